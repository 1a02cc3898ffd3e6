//! Errors of the rotor engine.

/// Everything that can go wrong when building or stepping the rotor model.
///
/// The engine never panics on finite input: every failure surfaces as one of these.
#[derive(Debug, thiserror::Error, Clone, PartialEq)]
pub enum RotorError {
    /// A parameter is outside its physical range (see [`crate::PARAMETERS`]).
    #[error("invalid parameter `{name}` = {value}: {reason}")]
    InvalidParameter {
        /// FMU-side name of the parameter, e.g. `amb.kp`.
        name: &'static str,
        /// The offending value.
        value: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// An input, the time, the step size or the resulting state is NaN or infinite.
    #[error("non-finite value in {what}")]
    NonFinite {
        /// What was non-finite (`input`, `t`, `h`, `state`).
        what: &'static str,
    },
    /// The communication step size is not positive (every finite h > 0 is a step).
    #[error("invalid communication step h = {h} s: {reason}")]
    InvalidStep {
        /// The offending step size [s].
        h: f64,
        /// Why it is rejected.
        reason: String,
    },
    /// The parameters give a closed loop (rotor + AMB PID) that is unstable or a model
    /// that cannot be built (singular matrices, failed eigen-decomposition).
    #[error("model cannot be built: {reason}")]
    Model {
        /// Explanation.
        reason: String,
    },
    /// The implicit contact solve did not converge (should not happen for physical inputs).
    #[error("contact solve did not converge at t = {t} s (residual {residual} N)")]
    ContactSolve {
        /// Time of the failing substep [s].
        t: f64,
        /// Remaining residual norm [N].
        residual: f64,
    },
    /// The step needs more internal substeps than its [`aab_stepping::WorkBound`] allows and
    /// may not end early; the state is unchanged.
    #[error(
        "the step of {h} s from t = {t} s takes more than {max_substeps} internal substeps, \
         the bound of one step (within it the step reaches t = {reached} s)"
    )]
    WorkBound {
        /// Start of the step [s].
        t: f64,
        /// The step asked for [s].
        h: f64,
        /// The bound.
        max_substeps: u64,
        /// Where an early end would have been [s].
        reached: f64,
    },
    /// A state from outside (a deserialised FMU state) that no run of the model reaches.
    #[error("invalid state: {0}")]
    InvalidState(String),
    /// A parameter name that the model does not know (by-name access).
    #[error("unknown parameter `{0}`")]
    UnknownParameter(String),
}
