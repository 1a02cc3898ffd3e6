//! `aab-master`: a co-simulation master for FMI 2.0 and FMI 3.0 FMUs, through their
//! Co-Simulation or their Model Exchange interface. It imports FMUs (`fmu`), builds a system
//! of instances and connections (`system`, from the flags or an SSP file: `ssp`), exchanges
//! the coupled values (`exchange`) and runs the coupling algorithms (`algorithm`; Model
//! Exchange components through `me`), records the results (`sink`, `output`) and summarizes a run (`summary`). It
//! knows no physics: a study (crates/drop-study) builds on it.
//!
//! The modules are private: what another crate (the `aab` command line, the drop study, the
//! tests, benches and fuzz targets) uses is re-exported here, so that anything else the
//! compiler sees unused is reported as dead.

#![warn(unreachable_pub)]

mod algorithm;
mod calls;
mod error;
mod exchange;
mod fmu;
mod me;
mod output;
mod sink;
mod slots;
mod ssp;
mod ssp_write;
mod summary;
mod system;
mod version;

pub use algorithm::{
    run, Algorithm, Ladder, Options, Stats, CHECKPOINT_INTERVAL, DEFAULT_LADDER_TOLERANCE,
    DEFAULT_TOLERANCE, LADDER_CLIMB_AFTER,
};
pub use error::{Error, Result};
pub use fmu::archive::{unzip_into, TempDir};
pub use fmu::instance::{Fmu, Instance, Interface, Unpacked};
pub use fmu::model_description::{Causality, ModelDescription, VarType};
pub use fmu::python_env::{pythonpath_with_site, site_packages_of};
pub use fmu::Value;
pub use me::run::{run as run_model_exchange, LinearAlgebra, MeOptions, SolverChoice};
pub use output::CsvSink;
pub use sink::{Recording, Select, Sink, Tee};
pub use ssp::{load as load_ssp, SspSystem};
pub use ssp_write::{describe, write_ssp, Experiment, SspFiles};
pub use summary::{FmuWarnings, RunSummary, SummaryExtension, FORMAT as SUMMARY_FORMAT};
pub use system::{System, SystemSpec, VarRef};
pub use version::FmiVersion;
