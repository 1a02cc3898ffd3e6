//! Model Exchange of ActiveAuxiliaryBearing: the declaration of its continuous states, their
//! derivatives and its event indicators, and the model's side of the Model Exchange calls, all
//! over the hybrid ODE of `aab_bearing::ode` (the physics; nothing of it here).
//!
//! States, axis x then y, in the order of `aab_bearing::model`: `state.<stack>.stack.x|v`,
//! `state.<stack>.line.y[k]` (node k from the stack, the equivalent pressure p − V/C),
//! `state.<stack>.line.q[j]` (branch j, towards the bearing), `state.<stack>.plug.x|v`,
//! `state.<axis>.bearing.x|v`, the same for the opposing stack, and
//! `state.<axis>.controller.z|w`; `<stack>` is xNeg, xPos, yNeg or yPos. Indicators, per axis:
//! `indicator.<stack>.contact` for both plugs, `indicator.<axis>.saturation.upper|lower`,
//! `indicator.<axis>.endStop.upper|lower`, `indicator.<stack>.line.cavity[k]` for both lines and
//! `indicator.<stack>.play.upper|lower` for both stacks.
//!
//! The description fixes the state count: that of the default line discretisation
//! (`line.segments` and the section lengths set how many nodes the lines have). A Model
//! Exchange instance refuses another count at ExitInitializationMode
//! (`prepare_model_exchange`), with a message that
//! names the declared count; `piezo.hysteresis` is part of the ODE (aab_bearing::ode).

use std::sync::OnceLock;

use aab_bearing::model::AxisModel;
use aab_bearing::ode::{AXIS_INDICATORS, PLAY_INDICATORS};
use std::collections::BTreeSet;

use aab_bearing::BearingParams;
use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, Controller};
use aab_fmi_export::{
    check_len, ContinuousState, Dependencies, EventIndicator, EventUpdate, Model, ModelError,
    ModelExchange, ModelExchangeModel, Seeds,
};

use crate::{model_error, Bearing};

/// Value reference of the first state (below the number of variables, see
/// `aab_fmi_export::me::check_model_exchange`), derivative and indicator.
const STATE_VR: u32 = 100;
const DERIVATIVE_VR: u32 = 2000;
const INDICATOR_VR: u32 = 3000;

/// Nominal displacement [m]: the bearing's and the stacks' motions are micrometres.
const NOMINAL_DISPLACEMENT: f64 = 1e-6;
/// Nominal velocity [m/s]: a micrometre at the kilohertz of the line and the stacks.
const NOMINAL_VELOCITY: f64 = 1e-3;
/// Nominal pressure deviation [Pa]: MPa (the static line pressure is tens of MPa).
const NOMINAL_PRESSURE: f64 = 1e6;

fn state(
    name: String,
    description: String,
    unit: Option<&'static str>,
    derivative_unit: Option<&'static str>,
    nominal: f64,
) -> ContinuousState {
    ContinuousState {
        name,
        description,
        unit,
        derivative_unit,
        nominal,
    }
}

fn indicator(name: String, description: String) -> EventIndicator {
    EventIndicator { name, description }
}

/// The states of one side as [stack, line, plug], each in layout order (the negative side
/// lays them out in this order, the positive side in the reverse one).
fn side_states(stack: &str, nn: usize, nb: usize, flow_nominal: f64) -> [Vec<ContinuousState>; 3] {
    let s = |what: &str| format!("state.{stack}.{what}");
    let piezo = vec![
        state(
            s("stack.x"),
            format!("Piezo stack {stack} displacement x_a from rest, positive into its line"),
            Some("m"),
            Some("m/s"),
            NOMINAL_DISPLACEMENT,
        ),
        state(
            s("stack.v"),
            format!("Piezo stack {stack} velocity"),
            Some("m/s"),
            Some("m/s2"),
            NOMINAL_VELOCITY,
        ),
    ];
    let mut line = Vec::with_capacity(nn + nb);
    for k in 0..nn {
        line.push(state(
            s(&format!("line.y[{k}]")),
            format!(
                "Line {stack}, node {k} from the stack: equivalent pressure p - V/C, deviation \
                 from the static pressure [Pa] (V the vapour cavity volume, C the node \
                 compliance; the pressure itself while the node is liquid)"
            ),
            Some("Pa"),
            Some("Pa/s"),
            NOMINAL_PRESSURE,
        ));
    }
    for j in 0..nb {
        line.push(state(
            s(&format!("line.q[{j}]")),
            format!("Line {stack}, branch {j} from the stack: flow towards the bearing"),
            Some("m3/s"),
            Some("m3/s2"),
            flow_nominal,
        ));
    }
    let plug = vec![
        state(
            s("plug.x"),
            format!("Plug {stack} displacement x_p from rest, positive out of its line"),
            Some("m"),
            Some("m/s"),
            NOMINAL_DISPLACEMENT,
        ),
        state(
            s("plug.v"),
            format!("Plug {stack} velocity"),
            Some("m/s"),
            Some("m/s2"),
            NOMINAL_VELOCITY,
        ),
    ];
    [piezo, line, plug]
}

fn build(p: &BearingParams) -> ModelExchange {
    let m = AxisModel::new(p);
    let l = &m.layout;
    let flow_nominal = m.line.area_b * NOMINAL_VELOCITY;
    let mut states = Vec::with_capacity(2 * l.n);
    let mut indicators = Vec::with_capacity(2 * (AXIS_INDICATORS + 2 * l.nn + PLAY_INDICATORS));
    for (axis, [neg, pos]) in [("x", ["xNeg", "xPos"]), ("y", ["yNeg", "yPos"])] {
        let [stack_l, line_l, plug_l] = side_states(neg, l.nn, l.nb, flow_nominal);
        let [stack_r, line_r, plug_r] = side_states(pos, l.nn, l.nb, flow_nominal);
        states.extend(stack_l);
        states.extend(line_l);
        states.extend(plug_l);
        states.push(state(
            format!("state.{axis}.bearing.x"),
            format!("Bearing displacement along {axis} from its centred rest position"),
            Some("m"),
            Some("m/s"),
            NOMINAL_DISPLACEMENT,
        ));
        states.push(state(
            format!("state.{axis}.bearing.v"),
            format!("Bearing velocity along {axis}"),
            Some("m/s"),
            Some("m/s2"),
            NOMINAL_VELOCITY,
        ));
        states.extend(plug_r);
        states.extend(line_r);
        states.extend(stack_r);
        states.push(state(
            format!("state.{axis}.controller.z"),
            format!(
                "Controller state z of axis {axis}: the PIDs' integral of x_b [m.s], the \
                 contact-force laws' low-passed x_b [m] (docs/control.md)"
            ),
            None,
            None,
            NOMINAL_DISPLACEMENT * 1e-3,
        ));
        states.push(state(
            format!("state.{axis}.controller.w"),
            format!(
                "Controller state w of axis {axis}: the PIDs' derivative filter of x_b [m], the \
                 contact-force laws' filtered contact force [N] (docs/control.md)"
            ),
            None,
            None,
            NOMINAL_DISPLACEMENT,
        ));
        for stack in [neg, pos] {
            indicators.push(indicator(
                format!("indicator.{stack}.contact"),
                format!("Contact force of plug {stack}, N_0 + k_c delta [N]: lifted off below 0"),
            ));
        }
        indicators.push(indicator(
            format!("indicator.{axis}.saturation.upper"),
            format!(
                "u_lin - U of axis {axis} [N]: saturated at +U above 0 (1 with the controller off)"
            ),
        ));
        indicators.push(indicator(
            format!("indicator.{axis}.saturation.lower"),
            format!(
                "u_lin + U of axis {axis} [N]: saturated at -U below 0 (1 with the controller off)"
            ),
        ));
        indicators.push(indicator(
            format!("indicator.{axis}.endStop.upper"),
            format!("x_b - s_h of axis {axis} [m]: on the end stop above 0 (1 without end stop)"),
        ));
        indicators.push(indicator(
            format!("indicator.{axis}.endStop.lower"),
            format!("x_b + s_h of axis {axis} [m]: on the end stop below 0 (1 without end stop)"),
        ));
        for stack in [neg, pos] {
            for k in 0..l.nn {
                indicators.push(indicator(
                    format!("indicator.{stack}.line.cavity[{k}]"),
                    format!(
                        "Line {stack}, node {k}: p - p_v while liquid, -V/C while a vapour \
                         cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)"
                    ),
                ));
            }
        }
        for stack in [neg, pos] {
            indicators.push(indicator(
                format!("indicator.{stack}.play.upper"),
                format!(
                    "Play operator of stack {stack}: v_in - y - r [V] while its output y holds \
                     (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), \
                     1 while dragged down or with piezo.hysteresis off"
                ),
            ));
            indicators.push(indicator(
                format!("indicator.{stack}.play.lower"),
                format!(
                    "Play operator of stack {stack}: v_in - y + r [V] while its output y holds \
                     (dragged down below 0), dv_in/dt [V/s] while dragged down (released above \
                     0), 1 while dragged up or with piezo.hysteresis off"
                ),
            ));
        }
    }
    let (derivatives, outputs) = sparsity(p);
    ModelExchange::new(
        states,
        indicators,
        [STATE_VR, DERIVATIVE_VR, INDICATOR_VR],
        false,
    )
    .with_dependencies(derivatives, outputs)
}

/// The declared sparsity: of the state derivatives, the union of the ODE's Jacobian pattern
/// (`aab_bearing::ode_jacobian`) over every controller with the controller and the play
/// operator on, in every regime, with the full lumped line and with `line.modeCutoff`'s
/// reduced one (the parameters that are off by default add entries; none
/// of the defaults is zero, so other values only keep or remove entries); of the outputs,
/// the states they are read from (x_b, v_b, x_a; u_c and v_in from the controller's inputs
/// x_b, v_b, z, w; the step prediction from its axis's whole state, its rows being dense).
fn sparsity(p: &BearingParams) -> (Vec<Dependencies>, Vec<(u32, Vec<usize>)>) {
    let mut states: Vec<BTreeSet<usize>> = Vec::new();
    let mut inputs: Vec<BTreeSet<usize>> = Vec::new();
    // The line with its modes above a cut-off at their static value (line.modeCutoff, dense
    // within each line) as well as the full lumped line: the cut-off is a parameter.
    let cutoffs = [0.0, 5.0e3];
    for (controller, cutoff) in Controller::ALL
        .into_iter()
        .flat_map(|c| cutoffs.map(|f| (c, f)))
    {
        let mut q = p.clone();
        q.control_on = true;
        q.piezo.hysteresis = true;
        q.controller = controller;
        q.line.mode_cutoff = cutoff;
        q.line.cavitation &= cutoff == 0.0;
        let engine = ActiveAuxiliaryBearing::new(&q).expect("the defaults with the controller on");
        let pat = engine.ode_jacobian_pattern();
        states.resize(pat.states.len(), BTreeSet::new());
        inputs.resize(pat.inputs.len(), BTreeSet::new());
        for (acc, row) in states.iter_mut().zip(pat.states) {
            acc.extend(row);
        }
        for (acc, row) in inputs.iter_mut().zip(pat.inputs) {
            acc.extend(row);
        }
    }
    // The pattern's inputs in order [contactForce.x, .y, actuatorDisturbance.xNeg .. .yPos].
    let input_names = [
        "contactForce.x",
        "contactForce.y",
        "actuatorDisturbance.xNeg",
        "actuatorDisturbance.xPos",
        "actuatorDisturbance.yNeg",
        "actuatorDisturbance.yPos",
    ];
    let vr = |name: &str| {
        Bearing::variables()
            .iter()
            .find(|v| v.name == name)
            .map(|v| v.vr)
            .expect("a variable of the table")
    };
    let derivatives = states
        .into_iter()
        .zip(inputs)
        .map(|(s, u)| {
            let mut inputs: Vec<u32> = u.into_iter().map(|k| vr(input_names[k])).collect();
            inputs.sort_unstable();
            Dependencies {
                states: s.into_iter().collect(),
                inputs,
                ..Dependencies::default()
            }
        })
        .collect();
    let l = AxisModel::new(p).layout;
    let n = l.n;
    let mut outputs = Vec::new();
    for (a, axis) in ["x", "y"].into_iter().enumerate() {
        let at = |i: usize| a * n + i;
        let controller = {
            let mut c = vec![at(l.xb), at(l.xb + 1), at(l.z), at(l.w)];
            c.sort_unstable();
            c
        };
        let [neg, pos] = [["xNeg", "xPos"], ["yNeg", "yPos"]][a];
        let entries = [
            (format!("displacement.{axis}"), vec![at(l.xb)]),
            (format!("validity.endStop.{axis}"), vec![at(l.xb)]),
            (format!("velocity.{axis}"), vec![at(l.xb + 1)]),
            (format!("actuator.{neg}.displacement"), vec![at(0)]),
            (format!("actuator.{pos}.displacement"), vec![at(l.xar)]),
            (format!("validity.stroke.{neg}"), vec![at(0)]),
            (format!("validity.stroke.{pos}"), vec![at(l.xar)]),
            (format!("actuator.{neg}.voltage"), controller.clone()),
            (format!("actuator.{pos}.voltage"), controller.clone()),
            (format!("controlForce.{axis}"), controller),
            (
                format!("stepPrediction.displacement.{axis}"),
                (at(0)..at(n)).collect(),
            ),
            (
                format!("stepPrediction.velocity.{axis}"),
                (at(0)..at(n)).collect(),
            ),
            (format!("stepPrediction.compliance.{axis}"), vec![]),
            (format!("stepPrediction.velocityCompliance.{axis}"), vec![]),
        ];
        outputs.extend(entries.into_iter().map(|(name, s)| (vr(&name), s)));
    }
    outputs.push((vr("stepPrediction.horizon"), vec![]));
    (derivatives, outputs)
}

/// The declaration, for the default parameters.
fn declaration() -> &'static ModelExchange {
    static ME: OnceLock<ModelExchange> = OnceLock::new();
    ME.get_or_init(|| build(&BearingParams::default()))
}

impl Bearing {
    /// The parameters the declared ODE cannot take: another state count.
    fn check_model_exchange(&self) -> Result<(), ModelError> {
        let declared = declaration().states.len();
        let n = self.engine.ode_len();
        if n != declared {
            return Err(ModelError::Fatal(format!(
                "Model Exchange declares {declared} continuous states (the default line \
                 discretisation); these parameters (line.segments = {}, the section lengths) \
                 give {n}: set them back or use Co-Simulation",
                self.params.line.segments
            )));
        }
        Ok(())
    }

    /// `Err` unless a slice has the ODE's length (the export layer passes the declared ones;
    /// this keeps a mismatch from indexing out of range).
    /// Directional derivatives of the state derivatives and the outputs
    /// (`aab_bearing::ode_jacobian`): exact within the frozen modes. The seeded inputs and the
    /// asked outputs are reached through the variable table's own setters and getters, on a copy
    /// whose inputs hold the seeds and whose outputs hold the sensitivities. Under
    /// Co-Simulation (no state seeds) the outputs follow no input of this instant: all 0.
    pub(crate) fn me_directional_derivatives(
        &self,
        seeds: &Seeds,
        d_dx: &mut [f64],
        d_out: &mut [f64],
    ) -> Result<(), ModelError> {
        let len = self.engine.ode_len();
        let v = &*seeds.state_direction(len)?;
        let mut probe = self.clone();
        probe.input = BearingInput::default();
        seeds.set_inputs(Self::variables(), &mut probe);
        if !d_dx.is_empty() {
            check_len("derivative sensitivities", d_dx.len(), len)?;
            self.engine
                .ode_jacobian_times(&self.cavities, &self.play, v, &probe.input, d_dx)
                .map_err(model_error)?;
        }
        if !seeds.outputs.is_empty() {
            probe.output = self
                .engine
                .output_jacobian_times(&self.cavities, v)
                .map_err(model_error)?;
            seeds.get_outputs(Self::variables(), &probe, d_out);
        }
        Ok(())
    }
}

impl ModelExchangeModel for Bearing {
    fn declaration() -> &'static ModelExchange {
        self::declaration()
    }

    /// ExitInitializationMode of a Model Exchange instance: refuse what the declared ODE cannot
    /// take (the cavity flags are those of the engine built by `exit_initialization`).
    fn prepare_model_exchange(&mut self) -> Result<(), ModelError> {
        self.check_model_exchange()
    }

    fn n_continuous_states(&self) -> usize {
        self.engine.ode_len()
    }

    /// The states; a slice of another length is left untouched.
    fn continuous_states(&self, x: &mut [f64]) {
        if x.len() == self.engine.ode_len() {
            self.engine.ode_state(x);
        }
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        check_len("continuous states", x.len(), self.engine.ode_len())?;
        self.engine
            .set_ode_state(x, &self.cavities)
            .map_err(model_error)?;
        self.output = self.engine.output();
        Ok(())
    }

    fn derivatives(&self, _t: f64, dx: &mut [f64]) -> Result<(), ModelError> {
        check_len("derivatives", dx.len(), self.engine.ode_len())?;
        self.engine
            .ode_derivatives(&self.cavities, &self.play, &self.input, dx)
            .map_err(model_error)
    }

    fn event_indicators(&self, _t: f64, z: &mut [f64]) -> Result<(), ModelError> {
        check_len("event indicators", z.len(), self.engine.ode_indicator_len())?;
        self.engine
            .ode_indicators(&self.cavities, &self.play, &self.input, z)
            .map_err(model_error)
    }

    /// The modes the state calls for, a fixed point at once (no further update is needed), the
    /// continuous state unchanged (aab_bearing::ode).
    fn update_discrete_states(&mut self, _t: f64) -> Result<EventUpdate, ModelError> {
        self.engine
            .ode_update(&mut self.cavities, &mut self.play, &self.input)
            .map_err(model_error)?;
        self.output = self.engine.output();
        Ok(EventUpdate::default())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aab_fmi_export::{Model, ModelExchangeModel};

    /// The declaration has a state per ODE state and an indicator per ODE indicator of the
    /// default parameters, distinct names, positive nominals, and the value-reference ranges
    /// apart from each other and from the variable table.
    #[test]
    fn the_declaration_matches_the_ode() {
        let me = declaration();
        let mut b = Bearing::default();
        b.exit_initialization().unwrap();
        assert_eq!(me.states.len(), b.engine.ode_len());
        assert_eq!(me.indicators.len(), b.engine.ode_indicator_len());
        let mut names: Vec<&str> = me.states.iter().map(|s| s.name.as_str()).collect();
        names.extend(me.indicators.iter().map(|i| i.name.as_str()));
        let n = names.len();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), n, "duplicate names");
        assert!(me.states.iter().all(|s| s.nominal > 0.0));
        let l = &b.engine.model().layout;
        assert_eq!(me.states[l.xb].name, "state.x.bearing.x");
        assert_eq!(me.states[l.n + l.xar].name, "state.yPos.stack.x");
        assert_eq!(me.states[l.n + l.line_r].name, "state.yPos.line.y[0]");
        let [s, d, z] = me.ranges();
        assert!(s.1 <= d.0 && d.1 <= z.0);
        let max_vr = Bearing::variables().iter().map(|v| v.vr).max().unwrap();
        assert!(max_vr < s.0);
    }

    /// Model Exchange refuses a state count other than the declared one, naming the count and
    /// the parameter; the defaults and the play operator pass.
    #[test]
    fn parameters_the_declaration_cannot_take_are_refused() {
        let mut b = Bearing::default();
        b.params.piezo.hysteresis = true;
        b.exit_initialization().unwrap();
        b.prepare_model_exchange().unwrap();
        let mut b = Bearing::default();
        b.params.line.segments = 6;
        b.exit_initialization().unwrap();
        let e = b.prepare_model_exchange().unwrap_err().to_string();
        let declared = declaration().states.len().to_string();
        assert!(e.contains(&declared) && e.contains("line.segments"), "{e}");
    }

    /// Slices of another length than the model's are refused or left untouched, never
    /// indexed out of range.
    #[test]
    fn slices_of_another_length_are_refused() {
        let mut b = Bearing::default();
        b.exit_initialization().unwrap();
        let n = b.engine.ode_len();
        let mut short = vec![7.0; n - 1];
        b.continuous_states(&mut short);
        assert!(short.iter().all(|&v| v == 7.0));
        assert!(b.set_continuous_states(&short).is_err());
        assert!(b.derivatives(0.0, &mut short).is_err());
        let mut z = vec![0.0; b.engine.ode_indicator_len() + 1];
        assert!(b.event_indicators(0.0, &mut z).is_err());
    }

    /// Setting states keeps the outputs those of the state, and the model valid; an event
    /// update after a pull that cavitates keeps both.
    #[test]
    fn set_states_recomputes_the_outputs() {
        let mut b = Bearing::default();
        b.exit_initialization().unwrap();
        let mut x = vec![0.0; b.engine.ode_len()];
        b.continuous_states(&mut x);
        let l = b.engine.model().layout;
        x[l.xb] = 3e-6;
        x[l.n + l.xb + 1] = -2e-3;
        b.set_continuous_states(&x).unwrap();
        assert_eq!(b.output.displacement[0], b.engine.output().displacement[0]);
        assert!((b.output.displacement[0] - 3e-6).abs() < 1e-20);
        assert!((b.output.velocity[1] + 2e-3).abs() < 1e-18);
        b.validate_state().unwrap();
        // A pull beyond the vapour pressure: the event opens cavities, outputs and FMU state
        // stay consistent.
        let p0 = b.engine.model().static_pressure();
        x[l.line_l] = -1.5 * p0;
        b.set_continuous_states(&x).unwrap();
        b.update_discrete_states(0.0).unwrap();
        assert!(b.cavities.open[0][0]);
        assert!(b.engine.cavity_volume() > 0.0);
        b.validate_state().unwrap();
        let mut y = vec![0.0; x.len()];
        b.continuous_states(&mut y);
        assert!((y[l.line_l] - x[l.line_l]).abs() < 1e-15 * p0);
        // The flags are part of the FMU state: kept by a serialise/restore, and a flag that
        // calls a node with a cavity volume liquid is refused.
        let back: Bearing = postcard::from_bytes(&postcard::to_allocvec(&b).unwrap()).unwrap();
        back.validate_state().unwrap();
        assert_eq!(back.cavities, b.cavities);
        let mut bad = b.clone();
        bad.cavities.open[0][0] = false;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("flagged liquid"), "{e}");
        let mut bad = b.clone();
        bad.cavities.open[1].pop();
        assert!(bad.validate_state().is_err());
        let mut bad = b.clone();
        bad.play.drag[1][0] = 1;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("piezo.hysteresis"), "{e}");
    }
}
