//! Issue 27: calls that never returned. `fmi3DoStep(0, h)` at rest cost about half a second
//! of wall time per simulated second in each FMU, so h = 100 s blocked the importer for a
//! minute and h = 1e300 for ever; FMI has no way to cancel a call. Each FMU now bounds the work
//! of one call (`solver.maxSubstepsPerCall`): a longer step returns early (FMI 3.0 with
//! `earlyReturnAllowed`), ends with `fmi2Discard` at `fmi2LastSuccessfulTime` (FMI 2.0), or is
//! refused with `fmi3Discard` and the state unchanged.
//!
//! These tests replay the sequences that hung, with the default bound, for both FMUs and both
//! FMI versions, and run seeded random call sequences (huge, zero, negative and NaN steps,
//! extreme values set into every variable, Model Exchange's event iteration) that must end
//! with valid statuses. They are a guard against hangs, not a timing: nothing measures time;
//! a watchdog aborts the process only if a test has not ended after a bound far beyond any
//! healthy run (which takes seconds).

mod fmu_common;
mod harden_common;

use std::sync::mpsc;
use std::time::Duration;

use fmu_common::*;
use harden_common::{variables, Var};

const FMUS: [&str; 2] = ["ActiveAuxiliaryBearing", "RotorAMB"];
/// The parameter that bounds the work of one call, in both FMUs.
const BOUND: &str = "solver.maxSubstepsPerCall";
/// Steps that took a minute or never ended before the bound.
const LONG: [f64; 4] = [1e300, f64::MAX, 100.0, 10.0];

/// The steps of [`LONG`] beyond the bound of FMU `name` at rest: the rotor's quiet substeps
/// (long exact substeps out of contact, up to 1 s each) take 100 s and 10 s within it.
fn long_steps(name: &str) -> &'static [f64] {
    if name == "RotorAMB" {
        &LONG[..2]
    } else {
        &LONG
    }
}

/// Whether an early end at `last` of a step from `t` is where the bound of FMU `name` ends
/// at rest: `reach` (what its substeps of solver.maxStep cover) after t; for the rotor, whose
/// quiet substeps cover more, beyond that, at a base substep of its 10 µs.
fn ends_at_the_bound(name: &str, t: f64, last: f64, reach: f64) -> bool {
    if name == "RotorAMB" {
        let k = (last - t) / 1e-5;
        last > t + reach && (k - k.round()).abs() <= 1e-6 * k
    } else {
        last == t + reach
    }
}
/// Steps every FMI call refuses at once.
const BAD: [f64; 7] = [
    0.0,
    -0.0,
    -1e-5,
    -1e300,
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
];
/// The guard of [`watchdog`]: a hang is a failure, and the suite must not wait for ever on it.
const WATCHDOG: Duration = Duration::from_secs(900);

/// Aborts the process if the returned guard is not dropped within [`WATCHDOG`].
fn watchdog(what: &'static str) -> mpsc::Sender<()> {
    let (tx, rx) = mpsc::channel::<()>();
    std::thread::spawn(move || {
        if rx.recv_timeout(WATCHDOG) == Err(mpsc::RecvTimeoutError::Timeout) {
            eprintln!("{what}: not finished after {WATCHDOG:?}: a call hangs");
            std::process::abort();
        }
    });
    tx
}

fn outputs(xml: &str) -> Vec<u32> {
    variables(xml)
        .iter()
        .filter(|v| v.ty == "Float64" && v.causality == "output")
        .map(|v| v.vr)
        .collect()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// FMI 3.0 without early return: a step beyond the bound is refused at once with
/// `fmi3Discard`, a message naming the bound, and the state unchanged; a bad step is refused
/// with `fmi3Error`; the instance goes on with a step within the bound.
#[test]
fn fmi3_steps_beyond_the_bound_are_discarded_with_the_state_unchanged() {
    let _guard = watchdog("fmi3 discard");
    for name in FMUS {
        let fmu = Fmu::load(name);
        let outs = outputs(&fmu.xml);
        let inst = fmu.instantiate("long");
        inst.init();
        let (s, before) = inst.get(&outs);
        assert_eq!(s, OK);
        for &h in long_steps(name) {
            let (s, early, last) = inst.step_full(0.0, h);
            assert_eq!(s, DISCARD, "{name}, h = {h}: {:?}", inst.messages());
            assert!(!early, "{name}: no early return unless allowed");
            assert_eq!(last, 0.0, "{name}, h = {h}: nothing moved");
            let m = inst.last_message();
            assert!(m.contains(BOUND), "{name}, h = {h}: {m}");
            assert_eq!(bits(&inst.get(&outs).1), bits(&before), "{name}, h = {h}");
        }
        for h in BAD {
            assert_eq!(inst.step(0.0, h), ERROR, "{name}, h = {h}");
        }
        let (s, early, last) = inst.step_full(0.0, 1e-5);
        assert_eq!((s, early), (OK, false), "{name}: {:?}", inst.messages());
        assert_eq!(last, 1e-5);
        // The rest of LONG is within the bound: taken whole.
        let mut t = last;
        for &h in &LONG[long_steps(name).len()..] {
            let (s, early, last) = inst.step_full(t, h);
            assert_eq!(
                (s, early),
                (OK, false),
                "{name}, h = {h}: {:?}",
                inst.messages()
            );
            assert_eq!(last, t + h);
            t = last;
        }
    }
}

/// FMI 3.0 with `earlyReturnAllowed`: a step beyond the bound advances to what the bound
/// covers at rest (0.5 s of the bearing's 5 µs substeps; beyond 1 s of the rotor's 10 µs ones,
/// its quiet substeps covering up to 1 s each) and
/// returns early there with fmi3OK; the importer goes on from `lastSuccessfulTime`.
#[test]
fn fmi3_steps_beyond_the_bound_return_early_where_allowed() {
    let _guard = watchdog("fmi3 early return");
    for (name, reach) in [("ActiveAuxiliaryBearing", 0.5), ("RotorAMB", 1.0)] {
        let fmu = Fmu::load(name);
        let outs = outputs(&fmu.xml);
        let inst = fmu.instantiate_early("early");
        inst.init();
        let mut t = 0.0;
        for &h in long_steps(name) {
            let (s, early, last) = inst.step_full(t, h);
            assert_eq!(
                (s, early),
                (OK, true),
                "{name}, h = {h}: {:?}",
                inst.messages()
            );
            // The bound's reach from t, in the FMU's arithmetic (t + reach).
            assert!(
                ends_at_the_bound(name, t, last, reach),
                "{name}, h = {h}: {last}"
            );
            let m = inst.last_message();
            assert!(m.contains(BOUND) && m.contains("early"), "{name}: {m}");
            let (s, y) = inst.get(&outs);
            assert_eq!(s, OK);
            assert!(y.iter().all(|v| v.is_finite()), "{name}: {y:?}");
            t = last;
        }
        // A step within the bound from there is whole.
        let (s, early, last) = inst.step_full(t, 1e-5);
        assert_eq!((s, early), (OK, false), "{name}: {:?}", inst.messages());
        assert_eq!(last, t + 1e-5);
        assert_eq!(inst.step(0.0, 1e-5), ERROR, "{name}: the old time is gone");
    }
}

/// The rotor in contact refines its substeps (16 per base substep at the defaults), so a step
/// whose base substeps are within the bound can still exceed it: it returns early at the base
/// substep where the bound is used up, or without early return is discarded, rolled back.
#[test]
fn rotor_in_contact_ends_early_where_the_bound_is_used_up() {
    let _guard = watchdog("rotor in contact");
    let fmu = Fmu::load("RotorAMB");
    let outs = outputs(&fmu.xml);
    let failure = fmu.vr("amb.failureTime");
    // 0.5 s: 5e4 base substeps of 10 µs, within the bound of 1e5; the drop lands after 8 ms.
    let h = 0.5;
    let early = fmu.instantiate_early("contact-early");
    assert_eq!(early.enter_init(0.0), OK);
    assert_eq!(early.set(&[failure], &[0.0]), OK);
    assert_eq!(early.exit_init(), OK);
    let (s, returned, last) = early.step_full(0.0, h);
    assert_eq!((s, returned), (OK, true), "{:?}", early.messages());
    assert!(last > 0.008 && last < h, "returned at {last}");
    let normal = fmu.vr("auxBearingA.normalForce");
    assert!(early.get(&[normal]).1[0] > 0.0, "in contact at the return");
    assert_eq!(early.step_full(last, 1e-5).0, OK);

    let refused = fmu.instantiate("contact-refused");
    assert_eq!(refused.enter_init(0.0), OK);
    assert_eq!(refused.set(&[failure], &[0.0]), OK);
    assert_eq!(refused.exit_init(), OK);
    let before = refused.get(&outs).1;
    let (s, returned, last) = refused.step_full(0.0, h);
    assert_eq!((s, returned, last), (DISCARD, false, 0.0));
    let m = refused.last_message();
    assert!(m.contains(BOUND), "{m}");
    assert_eq!(bits(&refused.get(&outs).1), bits(&before));
    assert_eq!(refused.step(0.0, 1e-5), OK);
}

/// FMI 2.0: a step beyond the bound ends with fmi2Discard at the time the bound covers, which
/// `fmi2GetRealStatus(fmi2LastSuccessfulTime)` reports and the importer goes on from.
#[test]
fn fmi2_steps_beyond_the_bound_end_with_discard_at_the_last_successful_time() {
    use fmu_common::fmi2::*;
    let _guard = watchdog("fmi2");
    for (name, reach) in [("ActiveAuxiliaryBearing", 0.5), ("RotorAMB", 1.0)] {
        let f = Fmu2::load(name);
        let inst = f.instantiate(&format!("long2-{name}"));
        inst.init();
        let mut t = 0.0;
        for &h in long_steps(name) {
            assert_eq!(inst.step(t, h), DISCARD, "{name}, h = {h}");
            let m = inst.last_message();
            assert!(m.contains(BOUND), "{name}: {m}");
            let mut last = f64::NAN;
            let mut status = OK;
            unsafe {
                assert_eq!(
                    f.lib.fmi2GetRealStatus(
                        inst.c,
                        fmi2StatusKind_fmi2LastSuccessfulTime,
                        &mut last
                    ),
                    OK
                );
                assert_eq!(
                    f.lib
                        .fmi2GetStatus(inst.c, fmi2StatusKind_fmi2DoStepStatus, &mut status),
                    OK
                );
            }
            assert_eq!(status, DISCARD, "{name}");
            assert!(
                ends_at_the_bound(name, t, last, reach),
                "{name}, h = {h}: {last}"
            );
            t = last;
        }
        for h in BAD {
            assert_eq!(inst.step(t, h), ERROR, "{name}, h = {h}");
        }
        assert_eq!(inst.step(t, 1e-5), OK, "{name}");
    }
}

/// A small deterministic generator (xorshift64*): the sequences are the same in every run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// An extreme value for `v` (or, one time in four, a moderate one of its scale).
fn extreme(rng: &mut Rng, v: &Var) -> f64 {
    match rng.below(16) {
        0 => 0.0,
        1 => -0.0,
        2 => 1e300,
        3 => -1e300,
        4 => f64::NAN,
        5 => f64::INFINITY,
        6 => f64::NEG_INFINITY,
        7 => 5e-324,
        8 => f64::MAX,
        9 => f64::MIN,
        10 => v.min.unwrap_or(-1e9),
        11 => v.max.unwrap_or(1e9),
        _ => harden_common::input_scale(v.unit.as_deref()) * 1e3 * (2.0 * rng.unit() - 1.0),
    }
}

/// Step sizes of the random sequences: huge, zero, negative, NaN, tiny and ordinary.
const STEPS: [f64; 16] = [
    1e300,
    f64::MAX,
    100.0,
    1.0,
    1e-3,
    1e-5,
    1e-5,
    1e-6,
    0.0,
    -1e-5,
    f64::NAN,
    f64::INFINITY,
    1e-300,
    5e-324,
    2.5e-6,
    3.3e-5,
];

/// Bound set in the random sequences: small, so that the many long steps of a sequence stay
/// cheap (the default is what the tests above replay). Its own extremes are left out of the
/// values set: its maximum allows about an hour per call by design.
const SMALL_BOUND: i32 = 2000;

/// Every status an FMI 3.0 or FMI 2.0 call may answer here: OK, Warning, Discard, Error
/// (never Fatal, never Pending).
fn valid(s: u32, what: &str) {
    assert!(s <= 3, "{what}: status {s}");
}

fn run_fmi3(name: &str, seed: u64, interface: &str) {
    let fmu = Fmu::load(name);
    let vars = variables(&fmu.xml);
    let floats: Vec<&Var> = vars.iter().filter(|v| v.ty == "Float64").collect();
    let all: Vec<u32> = floats.iter().map(|v| v.vr).collect();
    let outs = outputs(&fmu.xml);
    let ints: Vec<&Var> = vars
        .iter()
        .filter(|v| v.ty == "Int32" && v.name != BOUND)
        .collect();
    let bools: Vec<&Var> = vars.iter().filter(|v| v.ty == "Boolean").collect();
    let bound = fmu.vr(BOUND);
    let me = interface == "me";
    let mut rng = Rng(seed);
    let inst = match interface {
        "me" => fmu.instantiate_me("random-me").expect("ME instance"),
        "early" => fmu.instantiate_early("random-early"),
        _ => fmu.instantiate("random"),
    };
    let lib = &fmu.lib;
    let p = inst.ptr;
    let (mut nx, mut nz) = (0usize, 0usize);
    if me {
        unsafe {
            valid(lib.fmi3GetNumberOfContinuousStates(p, &mut nx), "nx");
            valid(lib.fmi3GetNumberOfEventIndicators(p, &mut nz), "nz");
        }
    }
    let set_bound =
        || unsafe { valid(lib.fmi3SetInt32(p, &bound, 1, &SMALL_BOUND, 1), "set bound") };
    // Event iteration until no update is needed: it must end.
    let iterate = || {
        for _ in 0..1000 {
            let mut f = [false; 5];
            let mut next = 0.0;
            let [a, b, c, d, e] = &mut f;
            let s = unsafe { lib.fmi3UpdateDiscreteStates(p, a, b, c, d, e, &mut next) };
            valid(s, "fmi3UpdateDiscreteStates");
            if s > 1 || !f[0] {
                return;
            }
        }
        panic!("{name}: the event iteration never ends");
    };
    // Initialise: some parameters at extreme values first (a refused combination is reset
    // and initialised with the defaults).
    let init = |rng: &mut Rng| {
        set_bound();
        for _ in 0..rng.below(4) {
            let v = rng.pick(&floats);
            let x = extreme(rng, v);
            valid(inst.set(&[v.vr], &[x]), "set parameter");
        }
        valid(inst.enter_init(0.0), "enter init");
        if inst.exit_init() != OK {
            unsafe { valid(lib.fmi3Reset(p), "reset") };
            set_bound();
            inst.init();
        }
        if me {
            iterate();
            unsafe { valid(lib.fmi3EnterContinuousTimeMode(p), "continuous") };
        }
    };
    init(&mut rng);
    let mut t = 0.0;
    // Every Float64 variable gets every kind of extreme value once, then random calls.
    let sweep = floats.len() * 3;
    for k in 0..sweep + 300 {
        let v = if k < sweep {
            floats[k % floats.len()]
        } else {
            rng.pick(&floats)
        };
        match rng.below(if k < sweep { 2 } else { 10 }) {
            0 => valid(inst.set(&[v.vr], &[extreme(&mut rng, v)]), "set"),
            1 if !me => {
                let h = rng.pick(&STEPS);
                let at = if rng.below(8) == 0 { t + 1.0 } else { t };
                let (s, _, last) = inst.step_full(at, h);
                valid(s, "fmi3DoStep");
                if s <= 2 && last.is_finite() {
                    t = last;
                }
                if s <= 1 {
                    // The outputs; the Model Exchange variables that a Co-Simulation instance
                    // also answers are functions of a state that may be huge (but finite).
                    let (s, y) = inst.get(&outs);
                    valid(s, "get");
                    assert!(
                        s > 1 || y.iter().all(|x| x.is_finite()),
                        "{name}: a successful step left {y:?}"
                    );
                }
            }
            1 => unsafe {
                let tt = rng.pick(&[t + 1e-5, 1e300, -1.0, f64::NAN, t]);
                valid(lib.fmi3SetTime(p, tt), "fmi3SetTime");
                let mut x = vec![0.0; nx];
                valid(lib.fmi3GetContinuousStates(p, x.as_mut_ptr(), nx), "states");
                if nx > 0 && rng.below(2) == 0 {
                    let i = rng.below(nx);
                    x[i] = extreme(&mut rng, v);
                }
                valid(lib.fmi3SetContinuousStates(p, x.as_ptr(), nx), "set states");
                let mut dx = vec![0.0; nx];
                valid(
                    lib.fmi3GetContinuousStateDerivatives(p, dx.as_mut_ptr(), nx),
                    "derivatives",
                );
                let mut z = vec![0.0; nz];
                valid(
                    lib.fmi3GetEventIndicators(p, z.as_mut_ptr(), nz),
                    "indicators",
                );
                let (mut ev, mut term) = (false, false);
                valid(
                    lib.fmi3CompletedIntegratorStep(p, true, &mut ev, &mut term),
                    "completed",
                );
            },
            2 => unsafe {
                if let Some(v) = (!ints.is_empty()).then(|| rng.pick(&ints)) {
                    let x = rng.pick(&[i32::MIN, -1, 0, 1, 7, 1 << 20, i32::MAX]);
                    valid(lib.fmi3SetInt32(p, &v.vr, 1, &x, 1), "set int");
                }
                if let Some(v) = (!bools.is_empty()).then(|| rng.pick(&bools)) {
                    let x = rng.below(2) == 0;
                    valid(lib.fmi3SetBoolean(p, &v.vr, 1, &x, 1), "set bool");
                }
            },
            3 | 4 => valid(inst.get(&all).0, "get"),
            5 if me => unsafe {
                valid(lib.fmi3EnterEventMode(p), "event mode");
                iterate();
                valid(lib.fmi3EnterContinuousTimeMode(p), "continuous");
            },
            6 => {
                let mut st: fmi3FMUState = std::ptr::null_mut();
                unsafe {
                    let s = lib.fmi3GetFMUState(p, &mut st);
                    valid(s, "get state");
                    if s == OK {
                        valid(inst.step_full(t, rng.pick(&STEPS)).0, "step");
                        valid(lib.fmi3SetFMUState(p, st), "set state");
                        valid(lib.fmi3FreeFMUState(p, &mut st), "free state");
                    }
                }
                t = inst.get(&[0]).1[0];
            }
            7 if rng.below(4) == 0 => {
                unsafe { valid(lib.fmi3Reset(p), "reset") };
                init(&mut rng);
                t = 0.0;
            }
            _ => valid(inst.get(&all).0, "get"),
        }
    }
}

fn run_fmi2(name: &str, seed: u64, me: bool) {
    use fmu_common::fmi2::*;
    let f = Fmu2::load(name);
    // The FMI 3.0 description names the same variables by the same references, with the
    // types that the reader here knows (Float64 for Real).
    let xml3 = std::fs::read_to_string(repo().join(format!("modelDescription/{name}.xml")))
        .expect("checked-in model description");
    let vars = variables(&xml3);
    let floats: Vec<&Var> = vars.iter().filter(|v| v.ty == "Float64").collect();
    let all: Vec<u32> = floats.iter().map(|v| v.vr).collect();
    let bound = f.vr(BOUND);
    let cb = Fmu2::callbacks();
    let kind = if me {
        fmi2Type_fmi2ModelExchange
    } else {
        fmi2Type_fmi2CoSimulation
    };
    let inst = f
        .instantiate_with(&format!("random2-{name}-{me}"), kind, &f.guid(), Some(&cb))
        .expect("instance");
    let (lib, c) = (&f.lib, inst.c);
    let nx = f.xml.matches("derivative=\"").count();
    let nz: usize = f
        .xml
        .split("numberOfEventIndicators=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    let mut rng = Rng(seed);
    let iterate = || {
        for _ in 0..1000 {
            let mut info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            let s = unsafe { lib.fmi2NewDiscreteStates(c, &mut info) };
            valid(s, "fmi2NewDiscreteStates");
            if s > 1 || info.newDiscreteStatesNeeded == 0 {
                return;
            }
        }
        panic!("{name}: the event iteration never ends");
    };
    let init = |rng: &mut Rng| unsafe {
        valid(lib.fmi2SetInteger(c, &bound, 1, &SMALL_BOUND), "set bound");
        for _ in 0..rng.below(4) {
            let v = rng.pick(&floats);
            let x = extreme(rng, v);
            valid(inst.set(&[v.vr], &[x]), "set parameter");
        }
        valid(inst.setup(0.0, None), "setup");
        valid(lib.fmi2EnterInitializationMode(c), "enter init");
        if lib.fmi2ExitInitializationMode(c) != OK {
            valid(lib.fmi2Reset(c), "reset");
            valid(lib.fmi2SetInteger(c, &bound, 1, &SMALL_BOUND), "set bound");
            inst.init();
        }
        if me {
            iterate();
            valid(lib.fmi2EnterContinuousTimeMode(c), "continuous");
        }
    };
    init(&mut rng);
    let mut t = 0.0;
    let sweep = floats.len() * 3;
    for k in 0..sweep + 300 {
        let v = if k < sweep {
            floats[k % floats.len()]
        } else {
            rng.pick(&floats)
        };
        match rng.below(if k < sweep { 2 } else { 8 }) {
            0 => valid(inst.set(&[v.vr], &[extreme(&mut rng, v)]), "set"),
            1 if !me => {
                let h = rng.pick(&STEPS);
                let at = if rng.below(8) == 0 { t + 1.0 } else { t };
                let s = inst.step(at, h);
                valid(s, "fmi2DoStep");
                let mut last = f64::NAN;
                unsafe {
                    lib.fmi2GetRealStatus(c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut last)
                };
                if last.is_finite() {
                    t = last;
                }
            }
            1 => unsafe {
                let tt = rng.pick(&[t + 1e-5, 1e300, -1.0, f64::NAN, t]);
                valid(lib.fmi2SetTime(c, tt), "fmi2SetTime");
                let mut x = vec![0.0; nx];
                valid(lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), nx), "states");
                if nx > 0 && rng.below(2) == 0 {
                    let i = rng.below(nx);
                    x[i] = extreme(&mut rng, v);
                }
                valid(lib.fmi2SetContinuousStates(c, x.as_ptr(), nx), "set states");
                let mut dx = vec![0.0; nx];
                valid(
                    lib.fmi2GetDerivatives(c, dx.as_mut_ptr(), nx),
                    "derivatives",
                );
                let mut z = vec![0.0; nz];
                valid(
                    lib.fmi2GetEventIndicators(c, z.as_mut_ptr(), nz),
                    "indicators",
                );
                let (mut ev, mut term) = (0, 0);
                valid(
                    lib.fmi2CompletedIntegratorStep(c, 1, &mut ev, &mut term),
                    "completed",
                );
            },
            2 if me => unsafe {
                valid(lib.fmi2EnterEventMode(c), "event mode");
                iterate();
                valid(lib.fmi2EnterContinuousTimeMode(c), "continuous");
            },
            3 if rng.below(4) == 0 => {
                unsafe { valid(lib.fmi2Reset(c), "reset") };
                init(&mut rng);
                t = 0.0;
            }
            _ => valid(inst.get(&all).0, "get"),
        }
    }
}

/// Seeded random call sequences through the FMI 3.0 ABI, Co-Simulation with and without early
/// return and Model Exchange, for both FMUs: they end, with valid statuses.
#[test]
fn random_fmi3_call_sequences_end_with_valid_statuses() {
    let _guard = watchdog("random fmi3");
    for name in FMUS {
        for (k, interface) in ["cs", "early", "me"].into_iter().enumerate() {
            run_fmi3(name, 0x9e37_79b9 + k as u64, interface);
        }
    }
}

/// The same through the FMI 2.0 ABI, Co-Simulation and Model Exchange.
#[test]
fn random_fmi2_call_sequences_end_with_valid_statuses() {
    let _guard = watchdog("random fmi2");
    for name in FMUS {
        for (k, me) in [false, true].into_iter().enumerate() {
            run_fmi2(name, 0x7f4a_7c15 + k as u64, me);
        }
    }
}
