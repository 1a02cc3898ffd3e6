//! ActiveAuxiliaryBearing.fmu: the variable table and the model of one active auxiliary
//! bearing (physics in `aab-bearing`, FMI glue in `aab-fmi-export`). Nothing else lives here.

use std::sync::OnceLock;

use aab_bearing::{ActiveAuxiliaryBearing, BearingError, BearingInput, BearingParams, Controller};
use aab_fmi_export::{Causality, Kind, Model, ModelError, ModelInfo, Variability, Variable};
use serde::{Deserialize, Serialize};

/// The FMU's whole state: parameters, the inputs last set, and the stepping engine.
#[derive(Serialize, Deserialize)]
pub struct Bearing {
    params: BearingParams,
    input: BearingInput,
    engine: ActiveAuxiliaryBearing,
    /// A line's absolute pressure has been at or below zero (the vapour pressure, to the
    /// model's accuracy) in this run: the linear fluid model has no cavitation, so the first
    /// time is warned of. Wave ringing takes the pressure across zero many times an episode,
    /// so later times are not repeated.
    cavitating: bool,
}

impl Clone for Bearing {
    fn clone(&self) -> Self {
        Bearing {
            params: self.params.clone(),
            input: self.input,
            engine: self.engine.clone(),
            cavitating: self.cavitating,
        }
    }

    /// Field by field, so that the engine reuses its buffers (a saved FMU state per step).
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        self.input = src.input;
        self.engine.clone_from(&src.engine);
        self.cavitating = src.cavitating;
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
            engine,
            cavitating: false,
        }
    }
}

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
        for info in aab_bearing::PARAMETERS {
            let v = self.params.get(info.name).unwrap_or(f64::NAN);
            if !(v.is_finite() && (info.min..=info.max).contains(&v)) {
                return refuse(format!(
                    "parameter {} = {v} outside [{}, {}]",
                    fmu_name(info.name),
                    info.min,
                    info.max
                ));
            }
        }
        self.engine
            .validate_state()
            .or_else(|e| refuse(e.to_string()))
    }
}

fn model_error(e: BearingError) -> ModelError {
    match e {
        BearingError::InvalidParameter {
            name,
            value,
            reason,
        } => ModelError::InvalidParameter {
            name: fmu_name(name),
            value: value.to_string(),
            reason,
        },
        BearingError::NonFinite { .. } | BearingError::Numerical(_) => {
            ModelError::Discard(e.to_string())
        }
        other => ModelError::Fatal(other.to_string()),
    }
}

/// FMU names are structured and camelCase (`line.actuatorChamber.length`), like the rest of
/// the contract (`amb.failureTime`); the physics crate names its fields in snake_case.
pub fn fmu_name(physics_name: &str) -> String {
    let mut out = String::with_capacity(physics_name.len());
    let mut upper = false;
    for c in physics_name.chars() {
        if c == '_' {
            upper = true;
        } else if upper {
            out.extend(c.to_uppercase());
            upper = false;
        } else {
            out.push(c);
        }
    }
    out
}

impl Model for Bearing {
    /// `ActiveAuxiliaryBearing::step` restores its state on failure, and nothing else changes
    /// in a step (test `a_failed_step_leaves_the_model_as_it_was`).
    const STEP_IS_ATOMIC: bool = true;
    /// Outputs are read from the state at the communication point (`engine.output()`).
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
        self.engine = ActiveAuxiliaryBearing::new(&self.params).map_err(model_error)?;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        self.engine.step(&self.input, h).map_err(model_error)
    }

    fn take_warning(&mut self) -> Option<String> {
        if self.cavitating {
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

/// Rebuilds the engine after a parameter change before initialisation, so that outputs read
/// in Initialization Mode are those of the parameters set; a combination that is not valid
/// yet (half-way through setting related parameters) keeps the old engine until
/// `fmi3ExitInitializationMode` decides.
fn rebuild(m: &mut Bearing) {
    if let Ok(e) = ActiveAuxiliaryBearing::new(&m.params) {
        m.engine = e;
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
    fixed_internal_step_size: None,
    documentation_html: include_str!("../documentation.html"),
};

macro_rules! float_param {
    ($($path:ident).+) => {
        (
            |m: &Bearing| m.params.$($path).+,
            |m: &mut Bearing, v: f64| {
                m.params.$($path).+ = v;
                rebuild(m);
            },
        )
    };
}

type Getter = fn(&Bearing) -> f64;
type Setter = fn(&mut Bearing, f64);

/// Accessors of every real parameter, by its name in `aab_bearing::PARAMETERS` (which holds
/// the unit, description and bounds: one source for the FMU and the physics checks).
fn real_parameters() -> Vec<(&'static str, Getter, Setter)> {
    macro_rules! row {
        ($name:literal, $($path:ident).+) => {{
            let (g, s) = float_param!($($path).+);
            ($name, g as Getter, s as Setter)
        }};
    }
    vec![
        row!("seal.stiffness", seal.stiffness),
        row!("seal.damping", seal.damping),
        row!("seal.preload", seal.preload),
        row!("isolator.stiffness", isolator.stiffness),
        row!("isolator.damping", isolator.damping),
        row!("piezo.mass", piezo.mass),
        row!("piezo.stiffness", piezo.stiffness),
        row!("piezo.damping", piezo.damping),
        row!("piezo.transform_ratio", piezo.transform_ratio),
        row!("piezo.max_voltage", piezo.max_voltage),
        row!("piezo.hysteresis_width", piezo.hysteresis_width),
        row!("plug.mass", plug.mass),
        row!("plug.contact_stiffness", plug.contact_stiffness),
        row!("bearing.mass", bearing.mass),
        row!("line.actuator_chamber.length", line.actuator_chamber.length),
        row!(
            "line.actuator_chamber.diameter",
            line.actuator_chamber.diameter
        ),
        row!("line.bearing_chamber.length", line.bearing_chamber.length),
        row!(
            "line.bearing_chamber.diameter",
            line.bearing_chamber.diameter
        ),
        row!("line.internal.length", line.internal.length),
        row!("line.internal.inner_diameter", line.internal.inner_diameter),
        row!("line.internal.outer_diameter", line.internal.outer_diameter),
        row!("line.internal.poisson_ratio", line.internal.poisson_ratio),
        row!("line.internal.youngs_modulus", line.internal.youngs_modulus),
        row!("line.external.length", line.external.length),
        row!("line.external.inner_diameter", line.external.inner_diameter),
        row!("line.external.outer_diameter", line.external.outer_diameter),
        row!("line.external.poisson_ratio", line.external.poisson_ratio),
        row!("line.external.youngs_modulus", line.external.youngs_modulus),
        row!("fluid.bulk_modulus", fluid.bulk_modulus),
        row!("fluid.viscosity", fluid.viscosity),
        row!("fluid.density", fluid.density),
        row!("pid.kp", pid.kp),
        row!("pid.ki", pid.ki),
        row!("pid.kd", pid.kd),
        row!("pid.cutoff", pid.cutoff),
        row!("control.retuned.kp", control.retuned.kp),
        row!("control.retuned.ki", control.retuned.ki),
        row!("control.retuned.kd", control.retuned.kd),
        row!("control.retuned.cutoff", control.retuned.cutoff),
        row!("control.admittance.softening", control.admittance.softening),
        row!(
            "control.admittance.yield_gain",
            control.admittance.yield_gain
        ),
        row!("control.admittance.damping", control.admittance.damping),
        row!("control.admittance.cutoff", control.admittance.cutoff),
        row!("control.whirl.softening", control.whirl.softening),
        row!("control.whirl.yield_gain", control.whirl.yield_gain),
        row!("control.whirl.damping", control.whirl.damping),
        row!("control.whirl.cutoff", control.whirl.cutoff),
    ]
}

/// Items of the `controller` Enumeration, in the order of `Controller::ALL` (values 1..4).
static CONTROLLER_ITEMS: &[(i64, &str, &str)] = &[
    (
        1,
        "paperPid",
        "The paper's PID, eq. (18), gains pid.kp, pid.ki, pid.kd, pid.cutoff",
    ),
    (
        2,
        "retunedPid",
        "PID re-tuned on the identified plant (gain margin >= 6 dB, phase margin >= 45 deg on +-30 % plants), gains control.retuned.*",
    ),
    (
        3,
        "admittance",
        "Contact-force reducing law: the bearing yields under the contact force within the voltage limits and recentres, control.admittance.*",
    ),
    (
        4,
        "whirlBreaking",
        "Whirl-breaking law: contact-force yield plus active damping of the bearing motion, control.whirl.*",
    ),
];

const AXES: [&str; 2] = ["x", "y"];
const ACTUATORS: [&str; 4] = ["xNeg", "xPos", "yNeg", "yPos"];

fn leak(s: String) -> &'static str {
    // Built once per process for the static table (OnceLock), never per instance.
    Box::leak(s.into_boxed_str())
}

/// The variable table, value references assigned in order from 1.
fn table() -> Vec<Variable<Bearing>> {
    let mut t: Vec<Variable<Bearing>> = Vec::new();
    let mut vr = 0u32;
    let mut next = || {
        vr += 1;
        vr
    };

    // Inputs.
    macro_rules! axis_input {
        ($i:expr, $name:literal, $desc:literal) => {
            t.push(Variable::input(
                next(),
                $name,
                $desc,
                "N",
                |m| m.input.contact_force[$i],
                |m, v| m.input.contact_force[$i] = v,
            ));
        };
    }
    axis_input!(
        0,
        "contactForce.x",
        "Force the rotor exerts on the auxiliary bearing, x"
    );
    axis_input!(
        1,
        "contactForce.y",
        "Force the rotor exerts on the auxiliary bearing, y (up)"
    );
    macro_rules! disturbance {
        ($i:expr) => {
            t.push(Variable::input(
                next(),
                leak(format!("actuatorDisturbance.{}", ACTUATORS[$i])),
                leak(format!(
                    "External force on piezo stack {} (the paper's impulse at the actuator), positive into its line",
                    ACTUATORS[$i]
                )),
                "N",
                |m| m.input.actuator_disturbance[$i],
                |m, v| m.input.actuator_disturbance[$i] = v,
            ));
        };
    }
    disturbance!(0);
    disturbance!(1);
    disturbance!(2);
    disturbance!(3);

    // Outputs.
    macro_rules! out {
        ($name:expr, $desc:expr, $unit:literal, $get:expr) => {
            t.push(Variable::output(next(), $name, $desc, $unit, $get));
        };
    }
    out!(
        "displacement.x",
        "Auxiliary bearing displacement from its centred rest position, x",
        "m",
        |m| m.engine.output().displacement[0]
    );
    out!(
        "displacement.y",
        "Auxiliary bearing displacement from its centred rest position, y (up)",
        "m",
        |m| m.engine.output().displacement[1]
    );
    out!("velocity.x", "Auxiliary bearing velocity, x", "m/s", |m| m
        .engine
        .output()
        .velocity[0]);
    out!(
        "velocity.y",
        "Auxiliary bearing velocity, y (up)",
        "m/s",
        |m| m.engine.output().velocity[1]
    );
    macro_rules! actuator_out {
        ($i:expr) => {
            out!(
                leak(format!("actuator.{}.displacement", ACTUATORS[$i])),
                leak(format!(
                    "Piezo stack {} displacement x_a, positive into its hydraulic line",
                    ACTUATORS[$i]
                )),
                "m",
                |m| m.engine.output().actuator_displacement[$i]
            );
            out!(
                leak(format!("actuator.{}.voltage", ACTUATORS[$i])),
                leak(format!(
                    "Voltage v_in applied to piezo stack {}, within [0, v_max]",
                    ACTUATORS[$i]
                )),
                "V",
                |m| m.engine.output().voltage[$i]
            );
        };
    }
    actuator_out!(0);
    actuator_out!(1);
    actuator_out!(2);
    actuator_out!(3);
    out!(
        "controlForce.x",
        "Control signal u_c of the selected controller (eq. (18) for the PIDs), x",
        "N",
        |m| m.engine.output().control_force[0]
    );
    out!(
        "controlForce.y",
        "Control signal u_c of the selected controller (eq. (18) for the PIDs), y",
        "N",
        |m| m.engine.output().control_force[1]
    );
    let _ = AXES;

    // Parameters.
    t.push(Variable {
        vr: next(),
        name: "pid.enabled",
        description: "Controller on; off holds both voltages of each axis at v_max/2",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.params.pid.enabled,
            set: Some(|m, v| {
                m.params.pid.enabled = v;
                rebuild(m);
            }),
        },
    });
    t.push(Variable {
        vr: next(),
        name: "piezo.hysteresis",
        description: "Rate-independent hysteresis v_c(q) of eq. (6) on (off by default)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.params.piezo.hysteresis,
            set: Some(|m, v| {
                m.params.piezo.hysteresis = v;
                rebuild(m);
            }),
        },
    });
    t.push(Variable {
        vr: next(),
        name: "line.segments",
        description: "Lumped segments per pipe section of the time-domain line model (resolution)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Int32 {
            min: Some(aab_bearing::params::SEGMENTS_MIN as i32),
            max: Some(aab_bearing::params::SEGMENTS_MAX as i32),
            get: |m| m.params.line.segments as i32,
            set: Some(|m, v| {
                m.params.line.segments = v.max(0) as u32;
                rebuild(m);
            }),
        },
    });
    for (name, get, set) in real_parameters() {
        t.push(real_parameter(next(), name, get, set));
    }
    // Appended last so the value references of the earlier variables are unchanged.
    t.push(Variable {
        vr: next(),
        name: "controller",
        description: "Which controller acts when pid.enabled is true (docs/control.md)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Enumeration {
            type_name: "ControllerType",
            items: CONTROLLER_ITEMS,
            get: |m| m.params.controller.value(),
            set: Some(|m, v| {
                // The export layer admits only the listed item values.
                if let Some(c) = Controller::from_value(v) {
                    m.params.controller = c;
                    rebuild(m);
                }
            }),
        },
    });
    t.push(Variable {
        vr: next(),
        name: "line.cavitation",
        description: "Column separation at the vapour pressure (discrete vapour cavity model) on \
                      (on by default; off: the linear fluid model, warned of below 0 Pa)",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.params.line.cavitation,
            set: Some(|m, v| {
                m.params.line.cavitation = v;
                rebuild(m);
            }),
        },
    });
    let end_stop: [(&str, Getter, Setter); 2] = [
        {
            let (g, s) = float_param!(end_stop.travel);
            ("end_stop.travel", g, s)
        },
        {
            let (g, s) = float_param!(end_stop.stiffness);
            ("end_stop.stiffness", g, s)
        },
    ];
    for (name, get, set) in end_stop {
        t.push(real_parameter(next(), name, get, set));
    }
    t
}

/// The FMU variable of the real parameter `name`, described and bounded by
/// `aab_bearing::PARAMETERS`.
fn real_parameter(vr: u32, name: &'static str, get: Getter, set: Setter) -> Variable<Bearing> {
    let info = aab_bearing::PARAMETERS
        .iter()
        .find(|p| p.name == name)
        .unwrap_or_else(|| panic!("{name} is not in aab_bearing::PARAMETERS"));
    Variable::parameter(
        vr,
        leak(fmu_name(name)),
        info.description,
        info.unit,
        Some(info.min),
        Some(info.max),
        get,
        set,
    )
}

aab_fmi_export::export_fmu!(Bearing);

/// The checked-in `modelDescription/ActiveAuxiliaryBearing.xml` is what this table generates: the published
/// description cannot drift from the code. Regenerate with
/// `cargo run -p active-auxiliary-bearing-fmu --bin active-auxiliary-bearing-pack -- --model-description modelDescription/ActiveAuxiliaryBearing.xml`.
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
             `cargo run -p active-auxiliary-bearing-fmu --bin active-auxiliary-bearing-pack -- --model-description modelDescription/ActiveAuxiliaryBearing.xml`"
        );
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
                    if let Some(w) = m.take_warning() {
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
                assert_eq!(back.take_warning(), None);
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

    #[test]
    fn normal_operation_does_not_warn() {
        let mut m = Bearing::default();
        m.exit_initialization().unwrap();
        m.input.contact_force = [2000.0, -1000.0];
        for _ in 0..2000 {
            m.do_step(0.0, 1e-6).unwrap();
            assert_eq!(m.take_warning(), None);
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
