//! FMU-state snapshots and their serialised form.
//!
//! The serialised form is plain data, never a memory image: a header, the snapshot encoded with
//! `postcard` (serde), and a checksum over everything before it.
//!
//! | bytes | content |
//! | --- | --- |
//! | 8 | magic `AABFMUST` |
//! | 2 | format version, little endian ([`FORMAT_VERSION`]) |
//! | 2 | length n of the instantiation token, little endian |
//! | n | instantiation token (UTF-8): a state of another model or table is refused |
//! | 4 | length m of the body, little endian |
//! | m | postcard encoding of [`Snapshot`] |
//! | 8 | FNV-1a 64 of all the bytes above, little endian ([`crate::hash`]) |
//!
//! Bytes after the checksum (an importer's buffer may be larger) are ignored. Decoding checks,
//! in order: length, magic, version, checksum (any single-byte corruption is refused here),
//! token, body; then every decoded field — the machine state is one of [`Mode::ALL`] (serde
//! refuses any other tag), the times are finite and ordered, and the model's own
//! [`Model::validate_state`] accepts the model.

use crate::hash::{fnv1a, OFFSET};
use crate::mode::Mode;
use crate::{instantiation_token, Model};

/// Everything SetFMUState restores.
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
pub const FORMAT_VERSION: u16 = 2;
/// Magic, version and token length.
const HEADER: usize = 12;
const CHECKSUM: usize = 8;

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
    #[error("serialized FMU state is corrupt: checksum {stored:016x} does not match the content ({computed:016x})")]
    Checksum { stored: u64, computed: u64 },
    #[error("serialized FMU state belongs to another model (token {0})")]
    OtherModel(String),
    #[error("serialized FMU state is corrupt: {0}")]
    Corrupt(String),
}

fn u16_at(b: &[u8], i: usize) -> Option<usize> {
    Some(usize::from(u16::from_le_bytes(
        b.get(i..i + 2)?.try_into().ok()?,
    )))
}

fn u32_at(b: &[u8], i: usize) -> Option<usize> {
    Some(u32::from_le_bytes(b.get(i..i + 4)?.try_into().ok()?) as usize)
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
        let sum = fnv1a(OFFSET, &out);
        out.extend_from_slice(&sum.to_le_bytes());
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let short = || SnapshotError::Truncated(bytes.len());
        if bytes.len() < HEADER {
            return Err(short());
        }
        if &bytes[..8] != MAGIC {
            return Err(SnapshotError::BadMagic);
        }
        let version = u16_at(bytes, 8).ok_or_else(short)? as u16;
        if version != FORMAT_VERSION {
            return Err(SnapshotError::Version(version));
        }
        let n = u16_at(bytes, 10).ok_or_else(short)?;
        let m = u32_at(bytes, HEADER + n).ok_or_else(short)?;
        let end = (HEADER + n + 4).checked_add(m).ok_or_else(short)?;
        let stored = bytes
            .get(end..end + CHECKSUM)
            .map(|b| u64::from_le_bytes(b.try_into().expect("8 bytes")))
            .ok_or_else(short)?;
        let computed = fnv1a(OFFSET, &bytes[..end]);
        if stored != computed {
            return Err(SnapshotError::Checksum { stored, computed });
        }
        let token = String::from_utf8_lossy(&bytes[HEADER..HEADER + n]);
        if token != instantiation_token::<M>() {
            return Err(SnapshotError::OtherModel(token.into_owned()));
        }
        let body = &bytes[HEADER + n + 4..end];
        let (snap, tail): (Self, &[u8]) =
            postcard::take_from_bytes(body).map_err(|e| SnapshotError::Corrupt(e.to_string()))?;
        if !tail.is_empty() {
            return Err(SnapshotError::Corrupt(format!(
                "{} bytes left inside the body",
                tail.len()
            )));
        }
        snap.validate()?;
        Ok(snap)
    }

    /// The decoded fields, each against what a state taken by this FMU can hold.
    fn validate(&self) -> Result<(), SnapshotError> {
        let bad = |what: String| Err(SnapshotError::Corrupt(what));
        if !self.time.is_finite() || !self.start_time.is_finite() {
            return bad(format!(
                "time {} / start time {} not finite",
                self.time, self.start_time
            ));
        }
        if let Some(stop) = self.stop_time {
            if !(stop.is_finite() && stop >= self.start_time) {
                return bad(format!(
                    "stop time {stop} not finite or before the start {}",
                    self.start_time
                ));
            }
        }
        // Before initialization the time is the start time (both 0 after instantiation).
        if self.time < self.start_time {
            return bad(format!(
                "time {} before the start time {}",
                self.time, self.start_time
            ));
        }
        self.model
            .validate_state()
            .map_err(|e| SnapshotError::Corrupt(format!("model state: {e}")))
    }
}
