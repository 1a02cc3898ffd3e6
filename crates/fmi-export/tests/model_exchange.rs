//! Model Exchange through the export layer, with a small hybrid test model: a ball falling onto
//! a floor, h' = v, v' = -g, an event indicator h, and at h = 0 the bounce v ← -e v. Driven
//! through the safe core (the event loop of an importer, against the analytic bounce time) and
//! through the generic FMI 3.0 and 2.0 functions (misuse: wrong modes, sizes, NULLs, NaN,
//! the wrong interface).

use std::ffi::{c_void, CStr, CString};
use std::sync::{Mutex, OnceLock};

use aab_fmi_export::ffi::{fmi2, fmi3};
use aab_fmi_export::instance::FmiError;
use aab_fmi_export::me::check_model_exchange;
use aab_fmi_export::{
    instantiation_token, ContinuousState, EventIndicator, EventUpdate, Instance, Interface,
    MeCalls, Mode, Model, ModelError, ModelExchange, ModelExchangeModel, ModelInfo, Variable,
};

/// Gravity [m/s²] and restitution of the test ball.
const G: f64 = 9.81;
const E: f64 = 0.5;

#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
struct Ball {
    /// Initial height [m].
    h0: f64,
    h: f64,
    v: f64,
    bounces: u32,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Ball",
    model_identifier: "Ball",
    description: "bouncing ball",
    version: "1",
    author: "tests",
    default_start: 0.0,
    default_stop: 3.0,
    default_step: 1e-3,
    default_tolerance: None,
    fixed_internal_step_size: None,
    documentation_html: "",
};

static VARS: [Variable<Ball>; 2] = [
    Variable::parameter(
        1,
        "h0",
        "initial height",
        "m",
        Some(0.0),
        Some(100.0),
        |m| m.h0,
        |m, v| m.h0 = v,
    ),
    Variable::output(2, "height", "height", "m", |m| m.h),
];

fn declaration() -> &'static ModelExchange {
    static ME: OnceLock<ModelExchange> = OnceLock::new();
    ME.get_or_init(|| {
        let state = |name: &str, unit, du, nominal| ContinuousState {
            name: name.into(),
            description: format!("ball {name}"),
            unit: Some(unit),
            derivative_unit: Some(du),
            nominal,
        };
        ModelExchange::new(
            vec![state("h", "m", "m/s", 1.0), state("v", "m/s", "m/s2", 1.0)],
            vec![EventIndicator {
                name: "floor".into(),
                description: "height above the floor".into(),
            }],
            [3, 20, 30],
            false,
        )
    })
}

impl Model for Ball {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn variables() -> &'static [Variable<Self>] {
        &VARS
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.h = self.h0;
        self.v = 0.0;
        Ok(())
    }
    fn do_step(&mut self, _t: f64, h: f64) -> Result<(), ModelError> {
        self.v -= G * h;
        self.h += self.v * h;
        Ok(())
    }
    const MODEL_EXCHANGE: Option<MeCalls<Self>> = Some(MeCalls::of());
}

impl ModelExchangeModel for Ball {
    fn declaration() -> &'static ModelExchange {
        declaration()
    }
    /// A limit of the ME formulation alone, to test the hook: Co-Simulation takes any h0.
    fn prepare_model_exchange(&mut self) -> Result<(), ModelError> {
        if self.h0 > 50.0 {
            return Err(ModelError::InvalidParameter {
                name: "h0".into(),
                value: self.h0.to_string(),
                reason: "Model Exchange takes at most 50 m".into(),
            });
        }
        Ok(())
    }
    fn n_continuous_states(&self) -> usize {
        2
    }
    fn continuous_states(&self, x: &mut [f64]) {
        x.copy_from_slice(&[self.h, self.v]);
    }
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        [self.h, self.v] = [x[0], x[1]];
        Ok(())
    }
    fn derivatives(&self, _t: f64, dx: &mut [f64]) -> Result<(), ModelError> {
        dx.copy_from_slice(&[self.v, -G]);
        Ok(())
    }
    fn event_indicators(&self, _t: f64, z: &mut [f64]) -> Result<(), ModelError> {
        z[0] = self.h;
        Ok(())
    }
    fn update_discrete_states(&mut self, _t: f64) -> Result<EventUpdate, ModelError> {
        let bounce = self.h <= 0.0 && self.v < 0.0;
        if bounce {
            self.h = 0.0;
            self.v *= -E;
            self.bounces += 1;
        }
        Ok(EventUpdate {
            values_of_continuous_states_changed: bounce,
            ..EventUpdate::default()
        })
    }
}

fn me_instance() -> Instance<Ball> {
    Instance::<Ball>::with_interface(
        Interface::ModelExchange,
        "ball",
        &instantiation_token::<Ball>(),
        false,
        None,
    )
    .map_err(|(e, _)| e)
    .unwrap()
}

fn in_event_mode(h0: f64) -> Instance<Ball> {
    let mut i = me_instance();
    i.set_float64(&[1], &[h0]).unwrap();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    i.exit_initialization_mode().unwrap();
    assert_eq!(i.mode(), Mode::EventMode);
    i
}

#[test]
fn the_declaration_is_consistent_with_the_table() {
    check_model_exchange::<Ball>().unwrap();
}

/// An importer's loop (explicit Euler with the event located by bisection on the indicator)
/// finds the first bounce at the analytic t₁ = √(2 h₀/g) and the second at t₁ (1 + 2e).
/// Euler's error in h over a fall is ½ g h_step t = 1.4e-5 m at h_step = 1e-6 s, moving the
/// located time by that over v ≈ 4.4 m/s, 3e-6 s; the bisection resolves to 1e-9 s. 1e-5 s
/// covers both.
#[test]
fn an_importer_loop_finds_the_analytic_bounce_times() {
    let h0 = 1.0;
    let mut i = in_event_mode(h0);
    let u = i.update_discrete_states().unwrap();
    assert_eq!(u, EventUpdate::default());
    i.enter_continuous_time_mode().unwrap();
    let dt = 1e-6;
    let mut t = 0.0;
    let (mut x, mut dx, mut z) = ([0.0; 2], [0.0; 2], [0.0; 1]);
    let mut events = Vec::new();
    while events.len() < 2 && t < 2.0 {
        i.get_continuous_states(&mut x).unwrap();
        i.get_derivatives(&mut dx).unwrap();
        let trial = [x[0] + dt * dx[0], x[1] + dt * dx[1]];
        i.set_time(t + dt).unwrap();
        i.set_continuous_states(&trial).unwrap();
        i.get_event_indicators(&mut z).unwrap();
        if z[0] < 0.0 {
            // Bisect the crossing inside the step (the state is linear in the fraction).
            let (mut lo, mut hi) = (0.0, 1.0);
            while (hi - lo) * dt > 1e-9 {
                let mid = 0.5 * (lo + hi);
                i.set_continuous_states(&[x[0] + mid * dt * dx[0], x[1] + mid * dt * dx[1]])
                    .unwrap();
                i.get_event_indicators(&mut z).unwrap();
                if z[0] < 0.0 {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            i.set_time(t + hi * dt).unwrap();
            i.set_continuous_states(&[x[0] + hi * dt * dx[0], x[1] + hi * dt * dx[1]])
                .unwrap();
            t += hi * dt;
            i.enter_event_mode().unwrap();
            let u = i.update_discrete_states().unwrap();
            assert!(u.values_of_continuous_states_changed);
            assert!(!u.discrete_states_need_update);
            i.enter_continuous_time_mode().unwrap();
            events.push(t);
        } else {
            t += dt;
            assert!(!i.completed_integrator_step().unwrap());
        }
    }
    let t1 = (2.0 * h0 / G).sqrt();
    assert!((events[0] - t1).abs() < 1e-5, "{events:?} vs {t1}");
    assert!(
        (events[1] - t1 * (1.0 + 2.0 * E)).abs() < 1e-5,
        "{events:?}"
    );
    assert_eq!(i.model().bounces, 2);
    // The states read as variables are the same numbers.
    let mut by_vr = [0.0; 4];
    i.get_float64(&[3, 4, 21, 30], &mut by_vr).unwrap();
    i.get_continuous_states(&mut x).unwrap();
    assert_eq!(&by_vr[..2], &x);
    assert_eq!(by_vr[2], -G);
    assert_eq!(by_vr[3], x[0]);
}

#[test]
fn derivatives_in_initialization_follow_the_parameters_set_so_far() {
    let mut i = me_instance();
    i.enter_initialization_mode(None, 0.0, None).unwrap();
    i.set_float64(&[1], &[2.5]).unwrap();
    let mut x = [0.0; 2];
    i.get_continuous_states(&mut x).unwrap();
    assert_eq!(x, [2.5, 0.0]);
    let mut dx = [0.0; 2];
    i.get_derivatives(&mut dx).unwrap();
    assert_eq!(dx, [0.0, -G]);
}

/// Every call in a mode the standard does not allow, with the wrong size, or with a value that
/// is not finite: refused, nothing changed.
#[test]
fn misuse_of_the_model_exchange_calls_is_refused_and_changes_nothing() {
    let mut i = me_instance();
    let mut x = [0.0; 2];
    // Before initialization: no states to read, no derivatives, no continuous-time calls.
    assert!(matches!(
        i.get_derivatives(&mut x),
        Err(FmiError::IllegalCall { .. })
    ));
    assert!(i.get_continuous_states(&mut x).is_err());
    assert!(i.enter_continuous_time_mode().is_err());
    assert!(i.set_time(0.1).is_err());
    // The nominals and the counts are known from instantiation on.
    i.get_nominals(&mut x).unwrap();
    assert_eq!(x, [1.0, 1.0]);
    assert_eq!(i.number_of_continuous_states().unwrap(), 2);
    assert_eq!(i.number_of_event_indicators().unwrap(), 1);

    let mut i = in_event_mode(1.0);
    // Event Mode: no integrator step here; states may be re-set (the next update follows them).
    i.set_continuous_states(&[1.0, 0.0]).unwrap();
    assert!(i.completed_integrator_step().is_err());
    assert!(i.do_step(0.0, 1e-3).is_err());
    i.enter_continuous_time_mode().unwrap();
    assert!(i.update_discrete_states().is_err());
    // Wrong sizes, NaN, infinities: refused, the state as it was.
    let before = *i.model();
    assert!(i.set_continuous_states(&[0.5]).is_err());
    assert!(i.set_continuous_states(&[0.5, 0.0, 1.0]).is_err());
    assert!(i.set_continuous_states(&[f64::NAN, 0.0]).is_err());
    assert!(i.set_continuous_states(&[0.5, f64::INFINITY]).is_err());
    assert!(i.get_derivatives(&mut [0.0; 3]).is_err());
    assert!(i.get_event_indicators(&mut [0.0; 2]).is_err());
    assert!(i.get_event_indicators(&mut []).is_err());
    assert!(i.get_nominals(&mut [0.0; 1]).is_err());
    assert!(i.set_time(f64::NAN).is_err());
    assert!(i.set_time(-1.0).is_err());
    // Through the variables: a state is settable here, a derivative or an indicator never.
    assert!(i.set_float64(&[20], &[1.0]).is_err());
    assert!(i.set_float64(&[30], &[1.0]).is_err());
    assert!(i.set_float64(&[3, 4], &[0.5, f64::NAN]).is_err());
    assert!(i.set_float64(&[3, 1], &[0.5, 3.0]).is_err(), "h0 is fixed");
    assert!(i.get_int32(&[3], &mut [0]).is_err());
    assert_eq!(before, *i.model());
    i.set_float64(&[4], &[-2.0]).unwrap();
    assert_eq!(i.model().v, -2.0);
}

#[test]
fn a_co_simulation_instance_refuses_model_exchange_calls_and_states_cross_no_interface() {
    let mut cs = Instance::<Ball>::new("cs", &instantiation_token::<Ball>(), false, None)
        .map_err(|(e, _)| e)
        .unwrap();
    cs.enter_initialization_mode(None, 0.0, None).unwrap();
    cs.exit_initialization_mode().unwrap();
    assert_eq!(cs.mode(), Mode::StepMode);
    assert!(cs.enter_event_mode().is_err());
    assert!(cs.set_continuous_states(&[0.0, 0.0]).is_err());
    assert!(cs.get_derivatives(&mut [0.0; 2]).is_err());
    // A Co-Simulation importer may still read the states as variables.
    let mut x = [0.0; 2];
    cs.get_float64(&[3, 21], &mut x).unwrap();
    assert_eq!(x, [0.0, -G]);
    // A state taken in Step Mode does not fit a Model Exchange instance, nor the other way.
    let step_state = cs.get_state().unwrap();
    let mut me = in_event_mode(1.0);
    assert!(matches!(
        me.set_state(&step_state),
        Err(FmiError::BadState(_))
    ));
    let event_state = me.get_state().unwrap();
    assert!(cs.set_state(&event_state).is_err());
    assert_eq!(cs.mode(), Mode::StepMode);
    me.set_state(&event_state).unwrap();
}

// The C functions: NULLs, the wrong interface, pointers of the other version.

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger3(
    _env: *mut c_void,
    _status: fmi3::fmi3Status,
    _category: *const std::ffi::c_char,
    message: *const std::ffi::c_char,
) {
    // SAFETY: the FMU passes NUL-terminated strings.
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(m);
}

fn logged(needle: &str) -> bool {
    LOG.lock().unwrap().iter().any(|m| m.contains(needle))
}

#[test]
fn fmi3_model_exchange_through_the_c_functions() {
    use fmi3::*;
    let token = CString::new(instantiation_token::<Ball>()).unwrap();
    let name = CString::new("ball").unwrap();
    // SAFETY: valid strings, a logger that accepts any call; the instance is used and freed
    // below by this thread only.
    unsafe {
        let inst = instantiate_model_exchange::<Ball>(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            std::ptr::null_mut(),
            Some(logger3),
        );
        assert!(!inst.is_null());
        let mut n = 0usize;
        assert_eq!(
            get_number::<Ball>(inst, "n", &mut n, Instance::number_of_continuous_states),
            fmi3Status_fmi3OK
        );
        assert_eq!(n, 2);
        assert_eq!(
            get_number::<Ball>(
                inst,
                "n",
                std::ptr::null_mut(),
                Instance::number_of_event_indicators
            ),
            fmi3Status_fmi3Error
        );
        assert_eq!(
            enter_initialization_mode::<Ball>(inst, false, 0.0, 0.0, false, 0.0),
            fmi3Status_fmi3OK
        );
        assert_eq!(exit_initialization_mode::<Ball>(inst), fmi3Status_fmi3OK);
        let mut flags = [true; 5];
        let mut next = 1.0;
        let [a, b, c, d, e] = &mut flags;
        assert_eq!(
            update_discrete_states::<Ball>(inst, a, b, c, d, e, &mut next),
            fmi3Status_fmi3OK
        );
        assert_eq!(flags, [false; 5]);
        let [a, b, c, d, e] = &mut flags;
        assert_eq!(
            update_discrete_states::<Ball>(inst, a, b, c, d, e, std::ptr::null_mut()),
            fmi3Status_fmi3Error
        );
        assert!(logged("nextEventTime"));
        assert_eq!(enter_continuous_time_mode::<Ball>(inst), fmi3Status_fmi3OK);
        assert_eq!(
            set_continuous_states::<Ball>(inst, std::ptr::null(), 2),
            fmi3Status_fmi3Error
        );
        let x = [0.5, f64::NAN];
        assert_eq!(
            set_continuous_states::<Ball>(inst, x.as_ptr(), 2),
            fmi3Status_fmi3Error
        );
        assert!(logged("not a finite number"));
        let mut dx = [0.0; 2];
        assert_eq!(
            get_me_array::<Ball>(inst, "d", dx.as_mut_ptr(), 2, Instance::get_derivatives),
            fmi3Status_fmi3OK
        );
        assert_eq!(dx, [0.0, -G]);
        let (mut ev, mut term) = (true, true);
        assert_eq!(
            completed_integrator_step::<Ball>(inst, true, &mut ev, &mut term),
            fmi3Status_fmi3OK
        );
        assert!(!ev && !term);
        // Co-Simulation's step on a Model Exchange instance.
        let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
        assert_eq!(
            do_step::<Ball>(inst, 0.0, 1e-3, true, &mut a, &mut b, &mut c, &mut t),
            fmi3Status_fmi3Error
        );
        // The FMI 2.0 functions refuse an FMI 3.0 instance.
        assert_eq!(
            fmi2::enter_event_mode::<Ball>(inst),
            fmi2::fmi2Status_fmi2Error
        );
        assert_eq!(terminate::<Ball>(inst), fmi3Status_fmi3OK);
        free_instance::<Ball>(inst);
    }
}

#[test]
fn fmi2_model_exchange_through_the_c_functions() {
    use fmi2::*;
    let guid = CString::new(instantiation_token::<Ball>()).unwrap();
    let name = CString::new("ball").unwrap();
    let functions = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    // SAFETY: as in the FMI 3.0 test.
    unsafe {
        let c = instantiate::<Ball>(
            name.as_ptr(),
            fmi2Type_fmi2ModelExchange,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        );
        assert!(!c.is_null());
        assert_eq!(enter_initialization_mode::<Ball>(c), fmi2Status_fmi2OK);
        assert_eq!(exit_initialization_mode::<Ball>(c), fmi2Status_fmi2OK);
        assert_eq!(
            new_discrete_states::<Ball>(c, std::ptr::null_mut()),
            fmi2Status_fmi2Error
        );
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 1,
            terminateSimulation: 1,
            nominalsOfContinuousStatesChanged: 1,
            valuesOfContinuousStatesChanged: 1,
            nextEventTimeDefined: 1,
            nextEventTime: 9.0,
        };
        assert_eq!(new_discrete_states::<Ball>(c, &mut info), fmi2Status_fmi2OK);
        assert_eq!(
            (info.newDiscreteStatesNeeded, info.nextEventTimeDefined),
            (0, 0)
        );
        assert_eq!(enter_continuous_time_mode::<Ball>(c), fmi2Status_fmi2OK);
        assert_eq!(set_time::<Ball>(c, 0.25), fmi2Status_fmi2OK);
        let x = [-0.1, -3.0];
        assert_eq!(
            set_continuous_states::<Ball>(c, x.as_ptr(), 2),
            fmi2Status_fmi2OK
        );
        let mut z = [0.0; 1];
        assert_eq!(
            get_me_array::<Ball>(c, "z", z.as_mut_ptr(), 1, Instance::get_event_indicators),
            fmi2Status_fmi2OK
        );
        assert_eq!(z, [-0.1]);
        assert_eq!(
            get_me_array::<Ball>(c, "z", z.as_mut_ptr(), 0, Instance::get_event_indicators),
            fmi2Status_fmi2Error
        );
        assert_eq!(enter_event_mode::<Ball>(c), fmi2Status_fmi2OK);
        assert_eq!(new_discrete_states::<Ball>(c, &mut info), fmi2Status_fmi2OK);
        assert_eq!(info.valuesOfContinuousStatesChanged, 1);
        let mut x = [0.0; 2];
        assert_eq!(
            get_me_array::<Ball>(c, "x", x.as_mut_ptr(), 2, Instance::get_continuous_states),
            fmi2Status_fmi2OK
        );
        assert_eq!(x, [0.0, 1.5]);
        assert_eq!(do_step::<Ball>(c, 0.25, 1e-3, 1), fmi2Status_fmi2Error);
        // An unknown fmuType is refused at instantiation.
        let bad = instantiate::<Ball>(
            name.as_ptr(),
            7,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            0,
        );
        assert!(bad.is_null());
        free_instance::<Ball>(c);
    }
}

#[test]
fn both_descriptions_declare_the_states_derivatives_and_indicators() {
    let xml3 = aab_fmi_export::xml::model_description::<Ball>();
    assert!(xml3.contains("<ModelExchange modelIdentifier=\"Ball\""));
    assert!(xml3.contains("name=\"der(h)\" valueReference=\"20\""));
    assert!(xml3.contains("derivative=\"3\""));
    assert!(xml3.contains("<ContinuousStateDerivative valueReference=\"21\"/>"));
    assert!(xml3.contains("<EventIndicator valueReference=\"30\"/>"));
    let xml2 = aab_fmi_export::xml::model_description_fmi2::<Ball>();
    assert!(xml2.contains("numberOfEventIndicators=\"1\""));
    assert!(xml2.contains("<ModelExchange modelIdentifier=\"Ball\""));
    // h0 1, height 2, h 3, v 4, der(h) 5: der(h) is the derivative of index 3; no `time` row.
    assert!(!xml2.contains("name=\"time\""));
    assert!(
        xml2.contains("<Real derivative=\"3\" unit=\"m/s\"/>"),
        "{xml2}"
    );
    assert!(
        xml2.contains("<Derivatives>\n      <Unknown index=\"5\"/>"),
        "{xml2}"
    );
}

#[test]
fn the_documentation_lists_the_states_and_indicators() {
    let html = aab_fmi_export::package::documentation_html::<Ball>();
    assert!(html.contains("Model Exchange: 2 continuous states, 1 event indicators"));
    assert!(html.contains(
        "<tr><td><code>v</code></td><td>4</td><td>m/s</td><td>1</td><td><code>der(v)</code> (21)</td>"
    ));
    assert!(html.contains("<td><code>floor</code></td><td>30</td>"));
}

#[test]
fn what_model_exchange_refuses_leaves_the_instance_in_initialization() {
    let mut me = me_instance();
    me.set_float64(&[1], &[60.0]).unwrap();
    me.enter_initialization_mode(None, 0.0, None).unwrap();
    assert!(me.get_derivatives(&mut [0.0; 2]).is_err());
    let e = me.exit_initialization_mode().unwrap_err().to_string();
    assert!(e.contains("at most 50 m"), "{e}");
    assert_eq!(me.mode(), Mode::InitializationMode);
    me.set_float64(&[1], &[40.0]).unwrap();
    me.exit_initialization_mode().unwrap();
    let mut cs = Instance::<Ball>::new("cs", &instantiation_token::<Ball>(), false, None)
        .map_err(|(e, _)| e)
        .unwrap();
    cs.set_float64(&[1], &[60.0]).unwrap();
    cs.enter_initialization_mode(None, 0.0, None).unwrap();
    cs.exit_initialization_mode().unwrap();
}

/// A state value reference beyond the description's variable count is refused at packing:
/// OMSimulator's FMI 3.0 import writes at that position (see `check_model_exchange`).
#[test]
fn state_value_references_stay_below_the_variable_count() {
    let me = declaration();
    let n_variables = 1 + VARS.len() + 2 * me.n_states() + me.n_indicators();
    assert!(me.state_vr as usize + me.n_states() <= n_variables);
}
