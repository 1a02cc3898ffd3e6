//! RotorAMB.fmu: the variable table and the model of the rotor on two active magnetic
//! bearings with auxiliary bearings A and B (physics in `aab-rotor`, FMI glue in
//! `aab-fmi-export`). Nothing else lives here.

use std::sync::OnceLock;

use aab_fmi_export::{Model, ModelError, ModelInfo, Variable};
use aab_rotor::{RotorAmb, RotorError, RotorInput, RotorOutput, RotorParams};
use serde::{Deserialize, Serialize};

/// The FMU's whole state: parameters, the inputs last set, and the stepping engine.
#[derive(Serialize, Deserialize)]
pub struct Rotor {
    params: RotorParams,
    input: RotorInput,
    engine: RotorAmb,
    /// Outputs at the current time, kept so that a Get reads a value, not a computation.
    output: RotorOutput,
}

impl Clone for Rotor {
    fn clone(&self) -> Self {
        Rotor {
            params: self.params.clone(),
            input: self.input,
            engine: self.engine.clone(),
            output: self.output,
        }
    }

    /// Field by field, so that the engine reuses its buffers (a saved FMU state per step).
    fn clone_from(&mut self, src: &Self) {
        self.params.clone_from(&src.params);
        self.input = src.input;
        self.engine.clone_from(&src.engine);
        self.output = src.output;
    }
}

impl Default for Rotor {
    fn default() -> Self {
        let params = RotorParams::default();
        let engine =
            RotorAmb::new(&params).expect("the default parameters are valid (tested in aab-rotor)");
        let output = engine.output();
        Rotor {
            params,
            input: RotorInput::default(),
            engine,
            output,
        }
    }
}

impl Rotor {
    pub fn params(&self) -> &RotorParams {
        &self.params
    }
    pub fn engine(&self) -> &RotorAmb {
        &self.engine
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
                .find(|v| !v.is_finite())
            {
                return refuse(format!("input {v} is not finite"));
            }
        }
        for spec in aab_rotor::PARAMETERS {
            let v = self.params.get(spec.name).unwrap_or(f64::NAN);
            if !(v.is_finite() && (spec.min..=spec.max).contains(&v)) {
                return refuse(format!(
                    "parameter {} = {v} outside [{}, {}]",
                    spec.name, spec.min, spec.max
                ));
            }
        }
        self.engine
            .validate_state()
            .or_else(|e| refuse(e.to_string()))?;
        if self.output != self.engine.output() {
            return refuse("the outputs are not those of the engine's state".into());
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
        other => ModelError::Fatal(other.to_string()),
    }
}

/// See the bearing FMU: outputs in Initialization Mode follow the parameters set so far.
fn rebuild(m: &mut Rotor) {
    if let Ok(e) = RotorAmb::new(&m.params) {
        m.output = e.output();
        m.engine = e;
    }
}

impl Model for Rotor {
    /// `RotorAmb::step` advances a scratch copy and restores its scalars on failure; the
    /// outputs are only taken after a success (test `a_failed_step_leaves_the_model_as_it_was`).
    const STEP_IS_ATOMIC: bool = true;
    /// Outputs are read from the state at the communication point (`engine.output()`).
    const DIRECT_FEEDTHROUGH: bool = false;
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
        self.engine = RotorAmb::new(&self.params).map_err(model_error)?;
        self.output = self.engine.output();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.engine.step(&self.input, t, h).map_err(model_error)?;
        self.output = self.engine.output();
        Ok(())
    }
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
    fixed_internal_step_size: None,
    documentation_html: include_str!("../documentation.html"),
};

type Getter = fn(&Rotor) -> f64;
type Setter = fn(&mut Rotor, f64);

/// Accessors of every parameter by its FMU name; unit, description and bounds come from
/// `aab_rotor::PARAMETERS` (one source for the FMU and the physics checks). A test checks
/// that the two lists cover each other.
pub fn parameter_accessors() -> Vec<(&'static str, Getter, Setter)> {
    macro_rules! rows {
        ($($name:literal => $field:ident),* $(,)?) => {
            vec![$((
                $name,
                (|m: &Rotor| m.params.$field) as Getter,
                (|m: &mut Rotor, v: f64| {
                    m.params.$field = v;
                    rebuild(m);
                }) as Setter,
            )),*]
        };
    }
    rows![
        "speed" => speed,
        "clearance" => clearance,
        "friction" => friction,
        "amb.failureTime" => amb_failure_time,
        "shock.acceleration" => shock_acceleration,
        "shock.start" => shock_start,
        "shock.duration" => shock_duration,
        "unbalance" => unbalance,
        "amb.kp" => amb_kp,
        "amb.ki" => amb_ki,
        "amb.kd" => amb_kd,
        "amb.negativeStiffness" => amb_negative_stiffness,
        "amb.forceCapacity" => amb_force_capacity,
        "amb.rolloff" => amb_rolloff,
        "amb.clearance" => amb_clearance,
        "contact.youngsModulus" => contact_youngs_modulus,
        "contact.poissonRatio" => contact_poisson_ratio,
        "contact.length" => contact_length,
        "contact.rotorRadius" => contact_rotor_radius,
        "contact.frictionVelocity" => contact_friction_velocity,
        "contact.damping" => contact_damping,
        "rotor.youngsModulus" => rotor_youngs_modulus,
        "rotor.poissonRatio" => rotor_poisson_ratio,
        "rotor.density" => rotor_density,
        "rotor.dampingRatio" => rotor_damping_ratio,
        "gravity" => gravity,
        "solver.maxStep" => solver_max_step,
        "solver.contactStep" => solver_contact_step,
    ]
}

const SIDES: [&str; 2] = ["A", "B"];
const AXES: [&str; 2] = ["x", "y"];

fn leak(s: String) -> &'static str {
    // Built once per process for the static table (OnceLock), never per instance.
    Box::leak(s.into_boxed_str())
}

/// The variable table, value references assigned in order from 1.
fn table() -> Vec<Variable<Rotor>> {
    let mut t: Vec<Variable<Rotor>> = Vec::new();
    let mut vr = 0u32;
    let mut next = || {
        vr += 1;
        vr
    };
    // Inputs: the auxiliary bearings' motion, from the bearing FMUs.
    macro_rules! aux_inputs {
        ($s:literal, $a:literal) => {
            t.push(Variable::input(
                next(),
                leak(format!("auxBearing{}.displacement.{}", SIDES[$s], AXES[$a])),
                leak(format!(
                    "Displacement of auxiliary bearing {} along {}",
                    SIDES[$s], AXES[$a]
                )),
                "m",
                |m| m.input.aux[$s].displacement[$a],
                |m, v| m.input.aux[$s].displacement[$a] = v,
            ));
            t.push(Variable::input(
                next(),
                leak(format!("auxBearing{}.velocity.{}", SIDES[$s], AXES[$a])),
                leak(format!(
                    "Velocity of auxiliary bearing {} along {}",
                    SIDES[$s], AXES[$a]
                )),
                "m/s",
                |m| m.input.aux[$s].velocity[$a],
                |m, v| m.input.aux[$s].velocity[$a] = v,
            ));
        };
    }
    aux_inputs!(0, 0);
    aux_inputs!(0, 1);
    aux_inputs!(1, 0);
    aux_inputs!(1, 1);

    // Outputs.
    macro_rules! vec_out {
        ($fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            vec_out!(@one 0, 0, $fmt, $desc, $unit, $field);
            vec_out!(@one 0, 1, $fmt, $desc, $unit, $field);
            vec_out!(@one 1, 0, $fmt, $desc, $unit, $field);
            vec_out!(@one 1, 1, $fmt, $desc, $unit, $field);
        };
        (@one $s:literal, $a:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            t.push(Variable::output(
                next(),
                leak(format!($fmt, SIDES[$s], AXES[$a])),
                leak(format!($desc, SIDES[$s], AXES[$a])),
                $unit,
                |m| m.output.$field[$s][$a],
            ));
        };
    }
    macro_rules! side_out {
        ($fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            side_out!(@one 0, $fmt, $desc, $unit, $field);
            side_out!(@one 1, $fmt, $desc, $unit, $field);
        };
        (@one $s:literal, $fmt:literal, $desc:literal, $unit:literal, $field:ident) => {
            t.push(Variable::output(
                next(),
                leak(format!($fmt, SIDES[$s])),
                leak(format!($desc, SIDES[$s])),
                $unit,
                |m| m.output.$field[$s],
            ));
        };
    }
    vec_out!(
        "auxBearing{}.contactForce.{}",
        "Force the rotor exerts on auxiliary bearing {} along {} (zero out of contact)",
        "N",
        contact_force
    );
    vec_out!(
        "rotor{}.{}",
        "Rotor displacement at the node of auxiliary bearing {}, {}",
        "m",
        rotor_displacement
    );
    vec_out!(
        "rotor{}.velocity.{}",
        "Rotor velocity at the node of auxiliary bearing {}, {}",
        "m/s",
        rotor_velocity
    );
    vec_out!(
        "amb{}.force.{}",
        "Force of AMB {} on the rotor along {} (zero after amb.failureTime)",
        "N",
        amb_force
    );
    vec_out!(
        "amb{}.displacement.{}",
        "Rotor displacement at AMB {}, {}",
        "m",
        amb_displacement
    );
    side_out!(
        "auxBearing{}.normalForce",
        "Normal contact force magnitude f_c at auxiliary bearing {}, eq. (3)-(4)",
        "N",
        normal_force
    );
    side_out!(
        "auxBearing{}.frictionForce",
        "Friction force on the rotor along z x n at auxiliary bearing {} (signed)",
        "N",
        friction_force
    );
    side_out!(
        "auxBearing{}.penetration",
        "Penetration beyond the clearance at auxiliary bearing {} (zero out of contact)",
        "m",
        penetration
    );
    side_out!(
        "auxBearing{}.eccentricity",
        "Radial excursion of the rotor relative to auxiliary bearing {}",
        "m",
        eccentricity
    );
    side_out!(
        "auxBearing{}.dragTorque",
        "Friction drag torque on the spin at auxiliary bearing {}",
        "N.m",
        drag_torque
    );
    t.push(Variable::output(
        next(),
        "midspan.x",
        "Rotor displacement at mid-span, x",
        "m",
        |m| m.output.midspan_displacement[0],
    ));
    t.push(Variable::output(
        next(),
        "midspan.y",
        "Rotor displacement at mid-span, y (up)",
        "m",
        |m| m.output.midspan_displacement[1],
    ));
    t.push(Variable::output(
        next(),
        "spinSpeed",
        "Spin speed of the rotor (slowed by contact friction)",
        "rad/s",
        |m| m.output.spin_speed,
    ));

    // Parameters.
    for (name, get, set) in parameter_accessors() {
        let spec = RotorParams::spec(name)
            .unwrap_or_else(|| panic!("{name} is not in aab_rotor::PARAMETERS"));
        t.push(Variable::parameter(
            next(),
            spec.name,
            leak(spec.description.trim().replace('\n', " ")),
            spec.unit,
            Some(spec.min),
            Some(spec.max),
            get,
            set,
        ));
    }
    t
}

aab_fmi_export::export_fmu!(Rotor);

/// The checked-in `modelDescription/RotorAMB.xml` is what this table generates: the published
/// description cannot drift from the code. Regenerate with
/// `cargo run -p rotor-amb-fmu --bin rotor-amb-pack -- --model-description modelDescription/RotorAMB.xml`.
#[cfg(test)]
mod model_description_tests {
    #[test]
    fn checked_in_model_description_matches_the_table() {
        aab_fmi_export::check_table(<super::Rotor as aab_fmi_export::Model>::variables()).unwrap();
        let on_disk = include_str!("../../../modelDescription/RotorAMB.xml");
        assert!(
            on_disk == aab_fmi_export::xml::model_description::<super::Rotor>(),
            "modelDescription/RotorAMB.xml differs from the variable table; regenerate it with \
             `cargo run -p rotor-amb-fmu --bin rotor-amb-pack -- --model-description modelDescription/RotorAMB.xml`"
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn every_physics_parameter_is_an_fmu_parameter() {
        let rows: Vec<_> = parameter_accessors().into_iter().map(|r| r.0).collect();
        for p in aab_rotor::PARAMETERS {
            assert!(rows.contains(&p.name), "{} has no FMU accessor", p.name);
        }
        assert_eq!(rows.len(), aab_rotor::PARAMETERS.len());
        // Each accessor reaches its own field: perturb one, read all.
        for (name, get, set) in parameter_accessors() {
            let mut m = Rotor::default();
            let before: Vec<f64> = parameter_accessors().iter().map(|r| (r.1)(&m)).collect();
            let v = get(&m) * 0.5 + RotorParams::spec(name).unwrap().max * 0.5;
            set(&mut m, v);
            assert_eq!(m.params.get(name), Some(v), "{name}");
            let after: Vec<f64> = parameter_accessors().iter().map(|r| (r.1)(&m)).collect();
            let changed = before.iter().zip(&after).filter(|(a, b)| a != b).count();
            assert!(changed <= 1, "{name} changed {changed} parameters");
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
