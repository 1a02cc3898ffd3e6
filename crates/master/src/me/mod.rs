//! The Model Exchange path of the master: the ME components of a system integrated together,
//! monolithically (one state vector, one stiff solver), with Co-Simulation components stepped
//! at the communication points around them.
//!
//! Leaf first: `integrator.rs` integrates any hybrid ODE (diffsol's BDF, events);
//! `system.rs` makes the ME components and their connections one hybrid ODE; `run.rs` drives a
//! run of a mixed system and records it.

mod integrator;
mod jacobian;
pub(crate) mod run;
mod system;

#[cfg(test)]
mod jacobian_tests;
#[cfg(test)]
mod tests;
