//! Model Exchange of both FMUs through their C ABIs, as an importer calls it: the counts agree
//! with the model description, and every misuse (wrong mode, wrong size, NULL, NaN, the wrong
//! interface) is refused with a message and changes nothing. The physics of Model Exchange
//! against Co-Simulation is in `fmu_bearing_me.rs` and `fmu_rotor_me.rs` (fmpy, CVode).

mod fmu_common;

use fmu_common::*;

const FMUS: [&str; 2] = ["ActiveAuxiliaryBearing", "RotorAMB"];

/// `count(<tag>)` of the FMI 3.0 model description.
fn count(xml: &str, tag: &str) -> usize {
    xml.matches(&format!("<{tag} ")).count()
}

struct Me<'a> {
    i: Inst<'a>,
    nx: usize,
    nz: usize,
}

impl<'a> Me<'a> {
    fn new(fmu: &'a Fmu) -> Me<'a> {
        let i = fmu.instantiate_me("me").expect("Model Exchange instance");
        let (mut nx, mut nz) = (usize::MAX, usize::MAX);
        unsafe {
            assert_eq!(fmu.lib.fmi3GetNumberOfContinuousStates(i.ptr, &mut nx), OK);
            assert_eq!(fmu.lib.fmi3GetNumberOfEventIndicators(i.ptr, &mut nz), OK);
        }
        Me { i, nx, nz }
    }
    fn lib(&self) -> &Fmi3Binding {
        &self.i.fmu.lib
    }
    fn states(&self) -> (fmi3Status, Vec<f64>) {
        let mut x = vec![0.0; self.nx];
        let s = unsafe {
            self.lib()
                .fmi3GetContinuousStates(self.i.ptr, x.as_mut_ptr(), x.len())
        };
        (s, x)
    }
    fn derivatives(&self) -> (fmi3Status, Vec<f64>) {
        let mut dx = vec![0.0; self.nx];
        let s = unsafe {
            self.lib()
                .fmi3GetContinuousStateDerivatives(self.i.ptr, dx.as_mut_ptr(), dx.len())
        };
        (s, dx)
    }
    fn set_states(&self, x: &[f64]) -> fmi3Status {
        unsafe {
            self.lib()
                .fmi3SetContinuousStates(self.i.ptr, x.as_ptr(), x.len())
        }
    }
    fn update(&self) -> fmi3Status {
        let mut f = [false; 5];
        let mut next = 0.0;
        let [a, b, c, d, e] = &mut f;
        unsafe {
            self.lib()
                .fmi3UpdateDiscreteStates(self.i.ptr, a, b, c, d, e, &mut next)
        }
    }
}

#[test]
fn the_counts_are_those_of_the_model_description() {
    for name in FMUS {
        let fmu = Fmu::load(name);
        let me = Me::new(&fmu);
        assert_eq!(
            me.nx,
            count(&fmu.xml, "ContinuousStateDerivative"),
            "{name}"
        );
        assert_eq!(me.nz, count(&fmu.xml, "EventIndicator"), "{name}");
        assert!(me.nx > 0 && me.nz > 0, "{name}");
        assert!(
            fmu.xml.contains("<ModelExchange modelIdentifier="),
            "{name}"
        );
        // The nominals are positive and known before initialization.
        let mut n = vec![0.0; me.nx];
        let s = unsafe {
            fmu.lib
                .fmi3GetNominalsOfContinuousStates(me.i.ptr, n.as_mut_ptr(), n.len())
        };
        assert_eq!(s, OK, "{name}");
        assert!(n.iter().all(|v| v.is_finite() && *v > 0.0), "{name}: {n:?}");
    }
}

#[test]
fn model_exchange_misuse_is_refused_with_a_message_and_changes_nothing() {
    for name in FMUS {
        let fmu = Fmu::load(name);
        let me = Me::new(&fmu);
        let lib = &fmu.lib;
        let p = me.i.ptr;
        // Before initialization: no derivatives, no continuous-time calls, no step.
        assert_eq!(me.derivatives().0, ERROR, "{name}");
        assert!(me.i.last_message().contains("GetDerivatives"), "{name}");
        assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(p) }, ERROR);
        assert_eq!(me.i.step(0.0, 1e-5), ERROR, "{name}: DoStep on ME");
        me.i.init();
        // Event Mode: no integrator step yet.
        let (s, x0) = me.states();
        assert_eq!(s, OK, "{name}");
        // Re-setting the states in Event Mode is accepted (OpenModelica's FMI 2.0 import does).
        assert_eq!(me.set_states(&x0), OK, "{name}");
        let (mut ev, mut term) = (false, false);
        assert_eq!(
            unsafe { lib.fmi3CompletedIntegratorStep(p, true, &mut ev, &mut term) },
            ERROR,
            "{name}"
        );
        assert_eq!(me.update(), OK, "{name}: {:?}", me.i.messages());
        assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(p) }, OK);
        let (_, x0) = me.states();
        let (s, dx0) = me.derivatives();
        assert_eq!(s, OK, "{name}");
        assert!(dx0.iter().all(|v| v.is_finite()), "{name}");
        // Wrong sizes, NULL, NaN and infinities: refused, nothing changed.
        let mut longer = x0.clone();
        longer.push(0.0);
        assert_eq!(me.set_states(&longer), ERROR, "{name}");
        assert!(me.i.last_message().contains("elements"), "{name}");
        assert_eq!(me.set_states(&x0[1..]), ERROR, "{name}");
        assert_eq!(
            unsafe { lib.fmi3SetContinuousStates(p, std::ptr::null(), me.nx) },
            ERROR
        );
        for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let mut x = x0.clone();
            x[me.nx / 2] = bad;
            assert_eq!(me.set_states(&x), ERROR, "{name}");
            assert!(me.i.last_message().contains("finite"), "{name}");
        }
        assert_eq!(
            me.states().1,
            x0,
            "{name}: a refused set changed the states"
        );
        assert_eq!(me.derivatives().1, dx0, "{name}");
        let mut z = vec![0.0; me.nz + 1];
        assert_eq!(
            unsafe { lib.fmi3GetEventIndicators(p, z.as_mut_ptr(), me.nz + 1) },
            ERROR
        );
        assert_eq!(
            unsafe { lib.fmi3GetEventIndicators(p, z.as_mut_ptr(), me.nz - 1) },
            ERROR
        );
        assert_eq!(
            unsafe { lib.fmi3GetEventIndicators(p, z.as_mut_ptr(), me.nz) },
            OK
        );
        assert!(z[..me.nz].iter().all(|v| v.is_finite()), "{name}: {z:?}");
        let mut d = vec![0.0; me.nx];
        assert_eq!(
            unsafe { lib.fmi3GetContinuousStateDerivatives(p, d.as_mut_ptr(), me.nx - 1) },
            ERROR
        );
        assert_eq!(unsafe { lib.fmi3SetTime(p, f64::NAN) }, ERROR);
        assert_eq!(unsafe { lib.fmi3SetTime(p, -1.0) }, ERROR);
        assert_eq!(
            me.update(),
            ERROR,
            "{name}: UpdateDiscreteStates outside Event Mode"
        );
        // The states set back, an accepted integrator step, Event Mode, and terminate.
        assert_eq!(unsafe { lib.fmi3SetTime(p, 1e-6) }, OK);
        assert_eq!(me.set_states(&x0), OK, "{name}");
        assert_eq!(
            unsafe { lib.fmi3CompletedIntegratorStep(p, true, &mut ev, &mut term) },
            OK
        );
        assert!(!term, "{name}");
        assert_eq!(unsafe { lib.fmi3EnterEventMode(p) }, OK);
        assert_eq!(me.update(), OK, "{name}");
        assert_eq!(unsafe { lib.fmi3Terminate(p) }, OK);
    }
}

#[test]
fn a_co_simulation_instance_refuses_the_model_exchange_calls() {
    for name in FMUS {
        let fmu = Fmu::load(name);
        let i = fmu.instantiate("cs");
        i.init();
        let mut x = vec![0.0; 4];
        assert_eq!(
            unsafe { fmu.lib.fmi3GetContinuousStates(i.ptr, x.as_mut_ptr(), 4) },
            ERROR
        );
        assert!(i.last_message().contains("Co-Simulation"), "{name}");
        assert_eq!(unsafe { fmu.lib.fmi3EnterEventMode(i.ptr) }, ERROR);
        assert_eq!(i.step(0.0, 1e-5), OK, "{name}");
    }
}

#[test]
fn fmi2_model_exchange_instances_run_the_same_calls() {
    use fmu_common::fmi2::*;
    for name in FMUS {
        let f = Fmu2::load(name);
        let cb = Fmu2::callbacks();
        let inst = f
            .instantiate_with("me2", fmi2Type_fmi2ModelExchange, &f.guid(), Some(&cb))
            .expect("FMI 2.0 Model Exchange instance");
        inst.init();
        let n = f.xml.matches("derivative=\"").count();
        assert!(n > 0, "{name}");
        let c = inst.c;
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        unsafe {
            assert_eq!(f.lib.fmi2NewDiscreteStates(c, &mut info), OK);
            assert_eq!(f.lib.fmi2EnterContinuousTimeMode(c), OK);
            let mut x = vec![0.0; n];
            assert_eq!(f.lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), n), OK);
            assert_eq!(
                f.lib.fmi2GetContinuousStates(c, x.as_mut_ptr(), n + 1),
                ERROR
            );
            let mut dx = vec![0.0; n];
            assert_eq!(f.lib.fmi2GetDerivatives(c, dx.as_mut_ptr(), n), OK);
            assert!(dx.iter().all(|v| v.is_finite()), "{name}");
            x[0] = f64::NAN;
            assert_eq!(f.lib.fmi2SetContinuousStates(c, x.as_ptr(), n), ERROR);
            assert_eq!(f.lib.fmi2DoStep(c, 0.0, 1e-5, 1), ERROR);
        }
    }
}

/// Issue 27: the once-per-episode warnings come out of Model Exchange too, at the instants the
/// importer has accepted a state: a completed integrator step and an event update (as at the
/// end of a Co-Simulation step), answered Warning with the function, the time and the value in
/// the log. The bearing's stack xNeg set 200 µm into its line, twice its 100 µm free stroke:
/// one Warning, none while it stays there, one again after a return within the stroke. FMI 3.0
/// and FMI 2.0.
#[test]
fn the_validity_warnings_come_out_of_model_exchange_steps_and_event_updates() {
    let warning = fmi3Status_fmi3Warning;
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    let me = Me::new(&fmu);
    let (lib, p) = (&fmu.lib, me.i.ptr);
    me.i.init();
    assert_eq!(me.update(), OK, "at rest: {:?}", me.i.messages());
    assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(p) }, OK);
    let (_, rest) = me.states();
    // State 0 is state.xNeg.stack.x (the module documentation of the bearing's me.rs).
    let mut beyond = rest.clone();
    beyond[0] = 2e-4;
    let completed = || {
        let (mut ev, mut term) = (false, false);
        unsafe { lib.fmi3CompletedIntegratorStep(p, true, &mut ev, &mut term) }
    };
    assert_eq!(completed(), OK, "{:?}", me.i.messages());
    assert_eq!(unsafe { lib.fmi3SetTime(p, 1e-4) }, OK);
    assert_eq!(me.set_states(&beyond), OK);
    me.i.clear_log();
    assert_eq!(completed(), warning);
    let said = me.i.messages().join("\n");
    assert!(
        said.contains("fmi3CompletedIntegratorStep at t = 0.0001")
            && said.contains("piezo stack xNeg")
            && said.contains("validity.stroke.xNeg"),
        "{said}"
    );
    let vr = fmu.vr("validity.stroke.xNeg");
    let (s, v) = me.i.get(&[vr]);
    // 2e-4 m over 1e-4 m, to round-off.
    assert!(s == OK && (v[0] - 2.0).abs() < 1e-12, "{s} {v:?}");
    // The same episode: OK, in an event update too.
    assert_eq!(completed(), OK);
    assert_eq!(unsafe { lib.fmi3EnterEventMode(p) }, OK);
    assert_eq!(me.update(), OK);
    assert_eq!(unsafe { lib.fmi3EnterContinuousTimeMode(p) }, OK);
    assert_eq!(me.set_states(&rest), OK);
    assert_eq!(completed(), OK);
    // A new episode, met at an event update.
    assert_eq!(unsafe { lib.fmi3EnterEventMode(p) }, OK);
    assert_eq!(me.set_states(&beyond), OK);
    me.i.clear_log();
    assert_eq!(me.update(), warning);
    assert!(
        me.i.last_message()
            .contains("fmi3UpdateDiscreteStates at t = 0.0001"),
        "{:?}",
        me.i.messages()
    );

    use fmu_common::fmi2::*;
    let f = Fmu2::load("ActiveAuxiliaryBearing");
    let cb = Fmu2::callbacks();
    let inst = f
        .instantiate_with(
            "me2-warning",
            fmi2Type_fmi2ModelExchange,
            &f.guid(),
            Some(&cb),
        )
        .expect("FMI 2.0 Model Exchange instance");
    inst.init();
    let c = inst.c;
    let mut info = fmi2EventInfo {
        newDiscreteStatesNeeded: 0,
        terminateSimulation: 0,
        nominalsOfContinuousStatesChanged: 0,
        valuesOfContinuousStatesChanged: 0,
        nextEventTimeDefined: 0,
        nextEventTime: 0.0,
    };
    let n = rest.len();
    let completed2 = || {
        let (mut ev, mut term) = (0, 0);
        unsafe { f.lib.fmi2CompletedIntegratorStep(c, 1, &mut ev, &mut term) }
    };
    unsafe {
        assert_eq!(f.lib.fmi2NewDiscreteStates(c, &mut info), OK);
        assert_eq!(f.lib.fmi2EnterContinuousTimeMode(c), OK);
        assert_eq!(completed2(), OK);
        assert_eq!(f.lib.fmi2SetTime(c, 2e-4), OK);
        assert_eq!(f.lib.fmi2SetContinuousStates(c, beyond.as_ptr(), n), OK);
        assert_eq!(completed2(), WARNING);
        assert!(
            inst.last_message()
                .contains("fmi2CompletedIntegratorStep at t = 0.0002"),
            "{}",
            inst.last_message()
        );
        assert_eq!(completed2(), OK);
        assert_eq!(f.lib.fmi2SetContinuousStates(c, rest.as_ptr(), n), OK);
        assert_eq!(completed2(), OK);
        assert_eq!(f.lib.fmi2EnterEventMode(c), OK);
        assert_eq!(f.lib.fmi2SetContinuousStates(c, beyond.as_ptr(), n), OK);
        assert_eq!(f.lib.fmi2NewDiscreteStates(c, &mut info), WARNING);
        assert!(
            inst.last_message().contains("fmi2NewDiscreteStates"),
            "{}",
            inst.last_message()
        );
    }
}
