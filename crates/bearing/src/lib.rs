//! Active auxiliary bearing physics: the piezo-hydraulic auxiliary bearing of
//! "On the design of an active auxiliary bearing for rotor/magnetic bearing systems",
//! both axes, four actuators. Pure Rust, no FFI, no unsafe. See `docs/physics.md`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops mirror the matrix equations; iterator rewrites obscure them.
#![allow(clippy::needless_range_loop)]

pub mod analysis;
pub mod control;
pub mod engine;
pub mod error;
pub mod figures;
pub mod line;
pub mod model;
pub mod params;
pub mod zoh;

pub use control::LinearLaw;
pub use engine::{ActiveAuxiliaryBearing, BearingInput, BearingOutput};
pub use error::BearingError;
pub use params::{
    BearingMassParams, BearingParams, ChamberParams, ControlParams, Controller, EndStopParams,
    FluidParams, ForceLawParams, IsolatorParams, LineParams, ParamInfo, PidParams, PiezoParams,
    PipeParams, PlugParams, RetunedPidParams, SealParams, PARAMETERS,
};
