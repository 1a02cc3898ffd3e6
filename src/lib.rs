//! `aab`: the command line that composes the generic co-simulation master (`aab-master`) with
//! the studies built on it: the rotor drop on active auxiliary bearings (`aab-drop`) and the
//! bearing study's figures (`aab-bearing-studies`).

pub mod cli;
mod figures;
