//! Import of FMI 3.0 Co-Simulation FMUs: unpack, read, load, instantiate.
//!
//! The layer is written on `fmi-sys` (bindgen types plus a libloading binding that resolves each
//! symbol as a `Result`) rather than on the `fmi` crate's `Fmi3Import`, because the master needs
//! things that importer does not give it in the form needed: per-instance log routing with the
//! instance name through `instanceEnvironment`, FMU-state rollback with reuse of state buffers,
//! `fmi3Discard` as a recoverable outcome, refusal of unsafe archive entries with a size cap, a
//! libpython preload for FMUs that expect the host to carry Python, and one error enum whose
//! messages name the file and the failing function.

pub mod archive;
pub mod elf;
pub mod instance;
pub mod model_description;
pub mod python_env;
pub mod value;

pub use instance::{Fmu, Instance, StepOutcome};
pub use model_description::{
    Causality, Initial, ModelDescription, ModelVariable, VarType, Variability,
};
pub use value::Value;
