//! FNV-1a, 64 bit: stable across platforms and Rust versions, for the instantiation token and
//! the checksum of serialized FMU states.
//!
//! Each step `h ← (h ⊕ byte) · P` is a bijection of `h` for a fixed byte (P is odd), so two
//! inputs of equal length that differ in exactly one byte always hash differently: every
//! single-byte corruption of a serialized state is detected, not just most.

const PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a of `bytes` from the offset basis `offset`.
pub fn fnv1a(offset: u64, bytes: &[u8]) -> u64 {
    bytes
        .iter()
        .fold(offset, |h, b| (h ^ u64::from(*b)).wrapping_mul(PRIME))
}

/// The standard FNV-1a 64-bit offset basis.
pub const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;

#[cfg(test)]
mod tests {
    use super::*;

    /// Published FNV-1a 64 test vectors.
    #[test]
    fn known_vectors() {
        assert_eq!(fnv1a(OFFSET, b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a(OFFSET, b"a"), 0xaf63_dc4c_8601_ec8c);
        assert_eq!(fnv1a(OFFSET, b"foobar"), 0x8594_4171_f739_67e8);
    }

    /// The property the checksum relies on, exhaustively for every byte value at every
    /// position of a short message.
    #[test]
    fn every_single_byte_change_changes_the_hash() {
        let msg: Vec<u8> = (0..16u8).map(|i| i.wrapping_mul(37)).collect();
        let h0 = fnv1a(OFFSET, &msg);
        for i in 0..msg.len() {
            for v in 0..=255u8 {
                if v == msg[i] {
                    continue;
                }
                let mut m = msg.clone();
                m[i] = v;
                assert_ne!(fnv1a(OFFSET, &m), h0, "byte {i} = {v}");
            }
        }
    }
}
