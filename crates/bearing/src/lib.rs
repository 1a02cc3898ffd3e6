//! Active auxiliary bearing physics. See docs/physics.md.
