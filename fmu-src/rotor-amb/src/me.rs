//! RotorAMB as Model Exchange: the declaration of its continuous states, derivatives and event
//! indicators, and its `ModelExchangeModel` methods over the rotor's ODE (`aab_rotor::ode`).
//!
//! The state vector is the engine's `[s, Ω, φ]`: modal coordinates and velocities of both
//! planes, the AMB PID integrators and filtered force commands, spin speed and angle. Its
//! dimension does not depend on the parameters (modes kept per plane is a constant).

use std::sync::OnceLock;

use aab_fmi_export::{
    check_len, ContinuousState, Dependencies, EventIndicator, EventUpdate, Model, ModelError,
    ModelExchange, ModelExchangeModel, Seeds,
};
use aab_rotor::model::MODES_PER_PLANE;
use aab_rotor::ode::{next_time_event, Modes};
use aab_rotor::validity::ContactValidity;
use aab_rotor::{RotorAmb, RotorInput, RotorParams};

use serde::{Deserialize, Serialize};

use crate::{model_error, Rotor, AXES, SIDES};

/// Value references: states from 100 (see `check_model_exchange`: below the variable count), their derivatives from 2000, indicators from 3000.
const STATE_VR: u32 = 100;
const DERIVATIVE_VR: u32 = 2000;
const INDICATOR_VR: u32 = 3000;

/// The declaration, with nominals from the default parameters (a description is static).
fn declaration() -> &'static ModelExchange {
    static ME: OnceLock<ModelExchange> = OnceLock::new();
    ME.get_or_init(|| {
        let p = RotorParams::default();
        let engine =
            RotorAmb::new(&p).expect("the default parameters are valid (tested in aab-rotor)");
        let mass = engine.model().mass;
        let weight = mass * p.gravity;
        let state =
            |name: String, description: String, unit, derivative_unit, nominal| ContinuousState {
                name,
                description,
                unit,
                derivative_unit,
                nominal,
            };
        let mut states = Vec::new();
        // A rigid translation by the clearance has the modal amplitude c √m (mass-normalised
        // modes); the impact velocity of a drop through it is √(2 g c).
        let q_nominal = p.clearance * mass.sqrt();
        let v_nominal = (2.0 * p.gravity * p.clearance).sqrt() * mass.sqrt();
        for (what, nominal, unit) in [
            ("coordinate", q_nominal, "m kg^(1/2)"),
            ("velocity", v_nominal, "m kg^(1/2)/s"),
        ] {
            for axis in AXES {
                for i in 1..=MODES_PER_PLANE {
                    states.push(state(
                        format!("modal.{axis}.{what}[{i}]"),
                        format!(
                            "Modal {what} of mode {i} in the {axis} plane (mass-normalised \
                             modes of the free-free, non-rotating rotor; 1 and 2 rigid) [{unit}]"
                        ),
                        None,
                        None,
                        nominal,
                    ));
                }
            }
        }
        // The integrators hold the weight per bearing through k_i; the commands carry it.
        for side in SIDES {
            for axis in AXES {
                states.push(state(
                    format!("amb{side}.integrator.{axis}"),
                    format!(
                        "Integral of the sensed rotor displacement at AMB {side}, {axis} \
                         (PID integrator state)"
                    ),
                    Some("m.s"),
                    Some("m"),
                    0.5 * weight / p.amb_ki,
                ));
            }
        }
        for side in SIDES {
            for axis in AXES {
                states.push(state(
                    format!("amb{side}.command.{axis}"),
                    format!(
                        "PID force command of AMB {side} along {axis} after the roll-off \
                         filter, before saturation"
                    ),
                    Some("N"),
                    Some("N/s"),
                    0.5 * weight,
                ));
            }
        }
        states.push(state(
            "spin.speed".into(),
            "Spin speed Ω (slowed by the friction drag torque)".into(),
            Some("rad/s"),
            Some("rad/s2"),
            p.speed,
        ));
        states.push(state(
            "spin.angle".into(),
            "Spin angle φ (phase of the unbalance)".into(),
            Some("rad"),
            Some("rad/s"),
            1.0,
        ));
        assert_eq!(
            states.len(),
            engine.ode_len(),
            "the declared states are the ODE's"
        );
        let indicators = SIDES
            .iter()
            .map(|side| EventIndicator {
                name: format!("auxBearing{side}.gap"),
                description: format!(
                    "Clearance minus the radial excursion of the rotor relative to auxiliary \
                     bearing {side}: zero at contact onset"
                ),
            })
            .collect();
        let (derivatives, outputs) = sparsity(&engine);
        ModelExchange::new(
            states,
            indicators,
            [STATE_VR, DERIVATIVE_VR, INDICATOR_VR],
            false,
        )
        .with_dependencies(derivatives, outputs)
    })
}

/// Value reference of the ODE's input k (`aab_rotor::ode_jacobian::input_index`: A's
/// displacement x, velocity x, displacement y, velocity y, then B's), the order of the table's
/// value references 1-8.
fn input_vr(k: usize) -> u32 {
    1 + k as u32
}

/// The declared sparsity: of the state derivatives, the ODE's Jacobian pattern
/// (`RotorAmb::ode_jacobian_pattern`, both AMB modes), its contact, unbalance, gyroscopic and
/// saturation entries `dependent`, the linear model's `discrete`; of the outputs, the states
/// each is read from under Model Exchange (`RotorAmb::output_pattern`; the contact outputs
/// follow their bearing's inputs too, `Model::output_dependencies`).
fn sparsity(engine: &RotorAmb) -> (Vec<Dependencies>, Vec<(u32, Vec<usize>)>) {
    let pat = engine.ode_jacobian_pattern();
    let vrs = |k: &[usize]| -> Vec<u32> { k.iter().map(|&k| input_vr(k)).collect() };
    let derivatives = (0..pat.states.len())
        .map(|i| Dependencies {
            states: pat.states[i].clone(),
            inputs: vrs(&pat.inputs[i]),
            nonlinear_states: pat.nonlinear_states[i].clone(),
            nonlinear_inputs: vrs(&pat.nonlinear_inputs[i]),
        })
        .collect();
    let o = engine.output_pattern();
    let mut outputs = Vec::new();
    for b in 0..2 {
        let vr = b as u32;
        for a in 0..2 {
            let k = 2 * vr + a as u32;
            outputs.push((9 + k, o.contact[b].clone()));
            outputs.push((13 + k, o.rotor_displacement[b][a].clone()));
            outputs.push((17 + k, o.rotor_velocity[b][a].clone()));
            outputs.push((21 + k, o.amb_force[b][a].clone()));
            outputs.push((25 + k, o.amb_displacement[b][a].clone()));
            // Set by a step only: constant under Model Exchange.
            outputs.push((70 + k, Vec::new()));
        }
        outputs.push((29 + vr, o.normal[b].clone()));
        outputs.push((31 + vr, o.contact[b].clone()));
        outputs.push((33 + vr, o.excursion[b].clone()));
        outputs.push((35 + vr, o.excursion[b].clone()));
        outputs.push((37 + vr, o.contact[b].clone()));
        outputs.push((92 + vr, o.contact[b].clone()));
        for flag in [150, 152, 154] {
            outputs.push((flag + vr, o.normal[b].clone()));
        }
    }
    for (a, axis) in o.midspan.iter().enumerate() {
        outputs.push((39 + a as u32, axis.clone()));
    }
    outputs.push((41, o.spin_speed.clone()));
    outputs.sort_by_key(|(vr, _)| *vr);
    (derivatives, outputs)
}

fn finite(what: &str, v: &[f64]) -> Result<(), ModelError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(i) => Err(ModelError::Discard(format!(
            "{what} [{i}] = {} is not finite",
            v[i]
        ))),
        None => Ok(()),
    }
}

/// What an instance holds for Model Exchange.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub(crate) enum MeModes {
    /// A Co-Simulation instance (or one not initialized yet): inputs change no output before
    /// the next step.
    #[default]
    Off,
    /// A Model Exchange instance before its first event update: the modes are those at the
    /// time of each evaluation (the start time, where the importer evaluates then).
    Initial,
    /// The modes of the last event update.
    Switched(Modes),
}

impl Rotor {
    /// The discrete modes in force at t (a Co-Simulation instance asked for Model Exchange
    /// values, by an importer recording the states, evaluates with those at t too).
    fn modes_at(&self, t: f64) -> Modes {
        match self.me {
            MeModes::Switched(modes) => modes,
            MeModes::Off | MeModes::Initial => Modes::at(&self.params, t),
        }
    }

    /// An input was set: in Model Exchange the contact, and so the outputs, follow at once.
    pub(crate) fn input_changed(&mut self) {
        if self.me != MeModes::Off {
            self.engine.refresh_contact(&self.input);
            self.output = self.engine.output();
        }
    }
}

impl Rotor {
    /// Directional derivatives of the state derivatives and the outputs
    /// (`aab_rotor::ode_jacobian`): exact, at the state, the inputs and the modes in force at
    /// `t`. The input seeds are read through the table's setters (on a copy whose inputs hold
    /// the seeds); the step predictions, which the ODE does not read, move nothing. The asked
    /// outputs are read through the table's getters from a copy whose outputs hold the
    /// sensitivities (each getter reads its field, or its field over a constant), but for the
    /// contact arc and the elastic limit, √ of the peak normal force, which are chained here.
    /// Under Co-Simulation (no state seeds) the outputs follow no input of this instant: 0.
    pub(crate) fn me_directional_derivatives(
        &self,
        t: f64,
        seeds: &Seeds,
        d_dx: &mut [f64],
        d_out: &mut [f64],
    ) -> Result<(), ModelError> {
        let len = self.engine.ode_len();
        let v = &*seeds.state_direction(len)?;
        let mut du = RotorInput::default();
        let mut probe = None;
        if !seeds.inputs.is_empty() || !seeds.outputs.is_empty() {
            let mut p = self.clone();
            // A probe: its setters write the seeds without evaluating the contact at them.
            p.me = MeModes::Off;
            p.input = RotorInput::default();
            seeds.set_inputs(Self::variables(), &mut p);
            du = p.input;
            probe = Some(p);
        }
        if !d_dx.is_empty() {
            check_len("derivative sensitivities", d_dx.len(), len)?;
            self.engine
                .ode_jacobian_times(&self.input, self.modes_at(t), v, &du, d_dx)
                .map_err(model_error)?;
        }
        if let Some(mut p) = probe.filter(|_| !seeds.outputs.is_empty()) {
            if self.me == MeModes::Off {
                du = RotorInput::default();
            }
            let o = self
                .engine
                .output_jacobian_times(&self.input, v, &du)
                .map_err(model_error)?;
            p.output = o;
            let flags = ContactValidity::new(self.engine.params());
            let f = self.output.peak_normal_force;
            seeds.get_outputs(Self::variables(), &p, d_out);
            for (out, &vr) in d_out.iter_mut().zip(&seeds.outputs) {
                match vr {
                    152 | 153 => {
                        let k = (vr - 152) as usize;
                        *out = flags.arc_slope(f[k]) * o.peak_normal_force[k];
                    }
                    154 | 155 => {
                        let k = (vr - 154) as usize;
                        *out = flags.elastic_limit_slope(f[k]) * o.peak_normal_force[k];
                    }
                    _ => {}
                }
            }
        }
        Ok(())
    }
}

impl ModelExchangeModel for Rotor {
    fn declaration() -> &'static ModelExchange {
        self::declaration()
    }

    /// A Model Exchange instance after ExitInitializationMode.
    fn prepare_model_exchange(&mut self) -> Result<(), ModelError> {
        self.me = MeModes::Initial;
        Ok(())
    }

    fn n_continuous_states(&self) -> usize {
        self.engine.ode_len()
    }

    fn continuous_states(&self, x: &mut [f64]) {
        // The core passes the declared length; any other is left untouched, not overrun.
        if x.len() == self.engine.ode_len() {
            self.engine.ode_state(x);
        }
    }

    /// Before the first event update the modes for the outputs are those at the engine's
    /// start (t = 0); the update that follows sets those of the importer's time.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        let modes = self.modes_at(self.engine.time());
        self.engine
            .set_ode_state(x, &self.input, modes)
            .map_err(model_error)?;
        self.output = self.engine.output();
        Ok(())
    }

    /// A derivative that overflows (a state far beyond the clearance) is discarded: the
    /// importer retries with a shorter step.
    /// (The core passes slices of the declared lengths; a wrong one is refused here too, not
    /// indexed out of range.)
    fn derivatives(&self, t: f64, dx: &mut [f64]) -> Result<(), ModelError> {
        check_len("derivatives", dx.len(), self.engine.ode_len())?;
        self.engine
            .ode_derivatives(&self.input, self.modes_at(t), dx);
        finite("derivative", dx)
    }

    fn event_indicators(&self, _t: f64, z: &mut [f64]) -> Result<(), ModelError> {
        check_len("event indicators", z.len(), aab_rotor::ode::N_INDICATORS)?;
        self.engine.ode_indicators(&self.input, z);
        finite("event indicator", z)
    }

    fn update_discrete_states(&mut self, t: f64) -> Result<EventUpdate, ModelError> {
        let modes = Modes::at(&self.params, t);
        let mut x = vec![0.0; self.engine.ode_len()];
        self.engine.ode_state(&mut x);
        self.engine
            .set_ode_state(&x, &self.input, modes)
            .map_err(model_error)?;
        self.me = MeModes::Switched(modes);
        self.output = self.engine.output();
        Ok(EventUpdate {
            // Neither mode moves a state: the AMB failure and the shock change the forces.
            discrete_states_need_update: false,
            terminate_simulation: false,
            values_of_continuous_states_changed: false,
            next_event_time: next_time_event(&self.params, t),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aab_fmi_export::{Model, ModelExchangeModel};

    fn me_rotor(params: RotorParams) -> Rotor {
        let mut m = Rotor {
            params,
            ..Default::default()
        };
        m.exit_initialization().unwrap();
        m.prepare_model_exchange().unwrap();
        m.update_discrete_states(0.0).unwrap();
        m
    }

    fn state(m: &Rotor) -> Vec<f64> {
        let mut x = vec![0.0; m.n_continuous_states()];
        m.continuous_states(&mut x);
        x
    }

    /// One state per entry of the ODE, the declaration sound against the variable table
    /// (names, units, nominals, value reference ranges), the ranges those of the contract.
    #[test]
    fn the_declaration_is_the_odes() {
        let me = declaration();
        aab_fmi_export::me::check_model_exchange::<Rotor>().unwrap();
        let m = me_rotor(RotorParams::default());
        assert_eq!(me.n_states(), m.n_continuous_states());
        assert_eq!(me.n_indicators(), aab_rotor::ode::N_INDICATORS);
        assert_eq!(me.ranges(), [(100, 150), (2000, 2050), (3000, 3002)]);
        assert_eq!(me.states[me.n_states() - 2].name, "spin.speed");
        assert_eq!(state(&m)[me.n_states() - 2], RotorParams::default().speed);
    }

    /// The declared sparsity names every output of the table (an output added later without
    /// its states would be declared to depend on none), and its derivatives' lists every state.
    #[test]
    fn the_sparsity_lists_every_output() {
        let me = declaration();
        for v in <Rotor as Model>::variables() {
            if v.causality == aab_fmi_export::Causality::Output {
                assert!(
                    me.output_states(v.vr).is_some(),
                    "{} is not declared",
                    v.name
                );
            }
        }
        let deps = me.derivative_dependencies.as_ref().expect("declared");
        assert_eq!(deps.len(), me.n_states());
    }

    /// Setting a state in contact recomputes the outputs from it (the contact force of the
    /// law at that state), and the FMU state stays valid; a bad state is refused unchanged.
    #[test]
    fn outputs_follow_the_states_set() {
        let mut m = me_rotor(RotorParams {
            amb_failure_time: 0.0,
            ..Default::default()
        });
        let model = m.engine.model().clone();
        let mut x = state(&m);
        // Lower the rigid translation mode of the y plane until A and B penetrate by ~2 µm.
        let (nm, c) = (model.nm, m.params.clearance);
        let ya = |x: &[f64]| model.node_disp(&model.row_aux[0], x)[1];
        let mut k = 0;
        while ya(&x) > -(c + 2e-6) {
            for i in 0..2 {
                x[nm + i] -= 1e-6 * model.row_aux[0][i].signum();
            }
            k += 1;
            assert!(k < 100_000, "never reached the bearing");
        }
        m.set_continuous_states(&x).unwrap();
        assert!(
            m.output.normal_force[0] > 0.0,
            "{:?}",
            m.output.normal_force
        );
        assert!(
            m.output.contact_force[0][1] < 0.0,
            "the rotor presses the bearing down"
        );
        m.validate_state().unwrap();
        let mut z = [0.0; 2];
        m.event_indicators(0.0, &mut z).unwrap();
        assert!(z[0] < 0.0);
        let before = postcard::to_allocvec(&m).unwrap();
        let mut bad = x.clone();
        bad[0] = f64::NAN;
        assert!(m.set_continuous_states(&bad).is_err());
        assert!(m.set_continuous_states(&x[1..]).is_err());
        assert_eq!(postcard::to_allocvec(&m).unwrap(), before);
        // An input moves the bearing away: the contact ends at once in Model Exchange.
        let set = |m: &mut Rotor, vr: u32, v: f64| {
            let var = <Rotor as Model>::variables()
                .iter()
                .find(|v| v.vr == vr)
                .unwrap();
            let aab_fmi_export::Kind::Float64 { set, .. } = &var.kind else {
                unreachable!()
            };
            set.unwrap()(m, v);
        };
        set(&mut m, 3, -1e-4); // auxBearingA.displacement.y
        assert_eq!(m.output.normal_force[0], 0.0);
        m.validate_state().unwrap();
    }

    /// In Co-Simulation an input changes no output before the next step.
    #[test]
    fn co_simulation_outputs_wait_for_the_step() {
        let mut m = Rotor::default();
        m.exit_initialization().unwrap();
        let before = m.output;
        let var = <Rotor as Model>::variables()
            .iter()
            .find(|v| v.vr == 3)
            .unwrap();
        let aab_fmi_export::Kind::Float64 { set, .. } = &var.kind else {
            unreachable!()
        };
        set.unwrap()(&mut m, 1e-3);
        assert_eq!(m.output, before);
    }

    /// Event updates switch the modes at the time events and schedule the next one; the
    /// derivatives follow the mode (the AMB force is gone after the failure).
    #[test]
    fn event_updates_switch_the_modes_at_the_time_events() {
        let mut m = me_rotor(RotorParams {
            amb_failure_time: 2e-3,
            shock_acceleration: 10.0 * aab_rotor::G0,
            shock_start: 1e-3,
            shock_duration: 3e-3,
            ..Default::default()
        });
        let u = m.update_discrete_states(0.0).unwrap();
        assert_eq!(u.next_event_time, Some(1e-3));
        assert!(!u.values_of_continuous_states_changed && !u.discrete_states_need_update);
        let n = m.n_continuous_states();
        let accel = |m: &Rotor| {
            let mut dx = vec![0.0; n];
            m.derivatives(0.0, &mut dx).unwrap();
            dx[m.engine.model().nq() + m.engine.model().nm] // rigid mode 1 of the y plane
        };
        let a0 = accel(&m);
        assert_eq!(
            m.update_discrete_states(1e-3).unwrap().next_event_time,
            Some(2e-3)
        );
        let a1 = accel(&m);
        assert!(m.output.amb_active);
        assert_eq!(
            m.update_discrete_states(2e-3).unwrap().next_event_time,
            Some(4e-3)
        );
        assert!(!m.output.amb_active && m.output.amb_force == [[0.0; 2]; 2]);
        let a2 = accel(&m);
        assert_eq!(
            m.update_discrete_states(4e-3).unwrap().next_event_time,
            None
        );
        // The shock adds its 10 g to the body load of the mode (only that term changes; the
        // sum rounds at 1e-16 of the larger); the failure takes away the AMB force that
        // carried the weight, g of body load to within the AMB's other forces at the
        // levitated state (unbalance orbit, negative stiffness: 5 %).
        println!("modal accelerations: {a0:.4e}, {a1:.4e}, {a2:.4e}");
        let (g, body) = (m.params.gravity, m.engine.model().body[0]);
        assert!((a1 - a0 - 10.0 * g * body).abs() <= 1e-12 * a1.abs());
        assert!((a1 - a2 - g * body).abs() <= 0.05 * g * body.abs());
        m.validate_state().unwrap();
        let mut bad = m.clone();
        bad.me = MeModes::Switched(Modes {
            amb_on: true,
            shock_on: false,
        });
        assert!(bad.validate_state().is_err());
    }

    /// Before the first event update the modes are those at the time of the evaluation: an
    /// importer starting after the AMB failure evaluates the dropped rotor at its start. A
    /// serialised FMU state keeps the modes of the last update.
    #[test]
    fn modes_before_the_first_update_follow_the_time_and_survive_serialisation() {
        let mut m = Rotor {
            params: RotorParams {
                amb_failure_time: 1.0,
                ..Default::default()
            },
            ..Default::default()
        };
        m.exit_initialization().unwrap();
        m.prepare_model_exchange().unwrap();
        let n = m.n_continuous_states();
        let ddy = |m: &Rotor, t: f64| {
            let mut dx = vec![0.0; n];
            m.derivatives(t, &mut dx).unwrap();
            dx
        };
        let (on, off) = (ddy(&m, 0.5), ddy(&m, 2.0));
        assert_ne!(on, off, "the AMB loop acts before the failure only");
        m.update_discrete_states(2.0).unwrap();
        assert_eq!(ddy(&m, 2.0), off);
        assert_eq!(
            ddy(&m, 0.5),
            off,
            "after an update the modes hold until the next"
        );
        let back: Rotor = postcard::from_bytes(&postcard::to_allocvec(&m).unwrap()).unwrap();
        back.validate_state().unwrap();
        assert_eq!(back.me, m.me);
        assert_eq!(ddy(&back, 2.0), off);
    }

    /// Slices of another length than the declaration's are refused, not overrun.
    #[test]
    fn wrong_lengths_are_refused() {
        let m = me_rotor(RotorParams::default());
        let n = m.n_continuous_states();
        assert!(m.derivatives(0.0, &mut vec![0.0; n - 1]).is_err());
        assert!(m.derivatives(0.0, &mut vec![0.0; n + 1]).is_err());
        assert!(m.event_indicators(0.0, &mut [0.0; 3]).is_err());
        let mut short = vec![7.0; n - 1];
        m.continuous_states(&mut short);
        assert!(short.iter().all(|v| *v == 7.0));
    }
}
