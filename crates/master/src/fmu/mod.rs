//! Import of FMI 2.0 and FMI 3.0 FMUs, Co-Simulation and Model Exchange: unpack, read, load,
//! instantiate.
//!
//! One importer: `model_description.rs` reads both versions into one model, `instance.rs`
//! drives one life cycle (`me.rs` the Model Exchange part of it); `abi2.rs` and `abi3.rs` make
//! the calls where the C ABIs differ, `abi_me.rs` their Model Exchange calls.
//!
//! The layer is written on `fmi-sys` (bindgen types plus a libloading binding that resolves each
//! symbol as a `Result`) rather than on the `fmi` crate's `Fmi3Import`, because the master needs
//! things that importer does not give it in the form needed: per-instance log routing with the
//! instance name through `instanceEnvironment`, FMU-state rollback with reuse of state buffers,
//! `fmi3Discard` as a recoverable outcome, refusal of unsafe archive entries with a size cap, a
//! libpython preload for FMUs that expect the host to carry Python, and one error enum whose
//! messages name the file and the failing function.

mod abi2;
mod abi3;
mod abi_me;
pub(crate) mod archive;
pub(crate) mod elf;
pub(crate) mod instance;
mod log;
pub(crate) mod me;
pub(crate) mod model_description;
pub(crate) mod python_env;
pub(crate) mod unpack_cache;
pub(crate) mod value;

pub(crate) use instance::{Fmu, Instance, Interface, StepOutcome};
pub(crate) use model_description::{Causality, ModelDescription, ModelVariable, VarType};
pub use value::Value;
