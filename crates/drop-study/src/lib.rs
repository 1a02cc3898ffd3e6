//! `aab-drop`: the study of a rotor drop on active auxiliary bearings, built on the generic
//! master (`aab-master`): the wiring of a drop (the contract's connections or the
//! interface-Jacobian coupling), its metrics ([`metrics`]), `aab demo` ([`demo`]) with its
//! figures (`demo_figures`, drawn by [`plot`]), page and tables (`demo_report`) and SSP
//! ([`demo_ssp`]), and the drop section of `aab simulate --summary-json` ([`summary`]).

pub mod cases;
pub mod demo;
mod demo_figures;
mod demo_report;
pub mod demo_ssp;
pub mod metrics;
pub mod plot;
pub mod summary;
pub mod wiring;
