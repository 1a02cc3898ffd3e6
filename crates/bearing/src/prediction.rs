//! The step prediction a bearing offers the model that drives it (an interface-Jacobian
//! coupling): where the bearing will be at the end of the next communication step if no contact
//! force acts on it, and how far a contact force held over that step moves it.
//!
//! Within one mode the bearing is linear, so over a step h with the inputs held (ZOH)
//! `x(t+h) = Φ(h) x(t) + Γ(h) u`, and the bearing displacement and velocity at t + h are two
//! rows of that update: `d(t+h) = d_free + c_d f`, `v(t+h) = v_free + c_v f`, with `f` the contact
//! force held over the step, `c_d = (Γ(h))_{x_b, f}` [m/N] and `c_v = (Γ(h))_{v_b, f}` [m/(N s)].
//! A rotor that solves its contact with these sees the bearing's response within its own step
//! instead of the bearing's position one step late. The rows are exact for the mode at the
//! start of the step; mode switches, cavitation and the play operator inside the step are not
//! predicted (the bearing's own step still takes them).

use crate::modal::dot;
use crate::modal_axis::ModalMode;
use crate::model::{AxisModel, Regime, N_INPUTS};
use crate::zoh::Discrete;
use std::sync::{Arc, OnceLock};

/// The inputs' part of the displacement and velocity rows: x_b(t+h) gains dg · u, v_b(t+h)
/// vg · u, in physical units.
type InputRows = ([f64; N_INPUTS], [f64; N_INPUTS]);

/// The displacement and velocity rows of [Φ(h) Γ(h)] for one mode over the horizon, in
/// physical units, each form built on first use: the basis of a mode is a function of the
/// mode.
#[derive(Debug, Default)]
struct StepRows {
    /// Acting on the scaled state ξ (a dense axis): x_b(t+h) = d · ξ(t) + dg · u,
    /// v_b(t+h) = v · ξ(t) + vg · u, from the matrix exponential over the horizon.
    physical: OnceLock<(Vec<f64>, Vec<f64>, InputRows)>,
    /// Acting on the modal coordinates z (an axis in the mode's modal form), from the mode's
    /// modal step over the horizon (its blocks' small exponentials, no dense one): per modal
    /// coordinate k, the rows of everything an output reads from z, interleaved: the mode's
    /// outputs [x_b, v_b, x_aL, x_aR] ([`ModalMode::outputs`]), its u_lin, then d and v
    /// (x_b and v_b read through the step), and a zero (eight lanes, two vectors of four).
    modal: OnceLock<(Vec<[f64; 8]>, InputRows)>,
}

impl StepRows {
    /// The physical rows over `h` (one matrix exponential of the mode's (A, B)).
    fn physical(model: &AxisModel, mode: Regime, h: f64) -> (Vec<f64>, Vec<f64>, InputRows) {
        let (a, b) = model.continuous(mode);
        let z = Discrete::new(&a, &b, h);
        let (n, m) = (z.n, z.m);
        let l = &model.layout;
        let row = |i: usize| -> (Vec<f64>, [f64; N_INPUTS]) {
            let s = model.scale[i];
            let phi = z.phi[i * n..(i + 1) * n].iter().map(|p| p / s).collect();
            let mut g = [0.0; N_INPUTS];
            for (k, gk) in g.iter_mut().enumerate() {
                *gk = z.gamma[i * m + k] / s;
            }
            (phi, g)
        };
        let (d, dg) = row(l.xb);
        let (v, vg) = row(l.xb + 1);
        (d, v, (dg, vg))
    }

    /// The modal rows over `h` of the mode whose modal form is `mm`.
    fn modal(mm: &ModalMode, h: f64) -> (Vec<[f64; 8]>, InputRows) {
        let st = mm.basis.step(h);
        let through = |col: usize| {
            let r: Vec<f64> = mm.output_rows().iter().map(|o| o[col]).collect();
            let (rz, ru) = st.row_through(&r);
            let mut g = [0.0; N_INPUTS];
            for (gk, &v) in g.iter_mut().zip(&ru) {
                *gk = v;
            }
            (rz, g)
        };
        let ((d, dg), (v, vg)) = (through(0), through(1));
        let rows = (0..mm.basis.n)
            .map(|k| {
                let o = mm.output_rows()[k];
                [o[0], o[1], o[2], o[3], mm.u_lin_row()[k], d[k], v[k], 0.0]
            })
            .collect();
        (rows, (dg, vg))
    }
}

/// What the outputs of an axis in modal coordinates read from z, in one pass over it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ModalReadout {
    /// [x_b [m], v_b [m/s], x_aL [m], x_aR [m]], as [`ModalMode::outputs`].
    pub outputs: [f64; 4],
    /// u_lin [N], as [`ModalMode::u_lin`].
    pub u_lin: f64,
    /// The prediction over the horizon.
    pub prediction: AxisPrediction,
}

/// The prediction of one axis over the horizon of [`PredictionCache`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AxisPrediction {
    /// Bearing displacement at t + h with no contact force [m].
    pub displacement: f64,
    /// Bearing velocity at t + h with no contact force [m/s].
    pub velocity: f64,
    /// ∂x_b(t+h)/∂f for a contact force f held over the step [m/N].
    pub compliance: f64,
    /// ∂v_b(t+h)/∂f [m/(N s)].
    pub velocity_compliance: f64,
}

/// The step rows of every mode for one horizon, built on first use and shared by clones (the
/// FMI layer clones the model for every FMU state), like the engine's discretisations.
#[derive(Clone, Debug, Default)]
pub struct PredictionCache {
    horizon: f64,
    rows: Option<Arc<[OnceLock<Box<StepRows>>]>>,
}

impl PredictionCache {
    /// Predict over `h` from now on (nothing to build if it is the horizon already).
    pub fn set_horizon(&mut self, h: f64) {
        if self.rows.is_none() || self.horizon.to_bits() != h.to_bits() {
            self.horizon = h;
            self.rows = Some((0..Regime::COUNT).map(|_| OnceLock::new()).collect());
        }
    }

    /// The horizon [s], if one is set.
    pub fn horizon(&self) -> Option<f64> {
        self.rows.as_ref().map(|_| self.horizon)
    }

    /// The step rows of `mode` (each form built on first use). `None` without a horizon.
    fn rows(&self, mode: Regime) -> Option<&StepRows> {
        let rows = self.rows.as_ref()?;
        Some(rows[mode.index()].get_or_init(Box::default))
    }

    /// Prediction of one axis at the scaled state `xi` in `mode`, with the actuator
    /// disturbances `disturbance` [N] (and no contact force) held over the horizon. `None`
    /// without a horizon.
    pub fn predict(
        &self,
        model: &AxisModel,
        mode: Regime,
        xi: &[f64],
        disturbance: [f64; 2],
    ) -> Option<AxisPrediction> {
        let h = self.horizon;
        let (d, v, inputs) = self
            .rows(mode)?
            .physical
            .get_or_init(|| StepRows::physical(model, mode, h));
        Some(prediction(dot(d, xi), dot(v, xi), inputs, disturbance))
    }

    /// The state part of [`Self::predict`] (displacement and velocity rows times `xi`, the
    /// inputs' terms left out): the prediction's derivative along a seed `xi` of the scaled
    /// state. `None` without a horizon.
    pub fn predict_linear(
        &self,
        model: &AxisModel,
        mode: Regime,
        xi: &[f64],
    ) -> Option<(f64, f64)> {
        let h = self.horizon;
        let (d, v, _) = self
            .rows(mode)?
            .physical
            .get_or_init(|| StepRows::physical(model, mode, h));
        Some((dot(d, xi), dot(v, xi)))
    }

    /// The outputs, u_lin and the prediction of an axis at the modal coordinates `z` of
    /// `mode` (whose modal form is `mm`), in one pass over z: each is the sum its own row
    /// gives, in the same order. `None` without a horizon.
    pub fn modal_readout(
        &self,
        mode: Regime,
        mm: &ModalMode,
        z: &[f64],
        disturbance: [f64; 2],
    ) -> Option<ModalReadout> {
        let h = self.horizon;
        let (rows, inputs) = self
            .rows(mode)?
            .modal
            .get_or_init(|| StepRows::modal(mm, h));
        let mut acc = [0.0f64; 8];
        for (row, &zk) in rows.iter().zip(z) {
            for j in 0..8 {
                acc[j] += row[j] * zk;
            }
        }
        Some(ModalReadout {
            outputs: [acc[0], acc[1], acc[2], acc[3]],
            u_lin: acc[4],
            prediction: prediction(acc[5], acc[6], inputs, disturbance),
        })
    }
}

/// The prediction from the state's part of the displacement and velocity rows and their
/// inputs' part.
fn prediction(
    d_state: f64,
    v_state: f64,
    (dg, vg): &InputRows,
    disturbance: [f64; 2],
) -> AxisPrediction {
    // Inputs in the order of the model: contact force, the two disturbances, the constant.
    let u = [0.0, disturbance[0], disturbance[1], 1.0];
    AxisPrediction {
        displacement: d_state + dot(dg, &u),
        velocity: v_state + dot(vg, &u),
        compliance: dg[0],
        velocity_compliance: vg[0],
    }
}

#[cfg(test)]
mod tests {
    use crate::{ActiveAuxiliaryBearing, BearingInput, BearingParams};

    /// The prediction is the bearing's own step: a step of the horizon with a contact force f
    /// ends at d_free + c_d f, v_free + c_v f (one mode throughout: a small force on the rest
    /// state, PID on, so the controller's states take part).
    #[test]
    fn prediction_is_the_step_of_its_horizon() {
        let p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let h = 1e-6;
        let warm = BearingInput {
            contact_force: [3.0, -5.0],
            ..Default::default()
        };
        for _ in 0..20 {
            b.step(&warm, h).unwrap();
        }
        let o = b.output();
        assert_eq!(o.step_prediction_horizon, h);
        let f = [-7.0, 11.0];
        let mut c = b.clone();
        c.step(
            &BearingInput {
                contact_force: f,
                ..Default::default()
            },
            h,
        )
        .unwrap();
        let after = c.output();
        for axis in 0..2 {
            let d = o.predicted_displacement[axis] + o.step_compliance[axis] * f[axis];
            let v = o.predicted_velocity[axis] + o.step_velocity_compliance[axis] * f[axis];
            // Same Φ and Γ as the step (one exponential of the same matrices, h = 1 µs is one
            // substep): they differ by the round-off of two summation orders, ~1e-15 of the
            // terms; 1e-9 of the displacement scale is far below any physical effect.
            assert!(
                (d - after.displacement[axis]).abs()
                    <= 1e-9 * after.displacement[axis].abs().max(1e-9),
                "axis {axis}: predicted {d}, stepped {}",
                after.displacement[axis]
            );
            assert!(
                (v - after.velocity[axis]).abs() <= 1e-9 * after.velocity[axis].abs().max(1e-6),
                "axis {axis}: predicted {v}, stepped {}",
                after.velocity[axis]
            );
            // A force pushes the bearing its way: positive compliance (mass-like at 1 µs:
            // c_d ≈ h²/(2 m_b), c_v ≈ h/m_b within the stiffness' correction (ω h)²).
            let mb = p.bearing.mass;
            assert!((o.step_compliance[axis] / (h * h / (2.0 * mb)) - 1.0).abs() < 0.05);
            assert!((o.step_velocity_compliance[axis] / (h / mb) - 1.0).abs() < 0.05);
        }
    }
}
