//! The plan of a repeated Float64 Set of inputs.
//!
//! A co-simulation master sets the same inputs with the same array of value references at
//! every step. The table lookups and the mode checks of one such call hold for the next one
//! with the same references in the same mode, so the instance keeps, per value, only what is
//! left to check (finite, within the bounds) and where to write. A plan is made when a call
//! repeats the references of the call before it (an importer alternating between two arrays
//! never pays for plans it cannot use) and only of inputs (a parameter's Set has side effects:
//! the model's rebuild hook, the trial copy of a tunable one). The checks of a planned call are
//! those of the general path; a value it refuses is left to the general path, which names it.

use crate::mode::Mode;
use crate::variables::{find, Causality, Kind, Variable};

pub(crate) struct SetPlan<M> {
    /// The mode the plan's settability checks were made in.
    mode: Option<Mode>,
    /// The references of the plan.
    vrs: Vec<u32>,
    /// Per planned value: its setter and the range a value must lie in, apart so that the
    /// checks of a call run as one branch-free pass over the values. The range is the declared
    /// bounds clamped to the finite numbers (`f64::MIN`, `f64::MAX` where none is declared):
    /// `lo <= x <= hi` is then "finite and within the bounds", NaN failing both comparisons.
    setters: Vec<fn(&mut M, f64)>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The references of the last call, planned or not.
    last: Vec<u32>,
}

impl<M> Default for SetPlan<M> {
    fn default() -> Self {
        SetPlan {
            mode: None,
            vrs: Vec::new(),
            setters: Vec::new(),
            lo: Vec::new(),
            hi: Vec::new(),
            last: Vec::new(),
        }
    }
}

impl<M> SetPlan<M> {
    /// Writes `values` where the plan covers the call (`vrs` in `mode`) and every value
    /// passes its checks; all or nothing. False leaves the model untouched.
    pub(crate) fn apply(&self, mode: Mode, vrs: &[u32], values: &[f64], model: &mut M) -> bool {
        if self.mode != Some(mode) || self.vrs != vrs || values.len() != vrs.len() {
            return false;
        }
        // `&`, not `&&`: every value is checked whichever fails, so the pass has no branch.
        let ok = values
            .iter()
            .zip(&self.lo)
            .zip(&self.hi)
            .fold(true, |ok, ((&x, &lo), &hi)| ok & (x >= lo) & (x <= hi));
        if ok {
            for (set, &x) in self.setters.iter().zip(values) {
                set(model, x);
            }
        }
        ok
    }

    /// After a successful general Set of `vrs` (variables of `table`) in `mode`: plans it if
    /// it repeats the last call's references and sets inputs only.
    pub(crate) fn observe(&mut self, mode: Mode, vrs: &[u32], table: &[Variable<M>]) {
        if self.last != vrs {
            self.last.clear();
            self.last.extend_from_slice(vrs);
            return;
        }
        type Slot<M> = (fn(&mut M, f64), f64, f64);
        let slots: Option<Vec<Slot<M>>> = vrs
            .iter()
            .map(|&vr| match find(table, vr).map(|v| (v, &v.kind)) {
                Some((
                    v,
                    Kind::Float64 {
                        set: Some(set),
                        min,
                        max,
                        ..
                    },
                )) if v.causality == Causality::Input => Some((
                    *set,
                    min.unwrap_or(f64::MIN).max(f64::MIN),
                    max.unwrap_or(f64::MAX).min(f64::MAX),
                )),
                _ => None,
            })
            .collect();
        if let Some(slots) = slots {
            self.mode = Some(mode);
            self.vrs.clear();
            self.vrs.extend_from_slice(vrs);
            self.setters = slots.iter().map(|s| s.0).collect();
            self.lo = slots.iter().map(|s| s.1).collect();
            self.hi = slots.iter().map(|s| s.2).collect();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::Variability;

    #[derive(Default)]
    struct M {
        a: f64,
        b: f64,
        k: f64,
    }

    fn table() -> Vec<Variable<M>> {
        let bounded = Variable {
            vr: 2,
            name: "b",
            description: "bounded input",
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Float64 {
                unit: None,
                min: Some(0.0),
                max: Some(1.0),
                get: |m: &M| m.b,
                set: Some(|m: &mut M, x| m.b = x),
            },
        };
        vec![
            Variable::input(1, "a", "input", "N", |m| m.a, |m, x| m.a = x),
            bounded,
            Variable::parameter(
                3,
                "k",
                "parameter",
                "N",
                None,
                None,
                |m| m.k,
                |m, x| m.k = x,
            ),
        ]
    }

    /// A call is planned on its second sight, then written by the plan, all or nothing, with
    /// the general path's checks: finite and within the bounds.
    #[test]
    fn a_repeated_set_is_planned_and_checked_as_the_general_one() {
        let t = table();
        let mut p = SetPlan::default();
        let mut m = M::default();
        p.observe(Mode::StepMode, &[1, 2], &t);
        assert!(
            !p.apply(Mode::StepMode, &[1, 2], &[1.0, 0.5], &mut m),
            "seen once"
        );
        p.observe(Mode::StepMode, &[1, 2], &t);
        assert!(p.apply(Mode::StepMode, &[1, 2], &[1.0, 0.5], &mut m));
        assert_eq!((m.a, m.b), (1.0, 0.5));
        for bad in [
            [f64::NAN, 0.5],
            [2.0, 1.5],
            [2.0, -0.1],
            [f64::INFINITY, 0.5],
            [f64::NEG_INFINITY, 0.5],
            [2.0, f64::NAN],
        ] {
            assert!(!p.apply(Mode::StepMode, &[1, 2], &bad, &mut m), "{bad:?}");
            assert_eq!((m.a, m.b), (1.0, 0.5), "a refused call writes nothing");
        }
        // Another mode, other references or a length mismatch are not the plan's.
        assert!(!p.apply(Mode::EventMode, &[1, 2], &[3.0, 0.5], &mut m));
        assert!(!p.apply(Mode::StepMode, &[2, 1], &[0.5, 3.0], &mut m));
        assert!(!p.apply(Mode::StepMode, &[1, 2], &[3.0], &mut m));
        assert_eq!((m.a, m.b), (1.0, 0.5));
        // The largest finite numbers and the bounds themselves pass.
        for ok in [[f64::MAX, 1.0], [f64::MIN, 0.0]] {
            assert!(p.apply(Mode::StepMode, &[1, 2], &ok, &mut m), "{ok:?}");
            assert_eq!([m.a, m.b], ok);
        }
    }

    /// A Set that includes a parameter is never planned (its Set has side effects).
    #[test]
    fn a_set_with_a_parameter_is_not_planned() {
        let t = table();
        let mut p = SetPlan::default();
        let mut m = M::default();
        for _ in 0..3 {
            p.observe(Mode::InitializationMode, &[1, 3], &t);
        }
        assert!(!p.apply(Mode::InitializationMode, &[1, 3], &[1.0, 2.0], &mut m));
        assert_eq!((m.a, m.k), (0.0, 0.0));
    }
}
