//! `aab-master`: a co-simulation master for FMI 2.0 and FMI 3.0 FMUs, through their
//! Co-Simulation or their Model Exchange interface. It imports FMUs ([`fmu`]), builds a system
//! of instances and connections ([`system`], from the flags or an SSP file: [`ssp`]), exchanges
//! the coupled values and runs the coupling algorithms ([`master`]; Model Exchange components
//! through [`me`]), records the results ([`output`]) and summarizes a run ([`summary`]). It
//! knows no physics: a study (crates/drop-study) builds on it.

pub mod error;
pub mod fmu;
pub mod master;
pub mod me;
pub mod output;
mod slots;
pub mod ssp;
pub mod ssp_write;
pub mod summary;
pub mod system;
mod version;
