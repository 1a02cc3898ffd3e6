//! Exact directional derivatives of the hybrid ODE ([`crate::ode`]) and of the outputs, its
//! modes frozen: within a mode ẋ = A(regime) x_e + B(regime) u is affine, so the derivative along
//! a seed is A v_e + B δu, with no finite difference and no round-off beyond the product's
//! (docs/physics.md, section 11). Three terms are not in (A, B) and are differentiated here:
//!
//! - an open vapour cavity holds its node's pressure at p_v − p_0, a constant: its column
//!   drops out (v_e is v with the open nodes' entries zeroed);
//! - the play operator of `piezo.hysteresis` adds T (y − v_in) to the stack force: while y
//!   holds, v_in = v_max/2 ± u_c/T moves it by ∓ δu_c (inside the amplifier range; 0 at a
//!   clamp, where v_in is constant); while v_in drags y the term is the constant ∓T r;
//! - the outputs: x_b, v_b, x_a are states; u_c = g·[x_b, z, w, v_b] in the linear regime (0
//!   saturated or with the controller off); v_in as above; the step prediction is linear in
//!   the state through its rows ([`crate::prediction`]) and does not follow the inputs of this
//!   instant (it holds the last step's disturbances).
//!
//! The sparsity of ∂ẋ/∂x and ∂ẋ/∂u is that of (A, B) plus, with `piezo.hysteresis`, the
//! controller's row into the stacks' velocities ([`ActiveAuxiliaryBearing::ode_jacobian_pattern`]).

use crate::engine::{ActiveAuxiliaryBearing, BearingInput, BearingOutput};
use crate::error::BearingError;
use crate::ode::{Cavities, Play};

/// Which entries of ∂ẋ/∂[x, u] can be nonzero: `states[i]` the states that ẋ_i depends on,
/// `inputs[i]` the inputs (0, 1: contact force x, y; 2..6: the actuator disturbances), both
/// sorted, for every mode, cavity flag and play operator state of these parameters.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct JacobianPattern {
    /// Per ODE state derivative, the ODE states it depends on.
    pub states: Vec<Vec<usize>>,
    /// Per ODE state derivative, the inputs it depends on.
    pub inputs: Vec<Vec<usize>>,
}

impl ActiveAuxiliaryBearing {
    /// ∂u_c/∂x · v of axis `axis` (0 with the controller off or saturated), `v` the axis's
    /// slice of an ODE seed.
    fn control_signal_along(&self, axis: usize, v: &[f64]) -> f64 {
        let m = &self.model;
        if !self.params.control_on || self.state.mode[axis].sat != 0 {
            return 0.0;
        }
        let l = &m.layout;
        let g = m.u_gains();
        g[0] * v[l.xb] + g[1] * v[l.z] + g[2] * v[l.w] + g[3] * v[l.xb + 1]
    }

    /// Whether v_in of each stack of `axis` is inside the amplifier range [0, v_max] (where it
    /// follows u_c), at the present state.
    fn voltages_free(&self, axis: usize) -> [bool; 2] {
        let vmax = self.params.piezo.max_voltage;
        let vin = self.stack_voltages(self.control_signal(axis));
        vin.map(|v| v > 0.0 && v < vmax)
    }

    /// ∂ẋ/∂x · `v` + ∂ẋ/∂u · `du` into `out` at the engine's state, modes and cavity flags
    /// frozen (module documentation); `v` and `out` have [`Self::ode_len`] entries.
    pub fn ode_jacobian_times(
        &self,
        open: &Cavities,
        play: &Play,
        v: &[f64],
        du: &BearingInput,
        out: &mut [f64],
    ) -> Result<(), BearingError> {
        let len = self.ode_len();
        if v.len() != len || out.len() != len {
            return Err(BearingError::Numerical(format!(
                "directional derivative: seed {} and result {} entries, the ODE has {len}",
                v.len(),
                out.len()
            )));
        }
        let n = self.model.layout.n;
        for axis in 0..2 {
            let (a, b) = self.model.physical(self.state.mode[axis]);
            let va = &v[axis * n..(axis + 1) * n];
            let mut u = [
                du.contact_force[axis],
                du.actuator_disturbance[2 * axis],
                du.actuator_disturbance[2 * axis + 1],
                0.0,
            ];
            if self.params.piezo.hysteresis {
                let dvin = self.control_signal_along(axis, va);
                let free = self.voltages_free(axis);
                for side in 0..2 {
                    // v_in = v_max/2 + u_c/T on side 0, − u_c/T on side 1; T (y − v_in) with y
                    // held moves by −T δv_in = ∓δu_c.
                    if play.drag[axis][side] == 0 && free[side] {
                        u[1 + side] -= if side == 0 { dvin } else { -dvin };
                    }
                }
            }
            let o = &mut out[axis * n..(axis + 1) * n];
            o.fill(0.0);
            for (j, col) in a.as_slice().chunks_exact(n).enumerate() {
                let held = self
                    .node_of_index(j)
                    .is_some_and(|k| open.open[axis].get(k).copied().unwrap_or(false));
                let vj = if held { 0.0 } else { va[j] };
                if vj != 0.0 {
                    for (oi, &aij) in o.iter_mut().zip(col) {
                        *oi += aij * vj;
                    }
                }
            }
            for (&uj, col) in u.iter().zip(b.as_slice().chunks_exact(n)) {
                if uj != 0.0 {
                    for (oi, &bij) in o.iter_mut().zip(col) {
                        *oi += bij * uj;
                    }
                }
            }
        }
        Ok(())
    }

    /// The outputs' derivative along the ODE seed `v` (the inputs of this instant move no
    /// output: the outputs are those of the state), as a [`BearingOutput`] of sensitivities;
    /// the horizon and the step compliances, which no state moves, are 0.
    pub fn output_jacobian_times(
        &self,
        open: &Cavities,
        v: &[f64],
    ) -> Result<BearingOutput, BearingError> {
        let len = self.ode_len();
        if v.len() != len {
            return Err(BearingError::Numerical(format!(
                "directional derivative: seed {} entries, the ODE has {len}",
                v.len()
            )));
        }
        let m = &self.model;
        let l = &m.layout;
        let n = l.n;
        let t = self.params.piezo.transform_ratio;
        let mut o = BearingOutput::default();
        for axis in 0..2 {
            let va = &v[axis * n..(axis + 1) * n];
            o.displacement[axis] = va[l.xb];
            o.velocity[axis] = va[l.xb + 1];
            o.actuator_displacement[2 * axis] = va[0];
            o.actuator_displacement[2 * axis + 1] = va[l.xar];
            let du = self.control_signal_along(axis, va);
            o.control_force[axis] = du;
            let free = self.voltages_free(axis);
            o.voltage[2 * axis] = if free[0] { du / t } else { 0.0 };
            o.voltage[2 * axis + 1] = if free[1] { -du / t } else { 0.0 };
            // The prediction rows act on the engine's scaled state ξ = S x_e.
            let xi: Vec<f64> = (0..n)
                .map(|j| {
                    let held = self
                        .node_of_index(j)
                        .is_some_and(|k| open.open[axis].get(k).copied().unwrap_or(false));
                    if held {
                        0.0
                    } else {
                        va[j] * m.scale[j]
                    }
                })
                .collect();
            match self
                .prediction
                .predict_linear(m, self.state.mode[axis], &xi)
            {
                Some((d, vel)) => {
                    o.predicted_displacement[axis] = d;
                    o.predicted_velocity[axis] = vel;
                }
                None => {
                    o.predicted_displacement[axis] =
                        va[l.xb] + va[l.xb + 1] * self.state.steps.last;
                    o.predicted_velocity[axis] = va[l.xb + 1];
                }
            }
        }
        Ok(o)
    }

    /// The sparsity of ∂ẋ/∂[x, u] over every mode these parameters can reach (the union of the
    /// regimes' (A, B), and the play operator's term), for a declared dependency list.
    pub fn ode_jacobian_pattern(&self) -> JacobianPattern {
        let n = self.model.layout.n;
        let len = self.ode_len();
        let mut states = vec![std::collections::BTreeSet::new(); len];
        let mut inputs = vec![std::collections::BTreeSet::new(); len];
        let l = &self.model.layout;
        for regime in crate::model::Regime::all() {
            let (a, b) = self.model.physical(regime);
            for axis in 0..2 {
                for j in 0..n {
                    for i in 0..n {
                        if a[(i, j)] != 0.0 {
                            states[axis * n + i].insert(axis * n + j);
                        }
                    }
                }
                for (k, input) in [axis, 2 + 2 * axis, 3 + 2 * axis].into_iter().enumerate() {
                    for i in 0..n {
                        if b[(i, k)] != 0.0 {
                            inputs[axis * n + i].insert(input);
                        }
                    }
                }
                if self.params.piezo.hysteresis && self.params.control_on {
                    // The stack forces' inputs (columns 1, 2 of B) carry ∓δu_c.
                    for k in [1, 2] {
                        for i in 0..n {
                            if b[(i, k)] != 0.0 {
                                for j in [l.xb, l.xb + 1, l.z, l.w] {
                                    states[axis * n + i].insert(axis * n + j);
                                }
                            }
                        }
                    }
                }
            }
        }
        JacobianPattern {
            states: states
                .into_iter()
                .map(|s| s.into_iter().collect())
                .collect(),
            inputs: inputs
                .into_iter()
                .map(|s| s.into_iter().collect())
                .collect(),
        }
    }

    /// Index of state `j` of an axis into that axis's cavity flags, if it is a line node.
    fn node_of_index(&self, j: usize) -> Option<usize> {
        let l = &self.model.layout;
        if (l.line_l..l.line_l + l.nn).contains(&j) {
            Some(j - l.line_l)
        } else if (l.line_r..l.line_r + l.nn).contains(&j) {
            Some(l.nn + j - l.line_r)
        } else {
            None
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BearingParams;

    fn engine(p: &BearingParams) -> ActiveAuxiliaryBearing {
        ActiveAuxiliaryBearing::new(p).unwrap()
    }

    /// The ODE is affine within a mode, so a central difference is exact up to round-off:
    /// the directional derivative along each state and input matches it to 1e-6 of the
    /// column's size (the difference's round-off over a step of 1e-3 nominal-scaled units), in
    /// the rest mode and in one with a saturated controller, the play operator and cavities,
    /// and in the rest mode with the line reduced (`line.mode_cutoff`).
    #[test]
    fn directional_derivatives_match_central_differences() {
        let mut cases = Vec::new();
        let mut p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        cases.push((p.clone(), false));
        let mut reduced = p.clone();
        reduced.line.mode_cutoff = 5e3;
        reduced.line.cavitation = false;
        cases.push((reduced, false));
        p.piezo.hysteresis = true;
        cases.push((p.clone(), true));
        for (p, pulled) in cases {
            let mut e = engine(&p);
            let len = e.ode_len();
            let mut x = vec![0.0; len];
            e.ode_state(&mut x);
            let l = e.model.layout;
            // A state off the rest, with (in the second case) a node pulled below the vapour
            // pressure so that its cavity opens.
            x[l.xb] = 2e-6;
            x[l.xb + 1] = -1e-3;
            x[l.z] = 1e-9;
            x[l.n + l.xb] = -3e-6;
            let mut open = e.cavities_open();
            let mut play = Play::default();
            let input = BearingInput {
                contact_force: [50.0, -100.0],
                actuator_disturbance: [1.0, -2.0, 3.0, 0.5],
            };
            if pulled {
                x[l.line_l + 1] = -2.0 * e.model.static_pressure();
            }
            e.set_ode_state(&x, &open).unwrap();
            e.ode_update(&mut open, &mut play, &input).unwrap();
            if pulled {
                assert!(open.open[0][1], "the pulled node cavitates");
            }
            let f = |e: &ActiveAuxiliaryBearing, x: &[f64], u: &BearingInput| {
                let mut e = e.clone();
                e.set_ode_state(x, &open).unwrap();
                let mut dx = vec![0.0; len];
                e.ode_derivatives(&open, &play, u, &mut dx).unwrap();
                dx
            };
            let scale: Vec<f64> = (0..len)
                .map(|i| {
                    let k = i % l.n;
                    if (l.line_l..l.xpl).contains(&k) || (l.line_r..l.xar).contains(&k) {
                        1e3
                    } else {
                        1e-9
                    }
                })
                .collect();
            let mut jv = vec![0.0; len];
            for j in 0..len + 6 {
                let mut v = vec![0.0; len];
                let mut du = BearingInput::default();
                let (mut xp, mut xm, mut up, mut um) = (x.clone(), x.clone(), input, input);
                let h;
                if j < len {
                    h = scale[j];
                    v[j] = 1.0;
                    xp[j] += h;
                    xm[j] -= h;
                } else {
                    h = 1.0;
                    let k = j - len;
                    if k < 2 {
                        du.contact_force[k] = 1.0;
                        up.contact_force[k] += h;
                        um.contact_force[k] -= h;
                    } else {
                        du.actuator_disturbance[k - 2] = 1.0;
                        up.actuator_disturbance[k - 2] += h;
                        um.actuator_disturbance[k - 2] -= h;
                    }
                }
                e.ode_jacobian_times(&open, &play, &v, &du, &mut jv)
                    .unwrap();
                let (fp, fm) = (f(&e, &xp, &up), f(&e, &xm, &um));
                let fd: Vec<f64> = fp
                    .iter()
                    .zip(&fm)
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect();
                let size = fd.iter().chain(&jv).fold(0.0f64, |m, v| m.max(v.abs()));
                let fsize = fp.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                for i in 0..len {
                    // Round-off of the difference: ~1e-16 of |f| over the step.
                    let tol = 1e-6 * size + 1e-13 * fsize / h;
                    assert!(
                        (jv[i] - fd[i]).abs() <= tol,
                        "column {j} row {i}: {} against {} (tol {tol})",
                        jv[i],
                        fd[i]
                    );
                }
            }
        }
    }

    /// The outputs' derivative along each state equals a central difference of the outputs
    /// (affine in the state within a mode), with the step prediction's horizon set by two
    /// equal steps, so that its rows are the ones differentiated; tolerance as above.
    #[test]
    fn output_derivatives_match_central_differences() {
        let p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        let mut e = engine(&p);
        let input = BearingInput {
            contact_force: [20.0, -80.0],
            ..BearingInput::default()
        };
        e.step(&input, 1e-5).unwrap();
        e.step(&input, 1e-5).unwrap();
        assert!(
            e.output().step_prediction_horizon > 0.0,
            "the horizon is set"
        );
        let len = e.ode_len();
        let mut x = vec![0.0; len];
        e.ode_state(&mut x);
        let open = e.cavities_open();
        let flat = |o: &BearingOutput| {
            let mut v = Vec::new();
            v.extend(o.displacement);
            v.extend(o.velocity);
            v.extend(o.actuator_displacement);
            v.extend(o.voltage);
            v.extend(o.control_force);
            v.extend(o.predicted_displacement);
            v.extend(o.predicted_velocity);
            v
        };
        let l = e.model.layout;
        for j in 0..len {
            let k = j % l.n;
            let line = (l.line_l..l.xpl).contains(&k) || (l.line_r..l.xar).contains(&k);
            let h = if line { 1e3 } else { 1e-9 };
            let mut v = vec![0.0; len];
            v[j] = 1.0;
            let jv = flat(&e.output_jacobian_times(&open, &v).unwrap());
            let at = |d: f64| {
                let mut f = e.clone();
                let mut y = x.clone();
                y[j] += d;
                f.set_ode_state(&y, &open).unwrap();
                flat(&f.output())
            };
            let (fp, fm, f0) = (at(h), at(-h), flat(&e.output()));
            let size = fp.iter().chain(&fm).fold(0.0f64, |m, a| m.max(a.abs()));
            let fsize = f0.iter().fold(0.0f64, |m, a| m.max(a.abs()));
            for (r, (a, (b, c))) in jv.iter().zip(fp.iter().zip(&fm)).enumerate() {
                let fd = (b - c) / (2.0 * h);
                // Round-off of the difference: ~1e-16 of the outputs over the step.
                let tol = 1e-6 * a.abs().max(fd.abs()) + 1e-13 * fsize.max(size) / h;
                assert!(
                    (a - fd).abs() <= tol,
                    "state {j}, output {r}: {a} against {fd}"
                );
            }
        }
    }

    /// The pattern covers every nonzero of the Jacobian of the regimes reached here (a dense
    /// probe: every column of ∂ẋ/∂x through [`ActiveAuxiliaryBearing::ode_jacobian_times`]).
    #[test]
    fn the_pattern_covers_a_dense_probe() {
        let mut p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        p.piezo.hysteresis = true;
        let e = engine(&p);
        let pat = e.ode_jacobian_pattern();
        let len = e.ode_len();
        let open = e.cavities_open();
        let play = Play::default();
        let mut jv = vec![0.0; len];
        let mut nnz = 0;
        for j in 0..len {
            let mut v = vec![0.0; len];
            v[j] = 1.0;
            e.ode_jacobian_times(&open, &play, &v, &BearingInput::default(), &mut jv)
                .unwrap();
            for i in 0..len {
                if jv[i] != 0.0 {
                    nnz += 1;
                    assert!(pat.states[i].contains(&j), "({i}, {j}) not declared");
                }
            }
        }
        let declared: usize = pat.states.iter().map(Vec::len).sum();
        // The union over regimes declares at least what this one has, and the Jacobian is
        // sparse: a few entries per row.
        assert!(
            declared >= nnz && declared < 6 * len,
            "{declared} {nnz} {len}"
        );
    }
}
