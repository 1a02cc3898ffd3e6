//! The plans of repeated Float64 Gets.
//!
//! A co-simulation master reads the same arrays of value references at every step: RotorAMB's
//! coupled outputs after each step, then its recorded ones at each output point. Which getter
//! answers a reference is fixed by the variable table, so the lookups of one such call hold
//! for every later call with the same array; a plan keeps the getters of one array. The
//! instance keeps the plans of the last [`PLANS`] arrays it read (two alternating arrays, as
//! the master's, both stay planned), each made on the array's first read. Only arrays of
//! table variables are planned: the independent variable and the Model Exchange variables
//! are answered from the instance's own state on the general path. A read changes nothing, so
//! a plan needs no mode: the instance checks the mode before it asks the plans.

use crate::variables::{find, Kind, Variable};

/// Arrays planned at once: a master's two per instance (coupled, recorded) with room for an
/// importer that reads a few more; past it the oldest plan is replaced.
pub(crate) const PLANS: usize = 4;

/// A Float64 variable's getter.
type Getter<M> = fn(&M) -> f64;

struct Plan<M> {
    vrs: Vec<u32>,
    getters: Vec<Getter<M>>,
}

pub(crate) struct GetPlans<M> {
    plans: Vec<Plan<M>>,
    /// The plan the next new array replaces once [`PLANS`] are kept.
    next: usize,
}

impl<M> Default for GetPlans<M> {
    fn default() -> Self {
        GetPlans {
            plans: Vec::new(),
            next: 0,
        }
    }
}

impl<M> GetPlans<M> {
    /// Reads `vrs` into `out` where a plan covers the array; false (and `out` untouched)
    /// where none does.
    pub(crate) fn apply(&self, vrs: &[u32], model: &M, out: &mut [f64]) -> bool {
        let Some(plan) = self.plans.iter().find(|p| p.vrs == vrs) else {
            return false;
        };
        if out.len() != plan.getters.len() {
            return false;
        }
        for (o, get) in out.iter_mut().zip(&plan.getters) {
            *o = get(model);
        }
        true
    }

    /// After a successful general Get of `vrs` (from `table`): plans the array if every
    /// reference is a Float64 variable of the table.
    pub(crate) fn observe(&mut self, vrs: &[u32], table: &[Variable<M>]) {
        if vrs.is_empty() || self.plans.iter().any(|p| p.vrs == vrs) {
            return;
        }
        let getters: Option<Vec<Getter<M>>> = vrs
            .iter()
            .map(|&vr| match find(table, vr).map(|v| &v.kind) {
                Some(Kind::Float64 { get, .. }) => Some(*get),
                _ => None,
            })
            .collect();
        let Some(getters) = getters else {
            return;
        };
        let plan = if self.plans.len() < PLANS {
            self.plans.push(Plan {
                vrs: Vec::new(),
                getters: Vec::new(),
            });
            self.plans.last_mut().expect("pushed above")
        } else {
            let k = self.next;
            self.next = (k + 1) % PLANS;
            &mut self.plans[k]
        };
        plan.vrs.clear();
        plan.vrs.extend_from_slice(vrs);
        plan.getters = getters;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::{Causality, Variability};

    #[derive(Default)]
    struct M {
        a: f64,
        b: f64,
        n: i32,
    }

    fn table() -> Vec<Variable<M>> {
        vec![
            Variable::input(1, "a", "input", "N", |m| m.a, |m, x| m.a = x),
            Variable::input(2, "b", "input", "N", |m| m.b, |m, x| m.b = x),
            Variable {
                vr: 3,
                name: "n",
                description: "an integer",
                causality: Causality::Output,
                variability: Variability::Discrete,
                initial: None,
                kind: Kind::Int32 {
                    min: None,
                    max: None,
                    get: |m: &M| m.n,
                    set: None,
                },
            },
        ]
    }

    /// An array is planned on its first read and then answered in its own order with the
    /// model's values of the moment; other arrays and wrong lengths are not the plan's.
    #[test]
    fn a_read_array_is_planned_and_reads_the_current_values() {
        let t = table();
        let mut p = GetPlans::default();
        let mut m = M {
            a: 1.0,
            b: 2.0,
            n: 3,
        };
        let mut out = [0.0; 2];
        assert!(!p.apply(&[2, 1], &m, &mut out), "not read yet");
        p.observe(&[2, 1], &t);
        assert!(p.apply(&[2, 1], &m, &mut out));
        assert_eq!(out, [2.0, 1.0]);
        m.a = 5.0;
        assert!(p.apply(&[2, 1], &m, &mut out));
        assert_eq!(out, [2.0, 5.0]);
        assert!(!p.apply(&[1, 2], &m, &mut out));
        assert!(!p.apply(&[2, 1], &m, &mut out[..1]));
        let mut three = [0.0; 3];
        assert!(!p.apply(&[2, 1], &m, &mut three));
    }

    /// Arrays with a reference outside the table's Float64 variables are never planned;
    /// past [`PLANS`] arrays the oldest plan gives way, the newer ones stay.
    #[test]
    fn only_float_arrays_are_planned_and_the_oldest_gives_way() {
        let t = table();
        let mut p = GetPlans::default();
        let m = M::default();
        let mut out = [0.0; 2];
        for vrs in [[1, 3], [1, 0], [1, 99]] {
            p.observe(&vrs, &t);
            assert!(!p.apply(&vrs, &m, &mut out), "{vrs:?}");
        }
        let arrays: Vec<Vec<u32>> = (0..=PLANS as u32)
            .map(|k| vec![1; k as usize + 1])
            .collect();
        for a in &arrays {
            p.observe(a, &t);
        }
        let mut buf = [0.0; PLANS + 1];
        assert!(
            !p.apply(&arrays[0], &m, &mut buf[..1]),
            "the oldest is gone"
        );
        for a in &arrays[1..] {
            assert!(p.apply(a, &m, &mut buf[..a.len()]), "{a:?}");
        }
    }
}
