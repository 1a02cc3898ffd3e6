//! ActiveAuxiliaryBearing.fmu: the variable table and the model of one active auxiliary
//! bearing (physics in `aab-bearing`, FMI glue in `aab-fmi-export`). Nothing else lives here.

mod me;

use std::sync::OnceLock;

use aab_bearing::ode::{Cavities, Play};
use aab_bearing::{
    ActiveAuxiliaryBearing, BearingError, BearingInput, BearingOutput, BearingParams, WorkBound,
};
use aab_fmi_export::variables::leak;
use aab_fmi_export::{bounded, MeCalls, Model, ModelError, ModelInfo, StepEnd, Variable};
use serde::{Deserialize, Serialize};

/// The FMU's whole state: parameters, the inputs last set, and the stepping engine.
#[derive(Serialize, Deserialize)]
pub struct Bearing {
    params: BearingParams,
    input: BearingInput,
    engine: ActiveAuxiliaryBearing,
    /// A line's absolute pressure has reached zero (the vapour pressure, to the model's
    /// accuracy) in this run: the first time is warned of (column separation, modelled by the
    /// cavities with `line.cavitation`, outside the linear fluid model's validity without).
    /// Wave ringing takes the pressure to zero many times an episode, so later times are not
    /// repeated.
    cavitating: bool,
    /// Along x and y: the bearing was on its housing end stop at the last communication point
    /// (an episode there is warned of once, when it begins).
    on_end_stop: [bool; 2],
    /// Per stack (xNeg, xPos, yNeg, yPos): it was beyond its free stroke at the last
    /// communication point (an episode there is warned of once, when it begins).
    beyond_stroke: [bool; 4],
    /// The outputs at the current communication point, computed once when the state changes
    /// (`engine.output()` evaluates every output at once; an importer reads several per step).
    output: BearingOutput,
    /// The open vapour cavities, the discrete state of Model Exchange next to the engine's
    /// regimes (`aab_bearing::ode`); in Co-Simulation those of the engine's cavity volumes.
    cavities: Cavities,
    /// The play operators' modes, Model Exchange's discrete state of `piezo.hysteresis`
    /// (all holding in Co-Simulation, where the engine clamps the outputs at every substep).
    play: Play,
    /// `solver.maxSubstepsPerCall`: the bound on the work of one `fmi3DoStep`/`fmi2DoStep`.
    max_substeps_per_call: i32,
    /// The engine is `ActiveAuxiliaryBearing::new(engine.params())` untouched (built in
    /// Initialization Mode and not stepped since), so ExitInitializationMode need not build it
    /// again. Not serialised: a restored state rebuilds.
    #[serde(skip)]
    fresh: bool,
}

impl Clone for Bearing {
    fn clone(&self) -> Self {
        Bearing {
            params: self.params.clone(),
            input: self.input,
            engine: self.engine.clone(),
            cavitating: self.cavitating,
            on_end_stop: self.on_end_stop,
            beyond_stroke: self.beyond_stroke,
            output: self.output,
            cavities: self.cavities.clone(),
            play: self.play,
            max_substeps_per_call: self.max_substeps_per_call,
            fresh: self.fresh,
        }
    }

    /// Field by field, so that the engine reuses its buffers (a saved FMU state per step).
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        self.input = src.input;
        self.engine.clone_from(&src.engine);
        self.cavitating = src.cavitating;
        self.on_end_stop = src.on_end_stop;
        self.beyond_stroke = src.beyond_stroke;
        self.output = src.output;
        self.cavities.clone_from(&src.cavities);
        self.play = src.play;
        self.max_substeps_per_call = src.max_substeps_per_call;
        self.fresh = src.fresh;
    }
}

impl Default for Bearing {
    fn default() -> Self {
        let params = BearingParams::default();
        let engine = ActiveAuxiliaryBearing::new(&params)
            .expect("the default parameters are valid (tested in aab-bearing)");
        Bearing {
            params,
            input: BearingInput::default(),
            output: engine.output(),
            cavities: engine.cavities_open(),
            play: Play::default(),
            engine,
            cavitating: false,
            on_end_stop: [false; 2],
            beyond_stroke: [false; 4],
            max_substeps_per_call: MAX_SUBSTEPS_PER_CALL,
            fresh: true,
        }
    }
}

/// Default of `solver.maxSubstepsPerCall`, the substeps of 5 µs
/// ([`aab_bearing::engine::H_SUB_MAX`]) one call may take. Measured on the 2-core development
/// machine: about 3 µs of wall time per substep, so a call takes at most about 0.3 s, and
/// covers 0.5 s of simulated time.
pub const MAX_SUBSTEPS_PER_CALL: i32 = 100_000;
/// Bounds of `solver.maxSubstepsPerCall`: from 0.5 ms per call (50 steps of the default
/// experiment's 10 µs) to about an hour of wall time per call.
pub const MAX_SUBSTEPS_PER_CALL_RANGE: (i32, i32) = (100, 1_000_000_000);

impl Bearing {
    pub fn params(&self) -> &BearingParams {
        &self.params
    }
    pub fn engine(&self) -> &ActiveAuxiliaryBearing {
        &self.engine
    }

    /// Check a restored (deserialised) FMU state for what no sequence of FMI calls produces:
    /// non-finite inputs, parameters outside their bounds (Set refuses both), and an engine
    /// state that fails [`ActiveAuxiliaryBearing::validate_state`]. The parameters set may
    /// differ from the engine's before initialisation (a combination half-way through being
    /// set), so only their bounds are checked.
    pub fn validate_state(&self) -> Result<(), ModelError> {
        let refuse = |what: String| Err(ModelError::Fatal(format!("FMU state refused: {what}")));
        let inputs = self
            .input
            .contact_force
            .iter()
            .chain(&self.input.actuator_disturbance);
        if let Some(v) = inputs.into_iter().find(|v| !v.is_finite()) {
            return refuse(format!("input {v} is not finite"));
        }
        bounded::check(self.max_substeps_per_call, MAX_SUBSTEPS_PER_CALL_RANGE)?;
        self.params
            .check_bounds()
            .or_else(|e| refuse(e.to_string()))?;
        self.engine
            .validate_state()
            .or_else(|e| refuse(e.to_string()))?;
        // The kept outputs are a function of the state: any other value is a corruption.
        if self.output != self.engine.output() {
            return refuse("the kept outputs differ from those of the state".into());
        }
        self.engine
            .check_cavities(&self.cavities)
            .and_then(|()| self.engine.check_play(&self.play))
            .or_else(|e| refuse(e.to_string()))
    }

    /// The Model Exchange discrete state of the engine's cavity volumes (after a step or a
    /// rebuild of the engine).
    fn sync_cavities(&mut self) {
        self.engine.cavities_open_into(&mut self.cavities);
    }
}

fn model_error(e: BearingError) -> ModelError {
    match e {
        BearingError::InvalidParameter {
            name,
            value,
            reason,
        } => ModelError::InvalidParameter {
            name: name.to_owned(),
            value: value.to_string(),
            reason,
        },
        BearingError::NonFinite { .. } | BearingError::Numerical(_) => {
            ModelError::Discard(e.to_string())
        }
        BearingError::WorkBound { .. } => bounded::refusal(e),
        other => ModelError::Fatal(other.to_string()),
    }
}

impl Model for Bearing {
    /// `ActiveAuxiliaryBearing::step` restores its state on failure, and nothing else changes
    /// in a step (test `a_failed_step_leaves_the_model_as_it_was`).
    const STEP_IS_ATOMIC: bool = true;
    /// Outputs are those of the state at the communication point (kept in `output`).
    const DIRECT_FEEDTHROUGH: bool = false;
    fn validate_state(&self) -> Result<(), ModelError> {
        Bearing::validate_state(self)
    }
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Vec<Variable<Bearing>>> = OnceLock::new();
        TABLE.get_or_init(table)
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if !(self.fresh && self.engine.params() == &self.params) {
            self.engine = ActiveAuxiliaryBearing::new(&self.params).map_err(model_error)?;
            self.output = self.engine.output();
            self.sync_cavities();
        }
        self.fresh = false;
        self.play = Play::default();
        Ok(())
    }

    fn parameters_changed(&mut self) {
        rebuild(self);
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.do_step_bounded(t, h, false).map(|_| ())
    }

    const MIGHT_RETURN_EARLY: bool = true;
    fn do_step_bounded(
        &mut self,
        t: f64,
        h: f64,
        may_stop_early: bool,
    ) -> Result<StepEnd, ModelError> {
        let bound = WorkBound {
            max_substeps: bounded::substeps(self.max_substeps_per_call),
            stop_early: may_stop_early,
        };
        let covered = self
            .engine
            .step_bounded(&self.input, h, bound)
            .map_err(model_error)?;
        self.output = self.engine.output();
        self.sync_cavities();
        Ok(bounded::step_end(covered.map(|part| t + part), || {
            format!(
                "the step of {h} s takes more than solver.maxSubstepsPerCall = {} substeps of \
                 {} s, the bound of one call ({} s); raise it for longer calls",
                self.max_substeps_per_call,
                aab_bearing::engine::H_SUB_MAX,
                covered.unwrap_or_default()
            )
        }))
    }

    const MODEL_EXCHANGE: Option<MeCalls<Self>> = Some(MeCalls::of());
    /// The ODE is affine within a mode: its Jacobian is A of the mode (`aab_bearing::ode_jacobian`).
    const PROVIDES_DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional_derivatives(
        &self,
        _t: f64,
        seeds: &aab_fmi_export::Seeds,
        d_dx: &mut [f64],
        d_out: &mut [f64],
    ) -> Result<(), ModelError> {
        self.me_directional_derivatives(seeds, d_dx, d_out)
    }

    fn take_warning(&mut self) -> Option<String> {
        let said: Vec<String> = [
            self.cavitation_warning(),
            self.end_stop_warning(),
            self.stroke_warning(),
        ]
        .into_iter()
        .flatten()
        .collect();
        (!said.is_empty()).then(|| said.join("; "))
    }
}

impl Bearing {
    /// The bearing's displacement along `axis` over the travel to its housing end stop,
    /// `endStop.travel` (`validity.endStop.*`), signed like the displacement (so linear in the
    /// state, and its directional derivative exact): at ±1 and beyond the bearing is on the
    /// stop, beyond the design's stroke.
    pub fn end_stop_ratio(&self, axis: usize) -> f64 {
        self.output.displacement[axis] / self.params.end_stop.travel
    }

    /// Once per episode along each axis: the bearing reached its housing end stop (the episode
    /// ends at a communication point off the stop).
    fn end_stop_warning(&mut self) -> Option<String> {
        let mut said = Vec::new();
        for (axis, name) in ["x", "y"].into_iter().enumerate() {
            let ratio = self.end_stop_ratio(axis).abs();
            let on = ratio >= 1.0;
            if on && !self.on_end_stop[axis] {
                said.push(format!(
                    "the bearing reached its housing end stop along {name} within the step \
                     (displacement {:.4e} m, {ratio:.3} times endStop.travel = {:.4e} m), \
                     beyond the design's stroke (output validity.endStop.{name})",
                    self.output.displacement[axis], self.params.end_stop.travel
                ));
            }
            self.on_end_stop[axis] = on;
        }
        (!said.is_empty()).then(|| said.join("; "))
    }

    /// The free stroke of a piezo stack, T·v_max/k_a [m] (100 µm for the defaults,
    /// docs/physics.md section 3): the largest extension its voltage range gives unloaded, and
    /// the compression its blocked force T·v_max gives at zero voltage.
    pub fn free_stroke(&self) -> f64 {
        let p = &self.params.piezo;
        p.transform_ratio * p.max_voltage / p.stiffness
    }

    /// Stack `stack`'s displacement x_a (xNeg, xPos, yNeg, yPos; positive into its line) over
    /// its free stroke T·v_max/k_a (`validity.stroke.*`), signed like the displacement (so
    /// linear in the state, and its directional derivative exact). Statically
    /// k_a x_a = T v − F with v in [0, v_max] and F = A_a p the line's load on the stack, so
    /// within the stack's rating (v in its range, 0 ≤ F ≤ T·v_max) |x_a| ≤ T·v_max/k_a: at -1
    /// and below the line pushes the stack back with more than its blocked force (10 kN: the
    /// line above T·v_max/A_a = 65 MPa at the actuator piston), at 1 and above the stack
    /// extends past its stroke (a load pulling it: only its casing's preload holds that).
    pub fn stroke_ratio(&self, stack: usize) -> f64 {
        self.output.actuator_displacement[stack] / self.free_stroke()
    }

    /// Once per episode for each stack: it went beyond its free stroke (the episode ends at a
    /// communication point back within it).
    fn stroke_warning(&mut self) -> Option<String> {
        let mut said = Vec::new();
        for (stack, name) in STACKS.into_iter().enumerate() {
            let ratio = self.stroke_ratio(stack);
            let beyond = ratio.abs() >= 1.0;
            if beyond && !self.beyond_stroke[stack] {
                let how = if ratio < 0.0 {
                    "pushed back from its line beyond its free stroke (statically: a load on \
                     it above its blocked force T·v_max)"
                } else {
                    "extended into its line beyond its free stroke"
                };
                said.push(format!(
                    "piezo stack {name} {how} (displacement {:.4e} m, {ratio:.3} times the free \
                     stroke T·v_max/k_a = {:.4e} m), beyond the actuator's rating (output \
                     validity.stroke.{name})",
                    self.output.actuator_displacement[stack],
                    self.free_stroke()
                ));
            }
            self.beyond_stroke[stack] = beyond;
        }
        (!said.is_empty()).then(|| said.join("; "))
    }

    /// The first time in a run that a line reached the vapour pressure.
    fn cavitation_warning(&mut self) -> Option<String> {
        if self.cavitating {
            return None;
        }
        // The engine rules an onset out by a bound where it can (one norm per axis in modal
        // coordinates); the minimum itself is for the message.
        if !self.engine.pressure_reaches(0.0) {
            return None;
        }
        let p = self.engine.min_abs_pressure();
        let onset = p <= 0.0;
        self.cavitating = onset;
        let modelled = self.params.line.cavitation;
        onset.then(|| {
            if modelled {
                "a hydraulic line reached the vapour pressure: column separation, modelled by \
                 vapour cavities at the line nodes (docs/physics.md, section 4); the bearing is \
                 loaded beyond what its preload holds (later occurrences in this run are not \
                 reported)"
                    .to_string()
            } else {
                format!(
                    "a hydraulic line's absolute pressure fell to {p:.3e} Pa: it would cavitate, \
                     which the linear fluid model (line.cavitation = false) does not represent \
                     (docs/physics.md, section 4); results past this point are outside the \
                     model's validity (later occurrences in this run are not reported)"
                )
            }
        })
    }
}

/// Rebuilds the engine when the parameters differ from its own (`Model::parameters_changed`:
/// at EnterInitializationMode and after a Set in it), so that outputs read in Initialization
/// Mode are those of the parameters set; a combination that is not valid yet (half-way through
/// setting related parameters) keeps the old engine until `fmi3ExitInitializationMode` decides.
fn rebuild(m: &mut Bearing) {
    if m.fresh && m.engine.params() == &m.params {
        return;
    }
    if let Ok(e) = ActiveAuxiliaryBearing::new(&m.params) {
        m.output = e.output();
        m.engine = e;
        m.sync_cavities();
        m.fresh = true;
    }
}

static INFO: ModelInfo = ModelInfo {
    model_name: "ActiveAuxiliaryBearing",
    model_identifier: "ActiveAuxiliaryBearing",
    description: "Piezo-hydraulic active auxiliary bearing: four compression-only piezo stacks \
                  drive a rolling-element auxiliary bearing through closed hydraulic lines, with \
                  local control of the bearing (the paper's PID, a re-tuned PID, a contact-force \
                  reducing admittance law or a whirl-breaking law)",
    version: env!("CARGO_PKG_VERSION"),
    author: "aab developers",
    default_start: 0.0,
    default_stop: 0.01,
    default_step: 1e-5,
    // CVode at this relative tolerance (absolute: it times each state's nominal) reproduces the
    // Co-Simulation responses within 100 tolerances of their peaks (tests/fmu_*_me.rs).
    default_tolerance: Some(1e-6),
    fixed_internal_step_size: None,
    documentation_html: include_str!("../documentation.html"),
};

type Getter = fn(&Bearing) -> f64;
type Setter = fn(&mut Bearing, f64);

/// A real parameter: value reference `$vr`, the field at `$path` in `BearingParams`; FMU
/// name, description, unit and bounds from its declaration in `aab_bearing::PARAMETERS`.
macro_rules! real {
    ($vr:literal, $($path:ident).+) => {
        aab_fmi_export::spec_parameter!($vr, aab_bearing::PARAMETERS, Bearing, params.$($path).+)
    };
}

/// A Boolean parameter: value reference `$vr`, the field at `$path` in `BearingParams`; FMU
/// name and description from its declaration in `aab_bearing::BOOLEAN_PARAMETERS`.
macro_rules! boolean {
    ($vr:literal, $($path:ident).+) => {
        aab_fmi_export::bool_spec_parameter!(
            $vr,
            aab_bearing::BOOLEAN_PARAMETERS,
            Bearing,
            params.$($path).+
        )
    };
}

/// The stacks in the order of [`BearingOutput::actuator_displacement`].
const STACKS: [&str; 4] = ["xNeg", "xPos", "yNeg", "yPos"];

/// The variable table. Each variable's value reference is written where it is declared;
/// `value-references.csv` pins the released ones (tests/value_references.rs).
fn table() -> Vec<Variable<Bearing>> {
    let disturbance = |vr: u32, i: usize, get: Getter, set: Setter| {
        Variable::input(
            vr,
            leak(format!("actuatorDisturbance.{}", STACKS[i])),
            leak(format!(
                "External force on piezo stack {} (the paper's impulse at the actuator), positive into its line",
                STACKS[i]
            )),
            "N",
            get,
            set,
        )
    };
    let stack_displacement = |vr: u32, i: usize, get: Getter| {
        Variable::output(
            vr,
            leak(format!("actuator.{}.displacement", STACKS[i])),
            leak(format!(
                "Piezo stack {} displacement x_a, positive into its hydraulic line",
                STACKS[i]
            )),
            "m",
            get,
        )
    };
    let stack_voltage = |vr: u32, i: usize, get: Getter| {
        Variable::output(
            vr,
            leak(format!("actuator.{}.voltage", STACKS[i])),
            leak(format!(
                "Voltage v_in applied to piezo stack {}, within [0, v_max]",
                STACKS[i]
            )),
            "V",
            get,
        )
    };
    vec![
        // Inputs.
        Variable::input(
            1,
            "contactForce.x",
            "Force the rotor exerts on the auxiliary bearing, x",
            "N",
            |m| m.input.contact_force[0],
            |m, v| m.input.contact_force[0] = v,
        ),
        Variable::input(
            2,
            "contactForce.y",
            "Force the rotor exerts on the auxiliary bearing, y (up)",
            "N",
            |m| m.input.contact_force[1],
            |m, v| m.input.contact_force[1] = v,
        ),
        disturbance(
            3,
            0,
            |m| m.input.actuator_disturbance[0],
            |m, v| m.input.actuator_disturbance[0] = v,
        ),
        disturbance(
            4,
            1,
            |m| m.input.actuator_disturbance[1],
            |m, v| m.input.actuator_disturbance[1] = v,
        ),
        disturbance(
            5,
            2,
            |m| m.input.actuator_disturbance[2],
            |m, v| m.input.actuator_disturbance[2] = v,
        ),
        disturbance(
            6,
            3,
            |m| m.input.actuator_disturbance[3],
            |m, v| m.input.actuator_disturbance[3] = v,
        ),
        // Outputs.
        Variable::output(
            7,
            "displacement.x",
            "Auxiliary bearing displacement from its centred rest position, x",
            "m",
            |m| m.output.displacement[0],
        ),
        Variable::output(
            8,
            "displacement.y",
            "Auxiliary bearing displacement from its centred rest position, y (up)",
            "m",
            |m| m.output.displacement[1],
        ),
        Variable::output(
            9,
            "velocity.x",
            "Auxiliary bearing velocity, x",
            "m/s",
            |m| m.output.velocity[0],
        ),
        Variable::output(
            10,
            "velocity.y",
            "Auxiliary bearing velocity, y (up)",
            "m/s",
            |m| m.output.velocity[1],
        ),
        stack_displacement(11, 0, |m| m.output.actuator_displacement[0]),
        stack_voltage(12, 0, |m| m.output.voltage[0]),
        stack_displacement(13, 1, |m| m.output.actuator_displacement[1]),
        stack_voltage(14, 1, |m| m.output.voltage[1]),
        stack_displacement(15, 2, |m| m.output.actuator_displacement[2]),
        stack_voltage(16, 2, |m| m.output.voltage[2]),
        stack_displacement(17, 3, |m| m.output.actuator_displacement[3]),
        stack_voltage(18, 3, |m| m.output.voltage[3]),
        Variable::output(
            19,
            "controlForce.x",
            "Control signal u_c of the selected controller (eq. (18) for the PIDs), x",
            "N",
            |m| m.output.control_force[0],
        ),
        Variable::output(
            20,
            "controlForce.y",
            "Control signal u_c of the selected controller (eq. (18) for the PIDs), y",
            "N",
            |m| m.output.control_force[1],
        ),
        // Parameters.
        boolean!(21, control_on),
        boolean!(22, piezo.hysteresis),
        aab_fmi_export::int_spec_parameter!(
            23,
            aab_bearing::INTEGER_PARAMETERS,
            Bearing,
            params.line.segments
        ),
        real!(24, seal.stiffness),
        real!(25, seal.damping),
        real!(26, seal.preload),
        real!(27, isolator.stiffness),
        real!(28, isolator.damping),
        real!(29, piezo.mass),
        real!(30, piezo.stiffness),
        real!(31, piezo.damping),
        real!(32, piezo.transform_ratio),
        real!(33, piezo.max_voltage),
        real!(34, piezo.hysteresis_width),
        real!(35, plug.mass),
        real!(36, plug.contact_stiffness),
        real!(37, bearing.mass),
        real!(38, line.actuator_chamber.length),
        real!(39, line.actuator_chamber.diameter),
        real!(40, line.bearing_chamber.length),
        real!(41, line.bearing_chamber.diameter),
        real!(42, line.internal.length),
        real!(43, line.internal.inner_diameter),
        real!(44, line.internal.outer_diameter),
        real!(45, line.internal.poisson_ratio),
        real!(46, line.internal.youngs_modulus),
        real!(47, line.external.length),
        real!(48, line.external.inner_diameter),
        real!(49, line.external.outer_diameter),
        real!(50, line.external.poisson_ratio),
        real!(51, line.external.youngs_modulus),
        real!(52, fluid.bulk_modulus),
        real!(53, fluid.viscosity),
        real!(54, fluid.density),
        real!(55, pid.kp),
        real!(56, pid.ki),
        real!(57, pid.kd),
        real!(58, pid.cutoff),
        real!(59, control.retuned.kp),
        real!(60, control.retuned.ki),
        real!(61, control.retuned.kd),
        real!(62, control.retuned.cutoff),
        real!(63, control.admittance.softening),
        real!(64, control.admittance.yield_gain),
        real!(65, control.admittance.damping),
        real!(66, control.admittance.cutoff),
        real!(67, control.whirl.softening),
        real!(68, control.whirl.yield_gain),
        real!(69, control.whirl.damping),
        real!(70, control.whirl.cutoff),
        aab_fmi_export::enum_spec_parameter!(
            71,
            aab_bearing::ENUMERATION_PARAMETERS,
            Bearing,
            params.controller
        ),
        boolean!(72, line.cavitation),
        real!(73, end_stop.travel),
        real!(74, end_stop.stiffness),
        // The step prediction (crates/bearing/src/prediction.rs), appended after the parameters
        // (value references are never reused).
        Variable::output(
            75,
            "stepPrediction.horizon",
            "Step the prediction is for: the last communication step if it repeated the one \
             before, else 0 (no prediction: velocity extrapolation, zero compliance)",
            "s",
            |m| m.output.step_prediction_horizon,
        ),
        prediction(
            76,
            "displacement",
            0,
            "Displacement at the end of a step of the horizon with no contact force",
            "m",
            |m| m.output.predicted_displacement[0],
        ),
        prediction(
            77,
            "displacement",
            1,
            "Displacement at the end of a step of the horizon with no contact force",
            "m",
            |m| m.output.predicted_displacement[1],
        ),
        prediction(
            78,
            "velocity",
            0,
            "Velocity at the end of a step of the horizon with no contact force",
            "m/s",
            |m| m.output.predicted_velocity[0],
        ),
        prediction(
            79,
            "velocity",
            1,
            "Velocity at the end of a step of the horizon with no contact force",
            "m/s",
            |m| m.output.predicted_velocity[1],
        ),
        prediction(
            80,
            "compliance",
            0,
            "Displacement at the end of a step of the horizon per unit contact force held over it",
            "m/N",
            |m| m.output.step_compliance[0],
        ),
        prediction(
            81,
            "compliance",
            1,
            "Displacement at the end of a step of the horizon per unit contact force held over it",
            "m/N",
            |m| m.output.step_compliance[1],
        ),
        prediction(
            82,
            "velocityCompliance",
            0,
            "Velocity at the end of a step of the horizon per unit contact force held over it",
            "s/kg",
            |m| m.output.step_velocity_compliance[0],
        ),
        prediction(
            83,
            "velocityCompliance",
            1,
            "Velocity at the end of a step of the horizon per unit contact force held over it",
            "s/kg",
            |m| m.output.step_velocity_compliance[1],
        ),
        boolean!(84, solver.modal_update),
        // The line's formulation (issue 25's range: 85-89).
        real!(85, line.mode_cutoff),
        // The validity flags and the bound on the work of one call (issue 27's range: 90-99).
        bounded::parameter(
            90,
            "Most substeps of 5 us one fmi3DoStep/fmi2DoStep takes (0.5 s of simulated time and \
             about 0.3 s of wall time at the default): a longer step returns early (FMI 3.0 with \
             earlyReturnAllowed) or ends with fmi2Discard at fmi2LastSuccessfulTime (FMI 2.0), \
             or else is refused with fmi3Discard",
            MAX_SUBSTEPS_PER_CALL_RANGE,
            |m| m.max_substeps_per_call,
            |m, v| m.max_substeps_per_call = v,
        ),
        end_stop_validity(91, 0, |m| m.end_stop_ratio(0)),
        end_stop_validity(92, 1, |m| m.end_stop_ratio(1)),
        stroke_validity(93, 0, |m| m.stroke_ratio(0)),
        stroke_validity(94, 1, |m| m.stroke_ratio(1)),
        stroke_validity(95, 2, |m| m.stroke_ratio(2)),
        stroke_validity(96, 3, |m| m.stroke_ratio(3)),
    ]
}

/// An output of the step prediction along axis `a` (0 = x, 1 = y).
fn prediction(
    vr: u32,
    what: &str,
    a: usize,
    desc: &str,
    unit: &'static str,
    get: Getter,
) -> Variable<Bearing> {
    let axis = ["x", "y"][a];
    Variable::output(
        vr,
        leak(format!("stepPrediction.{what}.{axis}")),
        leak(format!("{desc}, {axis}")),
        unit,
        get,
    )
}

/// The validity flag of the end stop along axis `a` (0 = x, 1 = y).
fn end_stop_validity(vr: u32, a: usize, get: Getter) -> Variable<Bearing> {
    let axis = ["x", "y"][a];
    Variable::output(
        vr,
        leak(format!("validity.endStop.{axis}")),
        leak(format!(
            "Bearing displacement along {axis} over the travel to the housing end stop \
             (endStop.travel), signed, at the communication point: at 1 or -1 and beyond the \
             bearing is on its end stop, beyond the design's stroke (warned of once per episode)"
        )),
        "1",
        get,
    )
}

/// The validity flag of the stroke of piezo stack `i` (the order of [`STACKS`]).
fn stroke_validity(vr: u32, i: usize, get: Getter) -> Variable<Bearing> {
    let stack = STACKS[i];
    Variable::output(
        vr,
        leak(format!("validity.stroke.{stack}")),
        leak(format!(
            "Piezo stack {stack} displacement (positive into its line) over its free stroke \
             T*v_max/k_a (100 um for the defaults), signed, at the communication point: within \
             its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it \
             stays within -1..1; at -1 and below the line loads the stack beyond its blocked \
             force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above \
             it extends past its stroke (warned of once per episode)"
        )),
        "1",
        get,
    )
}

aab_fmi_export::export_fmu!(Bearing);

/// The checked-in `modelDescription/ActiveAuxiliaryBearing.xml` is what this table generates: the published
/// description cannot drift from the code. Regenerate with
/// `cargo run -p aab-fmu-pack --bin active-auxiliary-bearing-pack -- --model-description modelDescription/ActiveAuxiliaryBearing.xml`.
#[cfg(test)]
mod model_description_tests {
    #[test]
    fn checked_in_model_description_matches_the_table() {
        aab_fmi_export::check_table(<super::Bearing as aab_fmi_export::Model>::variables())
            .unwrap();
        let on_disk = include_str!("../../../modelDescription/ActiveAuxiliaryBearing.xml");
        assert!(
            on_disk == aab_fmi_export::xml::model_description::<super::Bearing>(),
            "modelDescription/ActiveAuxiliaryBearing.xml differs from the variable table; regenerate it with \
             `cargo run -p aab-fmu-pack --bin active-auxiliary-bearing-pack -- --model-description modelDescription/ActiveAuxiliaryBearing.xml`"
        );
    }
}

#[cfg(test)]
mod end_stop_tests {
    use super::*;

    /// A contact force far beyond the rating pushes the bearing onto its housing end stop:
    /// `validity.endStop.y` reaches 1, and the FMU warns once per episode on the stop: as many
    /// warnings as arrivals on the stop (it bounces there: several per push), none along x, none
    /// while it stays on the stop or off it.
    #[test]
    fn the_end_stop_is_warned_of_once_per_episode() {
        let mut m = Bearing::default();
        m.exit_initialization().unwrap();
        let (mut arrivals, mut warned, mut was_on) = (0, 0, false);
        // 100 N moves the bearing about 6 µm: 5e4 N would take it far past the 200 µm travel.
        for (force, steps) in [(-5.0e4, 2000), (0.0, 4000), (-5.0e4, 2000)] {
            m.input.contact_force[1] = force;
            for _ in 0..steps {
                m.do_step(0.0, 1e-5).unwrap();
                let on = m.end_stop_ratio(1).abs() >= 1.0;
                arrivals += usize::from(on && !was_on);
                was_on = on;
                assert!(m.end_stop_ratio(0).abs() < 1.0);
                let w = m.take_warning().unwrap_or_default();
                assert!(!w.contains("along x"), "{w}");
                warned += w.matches("end stop along y").count();
            }
            if force == 0.0 {
                assert!(!was_on, "released, yet on the stop");
            }
        }
        assert!(
            arrivals >= 2,
            "on the stop in each push: {arrivals} arrivals"
        );
        assert_eq!(warned, arrivals);
    }
}

#[cfg(test)]
mod stroke_tests {
    use super::*;

    /// A piezo stack beyond its free stroke T·v_max/k_a (100 µm) is warned of once per
    /// episode, and `validity.stroke.*` gives the displacement over the stroke. The paper's
    /// Fig. 7 load case (a 10 kN impulse of 10 µs at a stack) stays well within it (the paper:
    /// the disturbed stack oscillates lightly damped, ~10 µm); a 20 kN push held on the xPos
    /// stack takes it about 20 kN/(k_a + the line's ~6.5 MN/m) ≈ 190 µm into its line, past
    /// the stroke, and a release brings it back (the episode ends).
    #[test]
    fn a_stack_beyond_its_stroke_is_warned_of_once_per_episode() {
        let mut m = Bearing::default();
        m.exit_initialization().unwrap();
        let stroke = m.free_stroke();
        // 100 µm for the defaults (T = 10 N/V, v_max = 1000 V, k_a = 100 MN/m), to round-off.
        assert!((stroke - 1e-4).abs() < 1e-16, "{stroke}");
        let mut largest: f64 = 0.0;
        m.input.actuator_disturbance[1] = 1.0e4;
        for k in 0..2000 {
            if k == 10 {
                m.input.actuator_disturbance[1] = 0.0;
            }
            m.do_step(0.0, 1e-6).unwrap();
            largest = (0..4)
                .map(|s| m.stroke_ratio(s).abs())
                .fold(largest, f64::max);
            let w = m.take_warning().unwrap_or_default();
            assert!(!w.contains("stroke"), "{w}");
        }
        assert!(largest < 0.5, "the Fig. 7 pulse reaches {largest} strokes");
        let (mut episodes, mut warned, mut was) = (0, 0, false);
        for (push, steps) in [(2.0e4, 3000), (0.0, 6000), (2.0e4, 3000)] {
            m.input.actuator_disturbance[1] = push;
            for _ in 0..steps {
                m.do_step(0.0, 1e-6).unwrap();
                let ratio = m.stroke_ratio(1);
                let beyond = ratio.abs() >= 1.0;
                episodes += usize::from(beyond && !was);
                was = beyond;
                for other in [0, 2, 3] {
                    assert!(m.stroke_ratio(other).abs() < 1.0);
                }
                let w = m.take_warning().unwrap_or_default();
                for other in ["xNeg", "yNeg", "yPos"] {
                    assert!(!w.contains(&format!("stack {other}")), "{w}");
                }
                warned += w.matches("piezo stack xPos").count();
            }
            if push == 0.0 {
                assert!(!was, "released, yet beyond the stroke");
            } else {
                // Held, it settles beyond the stroke, into its line (positive).
                assert!(m.stroke_ratio(1) > 1.0, "{}", m.stroke_ratio(1));
            }
        }
        assert!(episodes >= 2, "beyond the stroke in each push: {episodes}");
        assert_eq!(warned, episodes);
    }
}

#[cfg(test)]
mod cavitation_tests {
    use super::*;

    /// A stack pulled out of its line hard enough takes the line to the vapour pressure. With
    /// `line.cavitation` (the default) the nodes hold it and cavities open; without it the
    /// linear model goes below zero. Either way the FMU warns at the first onset, not again in
    /// the same run (also after a serialise/restore), and again after a reset.
    #[test]
    fn line_pressure_at_vapour_warns_once_per_run() {
        for cavitation in [true, false] {
            let mut m = Bearing::default();
            m.params.line.cavitation = cavitation;
            m.exit_initialization().unwrap();
            let p0 = m.engine.model().static_pressure();
            let mut warnings = Vec::new();
            let (mut min_p, mut max_cavity) = (f64::INFINITY, 0.0f64);
            for (pull, steps) in [(0.0, 200), (-2.0e4, 2000), (0.0, 4000), (-2.0e4, 2000)] {
                m.input.actuator_disturbance[0] = pull;
                for _ in 0..steps {
                    m.do_step(0.0, 1e-6).unwrap();
                    min_p = min_p.min(m.engine.min_abs_pressure());
                    max_cavity = max_cavity.max(m.engine.cavity_volume());
                    // The pull also takes the stack past its stroke (warned of per episode,
                    // `stroke_tests`): only the line's warnings are counted here.
                    if let Some(w) = m.take_warning().filter(|w| w.contains("hydraulic line")) {
                        warnings.push(w);
                    }
                }
            }
            if cavitation {
                // Held at the vapour pressure (0 Pa) up to the round-off of p0 + deviation.
                assert!(min_p >= -1e-9 * p0 && min_p <= 1e-9 * p0, "{min_p:e} Pa");
                assert!(max_cavity > 0.0, "no cavity opened");
                assert!(warnings[0].contains("vapour"), "{}", warnings[0]);
            } else {
                assert!(
                    min_p < 0.0,
                    "the pull must take a line below zero: {min_p:e} Pa"
                );
                assert_eq!(max_cavity, 0.0);
                assert!(warnings[0].contains("cavitate"), "{}", warnings[0]);
            }
            assert_eq!(warnings.len(), 1, "{warnings:?}");
            let bytes = postcard::to_allocvec(&m).unwrap();
            let mut back: Bearing = postcard::from_bytes(&bytes).unwrap();
            back.input.actuator_disturbance[0] = -2.0e4;
            for _ in 0..2000 {
                back.do_step(0.0, 1e-6).unwrap();
                let w = back.take_warning().unwrap_or_default();
                assert!(!w.contains("hydraulic line"), "{w}");
            }
        }
    }

    /// Pins `STEP_IS_ATOMIC`: the export layer makes no copy of the model before a step, so
    /// a failing step must leave the model exactly as it was (byte-identical serialised state).
    #[test]
    fn a_failed_step_leaves_the_model_as_it_was() {
        let mut m = Bearing::default();
        m.exit_initialization().unwrap();
        m.input.contact_force = [500.0, -100.0];
        for _ in 0..50 {
            m.do_step(0.0, 1e-6).unwrap();
        }
        // A state near f64::MAX overflows in the first product of the step.
        let n = m.engine.model().layout.n;
        m.engine
            .set_axis_state_physical(1, &vec![1e306; n])
            .unwrap();
        let before = postcard::to_allocvec(&m).unwrap();
        assert!(m.do_step(0.0, 1e-6).is_err(), "the step should overflow");
        assert_eq!(postcard::to_allocvec(&m).unwrap(), before);
    }

    /// `clone_from` (the in-place FMU state save) into a model with another history gives
    /// the same future as a fresh clone.
    #[test]
    fn clone_from_a_used_model_continues_like_the_source() {
        let mut a = Bearing::default();
        a.exit_initialization().unwrap();
        a.input.contact_force = [800.0, -300.0];
        let mut b = a.clone();
        b.input.contact_force = [-50.0, 20.0];
        for _ in 0..40 {
            a.do_step(0.0, 1e-6).unwrap();
        }
        for _ in 0..7 {
            b.do_step(0.0, 3e-6).unwrap();
        }
        b.clone_from(&a);
        let mut c = a.clone();
        for _ in 0..40 {
            b.do_step(0.0, 1e-6).unwrap();
            c.do_step(0.0, 1e-6).unwrap();
        }
        assert_eq!(
            postcard::to_allocvec(&b).unwrap(),
            postcard::to_allocvec(&c).unwrap()
        );
    }

    /// Within the stroke nothing is warned of. 100 N moves the bearing about 6 µm: a force
    /// stepped to 1000 N settles near 60 µm and overshoots to at most twice that, clear of the
    /// 200 µm end stop (2000 N stepped on overshoots onto it, which is warned of).
    #[test]
    fn normal_operation_does_not_warn() {
        let mut m = Bearing::default();
        m.exit_initialization().unwrap();
        m.input.contact_force = [1000.0, -500.0];
        for _ in 0..2000 {
            m.do_step(0.0, 1e-6).unwrap();
            assert_eq!(m.take_warning(), None);
        }
    }

    /// Every declared real parameter is an FMU parameter once, under its declared FMU name,
    /// and each accessor reaches its own field.
    #[test]
    fn every_physics_parameter_is_an_fmu_parameter_once() {
        let vars = <Bearing as Model>::variables();
        for spec in aab_bearing::PARAMETERS {
            let found: Vec<_> = vars.iter().filter(|v| v.name == spec.name).collect();
            assert_eq!(found.len(), 1, "{}", spec.name);
            let aab_fmi_export::Kind::Float64 { get, set, .. } = &found[0].kind else {
                panic!("{} is not a Float64", spec.name);
            };
            let set = set.expect("a parameter can be set");
            let mut m = Bearing::default();
            let v = 0.5 * (spec.default + spec.max);
            set(&mut m, v);
            assert_eq!(get(&m), v, "{}", spec.name);
            assert_eq!(m.params.get(spec.name), Some(v), "{}", spec.name);
            let changed = aab_bearing::PARAMETERS
                .iter()
                .filter(|o| m.params.get(o.name) != Some(o.default))
                .count();
            assert_eq!(changed, 1, "{} changed {changed} parameters", spec.name);
        }
    }

    /// A valid state passes, after steps and a serialise/restore; corrupted inputs and
    /// parameters are refused by the model, the engine's own fields by the engine (tested in
    /// aab-bearing, where they are reachable).
    #[test]
    fn validate_state_passes_a_run_and_refuses_corruption() {
        let mut m = Bearing::default();
        m.validate_state().unwrap();
        m.exit_initialization().unwrap();
        m.input.contact_force = [900.0, -200.0];
        for _ in 0..300 {
            m.do_step(0.0, 1e-5).unwrap();
        }
        m.validate_state().unwrap();
        let back: Bearing = postcard::from_bytes(&postcard::to_allocvec(&m).unwrap()).unwrap();
        back.validate_state().unwrap();

        let mut bad = m.clone();
        bad.input.actuator_disturbance[3] = f64::NAN;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("input"), "{e}");

        let mut bad = m.clone();
        bad.params.seal.stiffness = -1.0;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("seal.stiffness"), "{e}");
    }
}
