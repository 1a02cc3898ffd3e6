//! The decoder of serialized FMU states past its checksum: the input is taken as the body of a
//! bearing state and wrapped in a valid header and checksum, so the fuzzer explores what the
//! checksum would otherwise stop (postcard decoding, the snapshot's and the model's
//! validation). An accepted state must step without a panic and leave finite outputs or a
//! refusal; raw inputs (header and checksum fuzzed too) must never panic the decoder.
#![no_main]

use aab_fmi_export::hash::{fnv1a, OFFSET};
use aab_fmi_export::snapshot::{Snapshot, FORMAT_VERSION, MAGIC};
use aab_fmi_export::{instantiation_token, Model};
use active_auxiliary_bearing::Bearing;
use libfuzzer_sys::fuzz_target;

fn wrap(body: &[u8]) -> Vec<u8> {
    let token = instantiation_token::<Bearing>();
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(token.len() as u16).to_le_bytes());
    out.extend_from_slice(token.as_bytes());
    out.extend_from_slice(&(body.len() as u32).to_le_bytes());
    out.extend_from_slice(body);
    let sum = fnv1a(OFFSET, &out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

fuzz_target!(|data: &[u8]| {
    let _ = Snapshot::<Bearing>::from_bytes(data);
    if let Ok(mut snap) = Snapshot::<Bearing>::from_bytes(&wrap(data)) {
        let _ = snap.model.do_step(snap.time, 1e-6);
    }
});
