//! `aab`: a co-simulation master for FMI 2.0 and FMI 3.0 Co-Simulation FMUs, and the study of a rotor drop
//! on active auxiliary bearings built on it.

pub mod cli;
pub mod demo;
pub mod demo_figures;
pub mod demo_report;
pub mod demo_ssp;
pub mod error;
pub mod figures;
pub mod fmu;
pub mod master;
pub mod me;
pub mod metrics;
pub mod output;
pub mod plot;
mod slots;
pub mod ssp;
pub mod ssp_write;
pub mod summary;
pub mod system;
