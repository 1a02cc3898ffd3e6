//! The rotor as an ODE with events, for an importer's own solver (FMI Model Exchange):
//! `ẋ = f(x, u, modes)` from the same linear model (the system matrices of [`crate::model`]),
//! the same modal loads and the same contact law ([`crate::contact::ContactLaw::eval`]) as the
//! Co-Simulation engine; only the time integration differs.
//!
//! Continuous state `x = [s, Ω, φ]`: the engine's linear state `s` (modal coordinates and
//! velocities, PID integrators, filtered force commands, see [`crate::model`]), the spin speed
//! Ω (slowed by the friction torque) and the spin angle φ (phase of the unbalance).
//!
//! Discrete modes ([`Modes`]), switched only at time events: the AMBs acting (until
//! `amb.failureTime`) and the shock pulse acting (from `shock.start` for `shock.duration`).
//! Everything else is continuous in x: the contact force is zero at δ = 0 and grows from
//! there (eq. (2)-(3)), the Hunt-Crossley factor is clamped at zero continuously, and AMB
//! saturation is a clamp of the force command (continuous, only its slope jumps). A solver
//! steps over a kink of a continuous right-hand side with its error control; it is a mode
//! switch (a jump of f) that it must be stopped at. The contact onset is a kink of that kind,
//! but one so sharp (a free rotor meets a contact stiffness of order 1e8 N/m) that an
//! event indicator per auxiliary bearing, `c − |x_r − x_b|`, makes the solver land on it rather
//! than discover it by failed steps. Saturation keeps no indicator: its kink is mild (the
//! commanded force rolls off at ω_r, so it crosses the capacity at a finite rate).
//!
//! The auxiliary-bearing inputs (displacement and velocity of A and B) are held as set: no
//! extrapolation, the importer sets them as often as it evaluates f.

use crate::contact::ContactEval;
use crate::engine::{body_accel_in, shock_active};
use crate::{RotorAmb, RotorError, RotorInput, RotorParams};
use nalgebra::{DVector, DVectorView, DVectorViewMut};

/// Number of event indicators: contact onset at auxiliary bearings A and B.
pub const N_INDICATORS: usize = 2;

/// The discrete modes of the ODE, constant between events.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Modes {
    /// The AMBs act (before `amb.failureTime`): system matrix with the AMB loop, saturation.
    pub amb_on: bool,
    /// The shock pulse adds its base acceleration to gravity.
    pub shock_on: bool,
}

impl Modes {
    /// The modes that hold from time t on (the right limit at an event time): the AMBs act
    /// while `t < amb.failureTime`, the shock from its start (included) to its end (excluded),
    /// as in the Co-Simulation engine.
    pub fn at(p: &RotorParams, t: f64) -> Modes {
        Modes {
            amb_on: t < p.amb_failure_time,
            shock_on: shock_active(p, t),
        }
    }
}

/// The first time event after t (strictly): the AMB failure, the shock's start or end. A
/// shock of zero acceleration changes nothing and schedules no event.
pub fn next_time_event(p: &RotorParams, t: f64) -> Option<f64> {
    let shock = p.shock_duration > 0.0 && p.shock_acceleration != 0.0;
    let mut times = vec![p.amb_failure_time];
    if shock {
        times.extend([p.shock_start, p.shock_start + p.shock_duration]);
    }
    times.into_iter().filter(|&te| te > t).reduce(f64::min)
}

impl RotorAmb {
    /// Dimension of the ODE state `[s, Ω, φ]`.
    pub fn ode_len(&self) -> usize {
        self.model.n + 2
    }

    /// The ODE state `[s, Ω, φ]` into `x` (length [`RotorAmb::ode_len`]).
    pub fn ode_state(&self, x: &mut [f64]) {
        let n = self.model.n;
        x[..n].copy_from_slice(&self.state.s);
        x[n] = self.state.omega;
        x[n + 1] = self.state.phi;
    }

    /// Sets the ODE state and the modes, and evaluates the contact at the inputs so that
    /// [`RotorAmb::output`] reports this state's forces (the peak normal force is then the
    /// normal force: an importer samples the forces itself). Refuses a wrongly sized or
    /// non-finite `x` and leaves the rotor as it was.
    pub fn set_ode_state(
        &mut self,
        x: &[f64],
        input: &RotorInput,
        modes: Modes,
    ) -> Result<(), RotorError> {
        let n = self.model.n;
        if x.len() != n + 2 {
            return Err(RotorError::InvalidState(format!(
                "ODE state has {} entries, the model {}",
                x.len(),
                n + 2
            )));
        }
        if x.iter().any(|v| !v.is_finite()) {
            return Err(RotorError::NonFinite { what: "state" });
        }
        self.state.s.copy_from_slice(&x[..n]);
        self.state.omega = x[n];
        self.state.phi = x[n + 1];
        self.state.amb_on = modes.amb_on;
        self.refresh_contact(input);
        Ok(())
    }

    /// Re-evaluates the contact at the current state and the inputs `input` (after an input
    /// changed in Model Exchange), for [`RotorAmb::output`].
    pub fn refresh_contact(&mut self, input: &RotorInput) {
        let ev = self.ode_contact(input);
        for b in 0..2 {
            let e = &ev[b];
            self.state.fc[2 * b] = e.force[0];
            self.state.fc[2 * b + 1] = e.force[1];
            self.state.normal[b] = e.normal;
            self.state.peak[b] = e.normal;
            self.state.delta[b] = e.delta;
            self.state.tangential[b] = e.tangential;
            self.state.torque[b] = e.torque;
        }
        self.state.peak_force = self.state.force_magnitudes();
    }

    /// The contact at A and B for the current state and the bearings as set in `input`.
    pub(crate) fn ode_contact(&self, input: &RotorInput) -> [ContactEval; 2] {
        let m = &self.model;
        let s = self.state.s.as_slice();
        std::array::from_fn(|b| {
            let (x, v) = (m.node_disp(&m.row_aux[b], s), m.node_vel(&m.row_aux[b], s));
            let a = &input.aux[b];
            m.law.eval(
                [x[0] - a.displacement[0], x[1] - a.displacement[1]],
                [v[0] - a.velocity[0], v[1] - a.velocity[1]],
                self.state.omega,
            )
        })
    }

    /// `ẋ = f(x, u, modes)` at the current state into `dx` (length [`RotorAmb::ode_len`]):
    /// `ṡ = A s + B u` (eq. (1) reduced, with the AMB loop while it acts) with the modal loads
    /// `u` of the contact forces (eq. (2)-(4)), the unbalance `m e Ω²` at phase φ, the body
    /// acceleration (gravity and shock), the saturation excess and the gyroscopic change
    /// `-(Ω − Ω0) G ξ̇`; `Ω̇ = (τ_A + τ_B)/J_p` (friction drag); `φ̇ = Ω`.
    pub fn ode_derivatives(&self, input: &RotorInput, modes: Modes, dx: &mut [f64]) {
        let m = &self.model;
        let p = &self.params;
        let n = m.n;
        let nq = m.nq();
        let s = self.state.s.as_slice();
        let om = self.state.omega;
        let ev = self.ode_contact(input);
        let mut u = DVector::zeros(nq);
        let fc = [
            ev[0].force[0],
            ev[0].force[1],
            ev[1].force[0],
            ev[1].force[1],
        ];
        m.aux_modal_force(&fc, &mut u);
        let u = u.as_mut_slice();
        let ay = body_accel_in(p, modes.shock_on);
        m.add_unbalance_and_body(p.unbalance * om * om, self.state.phi, ay, u);
        if modes.amb_on {
            m.add_saturation_excess(s, p.amb_force_capacity, u);
        }
        m.add_gyroscopic_change(om, s, u);
        let a = if modes.amb_on { &m.a_on } else { &m.a_off };
        let mut ds = DVectorViewMut::from_slice(&mut dx[..n], n);
        ds.gemv(1.0, a, &DVectorView::from_slice(s, n), 0.0);
        for i in 0..nq {
            dx[nq + i] += u[i];
        }
        dx[n] = (ev[0].torque + ev[1].torque) / m.polar_inertia;
        dx[n + 1] = om;
    }

    /// The event indicators `z_b = c − |x_r − x_b|` at A and B (positive in the free gap,
    /// zero at contact onset) into `z` (length [`N_INDICATORS`]).
    pub fn ode_indicators(&self, input: &RotorInput, z: &mut [f64]) {
        let ev = self.ode_contact(input);
        for b in 0..2 {
            // δ = |d| − c as the contact law computes it, negated: the same rounding.
            z[b] = -ev[b].delta;
        }
    }
}
