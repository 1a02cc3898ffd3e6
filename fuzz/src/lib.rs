//! Shared code of the fuzz targets: the random FMI call sequence interpreter (run against
//! each FMU through its exported `fmi3*` symbols, which the target links from the FMU crate's
//! rlib) and the sandbox check of the archive readers.
#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};

use aab_fmi_export::{BaseType, Causality, Model};
pub use fmi_sys::fmi3::*;
use libfuzzer_sys::arbitrary::Unstructured;

// The exported C ABI of whichever FMU crate the target binary links (each exports the same
// names, so a binary links exactly one). Signatures are checked against fmi3Functions.h below.
extern "C" {
    fn fmi3InstantiateCoSimulation(
        instanceName: fmi3String,
        instantiationToken: fmi3String,
        resourcePath: fmi3String,
        visible: fmi3Boolean,
        loggingOn: fmi3Boolean,
        eventModeUsed: fmi3Boolean,
        earlyReturnAllowed: fmi3Boolean,
        requiredIntermediateVariables: *const fmi3ValueReference,
        nRequiredIntermediateVariables: usize,
        instanceEnvironment: fmi3InstanceEnvironment,
        logMessage: fmi3LogMessageCallback,
        intermediateUpdate: fmi3IntermediateUpdateCallback,
    ) -> fmi3Instance;
    fn fmi3FreeInstance(instance: fmi3Instance);
    fn fmi3SetDebugLogging(
        instance: fmi3Instance,
        loggingOn: fmi3Boolean,
        nCategories: usize,
        categories: *const fmi3String,
    ) -> fmi3Status;
    fn fmi3EnterInitializationMode(
        instance: fmi3Instance,
        toleranceDefined: fmi3Boolean,
        tolerance: fmi3Float64,
        startTime: fmi3Float64,
        stopTimeDefined: fmi3Boolean,
        stopTime: fmi3Float64,
    ) -> fmi3Status;
    fn fmi3ExitInitializationMode(instance: fmi3Instance) -> fmi3Status;
    fn fmi3EnterEventMode(instance: fmi3Instance) -> fmi3Status;
    fn fmi3EnterStepMode(instance: fmi3Instance) -> fmi3Status;
    fn fmi3Terminate(instance: fmi3Instance) -> fmi3Status;
    fn fmi3Reset(instance: fmi3Instance) -> fmi3Status;
    fn fmi3GetFloat64(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3Float64,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3SetFloat64(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *const fmi3Float64,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3GetFloat32(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3Float32,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3GetInt32(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3Int32,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3SetInt32(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *const fmi3Int32,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3GetInt64(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3Int64,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3SetInt64(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *const fmi3Int64,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3GetBoolean(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3SetBoolean(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *const fmi3Boolean,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3GetString(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *mut fmi3String,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3SetString(
        instance: fmi3Instance,
        vr: *const fmi3ValueReference,
        nvr: usize,
        values: *const fmi3String,
        nValues: usize,
    ) -> fmi3Status;
    fn fmi3DoStep(
        instance: fmi3Instance,
        currentCommunicationPoint: fmi3Float64,
        communicationStepSize: fmi3Float64,
        noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
        eventHandlingNeeded: *mut fmi3Boolean,
        terminateSimulation: *mut fmi3Boolean,
        earlyReturn: *mut fmi3Boolean,
        lastSuccessfulTime: *mut fmi3Float64,
    ) -> fmi3Status;
    fn fmi3GetFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status;
    fn fmi3SetFMUState(instance: fmi3Instance, state: fmi3FMUState) -> fmi3Status;
    fn fmi3FreeFMUState(instance: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status;
    fn fmi3SerializedFMUStateSize(
        instance: fmi3Instance,
        state: fmi3FMUState,
        size: *mut usize,
    ) -> fmi3Status;
    fn fmi3SerializeFMUState(
        instance: fmi3Instance,
        state: fmi3FMUState,
        serializedState: *mut fmi3Byte,
        size: usize,
    ) -> fmi3Status;
    fn fmi3DeserializeFMUState(
        instance: fmi3Instance,
        serializedState: *const fmi3Byte,
        size: usize,
        state: *mut fmi3FMUState,
    ) -> fmi3Status;
    fn fmi3SetTime(instance: fmi3Instance, time: fmi3Float64) -> fmi3Status;
}

macro_rules! check_type {
    ($f:ident, $t:ident) => {
        const _: $t = Some($f);
    };
}
check_type!(fmi3InstantiateCoSimulation, fmi3InstantiateCoSimulationTYPE);
check_type!(fmi3FreeInstance, fmi3FreeInstanceTYPE);
check_type!(fmi3SetDebugLogging, fmi3SetDebugLoggingTYPE);
check_type!(fmi3EnterInitializationMode, fmi3EnterInitializationModeTYPE);
check_type!(fmi3ExitInitializationMode, fmi3ExitInitializationModeTYPE);
check_type!(fmi3EnterEventMode, fmi3EnterEventModeTYPE);
check_type!(fmi3EnterStepMode, fmi3EnterStepModeTYPE);
check_type!(fmi3Terminate, fmi3TerminateTYPE);
check_type!(fmi3Reset, fmi3ResetTYPE);
check_type!(fmi3GetFloat64, fmi3GetFloat64TYPE);
check_type!(fmi3SetFloat64, fmi3SetFloat64TYPE);
check_type!(fmi3GetFloat32, fmi3GetFloat32TYPE);
check_type!(fmi3GetInt32, fmi3GetInt32TYPE);
check_type!(fmi3SetInt32, fmi3SetInt32TYPE);
check_type!(fmi3GetInt64, fmi3GetInt64TYPE);
check_type!(fmi3SetInt64, fmi3SetInt64TYPE);
check_type!(fmi3GetBoolean, fmi3GetBooleanTYPE);
check_type!(fmi3SetBoolean, fmi3SetBooleanTYPE);
check_type!(fmi3GetString, fmi3GetStringTYPE);
check_type!(fmi3SetString, fmi3SetStringTYPE);
check_type!(fmi3DoStep, fmi3DoStepTYPE);
check_type!(fmi3GetFMUState, fmi3GetFMUStateTYPE);
check_type!(fmi3SetFMUState, fmi3SetFMUStateTYPE);
check_type!(fmi3FreeFMUState, fmi3FreeFMUStateTYPE);
check_type!(fmi3SerializedFMUStateSize, fmi3SerializedFMUStateSizeTYPE);
check_type!(fmi3SerializeFMUState, fmi3SerializeFMUStateTYPE);
check_type!(fmi3DeserializeFMUState, fmi3DeserializeFMUStateTYPE);
check_type!(fmi3SetTime, fmi3SetTimeTYPE);

const OK: fmi3Status = fmi3Status_fmi3OK;
const ERROR: fmi3Status = fmi3Status_fmi3Error;

/// Messages logged to one instance, with their status.
#[derive(Default)]
struct Log {
    messages: Vec<(fmi3Status, String)>,
}

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    assert!(
        !env.is_null(),
        "logger called with NULL instanceEnvironment"
    );
    assert!(!category.is_null() && !message.is_null());
    // SAFETY: env is the Box<Log> the interpreter passed; strings valid for the call.
    unsafe {
        let log = &mut *(env as *mut Log);
        let m = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.messages.push((status, m));
    }
}

struct Slot {
    ptr: fmi3Instance,
    log: Box<Log>,
    has_logger: bool,
    /// Cleared once the sequence calls fmi3SetDebugLogging (it may silence errors).
    errors_logged: bool,
    /// The FMU's time as the importer tracks it (after EnterInitializationMode).
    time: f64,
    /// FMU states of this instance with the time they hold.
    states: Vec<(fmi3FMUState, f64)>,
}

/// What the interpreter knows of the model: value references by type and causality.
pub struct Table {
    token: String,
    float_vrs: Vec<u32>,
    outputs: Vec<u32>,
    int32_vrs: Vec<u32>,
    int64_vrs: Vec<u32>,
    bool_vrs: Vec<u32>,
    string_vrs: Vec<u32>,
    all_vrs: Vec<u32>,
}

impl Table {
    pub fn of<M: Model>() -> Table {
        let vars = M::variables();
        let pick = |t: BaseType| -> Vec<u32> {
            vars.iter()
                .filter(|v| v.base_type() == t)
                .map(|v| v.vr)
                .collect()
        };
        Table {
            token: aab_fmi_export::instantiation_token::<M>(),
            float_vrs: pick(BaseType::Float64),
            outputs: vars
                .iter()
                .filter(|v| v.causality == Causality::Output && v.base_type() == BaseType::Float64)
                .map(|v| v.vr)
                .collect(),
            int32_vrs: pick(BaseType::Int32),
            int64_vrs: pick(BaseType::Int64),
            bool_vrs: pick(BaseType::Boolean),
            string_vrs: pick(BaseType::String),
            all_vrs: vars.iter().map(|v| v.vr).collect(),
        }
    }
}

fn pick<'a, T>(u: &mut Unstructured<'_>, v: &'a [T]) -> Option<&'a T> {
    if v.is_empty() {
        None
    } else {
        let i = u.choose_index(v.len()).unwrap_or(0);
        v.get(i)
    }
}

/// A float as a careless or hostile importer might pass it.
fn value(u: &mut Unstructured<'_>) -> f64 {
    let k: u8 = u.arbitrary().unwrap_or(0);
    match k % 16 {
        0 => 0.0,
        1 => f64::NAN,
        2 => f64::INFINITY,
        3 => f64::NEG_INFINITY,
        4 => f64::from_bits(u.arbitrary().unwrap_or(0)),
        5 => -0.0,
        6 => f64::MAX,
        7 => f64::MIN_POSITIVE,
        8 => 1e300 * f64::from(u.arbitrary::<i8>().unwrap_or(1)),
        9 => f64::from(u.arbitrary::<i16>().unwrap_or(0)) * 1e-6,
        10 => f64::from(u.arbitrary::<i16>().unwrap_or(0)) * 1e3,
        _ => f64::from(u.arbitrary::<i16>().unwrap_or(0)) * 0.01,
    }
}

fn step_size(u: &mut Unstructured<'_>) -> f64 {
    let k: u8 = u.arbitrary().unwrap_or(0);
    match k % 12 {
        0 => 0.0,
        1 => -1e-5,
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => 1e-12,
        5 => 2.0,
        6 => value(u),
        7 => 1e-4,
        8 => 3.7e-6,
        _ => 1e-5,
    }
}

fn vrs(u: &mut Unstructured<'_>, known: &[u32], t: &Table) -> Vec<u32> {
    let n = u.int_in_range(0..=5).unwrap_or(1);
    (0..n)
        .map(|_| {
            let k: u8 = u.arbitrary().unwrap_or(0);
            match k % 10 {
                0 => u.arbitrary().unwrap_or(0),
                1 => *pick(u, &t.all_vrs).unwrap_or(&0),
                2 => 0,
                _ => *pick(u, known).unwrap_or(&1),
            }
        })
        .collect()
}

/// nValues as passed: usually matching, sometimes not.
fn n_values(u: &mut Unstructured<'_>, n: usize) -> usize {
    let k: u8 = u.arbitrary().unwrap_or(0);
    match k % 8 {
        0 => n + 1,
        1 => n.saturating_sub(1),
        _ => n,
    }
}

/// NULL for a non-empty array now and then.
fn maybe_null<T>(u: &mut Unstructured<'_>, p: *const T) -> *const T {
    if u.ratio(1, 16).unwrap_or(false) {
        std::ptr::null()
    } else {
        p
    }
}

fn maybe_null_mut<T>(u: &mut Unstructured<'_>, p: *mut T) -> *mut T {
    if u.ratio(1, 16).unwrap_or(false) {
        std::ptr::null_mut()
    } else {
        p
    }
}

fn c_string(u: &mut Unstructured<'_>) -> CString {
    let len = u.int_in_range(0..=12).unwrap_or(0);
    let bytes: Vec<u8> = (0..len)
        .map(|_| u.arbitrary::<u8>().unwrap_or(b'a').max(1))
        .collect();
    CString::new(bytes).unwrap()
}

/// Runs one random call sequence against the linked FMU. Panics (a libFuzzer crash) when
/// the FMU breaks a guarantee: a status outside the enumeration, an error without a log
/// message, a successful step whose outputs are not finite or whose time drifted.
pub fn run_calls(table: &Table, data: &[u8]) {
    let mut u = Unstructured::new(data);
    let mut slots: Vec<Slot> = Vec::new();
    let mut blobs: Vec<(Vec<u8>, f64)> = Vec::new();
    let mut foreign_states: Vec<fmi3FMUState> = Vec::new();
    let categories = [
        c"logEvents",
        c"logStatusWarning",
        c"logStatusDiscard",
        c"logStatusError",
        c"noSuchCategory",
    ];
    let mut ops = 0;
    while !u.is_empty() && ops < 200 {
        ops += 1;
        let op: u8 = u.arbitrary().unwrap_or(0);
        let op = op % 22;
        if op == 0 || slots.is_empty() {
            if slots.len() >= 3 {
                continue;
            }
            let name = c_string(&mut u);
            let token = if u.ratio(1, 10).unwrap_or(false) {
                c_string(&mut u)
            } else {
                CString::new(table.token.clone()).unwrap()
            };
            let logging_on: bool = u.arbitrary().unwrap_or(true);
            let event_mode: bool = u.ratio(1, 20).unwrap_or(false);
            let has_logger = !u.ratio(1, 10).unwrap_or(false);
            let mut log = Box::<Log>::default();
            let env = &mut *log as *mut Log as *mut c_void;
            let name_ptr = if u.ratio(1, 30).unwrap_or(false) {
                std::ptr::null()
            } else {
                name.as_ptr()
            };
            // SAFETY: valid strings or NULL; env outlives the instance (kept in the slot).
            let ptr = unsafe {
                fmi3InstantiateCoSimulation(
                    name_ptr,
                    token.as_ptr(),
                    std::ptr::null(),
                    false,
                    logging_on,
                    event_mode,
                    false,
                    std::ptr::null(),
                    0,
                    env,
                    if has_logger { Some(logger) } else { None },
                    None,
                )
            };
            // Instance names must be UTF-8 (the FMU refuses others, with a message).
            let good = !name_ptr.is_null()
                && std::str::from_utf8(name.to_bytes()).is_ok()
                && !event_mode
                && token.to_bytes() == table.token.as_bytes();
            assert_eq!(!ptr.is_null(), good, "instantiation outcome");
            if !ptr.is_null() {
                slots.push(Slot {
                    ptr,
                    log,
                    has_logger,
                    errors_logged: true,
                    time: 0.0,
                    states: Vec::new(),
                });
            } else if has_logger {
                assert!(
                    log.messages.iter().any(|m| m.0 == ERROR),
                    "failed instantiation logged nothing"
                );
            }
            continue;
        }
        let si = u.choose_index(slots.len()).unwrap_or(0);
        let s = &mut slots[si];
        let inst = s.ptr;
        let before = s.log.messages.len();
        // SAFETY (whole match): `inst` is a live instance of ours; every array passed is
        // either NULL or as long as the count given with it.
        let status: fmi3Status = unsafe {
            match op {
                1 => {
                    let s = slots.swap_remove(si);
                    foreign_states.extend(s.states.iter().map(|x| x.0));
                    fmi3FreeInstance(s.ptr);
                    continue;
                }
                2 => {
                    let start = if u.ratio(3, 4).unwrap_or(true) {
                        0.0
                    } else {
                        value(&mut u)
                    };
                    let tol_def: bool = u.arbitrary().unwrap_or(false);
                    let tol = value(&mut u);
                    let stop_def: bool = u.arbitrary().unwrap_or(false);
                    let stop = if u.arbitrary().unwrap_or(false) {
                        1e9
                    } else {
                        value(&mut u)
                    };
                    let st = fmi3EnterInitializationMode(inst, tol_def, tol, start, stop_def, stop);
                    if st == OK {
                        s.time = start;
                    }
                    st
                }
                3 => fmi3ExitInitializationMode(inst),
                4 => fmi3Terminate(inst),
                5 => {
                    let st = fmi3Reset(inst);
                    s.time = 0.0;
                    st
                }
                6 => {
                    let v = vrs(&mut u, &table.float_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let vals: Vec<f64> = (0..n).map(|_| value(&mut u)).collect();
                    fmi3SetFloat64(
                        inst,
                        maybe_null(&mut u, v.as_ptr()),
                        v.len(),
                        maybe_null(&mut u, vals.as_ptr()),
                        n,
                    )
                }
                7 => {
                    let v = vrs(&mut u, &table.float_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let mut out = vec![0.0; n];
                    let p = maybe_null_mut(&mut u, out.as_mut_ptr());
                    fmi3GetFloat64(inst, maybe_null(&mut u, v.as_ptr()), v.len(), p, n)
                }
                8 => {
                    let v = vrs(&mut u, &table.int32_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let vals: Vec<i32> = (0..n).map(|_| u.arbitrary().unwrap_or(0)).collect();
                    fmi3SetInt32(
                        inst,
                        v.as_ptr(),
                        v.len(),
                        maybe_null(&mut u, vals.as_ptr()),
                        n,
                    )
                }
                9 => {
                    let v = vrs(&mut u, &table.int32_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let mut out = vec![0i32; n];
                    fmi3GetInt32(inst, v.as_ptr(), v.len(), out.as_mut_ptr(), n)
                }
                10 => {
                    // Booleans as raw bytes: a C caller may pass 2..255.
                    let v = vrs(&mut u, &table.bool_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let bytes: Vec<u8> = (0..n).map(|_| u.arbitrary().unwrap_or(0)).collect();
                    fmi3SetBoolean(inst, v.as_ptr(), v.len(), bytes.as_ptr() as *const bool, n)
                }
                11 => {
                    let v = vrs(&mut u, &table.bool_vrs, table);
                    let n = n_values(&mut u, v.len());
                    let mut out = vec![0u8; n];
                    let st =
                        fmi3GetBoolean(inst, v.as_ptr(), v.len(), out.as_mut_ptr() as *mut bool, n);
                    assert!(
                        out.iter().all(|b| *b <= 1),
                        "GetBoolean wrote a byte other than 0/1"
                    );
                    st
                }
                12 => {
                    if u.arbitrary().unwrap_or(false) {
                        let v = vrs(&mut u, &table.int64_vrs, table);
                        let n = n_values(&mut u, v.len());
                        let vals: Vec<i64> = (0..n).map(|_| u.arbitrary().unwrap_or(0)).collect();
                        fmi3SetInt64(inst, v.as_ptr(), v.len(), vals.as_ptr(), n)
                    } else {
                        let v = vrs(&mut u, &table.int64_vrs, table);
                        let n = n_values(&mut u, v.len());
                        let mut out = vec![0i64; n];
                        fmi3GetInt64(inst, v.as_ptr(), v.len(), out.as_mut_ptr(), n)
                    }
                }
                13 => {
                    let v = vrs(&mut u, &table.string_vrs, table);
                    let n = n_values(&mut u, v.len());
                    if u.arbitrary().unwrap_or(false) {
                        let strings: Vec<CString> = (0..n).map(|_| c_string(&mut u)).collect();
                        let mut ptrs: Vec<*const c_char> =
                            strings.iter().map(|c| c.as_ptr()).collect();
                        if let Some(p) = ptrs.first_mut() {
                            if u.ratio(1, 8).unwrap_or(false) {
                                *p = std::ptr::null();
                            }
                        }
                        fmi3SetString(inst, v.as_ptr(), v.len(), ptrs.as_ptr(), n)
                    } else {
                        let mut out: Vec<*const c_char> = vec![std::ptr::null(); n];
                        let st = fmi3GetString(inst, v.as_ptr(), v.len(), out.as_mut_ptr(), n);
                        if st == OK {
                            for p in &out {
                                assert!(!p.is_null());
                                let _ = CStr::from_ptr(*p).to_bytes().len();
                            }
                        }
                        st
                    }
                }
                14 | 15 => {
                    // DoStep: mostly at the FMU's own time, sometimes off it.
                    let t = match u.arbitrary::<u8>().unwrap_or(0) % 8 {
                        0 => value(&mut u),
                        1 => s.time + 1e-3,
                        2 => s.time * (1.0 + 1e-15),
                        _ => s.time,
                    };
                    let h = step_size(&mut u);
                    let (mut a, mut b, mut c) = (true, true, true);
                    let mut last = f64::NAN;
                    let st = fmi3DoStep(inst, t, h, false, &mut a, &mut b, &mut c, &mut last);
                    assert!(!a && !b && !c, "DoStep flags set");
                    // fmi3Warning: the step completed (the bearing warns when a line reaches
                    // zero pressure), so time advances as for fmi3OK.
                    if st == OK || st == fmi3Status_fmi3Warning {
                        assert_eq!(last.to_bits(), (t + h).to_bits(), "lastSuccessfulTime");
                        s.time = t + h;
                        let n = table.outputs.len();
                        let mut y = vec![0.0; n];
                        let g = fmi3GetFloat64(inst, table.outputs.as_ptr(), n, y.as_mut_ptr(), n);
                        assert_eq!(g, OK);
                        assert!(
                            y.iter().all(|v| v.is_finite()),
                            "non-finite output after OK step: {y:?}"
                        );
                    }
                    st
                }
                16 => {
                    // GetFMUState into a new state, one of ours, or another instance's.
                    let mut st_ptr: fmi3FMUState = match u.arbitrary::<u8>().unwrap_or(0) % 4 {
                        0 => pick(&mut u, &s.states).map_or(std::ptr::null_mut(), |x| x.0),
                        1 => *pick(&mut u, &foreign_states).unwrap_or(&std::ptr::null_mut()),
                        _ => std::ptr::null_mut(),
                    };
                    let was_null = st_ptr.is_null();
                    let st = fmi3GetFMUState(inst, &mut st_ptr);
                    if st == OK {
                        assert!(!st_ptr.is_null());
                        if was_null {
                            s.states.push((st_ptr, s.time));
                        } else if let Some(x) = s.states.iter_mut().find(|x| x.0 == st_ptr) {
                            x.1 = s.time;
                        }
                    }
                    st
                }
                17 => {
                    let p = match u.arbitrary::<u8>().unwrap_or(0) % 5 {
                        0 => std::ptr::null_mut(),
                        1 => *pick(&mut u, &foreign_states).unwrap_or(&std::ptr::null_mut()),
                        _ => pick(&mut u, &s.states).map_or(std::ptr::null_mut(), |x| x.0),
                    };
                    let st = fmi3SetFMUState(inst, p);
                    if st == OK {
                        s.time = s
                            .states
                            .iter()
                            .find(|x| x.0 == p)
                            .expect("restored a state not ours")
                            .1;
                    }
                    st
                }
                18 => {
                    if s.states.is_empty() || u.ratio(1, 8).unwrap_or(false) {
                        let mut p = *pick(&mut u, &foreign_states).unwrap_or(&std::ptr::null_mut());
                        fmi3FreeFMUState(inst, &mut p)
                    } else {
                        let i = u.choose_index(s.states.len()).unwrap_or(0);
                        let mut p = s.states[i].0;
                        let st = fmi3FreeFMUState(inst, &mut p);
                        if st == OK {
                            assert!(p.is_null(), "FreeFMUState did not clear the pointer");
                            let freed = s.states.swap_remove(i);
                            foreign_states.push(freed.0); // now a dangling value: must be refused
                        }
                        st
                    }
                }
                19 => {
                    let (p, time) = pick(&mut u, &s.states)
                        .copied()
                        .unwrap_or((std::ptr::null_mut(), f64::NAN));
                    let mut size = 0usize;
                    let st = fmi3SerializedFMUStateSize(inst, p, &mut size);
                    if st != OK {
                        st
                    } else {
                        let extra = u.int_in_range(0..=3).unwrap_or(0);
                        let len = match extra {
                            0 => size.saturating_sub(1),
                            _ => size + extra - 1,
                        };
                        let mut buf = vec![0xAAu8; len];
                        let st = fmi3SerializeFMUState(inst, p, buf.as_mut_ptr(), len);
                        if st == OK {
                            assert!(len >= size);
                            buf.truncate(size);
                            blobs.push((buf, time));
                        }
                        st
                    }
                }
                20 => {
                    // Deserialize a genuine blob, a damaged one, or noise.
                    let (mut bytes, mut time) = pick(&mut u, &blobs)
                        .cloned()
                        .unwrap_or((Vec::new(), f64::NAN));
                    let damage = u.arbitrary::<u8>().unwrap_or(0) % 6;
                    if damage < 4 {
                        time = f64::NAN;
                    }
                    match damage {
                        0 if !bytes.is_empty() => {
                            let i = u.choose_index(bytes.len()).unwrap_or(0);
                            bytes[i] ^= u.arbitrary::<u8>().unwrap_or(1).max(1);
                        }
                        1 => {
                            let n = u.choose_index(bytes.len() + 1).unwrap_or(0);
                            bytes.truncate(n);
                        }
                        2 => {
                            let tail: Vec<u8> = u.arbitrary().unwrap_or_default();
                            if bytes.len() > 16 {
                                let at = 16 + u.choose_index(bytes.len() - 16).unwrap_or(0);
                                bytes.truncate(at);
                            }
                            bytes.extend(tail);
                        }
                        3 => bytes = u.arbitrary().unwrap_or_default(),
                        _ => {}
                    }
                    let mut p: fmi3FMUState = if u.ratio(1, 4).unwrap_or(false) {
                        pick(&mut u, &s.states).map_or(std::ptr::null_mut(), |x| x.0)
                    } else {
                        std::ptr::null_mut()
                    };
                    let was_null = p.is_null();
                    let st = fmi3DeserializeFMUState(
                        inst,
                        maybe_null(&mut u, bytes.as_ptr()),
                        bytes.len(),
                        &mut p,
                    );
                    if st == OK {
                        if was_null {
                            s.states.push((p, time));
                        } else if let Some(x) = s.states.iter_mut().find(|x| x.0 == p) {
                            x.1 = time;
                        }
                    }
                    st
                }
                _ => match u.arbitrary::<u8>().unwrap_or(0) % 6 {
                    0 => {
                        let on: bool = u.arbitrary().unwrap_or(false);
                        let n = u.int_in_range(0..=3).unwrap_or(0);
                        let cats: Vec<*const c_char> = (0..n)
                            .map(|_| pick(&mut u, &categories).unwrap().as_ptr())
                            .collect();
                        s.errors_logged = false;
                        fmi3SetDebugLogging(inst, on, n, cats.as_ptr())
                    }
                    1 => fmi3EnterEventMode(inst),
                    2 => fmi3EnterStepMode(inst),
                    3 => fmi3SetTime(inst, value(&mut u)),
                    4 => {
                        let v = vrs(&mut u, &table.float_vrs, table);
                        let mut out = vec![0f32; v.len()];
                        fmi3GetFloat32(inst, v.as_ptr(), v.len(), out.as_mut_ptr(), v.len())
                    }
                    _ => {
                        // Get the outputs in whatever mode: finite whenever OK.
                        let n = table.outputs.len();
                        let mut y = vec![0.0; n];
                        let st = fmi3GetFloat64(inst, table.outputs.as_ptr(), n, y.as_mut_ptr(), n);
                        if st == OK {
                            assert!(y.iter().all(|v| v.is_finite()), "non-finite outputs {y:?}");
                        }
                        st
                    }
                },
            }
        };
        assert!(
            status <= fmi3Status_fmi3Fatal,
            "status {status} outside fmi3Status"
        );
        let s = &slots[si];
        if status == ERROR && s.has_logger && s.errors_logged {
            assert!(
                s.log.messages[before..].iter().any(|m| m.0 == ERROR),
                "op {op} returned fmi3Error without a log message"
            );
        }
        for m in &s.log.messages[before..] {
            assert!(!m.1.is_empty(), "empty log message");
        }
    }
    for s in slots {
        // SAFETY: live instances of ours; their FMU states go with them.
        unsafe { fmi3FreeInstance(s.ptr) };
    }
}

/// A sandbox for the archive readers: `root/input` (the file read) and `$TMPDIR` set to a
/// folder nested eight levels deep in `root`, where the readers create their unpack folders.
/// Any `../` chain that a reader failed to refuse lands somewhere inside `root`, where
/// [`Sandbox::check_nothing_escaped`] finds it once the reader has dropped its folder.
pub struct Sandbox {
    pub root: PathBuf,
    pub deep: PathBuf,
    pub archive: PathBuf,
}

/// The unpack cap that the fuzz targets set (`AAB_MAX_UNPACKED_BYTES`).
pub const LIMIT: u64 = 1 << 20;

impl Sandbox {
    pub fn new(name: &str) -> Sandbox {
        let root = std::env::temp_dir().join(format!("aab-fuzz-{name}-{}", std::process::id()));
        let deep = root.join("a/b/c/d/e/f/g/h");
        std::fs::create_dir_all(&deep).unwrap();
        let archive = root.join("input");
        std::env::set_var("TMPDIR", &deep);
        std::env::set_var("AAB_MAX_UNPACKED_BYTES", LIMIT.to_string());
        Sandbox {
            root,
            deep,
            archive,
        }
    }

    /// Every path under `dir` other than the input file and the folders down to `deep`.
    fn strays(&self, dir: &Path, out: &mut Vec<PathBuf>) {
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            if p == self.archive {
                continue;
            }
            if self.deep.starts_with(&p) {
                self.strays(&p, out);
                continue;
            }
            out.push(p);
        }
    }

    /// After the reader returned (and dropped its unpack folder): nothing was written outside
    /// it. Panics with the stray paths otherwise.
    pub fn check_nothing_escaped(&self) {
        let mut strays = Vec::new();
        self.strays(&self.root, &mut strays);
        assert!(
            strays.is_empty(),
            "written outside the unpack folder: {strays:?}"
        );
    }

    /// `dir` (an unpack folder) holds no symbolic link and at most LIMIT + 1 bytes.
    pub fn check_unpacked(dir: &Path) {
        fn walk(d: &Path, total: &mut u64) {
            for e in std::fs::read_dir(d).unwrap().flatten() {
                let m = std::fs::symlink_metadata(e.path()).unwrap();
                assert!(
                    !m.file_type().is_symlink(),
                    "symlink unpacked: {:?}",
                    e.path()
                );
                if m.is_dir() {
                    walk(&e.path(), total);
                } else {
                    *total += m.len();
                }
            }
        }
        let mut total = 0;
        walk(dir, &mut total);
        assert!(total <= LIMIT + 1, "unpacked {total} bytes, cap {LIMIT}");
    }

    /// Removes whatever a case left in the deep folder (only after a check has run).
    pub fn clear(&self) {
        for e in std::fs::read_dir(&self.deep).unwrap().flatten() {
            let _ = std::fs::remove_dir_all(e.path()).or_else(|_| std::fs::remove_file(e.path()));
        }
    }
}
