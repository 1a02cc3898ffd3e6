//! Active auxiliary bearing physics: the piezo-hydraulic auxiliary bearing of
//! "On the design of an active auxiliary bearing for rotor/magnetic bearing systems",
//! both axes, four actuators. Pure Rust, no FFI, no unsafe. See `docs/physics.md`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops mirror the matrix equations; iterator rewrites obscure them.
#![allow(clippy::needless_range_loop)]

// Leaf first: parameters; the line and the laws; the time-domain model and its exact
// discretisation; the engine; the hybrid ODE over the engine's state (Model Exchange); the
// frequency response. Design studies are `aab-bearing-studies`.
pub mod engine;
pub mod error;
pub mod frf;
pub mod law;
pub mod line;
pub mod line_reduction;
pub mod modal;
pub mod modal_axis;
pub mod model;
pub mod ode;
pub mod ode_jacobian;
pub mod params;
pub mod prediction;
pub mod quiet;
pub mod real_schur;
pub mod switch_bound;
pub mod zoh;

pub use aab_stepping::WorkBound;
pub use engine::{ActiveAuxiliaryBearing, BearingInput, BearingOutput};
pub use error::BearingError;
pub use law::LinearLaw;
pub use params::{
    BearingMassParams, BearingParams, BoolSpec, ChamberParams, ControlParams, Controller,
    EndStopParams, EnumSpec, FluidParams, ForceLawParams, IntSpec, IsolatorParams, LineParams,
    ParamSpec, PidParams, PiezoParams, PipeParams, PlugParams, RetunedPidParams, SealParams,
    SolverParams, BOOLEAN_PARAMETERS, CONTROLLER_ITEMS, ENUMERATION_PARAMETERS, INTEGER_PARAMETERS,
    PARAMETERS,
};
