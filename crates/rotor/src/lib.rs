//! Rotor / AMB physics. See docs/rotor.md.
