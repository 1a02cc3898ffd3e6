//! The C ABIs' guard, driven through the generic `ffi::fmi3` and `ffi::fmi2` functions with a
//! model that panics on demand: no panic crosses the boundary, the instance goes to Failed,
//! where Get (diagnosis), GetFMUState's refusal, Reset and FreeInstance behave as the audit
//! table in `docs/fmi-export.md` says. No hook in the shipped FMUs is needed for this: the guard
//! is generic code, the same for every model.

use std::ffi::{c_void, CStr, CString};
use std::sync::Mutex;

use aab_fmi_export::ffi::{fmi2, fmi3};
use aab_fmi_export::{instantiation_token, Model, ModelError, ModelInfo, Variable};

#[derive(Clone, Default, serde::Serialize, serde::Deserialize)]
struct Bomb {
    /// A step with `arm` above 0.5 panics inside the model.
    arm: f64,
    x: f64,
}

static INFO: ModelInfo = ModelInfo {
    model_name: "Bomb",
    model_identifier: "Bomb",
    description: "panics on demand",
    version: "1",
    author: "tests",
    default_start: 0.0,
    default_stop: 1.0,
    default_step: 1e-3,
    default_tolerance: None,
    fixed_internal_step_size: None,
    documentation_html: "",
};

static VARS: [Variable<Bomb>; 2] = [
    Variable::input(
        1,
        "arm",
        "panic when above 0.5",
        "1",
        |m| m.arm,
        |m, v| m.arm = v,
    ),
    Variable::output(2, "x", "steps taken", "1", |m| m.x),
];

impl Model for Bomb {
    fn info() -> &'static ModelInfo {
        &INFO
    }
    fn variables() -> &'static [Variable<Self>] {
        &VARS
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _t: f64, _h: f64) -> Result<(), ModelError> {
        if self.arm > 0.5 {
            panic!("boom inside the model");
        }
        self.x += 1.0;
        Ok(())
    }
}

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    _env: *mut c_void,
    _status: fmi3::fmi3Status,
    _category: *const std::ffi::c_char,
    message: *const std::ffi::c_char,
) {
    // SAFETY: the FMU passes a NUL-terminated message valid for the call.
    let m = unsafe { CStr::from_ptr(message) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push(m);
}

#[test]
fn fmi3_panic_is_caught_and_failed_allows_get_reset_and_free() {
    let name = CString::new("bomb3").unwrap();
    let token = CString::new(instantiation_token::<Bomb>()).unwrap();
    unsafe {
        let p = fmi3::instantiate_co_simulation::<Bomb>(
            name.as_ptr(),
            token.as_ptr(),
            std::ptr::null(),
            false,
            true,
            false,
            false,
            std::ptr::null(),
            0,
            std::ptr::null_mut(),
            Some(logger),
            None,
        );
        assert!(!p.is_null());
        let ok = fmi3::fmi3Status_fmi3OK;
        let err = fmi3::fmi3Status_fmi3Error;
        assert_eq!(
            fmi3::enter_initialization_mode::<Bomb>(p, false, 0.0, 0.0, false, 0.0),
            ok
        );
        assert_eq!(fmi3::exit_initialization_mode::<Bomb>(p), ok);
        assert_eq!(fmi3::set_float64::<Bomb>(p, &1, 1, &1.0, 1), ok);
        let (mut a, mut b, mut c, mut last) = (false, false, false, -1.0);
        assert_eq!(
            fmi3::do_step::<Bomb>(p, 0.0, 1e-3, true, &mut a, &mut b, &mut c, &mut last),
            err
        );
        assert_eq!(last, 0.0, "nothing moved");
        let msg = LOG.lock().unwrap().last().cloned().unwrap();
        assert!(
            msg.contains("fmi3DoStep") && msg.contains("boom inside the model"),
            "{msg}"
        );
        // Failed: Get answers (diagnosis), Set and DoStep do not, no state can be taken.
        let mut x = -1.0;
        assert_eq!(fmi3::get_float64::<Bomb>(p, &2, 1, &mut x, 1), ok);
        assert_eq!(x, 0.0);
        assert_eq!(fmi3::set_float64::<Bomb>(p, &1, 1, &0.0, 1), err);
        assert_eq!(
            fmi3::do_step::<Bomb>(p, 0.0, 1e-3, true, &mut a, &mut b, &mut c, &mut last),
            err
        );
        let mut s: *mut c_void = std::ptr::null_mut();
        assert_eq!(fmi3::get_fmu_state::<Bomb>(p, &mut s), err);
        assert!(s.is_null());
        // Reset leads out of Failed; the instance runs again.
        assert_eq!(fmi3::reset::<Bomb>(p), ok);
        assert_eq!(
            fmi3::enter_initialization_mode::<Bomb>(p, false, 0.0, 0.0, false, 0.0),
            ok
        );
        assert_eq!(fmi3::exit_initialization_mode::<Bomb>(p), ok);
        assert_eq!(
            fmi3::do_step::<Bomb>(p, 0.0, 1e-3, true, &mut a, &mut b, &mut c, &mut last),
            ok
        );
        // FreeInstance in Failed frees without complaint.
        assert_eq!(fmi3::set_float64::<Bomb>(p, &1, 1, &1.0, 1), ok);
        assert_eq!(
            fmi3::do_step::<Bomb>(p, 1e-3, 1e-3, true, &mut a, &mut b, &mut c, &mut last),
            err
        );
        fmi3::free_instance::<Bomb>(p);
        // NULL and foreign pointers are refused, not dereferenced.
        assert_eq!(fmi3::reset::<Bomb>(std::ptr::null_mut()), err);
        let mut garbage = [0u64; 64];
        assert_eq!(
            fmi3::reset::<Bomb>(garbage.as_mut_ptr() as *mut c_void),
            err
        );
    }
}

#[test]
fn fmi2_panic_is_caught_and_failed_allows_get_reset_and_free() {
    let name = CString::new("bomb2").unwrap();
    let guid = CString::new(instantiation_token::<Bomb>()).unwrap();
    // The FMI 2.0 logger is C-variadic and cannot be written in Rust: no logger here; the
    // messages are the same core's, checked above.
    let functions = fmi2::fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    unsafe {
        let p = fmi2::instantiate::<Bomb>(
            name.as_ptr(),
            fmi2::fmi2Type_fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &functions,
            0,
            1,
        );
        assert!(!p.is_null());
        let ok = fmi2::fmi2Status_fmi2OK;
        let err = fmi2::fmi2Status_fmi2Error;
        assert_eq!(fmi2::setup_experiment::<Bomb>(p, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2::enter_initialization_mode::<Bomb>(p), ok);
        assert_eq!(fmi2::exit_initialization_mode::<Bomb>(p), ok);
        assert_eq!(fmi2::set_real::<Bomb>(p, &1, 1, &1.0), ok);
        assert_eq!(fmi2::do_step::<Bomb>(p, 0.0, 1e-3, 1), err);
        let mut x = -1.0;
        assert_eq!(
            fmi2::get_real::<Bomb>(p, &2, 1, &mut x),
            ok,
            "Get in the error state"
        );
        assert_eq!(x, 0.0);
        let mut s: *mut c_void = std::ptr::null_mut();
        assert_eq!(fmi2::get_fmu_state::<Bomb>(p, &mut s), err);
        assert_eq!(fmi2::reset::<Bomb>(p), ok);
        assert_eq!(fmi2::setup_experiment::<Bomb>(p, 0, 0.0, 0.0, 0, 0.0), ok);
        assert_eq!(fmi2::enter_initialization_mode::<Bomb>(p), ok);
        assert_eq!(fmi2::exit_initialization_mode::<Bomb>(p), ok);
        assert_eq!(fmi2::do_step::<Bomb>(p, 0.0, 1e-3, 1), ok);
        assert_eq!(fmi2::set_real::<Bomb>(p, &1, 1, &1.0), ok);
        assert_eq!(fmi2::do_step::<Bomb>(p, 1e-3, 1e-3, 1), err);
        fmi2::free_instance::<Bomb>(p);
    }
}
