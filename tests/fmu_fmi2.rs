//! The FMI 2.0 twins (`target/fmu/fmi2/*.fmu`) from an FMI 2.0 importer's side: fmpy validates
//! and simulates them; the same run through the FMI 2.0 and the FMI 3.0 ABI of the same library
//! gives bit-identical outputs; the FMI 2.0 state machine, argument checks and log messages hold
//! as for FMI 3.0.

mod fmu_common;
use fmu_common::fmi2::*;
use fmu_common::{fmpy_simulate, fmu_path, repo, Fmu};
use std::process::Command;

const BEARING: &str = "ActiveAuxiliaryBearing";
const ROTOR: &str = "RotorAMB";

#[test]
fn fmpy_validate_finds_no_problem_in_either_twin() {
    for name in [BEARING, ROTOR] {
        let out = Command::new(repo().join(".venv/bin/python"))
            .args(["-m", "fmpy", "validate"])
            .arg(fmu_path(&format!("fmi2/{name}")))
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{name}: {text}");
        assert!(text.contains("No problems found"), "{name}: {text}");
        assert!(
            std::fs::read_to_string(repo().join(format!("modelDescription/fmi2/{name}.xml")))
                .unwrap()
                .contains("fmiVersion=\"2.0\"")
        );
    }
}

/// fmpy runs each twin through its own FMI 2.0 and FMI 3.0 code paths; the numbers must be
/// the same bits, since one library computes both.
#[test]
fn fmpy_gives_the_same_numbers_through_fmi2_and_fmi3() {
    let force = |t: f64| vec![if t < 1e-4 { 2.0e3 } else { 0.0 }, -500.0];
    let names = ["displacement.x", "displacement.y", "actuator.xNeg.voltage"];
    let cols = ["contactForce.x", "contactForce.y"];
    let v3 = fmpy_simulate(BEARING, 1e-5, 2e-3, &cols, force, &names, "");
    let v2 = fmpy_simulate(
        &format!("fmi2/{BEARING}"),
        1e-5,
        2e-3,
        &cols,
        force,
        &names,
        "",
    );
    assert_eq!(v2, v3);
    assert!(
        v3.iter().any(|r| r[1].abs() > 1e-7),
        "the pulse moves the bearing"
    );

    let names = ["rotorA.y", "auxBearingA.contactForce.y"];
    let cols = ["auxBearingA.displacement.y"];
    let r3 = fmpy_simulate(
        ROTOR,
        1e-5,
        15e-3,
        &cols,
        |_| vec![0.0],
        &names,
        "amb.failureTime=0",
    );
    let r2 = fmpy_simulate(
        &format!("fmi2/{ROTOR}"),
        1e-5,
        15e-3,
        &cols,
        |_| vec![0.0],
        &names,
        "amb.failureTime=0",
    );
    assert_eq!(r2, r3);
    assert!(
        r3.iter().any(|r| r[2] != 0.0),
        "the dropped rotor reaches its auxiliary bearing"
    );
}

/// The same inputs through both ABIs of one library, driven here call by call.
#[test]
fn a_run_through_fmi2_is_bit_identical_to_fmi3() {
    let f3 = Fmu::load(BEARING);
    let f2 = Fmu2::load(BEARING);
    let i3 = f3.instantiate("b3");
    let i2 = f2.instantiate("b2");
    i3.init();
    i2.init();
    let inputs = [f3.vr("contactForce.x"), f3.vr("contactForce.y")];
    let outputs: Vec<u32> = [
        "displacement.x",
        "displacement.y",
        "velocity.y",
        "actuator.yNeg.displacement",
        "actuator.yPos.voltage",
        "controlForce.y",
    ]
    .iter()
    .map(|n| f3.vr(n))
    .collect();
    assert_eq!(
        outputs,
        [
            "displacement.x",
            "displacement.y",
            "velocity.y",
            "actuator.yNeg.displacement",
            "actuator.yPos.voltage",
            "controlForce.y"
        ]
        .iter()
        .map(|n| f2.vr(n))
        .collect::<Vec<_>>(),
        "value references equal in both descriptions"
    );
    let h = 2e-6;
    for k in 0..3000 {
        let t = k as f64 * h;
        let u = [1.5e3 * (2e3 * t).sin(), -800.0 + 300.0 * (5e2 * t).cos()];
        assert_eq!(i3.set(&inputs, &u), fmu_common::OK);
        assert_eq!(i2.set(&inputs, &u), OK);
        assert_eq!(i3.step(t, h), fmu_common::OK);
        assert_eq!(i2.step(t, h), OK);
        let (s3, y3) = i3.get(&outputs);
        let (s2, y2) = i2.get(&outputs);
        assert_eq!((s3, s2), (fmu_common::OK, OK));
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&y2), bits(&y3), "step {k}");
    }
}

#[test]
fn instantiation_refuses_what_fmi2_does_not_allow() {
    let f = Fmu2::load(BEARING);
    let cb = Fmu2::callbacks();
    // The bearing offers Model Exchange too (its calls: tests/fmu_model_exchange.rs).
    assert!(f
        .instantiate_with("me", fmi2Type_fmi2ModelExchange, &f.guid(), Some(&cb))
        .is_some());
    assert!(f
        .instantiate_with("stale", fmi2Type_fmi2CoSimulation, "{0}", Some(&cb))
        .is_none());
    assert!(messages("stale").last().unwrap().contains("GUID"));
    // No callbacks at all: nothing to log through, NULL.
    assert!(f
        .instantiate_with("nocb", fmi2Type_fmi2CoSimulation, &f.guid(), None)
        .is_none());
    // A NULL logger is allowed.
    let quiet = fmi2CallbackFunctions {
        logger: None,
        ..Fmu2::callbacks()
    };
    assert!(f
        .instantiate_with("quiet", fmi2Type_fmi2CoSimulation, &f.guid(), Some(&quiet))
        .is_some());
}

#[test]
fn the_fmi2_state_machine_refuses_calls_out_of_order_with_a_message() {
    let f = Fmu2::load(BEARING);
    let i = f.instantiate("order");
    let x = f.vr("displacement.x");
    assert_eq!(i.step(0.0, 1e-5), ERROR);
    assert!(
        i.last_message().contains("fmi2DoStep"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.get(&[x]).0, ERROR, "no Get before initialization");
    assert_eq!(i.setup(0.0, Some(1e-3)), OK);
    assert_eq!(unsafe { f.lib.fmi2EnterInitializationMode(i.c) }, OK);
    assert_eq!(i.setup(0.0, None), ERROR);
    assert!(i.last_message().contains("fmi2SetupExperiment"));
    assert_eq!(i.get(&[x]).0, OK, "outputs in Initialization Mode");
    assert_eq!(unsafe { f.lib.fmi2ExitInitializationMode(i.c) }, OK);
    assert_eq!(i.step(0.0, 5e-4), OK);
    // The stop time of fmi2SetupExperiment holds.
    assert_eq!(i.step(5e-4, 1e-3), ERROR);
    assert!(
        i.last_message().contains("stop time"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.step(1e-4, 1e-4), ERROR, "a skipped communication point");
    assert_eq!(unsafe { f.lib.fmi2Terminate(i.c) }, OK);
    assert_eq!(i.step(5e-4, 1e-4), ERROR);
    assert_eq!(i.get(&[x]).0, OK, "Get in terminated");
    assert_eq!(unsafe { f.lib.fmi2Reset(i.c) }, OK);
    i.init();
    assert_eq!(i.step(0.0, 1e-5), OK, "reset restarts the experiment");
    // A bad setup is refused at fmi2SetupExperiment.
    let j = f.instantiate("badsetup");
    assert_eq!(j.setup(1.0, Some(0.5)), ERROR);
    assert!(j.last_message().contains("stopTime"));
}

#[test]
fn fmi2_accessors_check_references_types_and_values() {
    let f = Fmu2::load(BEARING);
    let i = f.instantiate("access");
    let fy = f.vr("contactForce.y");
    let ctl = f.vr("controller");
    let pid = f.vr("pid.enabled");
    let seg = f.vr("line.segments");
    // Parameters before initialization; an Enumeration through fmi2SetInteger.
    let (mut n, mut b) = (0 as fmi2Integer, 0 as fmi2Boolean);
    unsafe {
        assert_eq!(f.lib.fmi2SetInteger(i.c, &ctl, 1, &4), OK);
        assert_eq!(f.lib.fmi2SetInteger(i.c, &ctl, 1, &9), ERROR);
        assert!(
            i.last_message().contains("enumeration"),
            "{}",
            i.last_message()
        );
        assert_eq!(f.lib.fmi2SetInteger(i.c, &seg, 1, &65), ERROR, "above max");
        assert_eq!(
            f.lib.fmi2SetBoolean(i.c, &pid, 1, &7),
            OK,
            "any non-zero is true"
        );
    }
    i.init();
    unsafe {
        assert_eq!(f.lib.fmi2GetInteger(i.c, &ctl, 1, &mut n), OK);
        assert_eq!(n, 4);
        assert_eq!(f.lib.fmi2GetBoolean(i.c, &pid, 1, &mut b), OK);
        assert_eq!(b, 1);
        assert_eq!(
            f.lib.fmi2GetReal(i.c, &ctl, 1, &mut 0.0),
            ERROR,
            "wrong type"
        );
        assert_eq!(f.lib.fmi2GetReal(i.c, &9999, 1, &mut 0.0), ERROR);
        assert!(i.last_message().contains("unknown value reference 9999"));
        assert_eq!(
            f.lib.fmi2GetReal(i.c, &fy, 1, std::ptr::null_mut()),
            ERROR,
            "NULL values"
        );
    }
    assert_eq!(i.set(&[fy], &[f64::NAN]), ERROR);
    assert!(i.last_message().contains("not a finite number"));
    // The independent variable: read as the FMU's time, never set.
    assert_eq!(i.step(0.0, 2.5e-5), OK);
    assert_eq!(i.get(&[0]), (OK, vec![2.5e-5]));
    assert_eq!(i.set(&[0], &[1.0]), ERROR);
    assert!(i.last_message().contains("independent variable"));
}

#[test]
fn status_queries_answer_what_a_synchronous_fmu_knows() {
    let f = Fmu2::load(BEARING);
    let i = f.instantiate("status");
    i.init();
    let (mut s, mut t, mut b) = (0 as fmi2Status, 0.0, 1 as fmi2Boolean);
    unsafe {
        assert_eq!(
            f.lib
                .fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut s),
            DISCARD,
            "no step yet: not available"
        );
        assert_eq!(i.step(0.0, 1e-5), OK);
        assert_eq!(
            f.lib
                .fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut s),
            OK
        );
        assert_eq!(s, OK);
        assert_eq!(
            f.lib
                .fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t),
            OK
        );
        assert_eq!(t, 1e-5);
        assert_eq!(
            f.lib
                .fmi2GetBooleanStatus(i.c, fmi2StatusKind_fmi2Terminated, &mut b),
            OK
        );
        assert_eq!(b, 0);
        let mut st: fmi2String = std::ptr::null();
        assert_eq!(
            f.lib
                .fmi2GetStringStatus(i.c, fmi2StatusKind_fmi2PendingStatus, &mut st),
            DISCARD
        );
        assert_eq!(f.lib.fmi2CancelStep(i.c), ERROR);
        assert!(i.last_message().contains("asynchronously"));
        // The bearing provides directional derivatives (tests/fmu_directional.rs): a call that
        // asks for none, with empty (null) arrays, is legal and answers OK.
        assert_eq!(
            f.lib.fmi2GetDirectionalDerivative(
                i.c,
                std::ptr::null(),
                0,
                std::ptr::null(),
                0,
                std::ptr::null(),
                std::ptr::null_mut()
            ),
            OK
        );
    }
}

/// A step the model cannot complete is a Discard with the step rolled back; the importer can
/// ask why, read the last successful time and terminate.
#[test]
fn a_discarded_step_is_rolled_back_and_can_be_terminated() {
    let f = Fmu2::load(ROTOR);
    let i = f.instantiate("discard");
    i.init();
    let fy = f.vr("auxBearingA.displacement.y");
    let y = f.vr("rotorA.y");
    // A bearing displacement of 1e10 m is finite, so Set accepts it; the contact solve of
    // that penetration does not converge, and the step is discarded.
    assert_eq!(i.set(&[fy], &[1e10]), OK);
    let mut k = 0;
    let mut before = i.get(&[y]).1;
    loop {
        let s = i.step(k as f64 * 1e-5, 1e-5);
        if s == DISCARD {
            break;
        }
        assert!(matches!(s, OK | WARNING) && k < 10, "step {k}: {s}");
        before = i.get(&[y]).1;
        k += 1;
    }
    let mut t = 0.0;
    let mut s = 0 as fmi2Status;
    unsafe {
        assert_eq!(
            f.lib
                .fmi2GetRealStatus(i.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut t),
            OK
        );
        assert_eq!(
            f.lib
                .fmi2GetStatus(i.c, fmi2StatusKind_fmi2DoStepStatus, &mut s),
            OK
        );
    }
    assert_eq!((t, s), (k as f64 * 1e-5, DISCARD));
    assert_eq!(i.get(&[y]).1, before, "the state before the step is kept");
    assert_eq!(unsafe { f.lib.fmi2Terminate(i.c) }, OK);
}

#[test]
fn fmi2_states_round_trip_and_corruption_is_refused() {
    let f = Fmu2::load(BEARING);
    let a = f.instantiate("sa");
    let b = f.instantiate("sb");
    a.init();
    b.init();
    let fy = f.vr("contactForce.y");
    let y = f.vr("displacement.y");
    assert_eq!(a.set(&[fy], &[-900.0]), OK);
    for k in 0..50 {
        assert_eq!(a.step(k as f64 * 1e-5, 1e-5), OK);
    }
    let mut st: fmi2FMUstate = std::ptr::null_mut();
    let mut n = 0usize;
    unsafe {
        assert_eq!(f.lib.fmi2GetFMUstate(a.c, &mut st), OK);
        assert_eq!(f.lib.fmi2SerializedFMUstateSize(a.c, st, &mut n), OK);
    }
    let mut buf = vec![0 as fmi2Byte; n];
    unsafe {
        assert_eq!(
            f.lib.fmi2SerializeFMUstate(a.c, st, buf.as_mut_ptr(), n),
            OK
        );
        assert_eq!(f.lib.fmi2FreeFMUstate(a.c, &mut st), OK);
    }
    assert!(st.is_null());
    let mut sb: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            f.lib.fmi2DeSerializeFMUstate(b.c, buf.as_ptr(), n, &mut sb),
            OK
        );
        assert_eq!(f.lib.fmi2SetFMUstate(b.c, sb), OK);
    }
    for k in 50..80 {
        let t = k as f64 * 1e-5;
        assert_eq!(a.step(t, 1e-5), OK);
        assert_eq!(b.step(t, 1e-5), OK);
        assert_eq!(a.get(&[y]).1[0].to_bits(), b.get(&[y]).1[0].to_bits());
    }
    // One flipped byte anywhere: refused with a message, the instance unchanged.
    let mut bad = buf.clone();
    bad[n / 2] ^= 0x10;
    let mut sc: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        assert_eq!(
            f.lib.fmi2DeSerializeFMUstate(b.c, bad.as_ptr(), n, &mut sc),
            ERROR
        );
    }
    assert!(sc.is_null());
    assert!(
        b.last_message().contains("checksum"),
        "{}",
        b.last_message()
    );
    assert_eq!(b.step(80e-5, 1e-5), OK);
}

/// An FMI 3.0 instance handed to an FMI 2.0 function of the same library is not ours to use
/// there: refused by its magic number, not misread.
#[test]
fn an_fmi3_instance_is_refused_by_the_fmi2_functions() {
    let f3 = Fmu::load(BEARING);
    let f2 = Fmu2::load(BEARING);
    let i3 = f3.instantiate("three");
    i3.init();
    assert_eq!(unsafe { f2.lib.fmi2DoStep(i3.ptr, 0.0, 1e-5, 1) }, ERROR);
    assert_eq!(i3.step(0.0, 1e-5), fmu_common::OK, "and it is intact");
}

/// The steps importers send that a model finds inconvenient, through FMI 2.0 too: the float
/// remainder of a time grid (a few attoseconds) and 2 s (above the rotor's internal maximum of
/// 1 s; the 10 s case is `fmu_importers`), both FMUs. 2 s is beyond the bearing's default bound
/// on one call (0.5 s, tests/harden_bounded_calls.rs), which the importer raises to cover it.
#[test]
fn fmi2_takes_every_finite_positive_step() {
    for name in [BEARING, ROTOR] {
        let f = Fmu2::load(name);
        let i = f.instantiate(&format!("steps-{name}"));
        let bound = f.vr("solver.maxSubstepsPerCall");
        assert_eq!(
            unsafe { f.lib.fmi2SetInteger(i.c, &bound, 1, &1_000_000) },
            OK
        );
        i.init();
        let mut t = 0.0;
        for h in [1e-5, 5.2e-18, 1e-18, 1e-5, 2.0, 1e-5] {
            assert_eq!(
                i.step(t, h),
                OK,
                "{name}: h = {h:e}: {:?}",
                messages(&i.name)
            );
            t += h;
            let (s, v) = i.get(&[0]);
            assert_eq!((s, v[0]), (OK, t));
        }
    }
}
