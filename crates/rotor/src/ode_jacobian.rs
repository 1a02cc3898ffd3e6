//! Exact directional derivatives of the rotor's ODE ([`crate::ode`]) and of its outputs under
//! Model Exchange, at the current state and inputs, the discrete modes ([`Modes`]) frozen:
//! `∂f/∂x · v + ∂f/∂u · δu` and the outputs' likewise, with no finite difference.
//!
//! The right-hand side is `ṡ = A s + B u(s, Ω, φ, inputs)`, `Ω̇ = (τ_A + τ_B)/J_p`, `φ̇ = Ω`.
//! `A` is constant within a mode; the modal loads `u` are differentiated term by term:
//!
//! - the contact forces of eq. (2)-(4) at A and B, through the gradients of the law
//!   ([`crate::contact::ContactEval`]: `dfd`, `dfv`, `dfo`, the normal and friction force's
//!   own), with d = rotor − bearing displacement and v likewise, so that a bearing input
//!   enters with the opposite sign of the rotor's motion;
//! - the unbalance `m e Ω²` at phase φ (in Ω and φ), the gyroscopic change `-(Ω − Ω0) G ξ̇`
//!   (in Ω and ξ̇), the AMB saturation excess `sat(f) − f` (in the filtered commands);
//! - the friction drag torque `τ = R × friction force` in Ω̇.
//!
//! Where the law is not differentiable, the derivative of the side the model evaluates:
//!
//! - **contact onset** (δ = 0): the law gives f = 0 and ∂f = 0 at δ ≤ 0. The limit from inside is
//!   the same: df/dδ = 1/(A (ln(B/f) − 1/3)) → 0 as f → 0 (eq. (3)), and the Hunt-Crossley and
//!   friction terms carry a factor f. So the force is once differentiable there, but its slope
//!   climbs from 0 within nanometres (logarithmically in f): a difference straddling the onset
//!   is no measure of the derivative;
//! - **Hunt-Crossley clamp** (1 + χ δ̇ ≤ 0, a fast separation): the force is continuous, its
//!   slope jumps; at the clamp and beyond, the separated side's 0;
//! - **friction**: the law has no stick/slip switch. Coulomb's sign is regularised,
//!   s(v_t) = v_t/√(v_t² + v_ε²), smooth everywhere, steepest (1/v_ε) at v_t = 0: the
//!   derivative there is exact and large, not a one-sided choice;
//! - **Hertz transition force** f_t: the law is continued with its slope at f_t, so the slope
//!   is continuous (the curvature is not);
//! - **AMB saturation** (a command at ±`amb.forceCapacity` along a control axis): the
//!   unsaturated side's slope at the capacity itself, 0 beyond;
//! - the outputs' magnitudes (penetration max(δ, 0), |contact force|, the validity flags' √f):
//!   0 out of contact, where each is 0 nearby; the flags' √f has an infinite slope at the
//!   onset and is differentiated only in contact (f > 0).
//!
//! [`RotorAmb::ode_jacobian_pattern`] gives which entries can be nonzero, and which of them are
//! linear with a factor that changes only at the time events (the linear model `A`) against
//! those that move with the state (contact, unbalance, gyroscopic change, saturation).

use std::collections::BTreeSet;

use nalgebra::{DVector, DVectorView, DVectorViewMut};

use crate::contact::ContactEval;
use crate::ode::Modes;
use crate::{RotorAmb, RotorError, RotorInput, RotorOutput};

/// The inputs the ODE depends on: the displacement and velocity of auxiliary bearings A and B,
/// numbered `4 b + 2 axis + (0 displacement, 1 velocity)` (b: 0 = A, 1 = B; axis: 0 = x, 1 = y),
/// the order of the FMU's input value references 1-8.
pub const N_INPUTS: usize = 8;

/// The input number (see [`N_INPUTS`]) of bearing `b`'s displacement (`velocity` false) or
/// velocity along `axis`.
pub fn input_index(b: usize, axis: usize, velocity: bool) -> usize {
    4 * b + 2 * axis + usize::from(velocity)
}

/// Which entries of ∂ẋ/∂[x, u] can be nonzero, per ODE state derivative (all sorted), in both
/// modes of the AMBs and for every state; `nonlinear_*` are the entries among them whose factor
/// moves with the state (FMI `dependenciesKind="dependent"`), the others are linear with a
/// factor that changes only at time events (`"discrete"`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct JacobianPattern {
    /// Per derivative, the ODE states it depends on.
    pub states: Vec<Vec<usize>>,
    /// Per derivative, the inputs it depends on ([`N_INPUTS`]).
    pub inputs: Vec<Vec<usize>>,
    /// Per derivative, the states among `states` it depends on nonlinearly.
    pub nonlinear_states: Vec<Vec<usize>>,
    /// Per derivative, the inputs among `inputs` it depends on nonlinearly (all of them: the
    /// inputs enter through the contact law only).
    pub nonlinear_inputs: Vec<Vec<usize>>,
}

/// The ODE states each output depends on under Model Exchange (their inputs: the contact
/// quantities of bearing b follow bearing b's four inputs, nothing else does).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct OutputPattern {
    /// Contact force, friction force, drag torque and |contact force| at A, B: the modal
    /// coordinates and velocities read at the bearing's node (both planes) and Ω.
    pub contact: [Vec<usize>; 2],
    /// Normal force at A, B (and the flags that are functions of it): as `contact` without Ω.
    pub normal: [Vec<usize>; 2],
    /// Penetration and eccentricity at A, B: the modal coordinates read at the node.
    pub excursion: [Vec<usize>; 2],
    /// Rotor displacement at the node of bearing b along axis a: `[b][a]`.
    pub rotor_displacement: [[Vec<usize>; 2]; 2],
    /// Rotor velocity at the node of bearing b along a.
    pub rotor_velocity: [[Vec<usize>; 2]; 2],
    /// Rotor displacement at AMB b along a.
    pub amb_displacement: [[Vec<usize>; 2]; 2],
    /// Force of AMB b along a: the AMB's two filtered commands (saturation acts along axes at
    /// ±45°) and the displacement at the AMB (negative stiffness).
    pub amb_force: [[Vec<usize>; 2]; 2],
    /// Mid-span displacement along a.
    pub midspan: [Vec<usize>; 2],
    /// Spin speed: Ω.
    pub spin_speed: Vec<usize>,
}

/// `sat(f) − f`'s derivative along `df` at the filtered command `f` of one AMB (the rotation
/// into the control axes at ±45° of `model::saturate`, each clamped at ±`fmax`; slope 1 up to
/// and at the capacity, 0 beyond).
fn saturation_excess_along(f: [f64; 2], df: [f64; 2], fmax: f64) -> [f64; 2] {
    let r = core::f64::consts::FRAC_1_SQRT_2;
    let slope = |a: f64| if a.abs() <= fmax { 1.0 } else { 0.0 };
    let da1 = slope(r * (f[0] + f[1])) * r * (df[0] + df[1]);
    let da2 = slope(r * (-f[0] + f[1])) * r * (-df[0] + df[1]);
    [r * (da1 - da2) - df[0], r * (da1 + da2) - df[1]]
}

/// The AMB force's own (saturated command) derivative along `df`.
fn saturated_along(f: [f64; 2], df: [f64; 2], fmax: f64) -> [f64; 2] {
    let e = saturation_excess_along(f, df, fmax);
    [e[0] + df[0], e[1] + df[1]]
}

/// The contact's sensitivities at one bearing along (δd, δv, δΩ).
struct ContactAlong {
    /// Of the force on the rotor [x, y].
    force: [f64; 2],
    normal: f64,
    friction: f64,
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn contact_along(e: &ContactEval, dd: [f64; 2], dv: [f64; 2], dom: f64) -> ContactAlong {
    let mut force = [0.0; 2];
    for i in 0..2 {
        force[i] = dot(e.dfd[i], dd) + dot(e.dfv[i], dv) + e.dfo[i] * dom;
    }
    ContactAlong {
        force,
        normal: dot(e.dnd, dd) + dot(e.dnv, dv),
        friction: dot(e.dtd, dd) + dot(e.dtv, dv) + e.dto * dom,
    }
}

impl RotorAmb {
    /// Relative displacement and velocity sensitivities (rotor − bearing) at bearing `b` along
    /// the linear-state seed `vs` and the input seed `du`.
    fn relative_along(&self, b: usize, vs: &[f64], du: &RotorInput) -> ([f64; 2], [f64; 2]) {
        let m = &self.model;
        let (x, v) = (
            m.node_disp(&m.row_aux[b], vs),
            m.node_vel(&m.row_aux[b], vs),
        );
        let a = &du.aux[b];
        (
            [x[0] - a.displacement[0], x[1] - a.displacement[1]],
            [v[0] - a.velocity[0], v[1] - a.velocity[1]],
        )
    }

    fn check_seed(&self, what: &str, len: usize) -> Result<(), RotorError> {
        if len == self.ode_len() {
            Ok(())
        } else {
            Err(RotorError::InvalidState(format!(
                "directional derivative: {what} has {len} entries, the ODE {}",
                self.ode_len()
            )))
        }
    }

    /// `∂f/∂x · v + ∂f/∂u · du` of [`RotorAmb::ode_derivatives`] at the current state, the
    /// inputs `input` and the modes `modes`, into `out` (`v`, `out`: [`RotorAmb::ode_len`]
    /// entries; `du`: the seeds of the bearings' displacements and velocities, its step
    /// predictions unused, as the ODE's).
    pub fn ode_jacobian_times(
        &self,
        input: &RotorInput,
        modes: Modes,
        v: &[f64],
        du: &RotorInput,
        out: &mut [f64],
    ) -> Result<(), RotorError> {
        self.check_seed("the seed", v.len())?;
        self.check_seed("the result", out.len())?;
        let m = &self.model;
        let p = &self.params;
        let (n, nm, nq) = (m.n, m.nm, m.nq());
        let s = self.state.s.as_slice();
        let (om, phi) = (self.state.omega, self.state.phi);
        let (vs, vom, vphi) = (&v[..n], v[n], v[n + 1]);
        let a = if modes.amb_on { &m.a_on } else { &m.a_off };
        DVectorViewMut::from_slice(&mut out[..n], n).gemv(
            1.0,
            a,
            &DVectorView::from_slice(vs, n),
            0.0,
        );
        let ev = self.ode_contact(input);
        let mut dfc = [0.0; 4];
        let mut dtorque = 0.0;
        for (b, e) in ev.iter().enumerate() {
            let (dd, dv) = self.relative_along(b, vs, du);
            let c = contact_along(e, dd, dv, vom);
            dfc[2 * b] = c.force[0];
            dfc[2 * b + 1] = c.force[1];
            dtorque += m.law.radius * c.friction;
        }
        let mut u = DVector::zeros(nq);
        m.aux_modal_force(&dfc, &mut u);
        let u = u.as_mut_slice();
        // Unbalance m e Ω² (cos φ, sin φ) on its node's row.
        let fu = p.unbalance * om * om;
        let dfu = 2.0 * p.unbalance * om * vom;
        let (sn, cs) = phi.sin_cos();
        for i in 0..nm {
            let r = m.row_unb[i];
            u[i] += r * (dfu * cs - fu * sn * vphi);
            u[nm + i] += r * (dfu * sn + fu * cs * vphi);
        }
        if modes.amb_on {
            let iff = m.iff();
            let mut e = [0.0; 4];
            for b in 0..2 {
                let k = iff + 2 * b;
                let d = saturation_excess_along(
                    [s[k], s[k + 1]],
                    [vs[k], vs[k + 1]],
                    p.amb_force_capacity,
                );
                e[2 * b] = d[0];
                e[2 * b + 1] = d[1];
            }
            m.add_amb_loads(&e, u);
        }
        // -(Ω − Ω0) G ξ̇: along ξ̇ with the factor of this Ω, along Ω with this ξ̇.
        let dom = om - m.omega0;
        for i in 0..nq {
            let (mut gv, mut gs) = (0.0, 0.0);
            for j in 0..nq {
                let g = m.gyro[(i, j)];
                gv += g * vs[nq + j];
                gs += g * s[nq + j];
            }
            u[i] -= dom * gv + vom * gs;
        }
        for i in 0..nq {
            out[nq + i] += u[i];
        }
        out[n] = dtorque / m.polar_inertia;
        out[n + 1] = vom;
        Ok(())
    }

    /// The outputs' ([`RotorAmb::output`]) derivative along the ODE seed `v` and the input seed
    /// `du`, as a [`RotorOutput`] of sensitivities, for the outputs as Model Exchange has them:
    /// the contact evaluated at the state and the inputs `input` (the peaks are then the
    /// present forces, [`RotorAmb::set_ode_state`]). The mean contact force, which only a step
    /// sets, does not move (0).
    pub fn output_jacobian_times(
        &self,
        input: &RotorInput,
        v: &[f64],
        du: &RotorInput,
    ) -> Result<RotorOutput, RotorError> {
        self.check_seed("the seed", v.len())?;
        let m = &self.model;
        let p = &self.params;
        let n = m.n;
        let s = self.state.s.as_slice();
        let (vs, vom) = (&v[..n], v[n]);
        let mut o = RotorOutput {
            spin_speed: vom,
            spin_angle: v[n + 1],
            amb_active: self.state.amb_on,
            ..Default::default()
        };
        let ev = self.ode_contact(input);
        for (b, e) in ev.iter().enumerate() {
            o.rotor_displacement[b] = m.node_disp(&m.row_aux[b], vs);
            o.rotor_velocity[b] = m.node_vel(&m.row_aux[b], vs);
            o.amb_displacement[b] = m.node_disp(&m.row_amb[b], vs);
            o.sensor_displacement[b] = m.node_disp(&m.row_sensor[b], vs);
            let (dd, dv) = self.relative_along(b, vs, du);
            let c = contact_along(e, dd, dv, vom);
            o.contact_force[b] = [-c.force[0], -c.force[1]];
            o.normal_force[b] = c.normal;
            o.peak_normal_force[b] = c.normal;
            o.friction_force[b] = c.friction;
            o.drag_torque[b] = m.law.radius * c.friction;
            let x = m.node_disp(&m.row_aux[b], s);
            let a = &input.aux[b].displacement;
            let d = [x[0] - a[0], x[1] - a[1]];
            let r = d[0].hypot(d[1]);
            if r > 0.0 {
                // ∂|d|/∂d = n.
                let excursion = dot([d[0] / r, d[1] / r], dd);
                o.eccentricity[b] = excursion;
                if e.delta > 0.0 {
                    o.penetration[b] = excursion;
                }
            }
            let magnitude = e.force[0].hypot(e.force[1]);
            if magnitude > 0.0 {
                o.peak_contact_force[b] = dot(e.force, c.force) / magnitude;
            }
            if self.state.amb_on {
                let k = m.iff() + 2 * b;
                let f = saturated_along([s[k], s[k + 1]], [vs[k], vs[k + 1]], p.amb_force_capacity);
                let ks = p.amb_negative_stiffness;
                let xa = o.amb_displacement[b];
                o.amb_force[b] = [f[0] + ks * xa[0], f[1] + ks * xa[1]];
            }
        }
        o.midspan_displacement = m.node_disp(&m.row_unb, vs);
        Ok(o)
    }

    /// The modal coordinates (`velocity` false) or velocities of both planes that a node's
    /// modal row reads.
    fn read_by(&self, row: &DVector<f64>, planes: &[usize], velocity: bool) -> Vec<usize> {
        let (nm, nq) = (self.model.nm, self.model.nq());
        let base = if velocity { nq } else { 0 };
        let mut out = Vec::new();
        for &pl in planes {
            out.extend(
                (0..nm)
                    .filter(|&j| row[j] != 0.0)
                    .map(|j| base + pl * nm + j),
            );
        }
        out.sort_unstable();
        out
    }

    /// The sparsity of ∂ẋ/∂[x, u] over both AMB modes and every state (module documentation
    /// for the kinds). The linear model's entries are those of `A` (none of the defaults that
    /// scale them is zero, so other parameter values only keep or remove entries); the
    /// nonlinear ones are structural (wherever a modal row is nonzero).
    pub fn ode_jacobian_pattern(&self) -> JacobianPattern {
        let m = &self.model;
        let (n, nm, nq) = (m.n, m.nm, m.nq());
        let len = self.ode_len();
        let (iom, iphi) = (n, n + 1);
        let mut linear = vec![BTreeSet::new(); len];
        let mut nonlinear = vec![BTreeSet::new(); len];
        let mut inputs = vec![BTreeSet::new(); len];
        for a in [&m.a_on, &m.a_off] {
            for j in 0..n {
                for i in 0..n {
                    if a[(i, j)] != 0.0 {
                        linear[i].insert(j);
                    }
                }
            }
        }
        linear[iphi].insert(iom);
        // The accelerations of the modes a node's row reads, in both planes.
        let rows_of = |row: &DVector<f64>| -> Vec<usize> {
            (0..2)
                .flat_map(|pl| {
                    (0..nm)
                        .filter(move |&i| row[i] != 0.0)
                        .map(move |i| nq + pl * nm + i)
                })
                .collect()
        };
        for b in 0..2 {
            let row = &m.row_aux[b];
            let mut knowns = self.read_by(row, &[0, 1], false);
            knowns.extend(self.read_by(row, &[0, 1], true));
            knowns.push(iom);
            let bearing: Vec<usize> = (0..2)
                .flat_map(|axis| [input_index(b, axis, false), input_index(b, axis, true)])
                .collect();
            for i in rows_of(row).into_iter().chain([iom]) {
                nonlinear[i].extend(knowns.iter().copied());
                inputs[i].extend(bearing.iter().copied());
            }
            // Saturation: both commands of the AMB move both axes' forces.
            let iff = m.iff() + 2 * b;
            for i in rows_of(&m.row_amb[b]) {
                nonlinear[i].extend([iff, iff + 1]);
            }
        }
        for i in rows_of(&m.row_unb) {
            nonlinear[i].extend([iom, iphi]);
        }
        for i in 0..nq {
            for j in 0..nq {
                if m.gyro[(i, j)] != 0.0 {
                    nonlinear[nq + i].extend([nq + j, iom]);
                }
            }
        }
        let sorted = |s: BTreeSet<usize>| s.into_iter().collect::<Vec<_>>();
        let states = linear
            .iter()
            .zip(&nonlinear)
            .map(|(l, nl)| sorted(l.union(nl).copied().collect()))
            .collect();
        JacobianPattern {
            states,
            nonlinear_states: nonlinear.into_iter().map(sorted).collect(),
            nonlinear_inputs: inputs.clone().into_iter().map(sorted).collect(),
            inputs: inputs.into_iter().map(sorted).collect(),
        }
    }

    /// The states each output depends on under Model Exchange ([`OutputPattern`]).
    pub fn output_pattern(&self) -> OutputPattern {
        let m = &self.model;
        let (n, nm) = (m.n, m.nm);
        let mut o = OutputPattern {
            spin_speed: vec![n],
            ..Default::default()
        };
        for b in 0..2 {
            let row = &m.row_aux[b];
            let disp = self.read_by(row, &[0, 1], false);
            let mut normal = disp.clone();
            normal.extend(self.read_by(row, &[0, 1], true));
            normal.sort_unstable();
            let mut contact = normal.clone();
            contact.push(n);
            o.contact[b] = contact;
            o.normal[b] = normal;
            o.excursion[b] = disp;
            for a in 0..2 {
                o.rotor_displacement[b][a] = self.read_by(row, &[a], false);
                o.rotor_velocity[b][a] = self.read_by(row, &[a], true);
                let amb = self.read_by(&m.row_amb[b], &[a], false);
                o.amb_displacement[b][a] = amb.clone();
                let iff = m.iff() + 2 * b;
                let mut force = amb;
                force.extend([iff, iff + 1]);
                force.sort_unstable();
                o.amb_force[b][a] = force;
            }
        }
        for a in 0..2 {
            o.midspan[a] = self.read_by(&m.row_unb, &[a], false);
        }
        debug_assert!(o.midspan[1].iter().all(|&j| j < 2 * nm));
        o
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::RotorParams;

    /// A rotor dropped (AMBs off) and lowered onto bearing A, the bearings moving, with the
    /// spin off its nominal (so that the gyroscopic change acts) and friction: the state and
    /// inputs of a contact with sliding at both bearings (B pushed into contact too by
    /// its input).
    fn in_contact() -> (RotorAmb, RotorInput, Modes, Vec<f64>) {
        let p = RotorParams {
            amb_failure_time: 0.0,
            ..RotorParams::default()
        };
        let mut e = RotorAmb::new(&p).unwrap();
        let modes = Modes::at(&p, 0.0);
        let m = e.model().clone();
        let mut x = vec![0.0; e.ode_len()];
        e.ode_state(&mut x);
        let nm = m.nm;
        let nq = m.nq();
        let c = p.clearance;
        // The rigid translation of the y plane (modes 0, 1) down by c + 3 µm at A.
        let ya = |x: &[f64]| m.node_disp(&m.row_aux[0], x)[1];
        let mut k = 0;
        while ya(&x) > -(c + 3e-6) {
            for i in 0..2 {
                x[nm + i] -= 1e-7 * m.row_aux[0][i].signum();
            }
            k += 1;
            assert!(k < 1_000_000);
        }
        // Some motion of every mode, and a spin below nominal.
        for i in 2..nq {
            x[i] += 1e-9 * ((i % 5) as f64 - 2.0);
            x[nq + i] += 1e-5 * ((i % 3) as f64 - 1.0);
        }
        x[nq] += 0.01;
        x[nq + nm] -= 0.02;
        let n = m.n;
        x[n] = 0.8 * p.speed;
        x[n + 1] = 0.7;
        let mut input = RotorInput::default();
        input.aux[0].displacement = [1e-6, 0.5e-6];
        input.aux[0].velocity = [0.01, -0.02];
        // B: the bearing moved up into the rotor.
        let yb = m.node_disp(&m.row_aux[1], &x)[1];
        input.aux[1].displacement = [0.3e-6, yb + c + 2e-6];
        input.aux[1].velocity = [-0.01, 0.03];
        e.set_ode_state(&x, &input, modes).unwrap();
        (e, input, modes, x)
    }

    fn flat(o: &RotorOutput) -> Vec<f64> {
        let mut v = Vec::new();
        for b in 0..2 {
            v.extend(o.contact_force[b]);
            v.extend(o.rotor_displacement[b]);
            v.extend(o.rotor_velocity[b]);
            v.extend(o.amb_force[b]);
            v.extend(o.amb_displacement[b]);
            v.extend(o.sensor_displacement[b]);
        }
        v.extend(o.midspan_displacement);
        v.extend([o.spin_speed, o.spin_angle]);
        v.extend(o.penetration);
        v.extend(o.eccentricity);
        v.extend(o.normal_force);
        v.extend(o.peak_normal_force);
        v.extend(o.peak_contact_force);
        v.extend(o.friction_force);
        v.extend(o.drag_torque);
        for b in 0..2 {
            v.extend(o.mean_contact_force[b]);
        }
        v
    }

    /// The step of the central difference along each state and input: ~1e-9 m of rotor
    /// displacement and ~1e-7 m/s of velocity at a node (mass-normalised modes: a modal unit
    /// moves a node by ~1/√m), small against where the contact law bends (over δ ≈ 3 µm
    /// itself; the friction's regularisation over v_ε = 1e-2 m/s), large against the
    /// round-off of the force (its Newton solve stops at 1e-15 in ln f, ~1e-14 of f).
    fn steps(e: &RotorAmb) -> (Vec<f64>, Vec<f64>) {
        let m = e.model();
        let (n, nq) = (m.n, m.nq());
        let mass = m.mass.sqrt();
        let mut h = vec![0.0; e.ode_len()];
        for i in 0..nq {
            h[i] = 1e-9 * mass;
            h[nq + i] = 1e-7 * mass;
        }
        for i in m.iz()..m.iff() {
            h[i] = 1e-12;
        }
        for i in m.iff()..n {
            h[i] = 1e-3;
        }
        h[n] = 1e-4;
        h[n + 1] = 1e-6;
        let mut hu = vec![0.0; N_INPUTS];
        for b in 0..2 {
            for a in 0..2 {
                hu[input_index(b, a, false)] = 1e-9;
                hu[input_index(b, a, true)] = 1e-7;
            }
        }
        (h, hu)
    }

    fn seed_input(k: usize, value: f64) -> RotorInput {
        let mut u = RotorInput::default();
        let (b, a, vel) = (k / 4, (k % 4) / 2, k % 2 == 1);
        if vel {
            u.aux[b].velocity[a] = value;
        } else {
            u.aux[b].displacement[a] = value;
        }
        u
    }

    fn add(u: &RotorInput, d: &RotorInput) -> RotorInput {
        let mut r = *u;
        for b in 0..2 {
            for a in 0..2 {
                r.aux[b].displacement[a] += d.aux[b].displacement[a];
                r.aux[b].velocity[a] += d.aux[b].velocity[a];
            }
        }
        r
    }

    /// Central differences of the right-hand side and of the outputs along every state and
    /// input against the directional derivatives, at `x` and `input`. Tolerance, per entry:
    /// the central difference's truncation h² f'''/6 ~ (h/δ)² of the slope at these steps
    /// ([`steps`]), ~1e-9 of the terms an entry sums; those terms cancel up to ~1e3-fold in
    /// the friction's entries at zero sliding (μ f_n s' against the normal force's), so 1e-5 of
    /// the entry plus 1e-8 of the column's largest entry (derivatives and outputs apart), plus
    /// the round-off, 1e-14 of the row's values over the step (the contact force's Newton
    /// solve stops at 1e-15 in ln f).
    fn check(e: &RotorAmb, input: &RotorInput, modes: Modes, x: &[f64]) {
        let len = e.ode_len();
        let (h, hu) = steps(e);
        let eval = |x: &[f64], u: &RotorInput| {
            let mut f = e.clone();
            f.set_ode_state(x, u, modes).unwrap();
            let mut dx = vec![0.0; len];
            f.ode_derivatives(u, modes, &mut dx);
            (dx, flat(&f.output()))
        };
        let (f0, y0) = eval(x, input);
        let fsize = f0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let ysize = y0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let mut jv = vec![0.0; len];
        for j in 0..len + N_INPUTS {
            let mut v = vec![0.0; len];
            let (du, step, (fp, yp), (fm, ym));
            if j < len {
                v[j] = 1.0;
                du = RotorInput::default();
                step = h[j];
                let (mut xp, mut xm) = (x.to_vec(), x.to_vec());
                xp[j] += step;
                xm[j] -= step;
                (fp, yp) = eval(&xp, input);
                (fm, ym) = eval(&xm, input);
            } else {
                let k = j - len;
                du = seed_input(k, 1.0);
                step = hu[k];
                (fp, yp) = eval(x, &add(input, &seed_input(k, step)));
                (fm, ym) = eval(x, &add(input, &seed_input(k, -step)));
            }
            e.ode_jacobian_times(input, modes, &v, &du, &mut jv)
                .unwrap();
            let jy = flat(&e.output_jacobian_times(input, &v, &du).unwrap());
            for (what, exact, p, m, size) in [
                ("derivative", &jv, &fp, &fm, fsize),
                ("output", &jy, &yp, &ym, ysize),
            ] {
                let fd: Vec<f64> = p
                    .iter()
                    .zip(m)
                    .map(|(a, b)| (a - b) / (2.0 * step))
                    .collect();
                let col = fd
                    .iter()
                    .chain(exact.iter())
                    .fold(0.0f64, |a, v| a.max(v.abs()));
                for (i, (a, b)) in exact.iter().zip(&fd).enumerate() {
                    let row = p[i].abs().max(m[i].abs());
                    let tol = 1e-5 * a.abs().max(b.abs())
                        + 1e-8 * col
                        + 1e-14 * row.max(1e-6 * size) / step;
                    assert!(
                        (a - b).abs() <= tol,
                        "known {j}, {what} {i}: {a:e} against {b:e} (tol {tol:e})"
                    );
                }
            }
        }
    }

    #[test]
    fn directional_derivatives_match_central_differences_in_contact() {
        let (e, input, modes, x) = in_contact();
        let out = e.output();
        assert!(
            out.normal_force.iter().all(|&f| f > 0.0),
            "{:?}",
            out.normal_force
        );
        // Sliding, not at the regularisation's plateau: both within the friction law's bend.
        assert!(out.friction_force.iter().all(|&f| f != 0.0));
        check(&e, &input, modes, &x);
    }

    /// Levitated (AMBs on, out of contact) with a command beyond the AMB capacity on one
    /// control axis and another below it: the linear model, the saturation's slope and the
    /// gyroscopic change.
    #[test]
    fn directional_derivatives_match_central_differences_levitated_and_saturated() {
        let p = RotorParams::default();
        let mut e = RotorAmb::new(&p).unwrap();
        let modes = Modes::at(&p, 0.0);
        let mut x = vec![0.0; e.ode_len()];
        e.ode_state(&mut x);
        let m = e.model().clone();
        let iff = m.iff();
        x[iff] = 3.0 * p.amb_force_capacity;
        x[iff + 1] = 0.5 * p.amb_force_capacity;
        x[iff + 3] = -p.amb_force_capacity;
        x[m.nq() + 3] = 0.05;
        x[m.n] = 1.3 * p.speed;
        let input = RotorInput::default();
        e.set_ode_state(&x, &input, modes).unwrap();
        assert!(e.output().normal_force == [0.0; 2]);
        check(&e, &input, modes, &x);
    }

    /// Regularised friction near v_t = 0, where it is steepest: exact there too (it is smooth).
    #[test]
    fn friction_is_differentiated_at_zero_sliding_velocity() {
        let (mut e, mut input, modes, x) = in_contact();
        // The bearing's tangential velocity cancelling the surface speed Ω R at A to within
        // a tenth of v_ε: t = ẑ × n with n straight down is +x.
        let om = x[e.model().n];
        let r = e.model().law.radius;
        let v = e.model().node_vel(&e.model().row_aux[0], &x);
        input.aux[0].velocity = [v[0] + om * r - 1e-3, v[1]];
        e.set_ode_state(&x, &input, modes).unwrap();
        let ev = e.ode_contact(&input);
        assert!(
            ev[0].slip.abs() < 0.2 * e.model().law.v_eps,
            "{}",
            ev[0].slip
        );
        check(&e, &input, modes, &x);
    }

    /// The pattern covers every nonzero of the Jacobian at the probes above (dense: every
    /// column), and the entries it calls linear keep their value from one state to another
    /// of the same mode.
    #[test]
    fn the_pattern_covers_a_dense_probe_and_its_linear_entries_are_constant() {
        let (e, input, modes, x) = in_contact();
        let pat = e.ode_jacobian_pattern();
        let len = e.ode_len();
        let column = |e: &RotorAmb, input: &RotorInput, j: usize| {
            let mut v = vec![0.0; len];
            let mut du = RotorInput::default();
            if j < len {
                v[j] = 1.0;
            } else {
                du = seed_input(j - len, 1.0);
            }
            let mut out = vec![0.0; len];
            e.ode_jacobian_times(input, modes, &v, &du, &mut out)
                .unwrap();
            (out, e.output_jacobian_times(input, &v, &du).unwrap())
        };
        let mut other = e.clone();
        let mut y = x.clone();
        for (i, yi) in y.iter_mut().enumerate() {
            *yi *= 1.0 + 0.01 * (i % 3) as f64;
        }
        other.set_ode_state(&y, &input, modes).unwrap();
        let op = e.output_pattern();
        let mut nonzeros = 0;
        for j in 0..len + N_INPUTS {
            let (a, oa) = column(&e, &input, j);
            let (b, _) = column(&other, &input, j);
            for i in 0..len {
                if a[i] != 0.0 {
                    nonzeros += 1;
                    if j < len {
                        assert!(pat.states[i].contains(&j), "({i}, {j}) not declared");
                    } else {
                        assert!(
                            pat.inputs[i].contains(&(j - len)),
                            "({i}, u{}) not declared",
                            j - len
                        );
                    }
                }
                if j < len && pat.states[i].contains(&j) && !pat.nonlinear_states[i].contains(&j) {
                    assert_eq!(a[i], b[i], "({i}, {j}) is declared linear");
                }
            }
            if j < len {
                let has = |list: &[usize], v: f64| v == 0.0 || list.contains(&j);
                for b in 0..2 {
                    for a in 0..2 {
                        assert!(has(&op.contact[b], oa.contact_force[b][a]));
                        assert!(has(
                            &op.rotor_displacement[b][a],
                            oa.rotor_displacement[b][a]
                        ));
                        assert!(has(&op.rotor_velocity[b][a], oa.rotor_velocity[b][a]));
                        assert!(has(&op.amb_displacement[b][a], oa.amb_displacement[b][a]));
                        assert!(has(&op.amb_force[b][a], oa.amb_force[b][a]));
                    }
                    assert!(has(&op.normal[b], oa.normal_force[b]));
                    assert!(has(&op.contact[b], oa.friction_force[b]));
                    assert!(has(&op.contact[b], oa.peak_contact_force[b]));
                    assert!(has(&op.excursion[b], oa.penetration[b]));
                    assert!(has(&op.excursion[b], oa.eccentricity[b]));
                }
                for a in 0..2 {
                    assert!(has(&op.midspan[a], oa.midspan_displacement[a]));
                }
                assert!(has(&op.spin_speed, oa.spin_speed));
            }
        }
        assert!(nonzeros > len, "{nonzeros}");
    }
}
