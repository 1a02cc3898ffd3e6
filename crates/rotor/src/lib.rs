//! Physics of the rotor on two active magnetic bearings (AMBs) with auxiliary-bearing contact,
//! after "On the design of an active auxiliary bearing for rotor/magnetic bearing systems"
//! (eq. (1)-(4)). Pure Rust, no FFI. See `docs/rotor.md` for the layout, the decisions and the
//! comparison with the paper.
//!
//! Frame: rotor axis z, x/y in the bearing plane, y vertical up, gravity along -y. Index 0 is
//! auxiliary bearing / AMB "A" (at z = 0.025 m / 0.100 m), index 1 is "B".

#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops mirror the matrix notation of the equations.
#![allow(clippy::needless_range_loop)]
// Units are written in square brackets ([N], [m/s]), which rustdoc would take for links.
#![allow(rustdoc::broken_intra_doc_links)]

pub mod analysis;
pub mod contact;
mod engine;
mod error;
pub mod fe;
mod kernel;
pub mod model;
pub mod ode;
pub mod ode_jacobian;
mod params;
mod quiet;
pub mod validity;

pub use aab_stepping::WorkBound;
pub use engine::{
    AuxBearingState, RotorAmb, RotorInput, RotorOutput, StepPrediction, StepStats, CHUNK_MAX,
    CONTACT_STEP_RIGID,
};
pub use error::RotorError;
pub use params::{ParamSpec, RotorParams, G0, PARAMETERS};
