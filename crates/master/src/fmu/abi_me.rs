//! The Model Exchange calls of both C ABIs (FMI 3.0 2.3.2 / 3.2, FMI 2.0 3.2), behind the same
//! method names on `Abi3` and `Abi2`, as `abi3.rs` and `abi2.rs` do for Co-Simulation. The life
//! cycle and its checks live in `me.rs`.

use std::ffi::{c_int, c_void, CStr, CString};
use std::path::Path;

use fmi_sys::fmi2 as sys2;

use super::abi2::{self, Abi2, Callbacks};
use super::abi3::{self, Abi3, Call};
use super::log::LogEnv;
use super::model_description::ModelDescription;
use crate::error::{Error, Result};

/// What an event update reports (`fmi3UpdateDiscreteStates`, FMI 2.0's `fmi2EventInfo`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct EventInfo {
    pub discrete_states_need_update: bool,
    pub terminate_simulation: bool,
    pub(crate) nominals_changed: bool,
    pub(crate) values_changed: bool,
    pub next_event_time: Option<f64>,
}

macro_rules! check_symbols {
    ($b:expr, $missing:ident, $($name:ident),* $(,)?) => {
        $( if $b.$name.is_err() { $missing.push(stringify!($name).to_string()); } )*
    };
}

fn missing_error(md: &ModelDescription, fmu: &Path, missing: Vec<String>) -> Result<()> {
    if missing.is_empty() {
        Ok(())
    } else {
        Err(Error::MissingSymbols {
            path: fmu.to_path_buf(),
            version: md.version,
            missing,
        })
    }
}

/// The resource directory with a trailing separator (FMI 3.0 `resourcePath`: `/` on Unix,
/// `\` on Windows).
pub(super) fn resource_path(dir: &Path) -> Result<CString> {
    let mut res = dir.to_string_lossy().into_owned();
    if !res.ends_with(std::path::MAIN_SEPARATOR) {
        res.push(std::path::MAIN_SEPARATOR);
    }
    CString::new(res).map_err(|_| Error::system("resource path contains NUL"))
}

impl Abi3 {
    /// Every Model Exchange function the master calls is there.
    pub(crate) fn check_me_symbols(&self, md: &ModelDescription, fmu: &Path) -> Result<()> {
        let b = &self.b;
        let mut missing = Vec::new();
        check_symbols!(
            b,
            missing,
            fmi3InstantiateModelExchange,
            fmi3EnterEventMode,
            fmi3UpdateDiscreteStates,
            fmi3EnterContinuousTimeMode,
            fmi3CompletedIntegratorStep,
            fmi3SetTime,
            fmi3SetContinuousStates,
            fmi3GetContinuousStates,
            fmi3GetContinuousStateDerivatives,
            fmi3GetEventIndicators,
            fmi3GetNominalsOfContinuousStates,
        );
        missing_error(md, fmu, missing)
    }

    /// `fmi3InstantiateModelExchange`; null when the FMU refuses.
    ///
    /// # Safety
    /// `env` must stay where it is until after `free_instance` of the returned instance; the
    /// ME symbols were checked (`check_me_symbols`).
    pub(super) unsafe fn instantiate_me(
        &self,
        name: &CStr,
        token: &CStr,
        resource_dir: &Path,
        env: &LogEnv,
    ) -> Result<*mut c_void> {
        let res = resource_path(resource_dir)?;
        // SAFETY: valid strings for the call; env outlives the instance (the caller's contract).
        Ok(unsafe {
            self.b.fmi3InstantiateModelExchange(
                name.as_ptr(),
                token.as_ptr(),
                res.as_ptr(),
                false,
                env.verbose,
                env as *const LogEnv as *mut c_void,
                Some(abi3::log_message),
            )
        })
    }

    /// # Safety
    /// `c` is a live ME instance of this binary (so for every method below).
    pub(super) unsafe fn enter_event_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3EnterEventMode(c) };
        ("fmi3EnterEventMode", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn update_discrete_states(&self, c: *mut c_void) -> (Call, EventInfo) {
        let (mut need, mut term, mut nom, mut val, mut defined) =
            (false, false, false, false, false);
        let mut next = 0.0;
        // SAFETY: the caller's contract; out-pointers to locals.
        let s = unsafe {
            self.b.fmi3UpdateDiscreteStates(
                c,
                &mut need,
                &mut term,
                &mut nom,
                &mut val,
                &mut defined,
                &mut next,
            )
        };
        let info = EventInfo {
            discrete_states_need_update: need,
            terminate_simulation: term,
            nominals_changed: nom,
            values_changed: val,
            next_event_time: defined.then_some(next),
        };
        (("fmi3UpdateDiscreteStates", abi3::status(s)), info)
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn enter_continuous_time_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3EnterContinuousTimeMode(c) };
        ("fmi3EnterContinuousTimeMode", abi3::status(s))
    }

    /// The call, enterEventMode and terminateSimulation.
    ///
    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn completed_integrator_step(
        &self,
        c: *mut c_void,
        no_set_prior: bool,
    ) -> (Call, bool, bool) {
        let (mut enter, mut term) = (false, false);
        // SAFETY: the caller's contract; out-pointers to locals.
        let s = unsafe {
            self.b
                .fmi3CompletedIntegratorStep(c, no_set_prior, &mut enter, &mut term)
        };
        (
            ("fmi3CompletedIntegratorStep", abi3::status(s)),
            enter,
            term,
        )
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn set_time(&self, c: *mut c_void, t: f64) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi3SetTime(c, t) };
        ("fmi3SetTime", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `x` has the FMU's number of states.
    pub(super) unsafe fn set_continuous_states(&self, c: *mut c_void, x: &[f64]) -> Call {
        // SAFETY: the caller's contract; x.len() values readable.
        let s = unsafe { self.b.fmi3SetContinuousStates(c, x.as_ptr(), x.len()) };
        ("fmi3SetContinuousStates", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `x` has the FMU's number of states.
    pub(super) unsafe fn get_continuous_states(&self, c: *mut c_void, x: &mut [f64]) -> Call {
        // SAFETY: the caller's contract; x.len() values writable.
        let s = unsafe { self.b.fmi3GetContinuousStates(c, x.as_mut_ptr(), x.len()) };
        ("fmi3GetContinuousStates", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `dx` has the FMU's number of states.
    pub(super) unsafe fn get_derivatives(&self, c: *mut c_void, dx: &mut [f64]) -> Call {
        // SAFETY: the caller's contract; dx.len() values writable.
        let s = unsafe {
            self.b
                .fmi3GetContinuousStateDerivatives(c, dx.as_mut_ptr(), dx.len())
        };
        ("fmi3GetContinuousStateDerivatives", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `z` has the FMU's number of indicators.
    pub(super) unsafe fn get_event_indicators(&self, c: *mut c_void, z: &mut [f64]) -> Call {
        // SAFETY: the caller's contract; z.len() values writable.
        let s = unsafe { self.b.fmi3GetEventIndicators(c, z.as_mut_ptr(), z.len()) };
        ("fmi3GetEventIndicators", abi3::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `n` has the FMU's number of states.
    pub(super) unsafe fn get_nominals(&self, c: *mut c_void, n: &mut [f64]) -> Call {
        // SAFETY: the caller's contract; n.len() values writable.
        let s = unsafe {
            self.b
                .fmi3GetNominalsOfContinuousStates(c, n.as_mut_ptr(), n.len())
        };
        ("fmi3GetNominalsOfContinuousStates", abi3::status(s))
    }
    /// Whether the binary exports `fmi3GetDirectionalDerivative`.
    pub(crate) fn has_directional_derivative(&self) -> bool {
        self.b.fmi3GetDirectionalDerivative.is_ok()
    }

    /// `fmi3GetDirectionalDerivative`: `sensitivity[i]` = Σ_j ∂unknowns[i]/∂knowns[j] seed[j].
    ///
    /// # Safety
    /// `c` is a live instance of this binary that exports the function
    /// (`has_directional_derivative`); `seed` has one value per known, `sensitivity` one per
    /// unknown.
    pub(super) unsafe fn get_directional_derivative(
        &self,
        c: *mut c_void,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Call {
        // SAFETY: the caller's contract; every slice passed with its own length.
        let s = unsafe {
            self.b.fmi3GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                sensitivity.as_mut_ptr(),
                sensitivity.len(),
            )
        };
        ("fmi3GetDirectionalDerivative", abi3::status(s))
    }
}

fn b2(v: sys2::fmi2Boolean) -> bool {
    v != 0
}

impl Abi2 {
    /// Every Model Exchange function the master calls is there.
    pub(crate) fn check_me_symbols(&self, md: &ModelDescription, fmu: &Path) -> Result<()> {
        let b = &self.b;
        let mut missing = Vec::new();
        check_symbols!(
            b,
            missing,
            fmi2EnterEventMode,
            fmi2NewDiscreteStates,
            fmi2EnterContinuousTimeMode,
            fmi2CompletedIntegratorStep,
            fmi2SetTime,
            fmi2SetContinuousStates,
            fmi2GetContinuousStates,
            fmi2GetDerivatives,
            fmi2GetEventIndicators,
            fmi2GetNominalsOfContinuousStates,
        );
        missing_error(md, fmu, missing)
    }

    /// `fmi2Instantiate` as Model Exchange; null when the FMU refuses.
    ///
    /// # Safety
    /// `env` and the returned callbacks must stay where they are until after `free_instance`
    /// of the returned instance.
    pub(super) unsafe fn instantiate_me(
        &self,
        name: &CStr,
        guid: &CStr,
        resource_dir: &Path,
        env: &LogEnv,
    ) -> Result<(*mut c_void, Box<Callbacks>)> {
        let res = CString::new(abi2::file_uri(resource_dir))
            .map_err(|_| Error::system("resource path contains NUL"))?;
        let callbacks = Callbacks::new(env);
        // SAFETY: valid strings; callbacks and env outlive the instance (the caller's contract).
        let c = unsafe {
            self.b.fmi2Instantiate(
                name.as_ptr(),
                sys2::fmi2Type_fmi2ModelExchange,
                guid.as_ptr(),
                res.as_ptr(),
                &callbacks.functions,
                0,
                c_int::from(env.verbose),
            )
        };
        Ok((c, callbacks))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary (so for every method below).
    pub(super) unsafe fn enter_event_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2EnterEventMode(c) };
        ("fmi2EnterEventMode", abi2::status(s))
    }

    /// `fmi2NewDiscreteStates`.
    ///
    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn update_discrete_states(&self, c: *mut c_void) -> (Call, EventInfo) {
        let mut e = sys2::fmi2EventInfo {
            newDiscreteStatesNeeded: 0,
            terminateSimulation: 0,
            nominalsOfContinuousStatesChanged: 0,
            valuesOfContinuousStatesChanged: 0,
            nextEventTimeDefined: 0,
            nextEventTime: 0.0,
        };
        // SAFETY: the caller's contract; out-pointer to a local.
        let s = unsafe { self.b.fmi2NewDiscreteStates(c, &mut e) };
        let info = EventInfo {
            discrete_states_need_update: b2(e.newDiscreteStatesNeeded),
            terminate_simulation: b2(e.terminateSimulation),
            nominals_changed: b2(e.nominalsOfContinuousStatesChanged),
            values_changed: b2(e.valuesOfContinuousStatesChanged),
            next_event_time: b2(e.nextEventTimeDefined).then_some(e.nextEventTime),
        };
        (("fmi2NewDiscreteStates", abi2::status(s)), info)
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn enter_continuous_time_mode(&self, c: *mut c_void) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2EnterContinuousTimeMode(c) };
        ("fmi2EnterContinuousTimeMode", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn completed_integrator_step(
        &self,
        c: *mut c_void,
        no_set_prior: bool,
    ) -> (Call, bool, bool) {
        let (mut enter, mut term): (sys2::fmi2Boolean, sys2::fmi2Boolean) = (0, 0);
        // SAFETY: the caller's contract; out-pointers to locals.
        let s = unsafe {
            self.b.fmi2CompletedIntegratorStep(
                c,
                sys2::fmi2Boolean::from(no_set_prior),
                &mut enter,
                &mut term,
            )
        };
        (
            ("fmi2CompletedIntegratorStep", abi2::status(s)),
            b2(enter),
            b2(term),
        )
    }

    /// # Safety
    /// `c` is a live ME instance of this binary.
    pub(super) unsafe fn set_time(&self, c: *mut c_void, t: f64) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2SetTime(c, t) };
        ("fmi2SetTime", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `x` has the FMU's number of states.
    pub(super) unsafe fn set_continuous_states(&self, c: *mut c_void, x: &[f64]) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2SetContinuousStates(c, x.as_ptr(), x.len()) };
        ("fmi2SetContinuousStates", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `x` has the FMU's number of states.
    pub(super) unsafe fn get_continuous_states(&self, c: *mut c_void, x: &mut [f64]) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2GetContinuousStates(c, x.as_mut_ptr(), x.len()) };
        ("fmi2GetContinuousStates", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `dx` has the FMU's number of states.
    pub(super) unsafe fn get_derivatives(&self, c: *mut c_void, dx: &mut [f64]) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2GetDerivatives(c, dx.as_mut_ptr(), dx.len()) };
        ("fmi2GetDerivatives", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `z` has the FMU's number of indicators.
    pub(super) unsafe fn get_event_indicators(&self, c: *mut c_void, z: &mut [f64]) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe { self.b.fmi2GetEventIndicators(c, z.as_mut_ptr(), z.len()) };
        ("fmi2GetEventIndicators", abi2::status(s))
    }

    /// # Safety
    /// `c` is a live ME instance of this binary; `n` has the FMU's number of states.
    pub(super) unsafe fn get_nominals(&self, c: *mut c_void, n: &mut [f64]) -> Call {
        // SAFETY: the caller's contract.
        let s = unsafe {
            self.b
                .fmi2GetNominalsOfContinuousStates(c, n.as_mut_ptr(), n.len())
        };
        ("fmi2GetNominalsOfContinuousStates", abi2::status(s))
    }

    /// Whether the binary exports `fmi2GetDirectionalDerivative`.
    pub(crate) fn has_directional_derivative(&self) -> bool {
        self.b.fmi2GetDirectionalDerivative.is_ok()
    }

    /// `fmi2GetDirectionalDerivative`: `sensitivity[i]` = Σ_j ∂unknowns[i]/∂knowns[j] seed[j].
    ///
    /// # Safety
    /// `c` is a live instance of this binary that exports the function
    /// (`has_directional_derivative`); `seed` has one value per known, `sensitivity` one per
    /// unknown.
    pub(super) unsafe fn get_directional_derivative(
        &self,
        c: *mut c_void,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Call {
        debug_assert!(seed.len() == knowns.len() && sensitivity.len() == unknowns.len());
        // SAFETY: the caller's contract; FMI 2.0 takes the seed and sensitivity lengths from
        // the knowns and unknowns, which the caller matched.
        let s = unsafe {
            self.b.fmi2GetDirectionalDerivative(
                c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                sensitivity.as_mut_ptr(),
            )
        };
        ("fmi2GetDirectionalDerivative", abi2::status(s))
    }
}
