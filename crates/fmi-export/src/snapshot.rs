//! FMU-state snapshots and their serialised form.
//!
//! The serialised form is plain data, never a memory image: a header, then the snapshot
//! encoded with `postcard` (serde). Header:
//!
//! | bytes | content |
//! | --- | --- |
//! | 8 | magic `AABFMUST` |
//! | 2 | format version, little endian ([`FORMAT_VERSION`]) |
//! | 2 | length n of the instantiation token, little endian |
//! | n | instantiation token (UTF-8): a state of another model or table is refused |
//! | 4 | length m of the body, little endian |
//! | m | postcard encoding of [`Snapshot`]; bytes after it are ignored |

use crate::instance::Mode;
use crate::{instantiation_token, Model};

/// Everything `fmi3SetFMUState` restores.
#[derive(Clone, serde::Serialize, serde::Deserialize)]
#[serde(bound = "M: Model")]
pub struct Snapshot<M: Model> {
    pub mode: Mode,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub model: M,
}

pub const MAGIC: &[u8; 8] = b"AABFMUST";
/// Bump when the layout of [`Snapshot`] or of any model state changes incompatibly.
pub const FORMAT_VERSION: u16 = 1;

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SnapshotError {
    #[error("serialized FMU state is too short ({0} bytes)")]
    Truncated(usize),
    #[error("not a serialized FMU state of this exporter (bad magic)")]
    BadMagic,
    #[error(
        "serialized FMU state has format version {0}, this FMU reads version {FORMAT_VERSION}"
    )]
    Version(u16),
    #[error("serialized FMU state belongs to another model (token {0})")]
    OtherModel(String),
    #[error("serialized FMU state is corrupt: {0}")]
    Corrupt(String),
}

impl<M: Model> Snapshot<M> {
    pub fn to_bytes(&self) -> Vec<u8> {
        let token = instantiation_token::<M>();
        let mut out = Vec::with_capacity(256);
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(token.len() as u16).to_le_bytes());
        out.extend_from_slice(token.as_bytes());
        // Serialising plain-data structs into a Vec cannot fail; an error here would be a bug
        // in a model's Serialize impl, which the FFI guard reports as an internal error.
        let body = postcard::to_allocvec(self).expect("model state serialisation failed");
        out.extend_from_slice(&(body.len() as u32).to_le_bytes());
        out.extend_from_slice(&body);
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, SnapshotError> {
        if bytes.len() < 12 {
            return Err(SnapshotError::Truncated(bytes.len()));
        }
        if &bytes[..8] != MAGIC {
            return Err(SnapshotError::BadMagic);
        }
        let version = u16::from_le_bytes([bytes[8], bytes[9]]);
        if version != FORMAT_VERSION {
            return Err(SnapshotError::Version(version));
        }
        let n = usize::from(u16::from_le_bytes([bytes[10], bytes[11]]));
        let token = bytes
            .get(12..12 + n)
            .ok_or(SnapshotError::Truncated(bytes.len()))?;
        let token = String::from_utf8_lossy(token);
        if token != instantiation_token::<M>() {
            return Err(SnapshotError::OtherModel(token.into_owned()));
        }
        let rest = &bytes[12 + n..];
        let m = rest
            .get(..4)
            .map(|b| u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as usize)
            .ok_or(SnapshotError::Truncated(bytes.len()))?;
        let body = rest
            .get(4..4 + m)
            .ok_or(SnapshotError::Truncated(bytes.len()))?;
        let (snap, tail): (Self, &[u8]) =
            postcard::take_from_bytes(body).map_err(|e| SnapshotError::Corrupt(e.to_string()))?;
        if !tail.is_empty() {
            return Err(SnapshotError::Corrupt(format!(
                "{} bytes left inside the body",
                tail.len()
            )));
        }
        Ok(snap)
    }
}
