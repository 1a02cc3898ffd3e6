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
    /// The step needs more substeps than its [`aab_stepping::WorkBound`] allows and may not
    /// end early; the state is unchanged.
    #[error(
        "the step of {h} s takes {substeps} substeps of at most {substep} s, more than \
         {max_substeps}, the bound of one step (within it the step covers {reach} s)"
    )]
    WorkBound {
        /// The step asked for [s].
        h: f64,
        /// Substeps it takes.
        substeps: f64,
        /// Their length [s].
        substep: f64,
        /// The bound.
        max_substeps: u64,
        /// The part of the step the bound covers [s].
        reach: f64,
    },
    /// A numerical operation failed (singular matrix, non-converging search).
    #[error("numerical failure: {0}")]
    Numerical(String),
    /// A state from outside (a deserialised FMU state) that no run of the model reaches.
    #[error("invalid state: {0}")]
    InvalidState(String),
    /// An axis index other than 0 (x) and 1 (y).
    #[error("axis {0} does not exist (0 = x, 1 = y)")]
    UnknownAxis(usize),
    /// Unknown structured parameter name.
    #[error("unknown parameter `{0}`")]
    UnknownParameter(String),
}
