//! Design studies of the active auxiliary bearing on top of the physics crate `aab-bearing`:
//! the paper's quantities and figures, impulse responses, and the offline design of the
//! controllers (margins over plant sets). The FMU does not depend on this crate; the master's
//! `aab figures` and `examples/control_design.rs` do.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops mirror the matrix equations; iterator rewrites obscure them.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod control;
pub mod figures;
pub mod plants;
