//! Errors of the bearing physics.

/// Everything that can go wrong when building or stepping the bearing model.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum BearingError {
    /// A parameter is outside its physical range or inconsistent with another one.
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// Structured parameter name, e.g. `seal.stiffness`.
        name: &'static str,
        /// The offending value (booleans/integers are converted to f64).
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// An input or the state is NaN or infinite.
    #[error("non-finite {what} (index {index}): {value}")]
    NonFinite {
        /// Which quantity: `contact_force`, `actuator_disturbance`, `state`, `step size`.
        what: &'static str,
        /// Index inside that quantity.
        index: usize,
        /// The value found.
        value: f64,
    },
    /// The communication step is not positive (every finite h > 0 is a step).
    #[error("step size h = {h} s is not positive")]
    InvalidStep {
        /// Requested step.
        h: f64,
    },
    /// A numerical operation failed (singular matrix, non-converging search).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A state from outside (a deserialised FMU state) that no run of the model reaches.
    #[error("invalid state: {0}")]
    InvalidState(String),
    /// Unknown structured parameter name.
    #[error("unknown parameter `{0}`")]
    UnknownParameter(String),
}
