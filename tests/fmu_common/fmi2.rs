//! An FMI 2.0 importer's view of our FMI 2.0 twins (`target/fmu/fmi2/*.fmu`): unpack, dlopen,
//! call `fmi2Functions.h` as an FMI 2.0 tool would. The logger is C-variadic, so it is fmi-sys's
//! C trampoline, which formats the message and reports it to the `log` facade; [`Capture`]
//! collects the records per instance name.

use std::ffi::CString;
use std::path::PathBuf;
use std::sync::{Mutex, Once};

pub use fmi_sys::fmi2::*;

pub const OK: fmi2Status = fmi2Status_fmi2OK;
pub const WARNING: fmi2Status = fmi2Status_fmi2Warning;
pub const DISCARD: fmi2Status = fmi2Status_fmi2Discard;
pub const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Log records of every FMI 2.0 instance of this test process: (instance name, message).
static RECORDS: Mutex<Vec<(String, String)>> = Mutex::new(Vec::new());

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        RECORDS
            .lock()
            .unwrap()
            .push((r.target().to_owned(), r.args().to_string()));
    }
    fn flush(&self) {}
}

fn install_logger() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        log::set_logger(&Capture).expect("no other logger in the test process");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// Messages logged so far by the instance named `name`.
pub fn messages(name: &str) -> Vec<String> {
    RECORDS
        .lock()
        .unwrap()
        .iter()
        .filter(|(n, _)| n == name)
        .map(|(_, m)| m.clone())
        .collect()
}

/// An unpacked FMI 2.0 FMU: its model description and its loaded binary.
pub struct Fmu2 {
    pub dir: PathBuf,
    pub xml: String,
    pub lib: Fmi2Binding,
}

impl Fmu2 {
    pub fn load(name: &str) -> Fmu2 {
        install_logger();
        let fmu = super::fmu_path(&format!("fmi2/{name}"));
        let dir = std::env::temp_dir().join(format!(
            "aab-test2-{name}-{}-{:?}",
            std::process::id(),
            std::thread::current().id()
        ));
        let _ = std::fs::remove_dir_all(&dir);
        let file = std::fs::File::open(&fmu).unwrap();
        zip::ZipArchive::new(file).unwrap().extract(&dir).unwrap();
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let so = dir.join(format!("binaries/linux64/{name}.so"));
        // SAFETY: our own FMU binary.
        let lib = unsafe { Fmi2Binding::new(&so) }.unwrap();
        Fmu2 { dir, xml, lib }
    }

    pub fn guid(&self) -> String {
        let i = self.xml.find("guid=\"").unwrap() + 6;
        self.xml[i..].split('"').next().unwrap().to_owned()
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

    pub fn callbacks() -> fmi2CallbackFunctions {
        fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }
    }

    /// `fmi2Instantiate` as a Co-Simulation importer calls it; None where it returned NULL.
    pub fn instantiate_with(
        &self,
        name: &str,
        kind: fmi2Type,
        guid: &str,
        functions: Option<&fmi2CallbackFunctions>,
    ) -> Option<Inst2<'_>> {
        let cname = CString::new(name).unwrap();
        let cguid = CString::new(guid).unwrap();
        // SAFETY: valid strings and callback structure for the duration of the call.
        let c = unsafe {
            self.lib.fmi2Instantiate(
                cname.as_ptr(),
                kind,
                cguid.as_ptr(),
                std::ptr::null(),
                functions.map_or(std::ptr::null(), |f| f as *const _),
                0,
                1,
            )
        };
        (!c.is_null()).then(|| Inst2 {
            fmu: self,
            c,
            name: name.to_owned(),
        })
    }

    pub fn instantiate(&self, name: &str) -> Inst2<'_> {
        let f = Self::callbacks();
        self.instantiate_with(name, fmi2Type_fmi2CoSimulation, &self.guid(), Some(&f))
            .expect("fmi2Instantiate returned NULL")
    }
}

impl Drop for Fmu2 {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// A live FMI 2.0 instance; freed on drop.
pub struct Inst2<'a> {
    pub fmu: &'a Fmu2,
    pub c: fmi2Component,
    pub name: String,
}

impl Inst2<'_> {
    pub fn last_message(&self) -> String {
        messages(&self.name)
            .last()
            .cloned()
            .expect("no log message")
    }
    pub fn setup(&self, start: f64, stop: Option<f64>) -> fmi2Status {
        unsafe {
            self.fmu.lib.fmi2SetupExperiment(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        }
    }
    pub fn init(&self) {
        assert_eq!(self.setup(0.0, None), OK);
        assert_eq!(
            unsafe { self.fmu.lib.fmi2EnterInitializationMode(self.c) },
            OK
        );
        assert_eq!(
            unsafe { self.fmu.lib.fmi2ExitInitializationMode(self.c) },
            OK
        );
    }
    pub fn set(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        unsafe {
            self.fmu
                .lib
                .fmi2SetReal(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        }
    }
    pub fn get(&self, vrs: &[u32]) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![0.0; vrs.len()];
        let s = unsafe {
            self.fmu
                .lib
                .fmi2GetReal(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        };
        (s, out)
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { self.fmu.lib.fmi2DoStep(self.c, t, h, 1) }
    }
}

impl Drop for Inst2<'_> {
    fn drop(&mut self) {
        unsafe { self.fmu.lib.fmi2FreeInstance(self.c) }
    }
}
