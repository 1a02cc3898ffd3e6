//! RotorAMB.fmu: the variable table and the model of the rotor on two active magnetic
//! bearings with auxiliary bearings A and B (physics in `aab-rotor`, FMI glue in
//! `aab-fmi-export`). Nothing else lives here.

mod me;

use std::sync::OnceLock;

use aab_fmi_export::variables::leak;
use aab_fmi_export::{bounded, MeCalls, Model, ModelError, ModelInfo, StepEnd, Variable};
use aab_rotor::validity::ContactValidity;
use aab_rotor::{RotorAmb, RotorError, RotorInput, RotorOutput, RotorParams, WorkBound};
use serde::{Deserialize, Serialize};

/// The FMU's whole state: parameters, the inputs last set, and the stepping engine.
#[derive(Serialize, Deserialize)]
pub struct Rotor {
    params: RotorParams,
    input: RotorInput,
    engine: RotorAmb,
    /// Outputs at the current time, kept so that a Get reads a value, not a computation.
    output: RotorOutput,
    /// Model Exchange: whether the instance serves it, and its discrete modes.
    me: me::MeModes,
    /// `solver.maxSubstepsPerCall`: the bound on the work of one `fmi3DoStep`/`fmi2DoStep`.
    max_substeps_per_call: i32,
    /// At A, B: the contact force is in an episode above the transition force f_t of eq. (3),
    /// where `docs/rotor.md` continues the law linearly (warned of once per episode).
    beyond_law: [bool; 2],
    /// At A, B: the contact arc of eq. (4) is in an episode of 1 rad or more (`contactArc`).
    wide_arc: [bool; 2],
    /// At A, B: the contact is in an episode past its elastic limit (`elasticLimit`).
    beyond_elastic: [bool; 2],
    /// The engine is `RotorAmb::new(engine.params())` untouched (built in Initialization Mode
    /// and not stepped since), so ExitInitializationMode need not build it again (~1.3 ms).
    /// Not serialised: a restored state rebuilds.
    #[serde(skip)]
    fresh: bool,
}

impl Clone for Rotor {
    fn clone(&self) -> Self {
        Rotor {
            params: self.params.clone(),
            input: self.input,
            engine: self.engine.clone(),
            output: self.output,
            me: self.me,
            max_substeps_per_call: self.max_substeps_per_call,
            beyond_law: self.beyond_law,
            wide_arc: self.wide_arc,
            beyond_elastic: self.beyond_elastic,
            fresh: self.fresh,
        }
    }

    /// Field by field, so that the engine reuses its buffers (a saved FMU state per step).
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        self.input = src.input;
        self.engine.clone_from(&src.engine);
        self.output = src.output;
        self.me = src.me;
        self.max_substeps_per_call = src.max_substeps_per_call;
        self.beyond_law = src.beyond_law;
        self.wide_arc = src.wide_arc;
        self.beyond_elastic = src.beyond_elastic;
        self.fresh = src.fresh;
    }
}

impl Default for Rotor {
    fn default() -> Self {
        let params = RotorParams::default();
        let engine = RotorAmb::with_default_params()
            .expect("the default parameters are valid (tested in aab-rotor)");
        let output = engine.output();
        Rotor {
            params,
            input: RotorInput::default(),
            engine,
            output,
            me: me::MeModes::Off,
            max_substeps_per_call: MAX_SUBSTEPS_PER_CALL,
            beyond_law: [false; 2],
            wide_arc: [false; 2],
            beyond_elastic: [false; 2],
            fresh: true,
        }
    }
}

/// Default of `solver.maxSubstepsPerCall`, the internal substeps one call may take (every
/// substep counts: a base substep of `solver.maxStep`, and the refinements at a contact onset
/// and in contact). Measured on the 2-core development machine: about 2 µs of wall time per
/// substep at rest and 5 µs in contact, so a call takes at most about 0.5 s; at rest with the
/// default `solver.maxStep` the bound covers 1 s of simulated time, in contact about 0.1 s.
pub const MAX_SUBSTEPS_PER_CALL: i32 = 100_000;
/// Bounds of `solver.maxSubstepsPerCall`: from what a step of the default experiment needs in
/// contact (10 µs of 1 µs substeps, with room for the onset refinement) to about an hour of
/// wall time per call.
pub const MAX_SUBSTEPS_PER_CALL_RANGE: (i32, i32) = (100, 1_000_000_000);

impl Rotor {
    pub fn params(&self) -> &RotorParams {
        &self.params
    }
    pub fn engine(&self) -> &RotorAmb {
        &self.engine
    }

    /// The largest normal force at A, B over the last step relative to the transition force
    /// f_t of eq. (3) (`auxBearing*.contactLawRange`): above 1 the force is beyond the range of
    /// the contact law, which is continued linearly there (`docs/rotor.md`).
    pub fn contact_law_range(&self, b: usize) -> f64 {
        self.output.peak_normal_force[b] / self.engine.model().law.hertz.ft
    }

    /// The angle [rad] the contact arc of eq. (4) subtends at the collar's axis, l/R, at the
    /// largest normal force at A, B over the last step (`auxBearing*.contactArc`): at 1 rad
    /// (a sixth of the circumference) and beyond, comparable to the collar's circumference
    /// and past Hertz's small-contact theory ([`ContactValidity::arc`]).
    pub fn contact_arc(&self, b: usize) -> f64 {
        ContactValidity::new(self.engine.params()).arc(self.output.peak_normal_force[b])
    }

    /// The Hertz peak pressure at the largest normal force at A, B over the last step over
    /// the pressure at the onset of yield, 1.79 `contact.yieldStrength`
    /// (`auxBearing*.elasticLimit`): at 1 and beyond the penetration is past what an elastic
    /// contact allows ([`ContactValidity::elastic_limit`]).
    pub fn elastic_limit(&self, b: usize) -> f64 {
        ContactValidity::new(self.engine.params()).elastic_limit(self.output.peak_normal_force[b])
    }

    /// Check a restored (deserialised) FMU state for what no sequence of FMI calls produces:
    /// non-finite inputs, parameters outside their bounds (Set refuses both), an engine state
    /// that fails [`RotorAmb::validate_state`], and outputs that are not the engine's (they are
    /// kept, not computed, at a Get).
    pub fn validate_state(&self) -> Result<(), ModelError> {
        let refuse = |what: String| Err(ModelError::Fatal(format!("FMU state refused: {what}")));
        for a in &self.input.aux {
            if let Some(v) = a
                .displacement
                .iter()
                .chain(&a.velocity)
                .chain(&a.prediction.displacement)
                .chain(&a.prediction.velocity)
                .chain(&a.prediction.compliance)
                .chain(&a.prediction.velocity_compliance)
                .chain(std::iter::once(&a.prediction.horizon))
                .find(|v| !v.is_finite())
            {
                return refuse(format!("input {v} is not finite"));
            }
        }
        bounded::check(self.max_substeps_per_call, MAX_SUBSTEPS_PER_CALL_RANGE)?;
        self.params
            .check_bounds()
            .or_else(|e| refuse(e.to_string()))?;
        self.engine
            .validate_state()
            .or_else(|e| refuse(e.to_string()))?;
        if self.output != self.engine.output() {
            return refuse("the outputs are not those of the engine's state".into());
        }
        if let me::MeModes::Switched(modes) = self.me {
            if modes.amb_on != self.output.amb_active {
                return refuse("the AMB mode is not the engine's".into());
            }
        }
        Ok(())
    }
}

fn model_error(e: RotorError) -> ModelError {
    match e {
        RotorError::InvalidParameter {
            name,
            value,
            reason,
        } => ModelError::InvalidParameter {
            name: name.to_owned(),
            value: value.to_string(),
            reason,
        },
        RotorError::NonFinite { .. } | RotorError::ContactSolve { .. } => {
            ModelError::Discard(e.to_string())
        }
        RotorError::WorkBound { .. } => bounded::refusal(e),
        other => ModelError::Fatal(other.to_string()),
    }
}

/// Outputs in Initialization Mode follow the parameters set so far (as the bearing FMU's): the
/// engine is rebuilt when they differ from its own. A combination the engine refuses keeps the
/// last engine; ExitInitializationMode then reports the refusal.
fn rebuild(m: &mut Rotor) {
    if m.fresh && m.engine.params() == &m.params {
        return;
    }
    if let Ok(e) = m.engine.with_params(&m.params) {
        m.output = e.output();
        m.engine = e;
        m.fresh = true;
    }
}

impl Model for Rotor {
    /// `RotorAmb::step` advances a scratch copy and restores its scalars on failure; the
    /// outputs are only taken after a success (test `a_failed_step_leaves_the_model_as_it_was`).
    const STEP_IS_ATOMIC: bool = true;
    /// Outputs are read from the state at the communication point (`engine.output()`).
    const DIRECT_FEEDTHROUGH: bool = false;
    /// Under Model Exchange the contact quantities of an auxiliary bearing follow its
    /// displacement and velocity inputs at once (`me.rs`).
    fn output_dependencies(output_vr: u32) -> &'static [u32] {
        const A_INPUTS: [u32; 4] = [1, 2, 3, 4];
        const B_INPUTS: [u32; 4] = [5, 6, 7, 8];
        // The peak contact force and the validity flags of the peak normal force too: under
        // Model Exchange the peaks are the present forces (`RotorAmb::set_ode_state`).
        match output_vr {
            9 | 10 | 29 | 31 | 33 | 35 | 37 | 92 | 150 | 152 | 154 => &A_INPUTS,
            11 | 12 | 30 | 32 | 34 | 36 | 38 | 93 | 151 | 153 | 155 => &B_INPUTS,
            _ => &[],
        }
    }
    /// Exact (`aab_rotor::ode_jacobian`), Model Exchange and Co-Simulation.
    const PROVIDES_DIRECTIONAL_DERIVATIVES: bool = true;
    fn directional_derivatives(
        &self,
        t: f64,
        seeds: &aab_fmi_export::Seeds,
        d_dx: &mut [f64],
        d_out: &mut [f64],
    ) -> Result<(), ModelError> {
        self.me_directional_derivatives(t, seeds, d_dx, d_out)
    }
    fn validate_state(&self) -> Result<(), ModelError> {
        Rotor::validate_state(self)
    }
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn variables() -> &'static [Variable<Self>] {
        static TABLE: OnceLock<Vec<Variable<Rotor>>> = OnceLock::new();
        TABLE.get_or_init(table)
    }

    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if !(self.fresh && self.engine.params() == &self.params) {
            self.engine = self.engine.with_params(&self.params).map_err(model_error)?;
            self.output = self.engine.output();
        }
        self.fresh = false;
        self.me = me::MeModes::Off;
        self.beyond_law = [false; 2];
        self.wide_arc = [false; 2];
        self.beyond_elastic = [false; 2];
        Ok(())
    }

    /// Once per episode at each auxiliary bearing: the contact force went above the transition
    /// force f_t of eq. (3) (the episode ends when a step's peak is back below it).
    fn take_warning(&mut self) -> Option<String> {
        let mut said = Vec::new();
        for (b, side) in SIDES.iter().enumerate() {
            let range = self.contact_law_range(b);
            let beyond = range > 1.0;
            if beyond && !self.beyond_law[b] {
                said.push(format!(
                    "auxiliary bearing {side}: peak contact force {:.4e} N, beyond the contact \
                     law's range (eq. (3) up to its transition force f_t = {:.4e} N, continued \
                     linearly above it; docs/rotor.md): {range:.3} f_t (output \
                     auxBearing{side}.contactLawRange)",
                    self.output.peak_normal_force[b],
                    self.engine.model().law.hertz.ft
                ));
            }
            self.beyond_law[b] = beyond;
            let arc = self.contact_arc(b);
            let wide = arc >= 1.0;
            if wide && !self.wide_arc[b] {
                said.push(format!(
                    "auxiliary bearing {side}: peak contact force {:.4e} N, contact arc of eq. \
                     (4) {:.4e} m, {arc:.3} rad of the collar's circumference (1 rad and more: \
                     comparable to it, past Hertz's small-contact theory; docs/rotor.md) \
                     (output auxBearing{side}.contactArc)",
                    self.output.peak_normal_force[b],
                    arc * self.engine.params().contact_rotor_radius
                ));
            }
            self.wide_arc[b] = wide;
            let limit = self.elastic_limit(b);
            let yielding = limit >= 1.0;
            if yielding && !self.beyond_elastic[b] {
                let v = ContactValidity::new(self.engine.params());
                let f = self.output.peak_normal_force[b];
                said.push(format!(
                    "auxiliary bearing {side}: peak contact force {f:.4e} N, Hertz peak \
                     pressure {:.4e} Pa, {limit:.3} times the onset of yield (1.79 \
                     contact.yieldStrength): penetrated beyond what an elastic contact allows \
                     (from {:.4e} N; docs/rotor.md) (output auxBearing{side}.elasticLimit)",
                    v.peak_pressure(f),
                    v.yield_force()
                ));
            }
            self.beyond_elastic[b] = yielding;
        }
        (!said.is_empty()).then(|| said.join("; "))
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
        let early_end = self
            .engine
            .step_bounded(&self.input, t, h, bound)
            .map_err(model_error)?;
        self.output = self.engine.output();
        Ok(bounded::step_end(early_end, || {
            format!(
                "the step of {h} s takes more than solver.maxSubstepsPerCall = {} internal \
                 substeps (of solver.maxStep = {} s at rest, solver.contactStep = {} s in \
                 contact), the bound of one call; raise it for longer calls",
                self.max_substeps_per_call,
                self.params.solver_max_step,
                self.params.solver_contact_step
            )
        }))
    }

    const MODEL_EXCHANGE: Option<MeCalls<Self>> = Some(MeCalls::of());
}

static INFO: ModelInfo = ModelInfo {
    model_name: "RotorAMB",
    model_identifier: "RotorAMB",
    description: "Flexible rotor (0.6 m, 30 mm, 6.5 kg) on two 8-pole active magnetic bearings \
                  with PID control, with Hertzian contact and dry friction at auxiliary \
                  bearings A and B",
    version: env!("CARGO_PKG_VERSION"),
    author: "aab developers",
    default_start: 0.0,
    default_stop: 0.05,
    default_step: 1e-5,
    // CVode at this relative tolerance (absolute: it times each state's nominal) reproduces the
    // Co-Simulation responses within 100 tolerances of their peaks (tests/fmu_*_me.rs).
    default_tolerance: Some(1e-6),
    fixed_internal_step_size: None,
    documentation_html: include_str!("../documentation.html"),
};

/// A parameter: value reference `$vr`, the field `$field` of `RotorParams`; FMU name,
/// description, unit and bounds from its declaration in `aab_rotor::PARAMETERS`.
macro_rules! param {
    ($vr:literal, $field:ident) => {
        aab_fmi_export::spec_parameter!($vr, aab_rotor::PARAMETERS, Rotor, params.$field)
    };
}

const SIDES: [&str; 2] = ["A", "B"];
const AXES: [&str; 2] = ["x", "y"];

/// The variable table. Each variable's value reference is written where it is declared (a
/// group of four: A x, A y, B x, B y from the one given; of two: A, B);
/// `value-references.csv` pins the released ones (tests/value_references.rs).
fn table() -> Vec<Variable<Rotor>> {
    let mut t: Vec<Variable<Rotor>> = Vec::new();
    // Inputs: the auxiliary bearings' motion, from the bearing FMUs.
    macro_rules! aux_inputs {
        ($vr:literal, $s:literal, $a:literal) => {
            t.push(Variable::input(
                $vr,
                leak(format!("auxBearing{}.displacement.{}", SIDES[$s], AXES[$a])),
                leak(format!(
                    "Displacement of auxiliary bearing {} along {}",
                    SIDES[$s], AXES[$a]
                )),
                "m",
                |m| m.input.aux[$s].displacement[$a],
                |m, v| {
                    m.input.aux[$s].displacement[$a] = v;
                    m.input_changed();
                },
            ));
            t.push(Variable::input(
                $vr + 1,
                leak(format!("auxBearing{}.velocity.{}", SIDES[$s], AXES[$a])),
                leak(format!(
                    "Velocity of auxiliary bearing {} along {}",
                    SIDES[$s], AXES[$a]
                )),
                "m/s",
                |m| m.input.aux[$s].velocity[$a],
                |m, v| {
                    m.input.aux[$s].velocity[$a] = v;
                    m.input_changed();
                },
            ));
        };
    }
    aux_inputs!(1, 0, 0);
    aux_inputs!(3, 0, 1);
    aux_inputs!(5, 1, 0);
    aux_inputs!(7, 1, 1);

    // Outputs.
    macro_rules! vec_out {
        ($vr:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            vec_out!(@one $vr, 0, 0, $fmt, $desc, $unit, $field);
            vec_out!(@one $vr + 1, 0, 1, $fmt, $desc, $unit, $field);
            vec_out!(@one $vr + 2, 1, 0, $fmt, $desc, $unit, $field);
            vec_out!(@one $vr + 3, 1, 1, $fmt, $desc, $unit, $field);
        };
        (@one $vr:expr, $s:literal, $a:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            t.push(Variable::output(
                $vr,
                leak(format!($fmt, SIDES[$s], AXES[$a])),
                leak(format!($desc, SIDES[$s], AXES[$a])),
                $unit,
                |m| m.output.$field[$s][$a],
            ));
        };
    }
    macro_rules! side_out {
        ($vr:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            side_out!(@one $vr, 0, $fmt, $desc, $unit, $field);
            side_out!(@one $vr + 1, 1, $fmt, $desc, $unit, $field);
        };
        (@one $vr:expr, $s:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            t.push(Variable::output(
                $vr,
                leak(format!($fmt, SIDES[$s])),
                leak(format!($desc, SIDES[$s])),
                $unit,
                |m| m.output.$field[$s],
            ));
        };
    }
    vec_out!(
        9,
        "auxBearing{}.contactForce.{}",
        "Force the rotor exerts on auxiliary bearing {} along {} (zero out of contact)",
        "N",
        contact_force
    );
    vec_out!(
        13,
        "rotor{}.{}",
        "Rotor displacement at the node of auxiliary bearing {}, {}",
        "m",
        rotor_displacement
    );
    vec_out!(
        17,
        "rotor{}.velocity.{}",
        "Rotor velocity at the node of auxiliary bearing {}, {}",
        "m/s",
        rotor_velocity
    );
    vec_out!(
        21,
        "amb{}.force.{}",
        "Force of AMB {} on the rotor along {} (zero after amb.failureTime)",
        "N",
        amb_force
    );
    vec_out!(
        25,
        "amb{}.displacement.{}",
        "Rotor displacement at AMB {}, {}",
        "m",
        amb_displacement
    );
    side_out!(
        29,
        "auxBearing{}.normalForce",
        "Normal contact force magnitude f_c at auxiliary bearing {}, eq. (3)-(4)",
        "N",
        normal_force
    );
    side_out!(
        31,
        "auxBearing{}.frictionForce",
        "Friction force on the rotor along z x n at auxiliary bearing {} (signed)",
        "N",
        friction_force
    );
    side_out!(
        33,
        "auxBearing{}.penetration",
        "Penetration beyond the clearance at auxiliary bearing {} (zero out of contact)",
        "m",
        penetration
    );
    side_out!(
        35,
        "auxBearing{}.eccentricity",
        "Radial excursion of the rotor relative to auxiliary bearing {}",
        "m",
        eccentricity
    );
    side_out!(
        37,
        "auxBearing{}.dragTorque",
        "Friction drag torque on the spin at auxiliary bearing {}",
        "N.m",
        drag_torque
    );
    t.push(Variable::output(
        39,
        "midspan.x",
        "Rotor displacement at mid-span, x",
        "m",
        |m| m.output.midspan_displacement[0],
    ));
    t.push(Variable::output(
        40,
        "midspan.y",
        "Rotor displacement at mid-span, y (up)",
        "m",
        |m| m.output.midspan_displacement[1],
    ));
    t.push(Variable::output(
        41,
        "spinSpeed",
        "Spin speed of the rotor (slowed by contact friction)",
        "rad/s",
        |m| m.output.spin_speed,
    ));

    // Parameters.
    t.extend([
        param!(42, speed),
        param!(43, clearance),
        param!(44, friction),
        param!(45, amb_failure_time),
        param!(46, shock_acceleration),
        param!(47, shock_start),
        param!(48, shock_duration),
        param!(49, unbalance),
        param!(50, amb_kp),
        param!(51, amb_ki),
        param!(52, amb_kd),
        param!(53, amb_negative_stiffness),
        param!(54, amb_force_capacity),
        param!(55, amb_rolloff),
        param!(56, amb_clearance),
        param!(57, contact_youngs_modulus),
        param!(58, contact_poisson_ratio),
        param!(59, contact_length),
        param!(60, contact_rotor_radius),
        param!(61, contact_friction_velocity),
        param!(62, contact_damping),
        param!(63, rotor_youngs_modulus),
        param!(64, rotor_poisson_ratio),
        param!(65, rotor_density),
        param!(66, rotor_damping_ratio),
        param!(67, gravity),
        param!(68, solver_max_step),
        param!(69, solver_contact_step),
    ]);

    // Outputs added after the parameters (value references are never reused).
    vec_out!(
        70,
        "auxBearing{}.meanContactForce.{}",
        "Force the rotor exerts on auxiliary bearing {} along {}, mean over the last \
         communication step (impulse / step): the input a bearing holds over the next step",
        "N",
        mean_contact_force
    );
    // Inputs: the bearings' step predictions (their `stepPrediction.*` outputs), used in the
    // contact solve when their horizon is the communication step.
    macro_rules! prediction_inputs {
        ($vr:literal, $s:literal) => {
            t.push(Variable::input(
                $vr,
                leak(format!("auxBearing{}.stepPrediction.horizon", SIDES[$s])),
                leak(format!(
                    "Step of the prediction of auxiliary bearing {} (0: none; used only when \
                     it is the communication step)",
                    SIDES[$s]
                )),
                "s",
                |m| m.input.aux[$s].prediction.horizon,
                |m, v| m.input.aux[$s].prediction.horizon = v,
            ));
            prediction_inputs!(@axis $vr + 1, $s, 0);
            prediction_inputs!(@axis $vr + 5, $s, 1);
        };
        (@axis $vr:expr, $s:literal, $a:literal) => {
            prediction_inputs!(@one $vr, $s, $a, "displacement", "Displacement at the end of the step with no contact force", "m", displacement);
            prediction_inputs!(@one $vr + 1, $s, $a, "velocity", "Velocity at the end of the step with no contact force", "m/s", velocity);
            prediction_inputs!(@one $vr + 2, $s, $a, "compliance", "Displacement at the end of the step per unit contact force held over it", "m/N", compliance);
            prediction_inputs!(@one $vr + 3, $s, $a, "velocityCompliance", "Velocity at the end of the step per unit contact force held over it", "s/kg", velocity_compliance);
        };
        (@one $vr:expr, $s:literal, $a:literal, $what:literal, $desc:literal, $unit:literal, $field:ident) => {
            t.push(Variable::input(
                $vr,
                leak(format!("auxBearing{}.stepPrediction.{}.{}", SIDES[$s], $what, AXES[$a])),
                leak(format!("{} (auxiliary bearing {}), {}", $desc, SIDES[$s], AXES[$a])),
                $unit,
                |m| m.input.aux[$s].prediction.$field[$a],
                |m, v| m.input.aux[$s].prediction.$field[$a] = v,
            ));
        };
    }
    prediction_inputs!(74, 0);
    prediction_inputs!(83, 1);

    side_out!(
        92,
        "auxBearing{}.peakContactForce",
        "Largest magnitude of the force the rotor exerts on auxiliary bearing {} within the last \
         communication step, over its internal substeps (an impact shorter than the step is \
         not missed)",
        "N",
        peak_contact_force
    );

    // The bound on the work of one call (issue 27's range: 94-99, 150-159).
    t.push(bounded::parameter(
        94,
        "Most internal substeps one fmi3DoStep/fmi2DoStep takes (about 0.5 s of wall time at \
         the default; at rest 1 s of simulated time at the default solver.maxStep, in contact \
         about 0.1 s): a longer step returns early (FMI 3.0 with earlyReturnAllowed) or ends \
         with fmi2Discard at fmi2LastSuccessfulTime (FMI 2.0), or else is refused with \
         fmi3Discard",
        MAX_SUBSTEPS_PER_CALL_RANGE,
        |m| m.max_substeps_per_call,
        |m, v| m.max_substeps_per_call = v,
    ));

    // The yield strength of the contact's elastic limit (`auxBearing*.elasticLimit`).
    t.push(param!(95, contact_yield_strength));

    // Validity flags (issue 27's range): the contact force against the range of eq. (3).
    for (k, side) in SIDES.iter().enumerate() {
        let get: fn(&Rotor) -> f64 = if k == 0 {
            |m| m.contact_law_range(0)
        } else {
            |m| m.contact_law_range(1)
        };
        t.push(Variable::output(
            150 + k as u32,
            leak(format!("auxBearing{side}.contactLawRange")),
            leak(format!(
                "Largest normal contact force at auxiliary bearing {side} over the last \
                 communication step relative to the transition force f_t of eq. (3): above 1 \
                 the force is beyond the contact law's range (continued linearly there; warned \
                 of once per episode)"
            )),
            "1",
            get,
        ));
    }
    // The contact arc of eq. (4) and the elastic limit of the contact.
    let arc: [fn(&Rotor) -> f64; 2] = [|m| m.contact_arc(0), |m| m.contact_arc(1)];
    let elastic: [fn(&Rotor) -> f64; 2] = [|m| m.elastic_limit(0), |m| m.elastic_limit(1)];
    for (k, side) in SIDES.iter().enumerate() {
        t.push(Variable::output(
            152 + k as u32,
            leak(format!("auxBearing{side}.contactArc")),
            leak(format!(
                "Angle the contact arc of eq. (4) subtends at the collar's axis (l/R) at the \
                 largest normal force at auxiliary bearing {side} over the last communication \
                 step: at 1 rad (a sixth of the circumference) and beyond the arc is comparable \
                 to the collar's circumference, past Hertz's small-contact theory (warned of \
                 once per episode)"
            )),
            "rad",
            arc[k],
        ));
    }
    for (k, side) in SIDES.iter().enumerate() {
        t.push(Variable::output(
            154 + k as u32,
            leak(format!("auxBearing{side}.elasticLimit")),
            leak(format!(
                "Hertz peak contact pressure 4f/(pi l L) at the largest normal force at \
                 auxiliary bearing {side} over the last communication step, over the pressure \
                 of the onset of yield, 1.79 contact.yieldStrength (von Mises, line contact): \
                 at 1 and beyond the penetration is past what an elastic contact allows \
                 (warned of once per episode)"
            )),
            "1",
            elastic[k],
        ));
    }
    t
}

aab_fmi_export::export_fmu!(Rotor);

/// The checked-in `modelDescription/RotorAMB.xml` is what this table generates: the published
/// description cannot drift from the code. Regenerate with
/// `cargo run -p aab-fmu-pack --bin rotor-amb-pack -- --model-description modelDescription/RotorAMB.xml`.
#[cfg(test)]
mod model_description_tests {
    #[test]
    fn checked_in_model_description_matches_the_table() {
        aab_fmi_export::check_table(<super::Rotor as aab_fmi_export::Model>::variables()).unwrap();
        let on_disk = include_str!("../../../modelDescription/RotorAMB.xml");
        assert!(
            on_disk == aab_fmi_export::xml::model_description::<super::Rotor>(),
            "modelDescription/RotorAMB.xml differs from the variable table; regenerate it with \
             `cargo run -p aab-fmu-pack --bin rotor-amb-pack -- --model-description modelDescription/RotorAMB.xml`"
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Outputs in Initialization Mode follow the parameters however they were set (before
    /// EnterInitializationMode or in it), although the setters only write the field and the
    /// engine is built once per batch (`parameters_changed`) and not again at
    /// ExitInitializationMode: every Get and the first step equal those of an engine built
    /// from scratch for the same parameters.
    #[test]
    fn initialization_outputs_follow_parameters_set_in_either_mode() {
        use aab_fmi_export::{instantiation_token, Instance};
        const SPEED: u32 = 42;
        const SPIN_SPEED: u32 = 41;
        const ROTOR_A_Y: u32 = 14;
        let scratch = |speed: f64| {
            RotorAmb::new(&RotorParams {
                speed,
                ..RotorParams::default()
            })
            .unwrap()
        };
        let Ok(mut inst) =
            Instance::<Rotor>::new("r", &instantiation_token::<Rotor>(), false, None)
        else {
            panic!("instantiation refused");
        };
        inst.set_float64(&[SPEED], &[600.0]).unwrap();
        inst.enter_initialization_mode(None, 0.0, None).unwrap();
        let mut got = [0.0; 2];
        inst.get_float64(&[SPIN_SPEED, ROTOR_A_Y], &mut got)
            .unwrap();
        let want = scratch(600.0).output();
        assert_eq!(got, [want.spin_speed, want.rotor_displacement[0][1]]);
        inst.set_float64(&[SPEED], &[700.0]).unwrap();
        inst.get_float64(&[SPIN_SPEED, ROTOR_A_Y], &mut got)
            .unwrap();
        let want = scratch(700.0).output();
        assert_eq!(got, [want.spin_speed, want.rotor_displacement[0][1]]);
        // Not vacuous: the speed shows in the outputs read.
        assert_ne!(want.spin_speed, scratch(600.0).output().spin_speed);
        inst.exit_initialization_mode().unwrap();
        let mut e = scratch(700.0);
        e.step(&RotorInput::default(), 0.0, 1e-5).unwrap();
        inst.do_step(0.0, 1e-5).unwrap();
        inst.get_float64(&[ROTOR_A_Y], &mut got[..1]).unwrap();
        assert_eq!(got[0], e.output().rotor_displacement[0][1]);
    }

    /// `clone_from` (the in-place FMU state save) into a model with another history gives
    /// the same future as a fresh clone, in contact too.
    #[test]
    fn clone_from_a_used_model_continues_like_the_source() {
        let mut a = Rotor::default();
        a.params.amb_failure_time = 0.0;
        a.exit_initialization().unwrap();
        let mut b = Rotor::default();
        b.exit_initialization().unwrap();
        let (mut ta, mut tb) = (0.0, 0.0);
        // Dropped without AMBs, `a` reaches the clearance within 8 ms.
        while a.engine.output().normal_force.iter().all(|f| *f == 0.0) {
            a.do_step(ta, 1e-6).unwrap();
            ta += 1e-6;
            assert!(ta < 0.05, "the dropped rotor never touched");
        }
        for _ in 0..30 {
            b.do_step(tb, 2e-6).unwrap();
            tb += 2e-6;
        }
        b.clone_from(&a);
        let mut c = a.clone();
        for _ in 0..200 {
            b.do_step(ta, 1e-6).unwrap();
            c.do_step(ta, 1e-6).unwrap();
            ta += 1e-6;
        }
        assert_eq!(
            postcard::to_allocvec(&b).unwrap(),
            postcard::to_allocvec(&c).unwrap()
        );
        assert_eq!(b.output, c.output);
    }

    /// Pins `STEP_IS_ATOMIC`: the export layer makes no copy of the model before a step, so
    /// a failing step must leave the model exactly as it was (byte-identical serialised state).
    #[test]
    fn a_failed_step_leaves_the_model_as_it_was() {
        let mut m = Rotor::default();
        m.exit_initialization().unwrap();
        let mut t = 0.0;
        for _ in 0..50 {
            m.do_step(t, 1e-6).unwrap();
            t += 1e-6;
        }
        // A bearing displaced by 1e150 m: the contact force overflows and the solve fails.
        m.input.aux[0].displacement = [1e150, 0.0];
        let before = postcard::to_allocvec(&m).unwrap();
        assert!(m.do_step(t, 1e-6).is_err(), "the step should fail");
        assert_eq!(postcard::to_allocvec(&m).unwrap(), before);
    }

    /// Issue 27: a contact force above the transition force f_t of eq. (3) is said once per
    /// episode and per bearing (a Warning with the value), and shows in the output
    /// `auxBearing*.contactLawRange` (peak / f_t); an episode ends with a step back below f_t.
    #[test]
    fn a_force_beyond_the_contact_law_is_warned_of_once_per_episode() {
        let mut m = Rotor::default();
        m.exit_initialization().unwrap();
        let ft = m.engine.model().law.hertz.ft;
        let range = |m: &Rotor, vr: u32| {
            let v = Rotor::variables().iter().find(|v| v.vr == vr).unwrap();
            let aab_fmi_export::Kind::Float64 { get, .. } = &v.kind else {
                panic!("not a Float64");
            };
            get(m)
        };
        assert_eq!(m.take_warning(), None);
        assert_eq!(range(&m, 150), 0.0);
        let peaks = |m: &mut Rotor, a: f64, b: f64| {
            m.output.peak_normal_force = [a, b];
            m.take_warning()
        };
        let w = peaks(&mut m, 1.9 * ft, 0.25 * ft).expect("a warning");
        assert!(
            w.contains("auxiliary bearing A") && !w.contains("bearing B"),
            "{w}"
        );
        assert!(
            w.contains("beyond the contact law's range") && w.contains("1.900 f_t"),
            "{w}"
        );
        assert_eq!(range(&m, 150), 1.9);
        assert_eq!(range(&m, 151), 0.25);
        // The same episode: said once.
        assert_eq!(peaks(&mut m, 2.5 * ft, 0.25 * ft), None);
        // B enters its own episode; A's ends and a new one is said again.
        let w = peaks(&mut m, 0.9 * ft, 1.2 * ft).expect("B's warning");
        assert!(
            w.contains("auxiliary bearing B") && !w.contains("bearing A"),
            "{w}"
        );
        let w = peaks(&mut m, 1.1 * ft, 1.3 * ft).expect("A's second episode");
        assert!(
            w.contains("auxiliary bearing A") && !w.contains("bearing B"),
            "{w}"
        );
    }

    /// Issue 27: the contact arc of eq. (4) reaching 1 rad, and the Hertz peak pressure
    /// reaching the onset of yield, are each said once per episode and per bearing, and show
    /// in `auxBearing*.contactArc` (l/R) and `auxBearing*.elasticLimit` (p_0 / 1.79 σ_y). The
    /// arc reaches 1 rad at (1/1.49)² = 0.45 f_t, below the law's own range; the defaults'
    /// contact yields at 2.9 f_t (`aab_rotor::validity`). A quarter of f_t says nothing.
    #[test]
    fn a_wide_arc_and_a_yielding_contact_are_warned_of_once_per_episode() {
        let mut m = Rotor::default();
        m.exit_initialization().unwrap();
        let ft = m.engine.model().law.hertz.ft;
        let v = ContactValidity::new(m.engine.params());
        let out = |m: &Rotor, vr: u32| {
            let var = Rotor::variables().iter().find(|v| v.vr == vr).unwrap();
            let aab_fmi_export::Kind::Float64 { get, .. } = &var.kind else {
                panic!("not a Float64");
            };
            get(m)
        };
        let peaks = |m: &mut Rotor, a: f64, b: f64| {
            m.output.peak_normal_force = [a, b];
            m.take_warning()
        };
        assert_eq!(peaks(&mut m, 0.25 * ft, 0.25 * ft), None);
        assert!(out(&m, 152) < 1.0 && out(&m, 155) < 1.0);
        // An arc of 1.2 rad at A, below f_t: the arc alone.
        let wide = ft * (1.2 / v.arc(ft)).powi(2);
        let w = peaks(&mut m, wide, 0.25 * ft).expect("the arc's warning");
        assert!(w.contains("auxBearingA.contactArc"), "{w}");
        assert!(
            !w.contains("contactLawRange") && !w.contains("elasticLimit"),
            "{w}"
        );
        assert!(!w.contains("bearing B"), "{w}");
        // Round-off of a square root of the force set for 1.2 rad.
        assert!((out(&m, 152) - 1.2).abs() < 1e-12, "{}", out(&m, 152));
        assert_eq!(out(&m, 153), v.arc(0.25 * ft));
        assert_eq!(peaks(&mut m, 1.1 * wide, 0.25 * ft), None);
        // Past the yield force at A: the elastic limit (and the law's range), the arc's
        // episode going on.
        let fy = v.yield_force();
        let w = peaks(&mut m, 1.05 * fy, 0.25 * ft).expect("the yield's warning");
        assert!(w.contains("auxBearingA.elasticLimit"), "{w}");
        assert!(w.contains("auxBearingA.contactLawRange"), "{w}");
        assert!(!w.contains("contactArc"), "{w}");
        assert_eq!(out(&m, 154), v.elastic_limit(1.05 * fy));
        assert!(out(&m, 154) > 1.0);
        assert_eq!(peaks(&mut m, 1.2 * fy, 0.25 * ft), None);
        // Out of contact the episodes end; all three come back at B.
        assert_eq!(peaks(&mut m, 0.0, 0.0), None);
        assert_eq!((out(&m, 152), out(&m, 154)), (0.0, 0.0));
        let w = peaks(&mut m, 0.0, 1.05 * fy).expect("B's warnings");
        for flag in ["contactArc", "elasticLimit", "contactLawRange"] {
            assert!(w.contains(&format!("auxBearingB.{flag}")), "{w}");
        }
        assert!(!w.contains("auxBearingA"), "{w}");
    }

    /// Every declared parameter is an FMU parameter once, under its declared FMU name, and
    /// each accessor reaches its own field; the one other parameter is the FMU's bound on the
    /// work of one call.
    #[test]
    fn every_physics_parameter_is_an_fmu_parameter_once() {
        let vars = <Rotor as Model>::variables();
        let params: Vec<_> = vars
            .iter()
            .filter(|v| v.causality == aab_fmi_export::Causality::Parameter)
            .filter(|v| v.name != "solver.maxSubstepsPerCall")
            .collect();
        assert_eq!(params.len(), aab_rotor::PARAMETERS.len());
        for spec in aab_rotor::PARAMETERS {
            let found: Vec<_> = vars.iter().filter(|v| v.name == spec.name).collect();
            assert_eq!(found.len(), 1, "{}", spec.name);
            let aab_fmi_export::Kind::Float64 { get, set, .. } = &found[0].kind else {
                panic!("{} is not a Float64", spec.name);
            };
            let set = set.expect("a parameter can be set");
            let mut m = Rotor::default();
            let v = 0.5 * (spec.default + spec.max);
            set(&mut m, v);
            assert_eq!(get(&m), v, "{}", spec.name);
            assert_eq!(m.params.get(spec.name), Some(v), "{}", spec.name);
            let changed = aab_rotor::PARAMETERS
                .iter()
                .filter(|o| m.params.get(o.name) != Some(o.default))
                .count();
            assert_eq!(changed, 1, "{} changed {changed} parameters", spec.name);
        }
    }

    /// A valid state passes, after steps and a serialise/restore; corrupted inputs, parameters
    /// and kept outputs are refused by the model, the engine's own fields by the engine
    /// (tested in aab-rotor, where they are reachable).
    #[test]
    fn validate_state_passes_a_run_and_refuses_corruption() {
        let mut m = Rotor::default();
        m.validate_state().unwrap();
        m.params.amb_failure_time = 1e-4;
        m.exit_initialization().unwrap();
        let mut t = 0.0;
        for _ in 0..300 {
            m.do_step(t, 1e-5).unwrap();
            t += 1e-5;
        }
        m.validate_state().unwrap();
        let back: Rotor = postcard::from_bytes(&postcard::to_allocvec(&m).unwrap()).unwrap();
        back.validate_state().unwrap();

        let mut bad = m.clone();
        bad.input.aux[1].velocity[0] = f64::INFINITY;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("input"), "{e}");

        let mut bad = m.clone();
        bad.params.clearance = -1.0;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("clearance"), "{e}");

        let mut bad = m.clone();
        bad.output.spin_speed += 1.0;
        let e = bad.validate_state().unwrap_err().to_string();
        assert!(e.contains("outputs"), "{e}");
    }
}
