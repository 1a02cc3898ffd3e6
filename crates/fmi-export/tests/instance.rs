//! The safe API of the export layer, driven with a small test model (a damped oscillator
//! with an exact solution), independent of the real FMUs.

use std::sync::{Arc, Mutex};

use aab_fmi_export::instance::FmiError;
use aab_fmi_export::snapshot::Snapshot;
use aab_fmi_export::{
    check_table, instantiation_token, Causality, Instance, Kind, LogCategory, Mode, Model,
    ModelError, ModelInfo, Variability, Variable,
};

#[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
struct Osc {
    /// Spring stiffness [N/m]; the oscillator is x'' = -k x + f with unit mass.
    k: f64,
    f: f64,
    x: f64,
    v: f64,
    on: bool,
    label: String,
    mode: i64,
    n: i32,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Osc",
    model_identifier: "Osc",
    description: "test oscillator",
    version: "1",
    author: "tests",
    default_start: 0.0,
    default_stop: 1.0,
    default_step: 1e-3,
    default_tolerance: None,
    fixed_internal_step_size: None,
    documentation_html: "",
};

static VARS: [Variable<Osc>; 7] = [
    Variable::parameter(
        1,
        "k",
        "stiffness",
        "N/m",
        Some(0.0),
        Some(1e6),
        |m| m.k,
        |m, v| m.k = v,
    ),
    Variable::input(2, "f", "force", "N", |m| m.f, |m, v| m.f = v),
    Variable::output(3, "x", "position", "m", |m| m.x),
    Variable {
        vr: 4,
        name: "on",
        description: "switch",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: None,
        kind: Kind::Boolean {
            get: |m| m.on,
            set: Some(|m, v| m.on = v),
        },
    },
    Variable {
        vr: 5,
        name: "label",
        description: "a string",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::String {
            get: |m| m.label.clone(),
            set: Some(|m, v| m.label = v.to_owned()),
        },
    },
    Variable {
        vr: 6,
        name: "mode",
        description: "an enumeration",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Enumeration {
            type_name: "ModeType",
            items: &[(1, "a", "first"), (2, "b", "second")],
            get: |m| m.mode.max(1),
            set: Some(|m, v| m.mode = v),
        },
    },
    Variable {
        vr: 7,
        name: "n",
        description: "an integer",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: None,
        kind: Kind::Int32 {
            min: Some(1),
            max: Some(10),
            get: |m| m.n.max(1),
            set: Some(|m, v| m.n = v),
        },
    },
];

impl Model for Osc {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn variables() -> &'static [Variable<Self>] {
        &VARS
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.k > 1e5 {
            return Err(ModelError::Fatal("closed loop unstable".into()));
        }
        if self.k == 0.0 && self.on {
            return Err(ModelError::InvalidParameter {
                name: "k".into(),
                value: "0".into(),
                reason: "must be positive when on".into(),
            });
        }
        Ok(())
    }
    fn take_warning(&mut self) -> Option<String> {
        (self.f > 1e6 && self.f <= 1e300).then(|| "force above 1 MN".to_owned())
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        if self.f > 1e300 {
            return Err(ModelError::Discard("force too large".into()));
        }
        // Semi-implicit Euler: enough for the layer's tests.
        self.v += h * (self.f - self.k * self.x);
        self.x += h * self.v;
        Ok(())
    }
}

type Log = Arc<Mutex<Vec<(LogCategory, String)>>>;

fn instance(logging: bool) -> (Instance<Osc>, Log) {
    let log: Log = Arc::default();
    let sink_log = log.clone();
    let inst = Instance::<Osc>::new(
        "osc",
        &instantiation_token::<Osc>(),
        logging,
        Some(Box::new(move |c, m| {
            sink_log.lock().unwrap().push((c, m.to_owned()))
        })),
    )
    .map_err(|(e, _)| e)
    .unwrap();
    (inst, log)
}

fn stepping() -> (Instance<Osc>, Log) {
    let (mut i, log) = instance(true);
    i.set_float64(&[1], &[4.0]).unwrap();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    i.exit_initialization_mode().unwrap();
    (i, log)
}

#[test]
fn table_is_consistent() {
    check_table(&VARS).unwrap();
}

#[test]
fn token_mismatch_is_refused() {
    let r = Instance::<Osc>::new("osc", "{wrong}", true, None);
    assert!(matches!(r, Err((FmiError::TokenMismatch { .. }, _))));
}

#[test]
fn illegal_calls_in_each_state_are_refused_and_change_nothing() {
    let (mut i, _) = instance(true);
    let mut out = [0.0];
    assert!(matches!(
        i.get_float64(&[3], &mut out),
        Err(FmiError::IllegalCall { .. })
    ));
    assert!(i.do_step(0.0, 1e-3).is_err());
    assert!(i.exit_initialization_mode().is_err());
    i.enter_initialization_mode(None, 0.0, Some(1.0)).unwrap();
    assert!(i.enter_initialization_mode(None, 0.0, None).is_err());
    assert!(i.do_step(0.0, 1e-3).is_err());
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.mode(), Mode::StepMode);
    // Fixed parameter in Step Mode: refused, value kept.
    assert!(matches!(
        i.set_float64(&[1], &[5.0]),
        Err(FmiError::NotSettable { .. })
    ));
    assert_eq!(i.model().k, 0.0);
    // Tunable parameter in Step Mode: accepted.
    i.set_boolean(&[4], &[true]).unwrap();
    i.terminate().unwrap();
    assert!(i.do_step(0.0, 1e-3).is_err());
    assert!(i.set_float64(&[2], &[1.0]).is_err());
    i.get_float64(&[3], &mut out).unwrap();
    i.reset();
    assert_eq!(i.mode(), Mode::Instantiated);
}

#[test]
fn value_references_types_lengths_and_values_are_checked() {
    let (mut i, _) = stepping();
    let mut out = [0.0; 2];
    assert!(matches!(
        i.get_float64(&[99], &mut out[..1]),
        Err(FmiError::UnknownValueReference(99))
    ));
    assert!(matches!(
        i.get_float64(&[3], &mut out),
        Err(FmiError::ArrayLength { .. })
    ));
    assert!(matches!(
        i.get_float64(&[4], &mut out[..1]),
        Err(FmiError::WrongType { .. })
    ));
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(matches!(
            i.set_float64(&[2], &[bad]),
            Err(FmiError::NonFinite { .. })
        ));
    }
    // A refused multi-value set writes none of its values.
    i.set_float64(&[2], &[1.5]).unwrap();
    assert!(i.set_float64(&[2, 2], &[2.5, f64::NAN]).is_err());
    assert_eq!(i.model().f, 1.5);
    // Out of range at set, with the bounds in the message.
    let (mut j, _) = instance(true);
    let e = j.set_float64(&[1], &[-1.0]).unwrap_err();
    assert!(
        e.to_string().contains("k") && e.to_string().contains("0e0"),
        "{e}"
    );
    assert!(j.set_int32(&[7], &[11]).is_err());
    assert!(j.set_int64(&[6], &[3]).is_err());
    j.set_int64(&[6], &[2]).unwrap();
    j.set_string(&[5], &["hello"]).unwrap();
    j.enter_initialization_mode(None, 0.0, None).unwrap();
    assert_eq!(j.get_string(&[5], 1).unwrap(), vec!["hello".to_owned()]);
}

/// An importer's Set repeated every step (planned after its second call) keeps the general
/// path's answers: a refused value changes nothing and is named, and a call that the mode
/// does not allow stays refused.
#[test]
fn a_repeated_set_keeps_every_check() {
    let (mut i, _) = stepping();
    for k in 0..4 {
        i.set_float64(&[2, 2], &[k as f64, 1.5]).unwrap();
        assert_eq!(i.model().f, 1.5, "the last of equal references wins");
    }
    for bad in [f64::NAN, f64::INFINITY] {
        assert!(matches!(
            i.set_float64(&[2, 2], &[1.0, bad]),
            Err(FmiError::NonFinite { .. })
        ));
        assert_eq!(i.model().f, 1.5);
    }
    i.set_float64(&[2, 2], &[0.0, 2.5]).unwrap();
    assert_eq!(i.model().f, 2.5);
    i.terminate().unwrap();
    assert!(i.set_float64(&[2, 2], &[0.0, 3.5]).is_err());
    assert_eq!(i.model().f, 2.5);
}

/// Regression (docs/hardening.md): a NaN or infinite value of a bounded parameter was refused
/// with a message that named the variable but not its bounds.
#[test]
fn non_finite_parameter_refusal_names_the_bounds() {
    let (mut i, _) = instance(true);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let m = i.set_float64(&[1], &[bad]).unwrap_err().to_string();
        assert!(m.contains("k = ") && m.contains("[0e0, 1e6]"), "{m}");
    }
    // An unbounded input says only that the value is not finite.
    let m = i.set_float64(&[2], &[f64::NAN]).unwrap_err().to_string();
    assert!(m.ends_with("is not a finite number"), "{m}");
}

#[test]
fn exit_initialization_refuses_bad_parameters_and_stays_in_initialization_mode() {
    let (mut i, _) = instance(true);
    i.set_boolean(&[4], &[true]).unwrap();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(e.to_string().contains("k"), "{e}");
    assert_eq!(i.mode(), Mode::InitializationMode);
    i.set_float64(&[1], &[1.0]).unwrap();
    i.exit_initialization_mode().unwrap();
}

/// Regression: an engine that refused the parameters as a whole (RotorAMB's unstable closed
/// loop) was reported as "invalid parameter (model) = :", naming nothing.
#[test]
fn parameters_refused_together_say_so_and_stay_in_initialization_mode() {
    let (mut i, _) = instance(true);
    i.set_float64(&[1], &[2e5]).unwrap();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    let e = i.exit_initialization_mode().unwrap_err();
    assert!(
        e.to_string().contains("refused") && e.to_string().contains("unstable"),
        "{e}"
    );
    i.report("fmi3ExitInitializationMode", &e);
    assert_eq!(i.mode(), Mode::InitializationMode);
    i.set_float64(&[1], &[4.0]).unwrap();
    i.exit_initialization_mode().unwrap();
}

#[test]
fn do_step_checks_time_with_tolerance_and_never_drifts() {
    let (mut i, _) = stepping();
    assert!(matches!(i.do_step(0.0, 0.0), Err(FmiError::BadStepSize(_))));
    assert!(matches!(
        i.do_step(0.0, -1e-3),
        Err(FmiError::BadStepSize(_))
    ));
    assert!(matches!(
        i.do_step(0.0, f64::NAN),
        Err(FmiError::BadStepSize(_))
    ));
    i.do_step(0.0, 1e-3).unwrap();
    // What tools send after adding 0.001 in their own arithmetic.
    i.do_step(0.0010000000000000009, 1e-3).unwrap();
    assert!(matches!(
        i.do_step(0.0031, 1e-3),
        Err(FmiError::TimeMismatch { .. })
    ));
    // Many steps: the FMU's time is the master's, with no accumulated error of its own.
    let mut t = i.time();
    for k in 0..100_000 {
        let tk = 0.002 + k as f64 * 1e-5;
        i.do_step(tk, 1e-5).unwrap();
        t = tk + 1e-5;
    }
    assert_eq!(i.time(), t);
}

#[test]
fn discard_keeps_the_state_before_the_step() {
    let (mut i, log) = stepping();
    i.set_float64(&[2], &[1.0]).unwrap();
    i.do_step(0.0, 1e-3).unwrap();
    let x = i.model().x;
    i.set_float64(&[2], &[1e301]).unwrap();
    let e = i.do_step(1e-3, 1e-3).unwrap_err();
    i.report("fmi3DoStep", &e);
    assert_eq!(i.model().x, x);
    assert_eq!(i.time(), 1e-3);
    assert_eq!(i.mode(), Mode::StepMode);
    assert!(log
        .lock()
        .unwrap()
        .iter()
        .any(|(c, m)| *c == LogCategory::Discard && m.contains("force too large")));
}

/// The core hands the warning to the ABI, which logs it under its own function name
/// (`fmi3DoStep`/`fmi2DoStep`, pinned by `tests/harden_params.rs` on the real FMU).
#[test]
fn a_model_warning_is_returned_with_its_time_and_the_step_completes() {
    let (mut i, _log) = stepping();
    let r = i.do_step(0.0, 1e-3).unwrap();
    assert!(r.warning.is_none());
    i.set_float64(&[2], &[2e6]).unwrap();
    let r = i.do_step(1e-3, 1e-3).unwrap();
    let w = r.warning.expect("a warning");
    assert!(
        w.contains("force above 1 MN") && w.contains("t = 0.001"),
        "{w}"
    );
    assert_eq!(i.time(), 2e-3);
}

#[test]
fn snapshot_restores_bit_identical_and_serialises() {
    let (mut i, _) = stepping();
    i.set_float64(&[2], &[1.0]).unwrap();
    for k in 0..10 {
        i.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let s = i.get_state().unwrap();
    let run = |i: &mut Instance<Osc>| {
        let t0 = i.time();
        (0..10)
            .map(|k| {
                i.do_step(t0 + k as f64 * 1e-3, 1e-3).unwrap();
                i.model().x.to_bits()
            })
            .collect::<Vec<_>>()
    };
    let first = run(&mut i);
    i.set_state(&s).unwrap();
    assert_eq!(run(&mut i), first);
    let bytes = s.to_bytes();
    let back = Snapshot::<Osc>::from_bytes(&bytes).unwrap();
    let (mut fresh, _) = instance(true);
    fresh.set_state(&back).unwrap();
    assert_eq!(run(&mut fresh), first);
    // Corrupt or foreign bytes are refused.
    assert!(Snapshot::<Osc>::from_bytes(&bytes[..bytes.len() / 2]).is_err());
    let mut bad = bytes.clone();
    bad[0] ^= 1;
    assert!(Snapshot::<Osc>::from_bytes(&bad).is_err());
    let mut version = bytes.clone();
    version[8] = 99;
    assert!(Snapshot::<Osc>::from_bytes(&version).is_err());
}

#[test]
fn nothing_is_logged_with_logging_off_except_errors() {
    let (mut i, log) = instance(false);
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    i.exit_initialization_mode().unwrap();
    i.do_step(0.0, 1e-3).unwrap();
    assert!(log.lock().unwrap().is_empty());
    let e = i.do_step(5.0, 1e-3).unwrap_err();
    i.report("fmi3DoStep", &e);
    assert_eq!(log.lock().unwrap().len(), 1);
    // Errors off too, explicitly.
    i.set_debug_logging(false, &["logStatusError"]).unwrap();
    i.report("fmi3DoStep", &e);
    assert_eq!(log.lock().unwrap().len(), 1);
    assert!(i.set_debug_logging(true, &["noSuchCategory"]).is_err());
}

#[test]
fn model_description_has_units_structure_and_capabilities() {
    let xml = aab_fmi_export::xml::model_description::<Osc>();
    for needle in [
        "fmiVersion=\"3.0\"",
        "canGetAndSetFMUState=\"true\"",
        "canSerializeFMUState=\"true\"",
        "canBeInstantiatedOnlyOncePerProcess=\"false\"",
        "<Unit name=\"N/m\">",
        "<BaseUnit kg=\"1\" s=\"-2\"/>",
        "<Output valueReference=\"3\"/>",
        "<InitialUnknown valueReference=\"3\"/>",
        "<EnumerationType name=\"ModeType\">",
        "<Category name=\"logStatusError\"",
        "generationTool=",
        &instantiation_token::<Osc>(),
    ] {
        assert!(xml.contains(needle), "missing {needle} in\n{xml}");
    }
}
