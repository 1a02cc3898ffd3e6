//! Shared by the `harden_*` tests: the variables of a packed FMU read from its
//! `modelDescription.xml` (quick-xml, independent of the master's reader), which FMUs exist,
//! and deterministic input signals. The importer itself is `tests/fmu_common`.
#![allow(dead_code)]

use std::path::PathBuf;

use quick_xml::events::Event;
use quick_xml::Reader;

/// One `ModelVariables` entry.
#[derive(Clone, Debug)]
pub struct Var {
    /// Element name: `Float64`, `Int32`, `Boolean`, ...
    pub ty: String,
    pub name: String,
    pub vr: u32,
    pub causality: String,
    pub variability: String,
    pub unit: Option<String>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub start: Option<String>,
}

/// Every variable of the model description, in document order.
pub fn variables(xml: &str) -> Vec<Var> {
    let mut reader = Reader::from_str(xml);
    let mut inside = false;
    let mut out = Vec::new();
    loop {
        match reader
            .read_event()
            .expect("modelDescription.xml is well formed")
        {
            Event::Start(e) if e.local_name().as_ref() == b"ModelVariables" => inside = true,
            Event::End(e) if e.local_name().as_ref() == b"ModelVariables" => inside = false,
            Event::Start(e) | Event::Empty(e) if inside => {
                let get = |key: &str| -> Option<String> {
                    e.attributes()
                        .filter_map(Result::ok)
                        .find(|a| a.key.as_ref() == key.as_bytes())
                        .map(|a| a.unescape_value().unwrap().into_owned())
                };
                let (Some(name), Some(vr)) = (get("name"), get("valueReference")) else {
                    continue;
                };
                out.push(Var {
                    ty: String::from_utf8_lossy(e.local_name().as_ref()).into_owned(),
                    name,
                    vr: vr.parse().unwrap(),
                    causality: get("causality").unwrap_or_else(|| "local".into()),
                    variability: get("variability").unwrap_or_else(|| "continuous".into()),
                    unit: get("unit"),
                    min: get("min").map(|s| s.parse().unwrap()),
                    max: get("max").map(|s| s.parse().unwrap()),
                    start: get("start"),
                });
            }
            Event::Eof => break,
            _ => {}
        }
    }
    out
}

pub fn float_vars<'a>(vars: &'a [Var], causality: &str) -> Vec<&'a Var> {
    vars.iter()
        .filter(|v| v.ty == "Float64" && v.causality == causality)
        .collect()
}

pub fn packed(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(format!("{name}.fmu"))
}

/// The FMUs to exercise: ActiveAuxiliaryBearing (required: the test fails without it, see
/// `fmu_common::fmu_path`), and RotorAMB when it has been packed.
pub fn fmus() -> Vec<&'static str> {
    let mut v = vec!["ActiveAuxiliaryBearing"];
    if packed("RotorAMB").exists() {
        v.push("RotorAMB");
    }
    v
}

/// A typical magnitude for an input of this unit, so that the drive is physical (forces of
/// tens of newtons, displacements of micrometres).
pub fn input_scale(unit: Option<&str>) -> f64 {
    match unit {
        Some("N") => 50.0,
        Some("m") => 2.0e-5,
        Some("m/s") => 1.0e-3,
        _ => 1.0,
    }
}

/// Deterministic, slowly varying drive of input `j` of instance `k` at step `n`.
pub fn drive(k: usize, j: usize, n: usize, scale: f64) -> f64 {
    let t = n as f64;
    let phase = 0.7 * k as f64 + 1.3 * j as f64;
    scale * (1.0 + 0.1 * k as f64) * ((0.01 * t + phase).sin() + 0.3 * (0.037 * t).cos())
}
