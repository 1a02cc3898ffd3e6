//! Call sequences that real importers make, through the FMI 3.0 C ABI of both FMUs. Each
//! OMSimulator failure that a user met has its test named after it; the rest pin the rows of
//! the audit table in `docs/fmi-export.md` (what the standard allows, what we answer).

mod fmu_common;
use fmu_common::*;

const BEARING: &str = "ActiveAuxiliaryBearing";
const ROTOR: &str = "RotorAMB";

/// Every Float64 value reference declared in the model description, `time` (0) included, as
/// OMSimulator reads them after each step.
fn all_float64(fmu: &Fmu) -> Vec<u32> {
    fmu.xml
        .split("<Float64 ")
        .skip(1)
        .map(|e| {
            let i = e.find("valueReference=\"").unwrap() + 16;
            e[i..].split('"').next().unwrap().parse().unwrap()
        })
        .collect()
}

/// Value references of the Float64 variables whose names start with `prefix`.
fn all_float64_named(fmu: &Fmu, prefix: &str) -> Vec<u32> {
    fmu.xml
        .split("<Float64 ")
        .skip(1)
        .filter(|e| e.starts_with(&format!("name=\"{prefix}")))
        .map(|e| {
            let i = e.find("valueReference=\"").unwrap() + 16;
            e[i..].split('"').next().unwrap().parse().unwrap()
        })
        .collect()
}

fn errors(i: &Inst) -> Vec<String> {
    i.log
        .0
        .lock()
        .unwrap()
        .iter()
        .filter(|m| m.0 == ERROR)
        .map(|m| m.2.clone())
        .collect()
}

/// OMSimulator 3.0 reads every variable after each step, the independent variable `time`
/// (vr 0) included; ours answered "unknown value reference 0" about 200 times a run.
#[test]
fn omsimulator_reads_time_with_every_variable_after_each_step() {
    for name in [BEARING, ROTOR] {
        let fmu = Fmu::load(name);
        let vrs = all_float64(&fmu);
        assert_eq!(vrs[0], 0, "{name}: time is declared first, at vr 0");
        let i = fmu.instantiate("oms");
        assert_eq!(
            unsafe {
                fmu.lib
                    .fmi3EnterInitializationMode(i.ptr, true, 1e-4, 0.0, true, 0.01)
            },
            OK
        );
        let (s, v) = i.get(&vrs);
        assert_eq!((s, v[0]), (OK, 0.0), "{name}: in Initialization Mode");
        assert_eq!(i.exit_init(), OK);
        let h = 1e-4;
        let mut t = 0.0;
        for _ in 0..100 {
            assert_eq!(i.step(t, h), OK, "{name}: {:?}", i.messages());
            t += h;
            let (s, v) = i.get(&vrs);
            assert_eq!(s, OK, "{name}: {:?}", errors(&i));
            assert_eq!(
                v[0], t,
                "{name}: time is the FMU's time, the master's own sum"
            );
            assert!(v.iter().all(|x| x.is_finite()));
        }
        assert!(errors(&i).is_empty(), "{name}: {:?}", errors(&i));
        // Setting the independent variable stays an error, with its name.
        assert_eq!(i.set(&[0], &[1.0]), ERROR);
        assert!(
            i.last_message().contains("independent variable time"),
            "{}",
            i.last_message()
        );
        let mut n = 0i32;
        assert_eq!(
            unsafe { fmu.lib.fmi3GetInt32(i.ptr, &0, 1, &mut n, 1) },
            ERROR,
            "time is a Float64"
        );
    }
}

/// OMSimulator's last step of a run is the floating-point remainder of its time grid, here
/// 0.01 minus the sum of a thousand 1e-5 steps. Every finite h > 0 is a legal step: the FMU
/// must take it, advance time exactly and keep the state consistent.
#[test]
fn omsimulator_last_step_of_a_few_attoseconds_is_taken() {
    for name in [BEARING, ROTOR] {
        let fmu = Fmu::load(name);
        let i = fmu.instantiate("tail");
        assert_eq!(
            unsafe {
                fmu.lib
                    .fmi3EnterInitializationMode(i.ptr, false, 0.0, 0.0, true, 0.01)
            },
            OK
        );
        assert_eq!(i.exit_init(), OK);
        let (h, stop) = (1e-5, 0.01);
        let mut t = 0.0f64;
        while t + h <= stop {
            assert_eq!(i.step(t, h), OK, "{name}: t = {t}");
            t += h;
        }
        let remainder = stop - t;
        assert!(
            remainder > 0.0 && remainder < 1e-15,
            "{name}: {remainder:e}"
        );
        let y_before = i.get(&all_float64(&fmu)).1;
        assert_eq!(
            i.step(t, remainder),
            OK,
            "{name}: step of {remainder:e} s: {:?}",
            i.messages()
        );
        let y_after = i.get(&all_float64(&fmu)).1;
        assert_eq!(y_after[0], t + remainder);
        // Over a few attoseconds nothing physical moves measurably: every output within 1e-9 of
        // its own size (a velocity of 1 m/s moves 5e-18 m), none non-finite. The bearing's
        // step prediction is about the next step, not the state: it predicts for a step that
        // repeats the one before, and a remainder step does not, so its horizon drops to 0
        // (docs/coupling.md); it is left out here.
        let prediction = all_float64_named(&fmu, "stepPrediction.");
        let vrs = all_float64(&fmu);
        for ((a, b), vr) in y_before.iter().zip(&y_after).zip(&vrs).skip(1) {
            if prediction.contains(vr) {
                continue;
            }
            assert!(
                (a - b).abs() <= 1e-9 * a.abs().max(1e-300) + 1e-12,
                "{name}: vr {vr}: {a} -> {b}"
            );
        }
        // And the smallest steps of all, past the stop time's remainder.
        let j = fmu.instantiate("tiny");
        j.init();
        assert_eq!(j.step(0.0, 1e-18), OK, "{name}: {:?}", j.messages());
        assert_eq!(j.step(1e-18, 5.2e-18), OK, "{name}: {:?}", j.messages());
        assert_eq!(j.get(&[0]).1[0], 1e-18 + 5.2e-18);
    }
}

/// A step of 10 s (a tool's default experiment, a user asking for the steady state) is legal;
/// an internal maximum is the FMU's to subdivide. Its work is beyond the default bound on one
/// call (`solver.maxSubstepsPerCall`, tests/harden_bounded_calls.rs), which the importer raises
/// here to cover it: 2e6 substeps are 10 s of the bearing's 5 µs, 20 s of the rotor's 10 µs.
#[test]
fn a_step_of_ten_seconds_is_taken() {
    for name in [BEARING, ROTOR] {
        let fmu = Fmu::load(name);
        let i = fmu.instantiate("long");
        let bound = fmu.vr("solver.maxSubstepsPerCall");
        assert_eq!(
            unsafe { fmu.lib.fmi3SetInt32(i.ptr, &bound, 1, &2_000_000, 1) },
            OK
        );
        i.init();
        assert_eq!(i.step(0.0, 10.0), OK, "{name}: {:?}", i.messages());
        let (s, v) = i.get(&all_float64(&fmu));
        assert_eq!(s, OK);
        assert_eq!(v[0], 10.0);
        assert!(v.iter().all(|x| x.is_finite()), "{name}");
    }
}

fn instantiate_flags(fmu: &Fmu, name: &str, event_mode: bool, early_return: bool) -> fmi3Instance {
    let n = c(name);
    let token = c(&fmu.token());
    unsafe {
        fmu.lib.fmi3InstantiateCoSimulation(
            n.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            false,
            event_mode,
            early_return,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            None,
            None,
        )
    }
}

/// FMI 3.0 §4.3.1: eventModeUsed may only be true if the FMU declares hasEventMode, "otherwise
/// the FMU must raise an error" (NULL). earlyReturnAllowed only permits an early return, which
/// the FMU never takes: accepted.
#[test]
fn event_mode_is_refused_as_the_standard_requires_early_return_is_accepted() {
    let fmu = Fmu::load(BEARING);
    assert!(fmu.xml.contains("hasEventMode=\"false\""));
    assert!(instantiate_flags(&fmu, "ev", true, false).is_null());
    assert!(fmu
        .instantiate_with("ev-logged", &fmu.token(), true)
        .is_some());
    let p = instantiate_flags(&fmu, "early", false, true);
    assert!(!p.is_null());
    unsafe {
        assert_eq!(
            fmu.lib
                .fmi3EnterInitializationMode(p, false, 0.0, 0.0, false, 0.0),
            OK
        );
        assert_eq!(fmu.lib.fmi3ExitInitializationMode(p), OK);
        let (mut e, mut term, mut early, mut last) = (true, true, true, 0.0);
        assert_eq!(
            fmu.lib
                .fmi3DoStep(p, 0.0, 1e-5, true, &mut e, &mut term, &mut early, &mut last),
            OK
        );
        assert_eq!((e, term, early, last), (false, false, false, 1e-5));
        fmu.lib.fmi3FreeInstance(p);
    }
}

/// fmi3EnterStepMode belongs to Event Mode; an importer that calls it once initialized (once
/// or repeatedly) asks for the mode the instance is in: OK, logged. Before that, an error.
#[test]
fn enter_step_mode_repeated_in_step_mode_is_answered_ok() {
    let fmu = Fmu::load(ROTOR);
    let i = fmu.instantiate("esm");
    assert_eq!(unsafe { fmu.lib.fmi3EnterStepMode(i.ptr) }, ERROR);
    i.init();
    for _ in 0..3 {
        assert_eq!(unsafe { fmu.lib.fmi3EnterStepMode(i.ptr) }, OK);
    }
    assert_eq!(i.step(0.0, 1e-5), OK);
    assert_eq!(unsafe { fmu.lib.fmi3EnterStepMode(i.ptr) }, OK);
}

/// After fmi3Discard the instance stays in Step Mode with the step rolled back: it may retry
/// smaller, restore a state, or terminate (FMI 3.0 §4.2.1).
#[test]
fn terminate_after_a_discarded_step() {
    let fmu = Fmu::load(ROTOR);
    let i = fmu.instantiate("disc");
    i.init();
    assert_eq!(i.step(0.0, 1e-5), OK);
    let y = fmu.vr("auxBearingA.displacement.y");
    assert_eq!(i.set(&[y], &[1e10]), OK);
    assert_eq!(i.step(1e-5, 1e-5), DISCARD);
    assert_eq!(
        i.get(&[0]).1[0],
        1e-5,
        "time stays at the last communication point"
    );
    assert_eq!(unsafe { fmu.lib.fmi3Terminate(i.ptr) }, OK);
    assert_eq!(i.get(&[0]), (OK, vec![1e-5]), "Get in Terminated");
}

/// fmi3Reset from every state an importer can leave an instance in; the instance then runs as
/// a fresh one would, bit for bit.
#[test]
fn reset_from_every_state_gives_a_fresh_instance() {
    let fmu = Fmu::load(BEARING);
    let f = [fmu.vr("contactForce.x"), fmu.vr("contactForce.y")];
    let x = fmu.vr("displacement.y");
    let run = |i: &Inst| -> Vec<u64> {
        i.init();
        assert_eq!(i.set(&f, &[300.0, -700.0]), OK);
        (0..200)
            .map(|k| {
                assert_eq!(i.step(k as f64 * 1e-5, 1e-5), OK);
                i.get(&[x]).1[0].to_bits()
            })
            .collect()
    };
    let reference = run(&fmu.instantiate("fresh"));
    type Into<'a> = (&'a str, &'a dyn Fn(&Inst));
    let into_state: [Into; 5] = [
        ("Instantiated", &|_| {}),
        ("Initialization Mode", &|i| {
            assert_eq!(i.enter_init(0.0), OK)
        }),
        ("Step Mode", &|i| {
            i.init();
            assert_eq!(i.set(&f, &[-2e3, 5e2]), OK);
            assert_eq!(i.step(0.0, 3e-5), OK);
        }),
        ("Terminated", &|i| {
            i.init();
            assert_eq!(i.step(0.0, 1e-5), OK);
            assert_eq!(unsafe { i.fmu.lib.fmi3Terminate(i.ptr) }, OK);
        }),
        ("after a refused call", &|i| {
            i.init();
            assert_eq!(i.step(5.0, 1e-5), ERROR);
        }),
    ];
    for (state, go) in into_state {
        let i = fmu.instantiate("reset");
        go(&i);
        assert_eq!(unsafe { fmu.lib.fmi3Reset(i.ptr) }, OK, "{state}");
        assert_eq!(run(&i), reference, "{state}");
    }
}

/// Get of inputs, parameters, outputs and time wherever FMI 3.0 allows Get (Initialization
/// Mode, Step Mode, Terminated); outputs right after initialization are those of Initialization
/// Mode. Not before (Instantiated).
#[test]
fn get_of_every_causality_in_every_state_that_allows_it() {
    let fmu = Fmu::load(BEARING);
    let vrs = [
        0,
        fmu.vr("contactForce.x"),
        fmu.vr("seal.stiffness"),
        fmu.vr("displacement.x"),
    ];
    let i = fmu.instantiate("get");
    assert_eq!(i.get(&vrs).0, ERROR, "Instantiated");
    assert_eq!(i.set(&[vrs[1]], &[123.0]), OK);
    assert_eq!(i.enter_init(0.0), OK);
    let (s, in_init) = i.get(&vrs);
    assert_eq!(s, OK);
    assert_eq!(in_init[1], 123.0);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(
        i.get(&vrs),
        (OK, in_init.clone()),
        "outputs right after initialization"
    );
    assert_eq!(i.step(0.0, 1e-5), OK);
    assert_eq!(i.get(&vrs).0, OK);
    assert_eq!(unsafe { fmu.lib.fmi3Terminate(i.ptr) }, OK);
    let (s, v) = i.get(&vrs);
    assert_eq!((s, v[0], v[1]), (OK, 1e-5, 123.0));
    // A fixed parameter is not settable in Step Mode (only tunable ones are): an error that
    // says so, the value unchanged.
    let j = fmu.instantiate("fixed");
    j.init();
    assert_eq!(j.set(&[vrs[2]], &[1.0]), ERROR);
    assert!(
        j.last_message().contains("cannot be set in StepMode"),
        "{}",
        j.last_message()
    );
}
