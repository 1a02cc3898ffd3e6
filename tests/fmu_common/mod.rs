//! An importer's view of our FMUs for the system tests: unpack the `.fmu` built by
//! `scripts/build-fmus.sh`, dlopen its binary, call the C ABI as any FMI 3.0 tool would.
#![allow(dead_code)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

pub mod fmi2;

pub use fmi_sys::fmi3::*;

pub const OK: fmi3Status = fmi3Status_fmi3OK;
pub const ERROR: fmi3Status = fmi3Status_fmi3Error;
pub const DISCARD: fmi3Status = fmi3Status_fmi3Discard;

pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The packed FMU; the test fails with the command to run when it is missing.
pub fn fmu_path(name: &str) -> PathBuf {
    let p = repo().join("target/fmu").join(format!("{name}.fmu"));
    assert!(
        p.exists(),
        "{} is missing: run `bash scripts/build-fmus.sh` first",
        p.display()
    );
    p
}

/// An unpacked FMU: its modelDescription.xml text and its loaded binary.
pub struct Fmu {
    pub dir: PathBuf,
    pub xml: String,
    pub lib: Fmi3Binding,
}

impl Fmu {
    pub fn load(name: &str) -> Fmu {
        let fmu = fmu_path(name);
        let dir = std::env::temp_dir().join(format!(
            "aab-test-{name}-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        let file = std::fs::File::open(&fmu).unwrap();
        zip::ZipArchive::new(file).unwrap().extract(&dir).unwrap();
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let so = dir.join(format!("binaries/x86_64-linux/{name}.so"));
        // SAFETY: our own FMU binary; loading runs no initialisers beyond Rust's.
        let lib = unsafe { Fmi3Binding::new(&so) }.unwrap();
        Fmu { dir, xml, lib }
    }

    /// The `instantiationToken` attribute of the model description.
    pub fn token(&self) -> String {
        attr(&self.xml, "instantiationToken")
    }

    /// Value reference of a variable by name.
    pub fn vr(&self, name: &str) -> u32 {
        let needle = format!("name=\"{name}\" valueReference=\"");
        let i = self
            .xml
            .find(&needle)
            .unwrap_or_else(|| panic!("no variable {name}"))
            + needle.len();
        self.xml[i..].split('"').next().unwrap().parse().unwrap()
    }

    pub fn instantiate(&self, name: &str) -> Inst<'_> {
        self.instantiate_with(name, &self.token(), true)
            .expect("instantiation failed")
    }

    pub fn instantiate_with(&self, name: &str, token: &str, logging: bool) -> Option<Inst<'_>> {
        self.instantiate_cs(name, token, logging, false)
    }

    /// A Co-Simulation instance that allows early returns from `fmi3DoStep`.
    pub fn instantiate_early(&self, name: &str) -> Inst<'_> {
        self.instantiate_cs(name, &self.token(), true, true)
            .expect("instantiation failed")
    }

    /// `fmi3InstantiateCoSimulation` with `earlyReturnAllowed = early_return`.
    pub fn instantiate_cs(
        &self,
        name: &str,
        token: &str,
        logging: bool,
        early_return: bool,
    ) -> Option<Inst<'_>> {
        let log: Box<Log> = Box::default();
        let log_ptr = Box::into_raw(log);
        let cname = CString::new(name).unwrap();
        let ctoken = CString::new(token).unwrap();
        // SAFETY: valid strings; the environment pointer lives as long as the Inst.
        let inst = unsafe {
            self.lib.fmi3InstantiateCoSimulation(
                cname.as_ptr(),
                ctoken.as_ptr(),
                std::ptr::null(),
                false,
                logging,
                false,
                early_return,
                std::ptr::null(),
                0,
                log_ptr as *mut c_void,
                Some(logger),
                None,
            )
        };
        // SAFETY: from Box::into_raw above.
        let log = unsafe { Box::from_raw(log_ptr) };
        if inst.is_null() {
            LAST_FAILED
                .lock()
                .unwrap()
                .clone_from(&log.0.lock().unwrap());
            return None;
        }
        Some(Inst {
            fmu: self,
            ptr: inst,
            log,
        })
    }
}

impl Fmu {
    /// A Model Exchange instance (None, with the messages in [`LAST_FAILED`], if refused).
    pub fn instantiate_me(&self, name: &str) -> Option<Inst<'_>> {
        let log: Box<Log> = Box::default();
        let log_ptr = Box::into_raw(log);
        let cname = CString::new(name).unwrap();
        let ctoken = CString::new(self.token()).unwrap();
        // SAFETY: valid strings; the environment pointer lives as long as the Inst.
        let inst = unsafe {
            self.lib.fmi3InstantiateModelExchange(
                cname.as_ptr(),
                ctoken.as_ptr(),
                std::ptr::null(),
                false,
                true,
                log_ptr as *mut c_void,
                Some(logger),
            )
        };
        // SAFETY: from Box::into_raw above.
        let log = unsafe { Box::from_raw(log_ptr) };
        if inst.is_null() {
            LAST_FAILED
                .lock()
                .unwrap()
                .clone_from(&log.0.lock().unwrap());
            return None;
        }
        Some(Inst {
            fmu: self,
            ptr: inst,
            log,
        })
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Messages logged by a failed instantiation (no instance to hold them).
pub static LAST_FAILED: Mutex<Vec<(fmi3Status, String, String)>> = Mutex::new(Vec::new());

#[derive(Default)]
pub struct Log(pub Arc<Mutex<Vec<(fmi3Status, String, String)>>>);

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: env is the Log we passed; strings are valid for the call.
    unsafe {
        let log = &*(env as *const Log);
        let c = CStr::from_ptr(category).to_string_lossy().into_owned();
        let m = CStr::from_ptr(message).to_string_lossy().into_owned();
        log.0.lock().unwrap().push((status, c, m));
    }
}

fn attr(xml: &str, name: &str) -> String {
    let needle = format!("{name}=\"");
    let i = xml.find(&needle).unwrap() + needle.len();
    xml[i..].split('"').next().unwrap().to_owned()
}

/// A live instance; freed on drop.
pub struct Inst<'a> {
    pub fmu: &'a Fmu,
    pub ptr: fmi3Instance,
    pub log: Box<Log>,
}

impl Inst<'_> {
    pub fn messages(&self) -> Vec<String> {
        self.log
            .0
            .lock()
            .unwrap()
            .iter()
            .map(|m| m.2.clone())
            .collect()
    }
    pub fn clear_log(&self) {
        self.log.0.lock().unwrap().clear();
    }
    /// The last message, which must exist (every refusal logs one).
    pub fn last_message(&self) -> String {
        self.messages().last().cloned().expect("no log message")
    }

    pub fn enter_init(&self, start: f64) -> fmi3Status {
        unsafe {
            self.fmu
                .lib
                .fmi3EnterInitializationMode(self.ptr, false, 0.0, start, false, 0.0)
        }
    }
    pub fn exit_init(&self) -> fmi3Status {
        unsafe { self.fmu.lib.fmi3ExitInitializationMode(self.ptr) }
    }
    pub fn init(&self) {
        assert_eq!(self.enter_init(0.0), OK, "{:?}", self.messages());
        assert_eq!(self.exit_init(), OK, "{:?}", self.messages());
    }
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> fmi3Status {
        unsafe {
            self.fmu.lib.fmi3SetFloat64(
                self.ptr,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
                values.len(),
            )
        }
    }
    pub fn get(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe {
            self.fmu.lib.fmi3GetFloat64(
                self.ptr,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        (s, out)
    }
    pub fn set_bool(&self, vr: u32, v: bool) -> fmi3Status {
        unsafe { self.fmu.lib.fmi3SetBoolean(self.ptr, &vr, 1, &v, 1) }
    }
    /// `fmi3DoStep`: the status, `earlyReturn` and `lastSuccessfulTime`.
    pub fn step_full(&self, t: f64, h: f64) -> (fmi3Status, bool, f64) {
        let (mut a, mut b, mut early, mut last) = (false, false, false, f64::NAN);
        let s = unsafe {
            self.fmu
                .lib
                .fmi3DoStep(self.ptr, t, h, true, &mut a, &mut b, &mut early, &mut last)
        };
        (s, early, last)
    }
    pub fn step(&self, t: f64, h: f64) -> fmi3Status {
        let (mut a, mut b, mut c, mut last) = (false, false, false, 0.0);
        unsafe {
            self.fmu
                .lib
                .fmi3DoStep(self.ptr, t, h, true, &mut a, &mut b, &mut c, &mut last)
        }
    }
    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            unsafe { self.fmu.lib.fmi3GetFMUState(self.ptr, &mut s) },
            OK
        );
        s
    }
    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        unsafe { self.fmu.lib.fmi3SetFMUState(self.ptr, s) }
    }
    pub fn free_state(&self, mut s: fmi3FMUState) -> fmi3Status {
        unsafe { self.fmu.lib.fmi3FreeFMUState(self.ptr, &mut s) }
    }
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        assert_eq!(
            unsafe { self.fmu.lib.fmi3SerializedFMUStateSize(self.ptr, s, &mut n) },
            OK
        );
        let mut buf = vec![0u8; n];
        assert_eq!(
            unsafe {
                self.fmu
                    .lib
                    .fmi3SerializeFMUState(self.ptr, s, buf.as_mut_ptr(), n)
            },
            OK
        );
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (fmi3Status, fmi3FMUState) {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        let st = unsafe {
            self.fmu
                .lib
                .fmi3DeserializeFMUState(self.ptr, bytes.as_ptr(), bytes.len(), &mut s)
        };
        (st, s)
    }
}

impl Drop for Inst<'_> {
    fn drop(&mut self) {
        unsafe { self.fmu.lib.fmi3FreeInstance(self.ptr) }
    }
}

pub fn c(s: &str) -> CString {
    CString::new(s).unwrap()
}

pub fn cstr_ptr(s: &CString) -> *const c_char {
    s.as_ptr()
}

pub fn path_exists(p: &Path) -> bool {
    p.exists()
}

/// Simulates `name`'s FMU with fmpy (`tests/python/fmpy_run.py`) at step `h` up to `stop`,
/// with the inputs `columns` given by `input(t)` at every communication point, and returns the
/// rows `[time, names...]` that fmpy recorded. `start_values` is `name=value,...` or empty.
pub fn fmpy_simulate(
    name: &str,
    h: f64,
    stop: f64,
    columns: &[&str],
    input: impl Fn(f64) -> Vec<f64>,
    names: &[&str],
    start_values: &str,
) -> Vec<Vec<f64>> {
    let python = repo().join(".venv/bin/python");
    assert!(
        python.exists(),
        "{} is missing: run `bash scripts/setup-venv.sh`",
        python.display()
    );
    let n = (stop / h).round() as usize;
    let dir = std::env::temp_dir().join(format!("aab-fmpy-{name}-{}-{n}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input_csv = dir.join("input.csv");
    let mut text = format!("time,{}\n", columns.join(","));
    for k in 0..=n {
        let t = k as f64 * h;
        let row: Vec<String> = input(t).iter().map(|v| format!("{v:?}")).collect();
        text.push_str(&format!("{t:?},{}\n", row.join(",")));
    }
    std::fs::write(&input_csv, text).unwrap();
    let output = dir.join("output.csv");
    let st = std::process::Command::new(python)
        .arg(repo().join("tests/python/fmpy_run.py"))
        .arg(fmu_path(name))
        .arg(h.to_string())
        .arg(stop.to_string())
        .arg(&input_csv)
        .arg(&output)
        .args(names)
        .env("AAB_FMPY_START_VALUES", start_values)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(&output)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(rows.len(), n + 1, "one row per communication point");
    rows
}
