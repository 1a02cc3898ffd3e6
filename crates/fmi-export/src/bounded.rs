//! The bound on the work of one DoStep as a model declares and applies it: the parameter
//! `solver.maxSubstepsPerCall` (the most internal substeps one call takes), the refusal of a
//! step beyond it, and the [`StepEnd`] of a step that ended at it. Both FMUs step their engines
//! under this bound in [`crate::Model::do_step_bounded`]; what is theirs is the engine call and
//! the reason they give (their substeps, their wall time per substep).

use crate::variables::{Causality, Kind, Variability, Variable};
use crate::{ModelError, StepEnd};

/// The parameter's name.
pub const NAME: &str = "solver.maxSubstepsPerCall";

/// The parameter: a fixed Int32 within `range`, kept by the model (`get`, `set`).
pub fn parameter<M>(
    vr: u32,
    description: &'static str,
    range: (i32, i32),
    get: fn(&M) -> i32,
    set: fn(&mut M, i32),
) -> Variable<M> {
    Variable {
        vr,
        name: NAME,
        description,
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Int32 {
            min: Some(range.0),
            max: Some(range.1),
            get,
            set: Some(set),
        },
    }
}

/// The substeps one call may take at the parameter's value (at least one).
pub fn substeps(max_substeps_per_call: i32) -> u64 {
    max_substeps_per_call.max(1) as u64
}

/// Where the step ended: at t + h (`early_end` `None`), or at `early_end`, short of it, with
/// `reason` naming the bound.
pub fn step_end(early_end: Option<f64>, reason: impl FnOnce() -> String) -> StepEnd {
    match early_end {
        None => StepEnd::Complete,
        Some(time) => StepEnd::Early {
            time,
            reason: reason(),
        },
    }
}

/// A step beyond the bound that may not end early (FMI 3.0 without `earlyReturnAllowed`):
/// discarded, with what the importer can do about it.
pub fn refusal(engine_error: impl std::fmt::Display) -> ModelError {
    ModelError::Discard(format!(
        "{engine_error}: {NAME}; take shorter steps, raise it, or instantiate with \
         earlyReturnAllowed (FMI 3.0) to get the part within the bound"
    ))
}

/// The value of a restored FMU state against `range` (a Set refuses any other).
pub fn check(max_substeps_per_call: i32, (lo, hi): (i32, i32)) -> Result<(), ModelError> {
    if (lo..=hi).contains(&max_substeps_per_call) {
        Ok(())
    } else {
        Err(ModelError::Fatal(format!(
            "FMU state refused: {NAME} = {max_substeps_per_call} outside [{lo}, {hi}]"
        )))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_step_ends_where_the_engine_stopped_and_says_why() {
        assert_eq!(step_end(None, || unreachable!()), StepEnd::Complete);
        assert_eq!(
            step_end(Some(0.25), || "the bound".into()),
            StepEnd::Early {
                time: 0.25,
                reason: "the bound".into()
            }
        );
    }

    /// At least one substep, whatever a corrupted value says; the range inclusive.
    #[test]
    fn substeps_and_the_range_check() {
        assert_eq!(substeps(0), 1);
        assert_eq!(substeps(-5), 1);
        assert_eq!(substeps(100), 100);
        assert!(check(100, (100, 200)).is_ok() && check(200, (100, 200)).is_ok());
        let e = check(99, (100, 200)).unwrap_err().to_string();
        assert!(e.contains(NAME) && e.contains("99"), "{e}");
    }
}
