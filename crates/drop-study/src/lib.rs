//! `aab-drop`: the study of a rotor drop on active auxiliary bearings, built on the generic
//! master (`aab-master`): the wiring of a drop (the contract's connections or the
//! interface-Jacobian coupling, `wiring`), its cases (`cases`) and metrics (`metrics`),
//! `aab demo` (`demo`) with its figures (`demo_figures`, drawn by `plot`), page and tables
//! (`demo_report`) and SSP (`demo_ssp`), and the drop section of `aab simulate
//! --summary-json` (`summary`).
//!
//! The modules are private: what the `aab` command line, the tests and the benches use is
//! re-exported here.

#![warn(unreachable_pub)]

mod cases;
mod demo;
mod demo_figures;
mod demo_report;
mod demo_ssp;
mod metrics;
mod plot;
mod summary;
mod wiring;

pub use cases::{Case, Coupling, DemoArgs, Settings, SCENARIOS};
pub use demo::run as run_demo;
pub use demo_ssp::files as demo_ssp_files;
pub use metrics::{peak_signals, validity_signals};
pub use plot::{render_png, write_figure_csv};
pub use summary::DropSummary;
pub use wiring::{case_spec, STEP_PREDICTIONS};
