//! Writing a system as SSP 1.0: `SystemStructure.ssd` (components with their connectors: outputs,
//! connected inputs, bound parameters; the connections, units, the default experiment), one `resources/<component>.ssv` per component
//! with its parameter values, and the `.ssp` archive that holds them with the FMUs. What
//! `ssp.rs` reads back into the same `SystemSpec`.
//!
//! SSP 1.0's default experiment has start and stop time only; the communication step and the
//! output interval, which a run of the master needs to repeat a result bit for bit, travel in an
//! `ssc:Annotation` of type `org.aab.master` that other tools ignore (SSP 1.0, 2.4.7).
//!
//! OMSimulator refuses a system that does not say which of its masters runs it ("internal
//! error" at import): its vendor annotation `org.openmodelica` on the system, with a fixed-step
//! master at the communication step, is written too, so that OMSimulator runs `drop.ssp` as it
//! is; other tools ignore it.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use quick_xml::escape::escape;

use crate::error::{Error, Result};
use crate::fmu::instance::Unpacked;
use crate::fmu::{Causality, ModelDescription, Value, VarType};
use crate::system::SystemSpec;

pub(crate) const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
pub(crate) const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
pub(crate) const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// The annotation type and namespace of the master's own experiment settings.
pub(crate) const AAB_ANNOTATION: &str = "org.aab.master";
pub(crate) const NS_AAB: &str = "urn:aab:master:1";
/// OMSimulator's vendor annotation: type and namespace, as OMSimulator writes them itself.
pub(crate) const OMS_ANNOTATION: &str = "org.openmodelica";
pub(crate) const NS_OMS: &str =
    "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd";

/// The experiment the SSD proposes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Experiment {
    pub start_time: f64,
    pub stop_time: f64,
    /// The master's communication step [s].
    pub step: Option<f64>,
    /// The master's recording interval [s].
    pub output_interval: Option<f64>,
    /// The adaptive master's top rung [s] and top rung while the coupling is active
    /// ([`crate::Ladder`]): `--algorithm adaptive` steps on the ladder from `step`.
    pub max_step: Option<f64>,
    pub active_max_step: Option<f64>,
}

/// The text files of an SSP and the FMUs it packs.
#[derive(Debug, Clone)]
pub struct SspFiles {
    /// `SystemStructure.ssd`.
    pub ssd: String,
    /// (path in the archive, text): `resources/<component>.ssv`.
    pub ssvs: Vec<(String, String)>,
    /// (path in the archive, FMU on disk): `resources/<file name>.fmu`.
    pub fmus: Vec<(String, PathBuf)>,
}

/// The FMU variable types as SSP 1.0 names them (SSP 1.0 has no sized numeric types).
fn ssp_type(ty: VarType) -> Option<&'static str> {
    Some(match ty {
        VarType::Float32 | VarType::Float64 => "Real",
        VarType::Int8
        | VarType::UInt8
        | VarType::Int16
        | VarType::UInt16
        | VarType::Int32
        | VarType::UInt32
        | VarType::Int64
        | VarType::UInt64 => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
        VarType::Enumeration => "Enumeration",
        VarType::Binary | VarType::Clock => return None,
    })
}

/// A value as XML Schema text (xs:double, xs:int, xs:boolean), read back to the same value.
fn schema_text(v: &Value) -> String {
    match v {
        Value::Bool(b) => b.to_string(),
        Value::Float(x) if x.is_infinite() => if *x > 0.0 { "INF" } else { "-INF" }.into(),
        Value::Float(x) if x.is_nan() => "NaN".into(),
        Value::Str(s) => s.clone(),
        other => other.to_string(),
    }
}

fn attr(s: &str) -> std::borrow::Cow<'_, str> {
    escape(s)
}

/// The SSD and SSVs of `spec` named `name`, with the FMUs packed under `resources/`.
pub fn describe(name: &str, spec: &SystemSpec, exp: &Experiment) -> Result<SspFiles> {
    // One archive entry per FMU file; two different files with one name get a suffix.
    let mut fmus: Vec<(String, PathBuf)> = Vec::new();
    let mut mds: Vec<ModelDescription> = Vec::new();
    let mut comp_fmu: Vec<usize> = Vec::new();
    for (_, path) in &spec.components {
        let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.clone());
        let i = match fmus
            .iter()
            .position(|(_, p)| std::fs::canonicalize(p).unwrap_or_else(|_| p.clone()) == key)
        {
            Some(i) => i,
            None => {
                let file = path
                    .file_name()
                    .map(|f| f.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "component.fmu".into());
                let mut entry = format!("resources/{file}");
                let mut n = 2;
                while fmus.iter().any(|(e, _)| *e == entry) {
                    entry = format!("resources/{n}-{file}");
                    n += 1;
                }
                mds.push(Unpacked::open(path)?.md);
                fmus.push((entry, path.clone()));
                fmus.len() - 1
            }
        };
        comp_fmu.push(i);
    }

    // Parameter values per component, the last value of a variable winning, checked and
    // written canonically (they read back to the same value).
    let mut params: Vec<BTreeMap<String, Value>> = vec![BTreeMap::new(); spec.components.len()];
    let mut order: Vec<Vec<String>> = vec![Vec::new(); spec.components.len()];
    for (r, text) in &spec.parameters {
        let ci = spec
            .components
            .iter()
            .position(|(n, _)| *n == r.component)
            .ok_or_else(|| Error::system(format!("`{r}`: no component `{}`", r.component)))?;
        let md = &mds[comp_fmu[ci]];
        let v = md.variable(&r.variable).ok_or_else(|| {
            Error::system(format!(
                "`{r}`: component `{}` has no variable `{}`",
                r.component, r.variable
            ))
        })?;
        let value = Value::parse(v.ty, text, md.enumeration_items(v))
            .map_err(|e| Error::system(format!("cannot write `{r}` to SSV: {e}")))?;
        if params[ci].insert(r.variable.clone(), value).is_none() {
            order[ci].push(r.variable.clone());
        }
    }

    let mut ssd = String::new();
    let w = &mut ssd;
    let _ = writeln!(w, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        w,
        r#"<ssd:SystemStructureDescription xmlns:ssd="{NS_SSD}" xmlns:ssc="{NS_SSC}" xmlns:ssv="{NS_SSV}" version="1.0" name="{}" generationTool="aab">"#,
        attr(name)
    );
    let _ = writeln!(w, r#"  <ssd:System name="{}">"#, attr(name));
    let _ = writeln!(w, "    <ssd:Elements>");
    let mut units: BTreeMap<String, [i32; 8]> = BTreeMap::new();
    let mut unit_defs = Vec::new();
    let mut ssvs = Vec::new();
    for (ci, (cname, _)) in spec.components.iter().enumerate() {
        let md = &mds[comp_fmu[ci]];
        let _ = writeln!(
            w,
            r#"      <ssd:Component name="{}" type="application/x-fmu-sharedlibrary" source="{}">"#,
            attr(cname),
            attr(&fmus[comp_fmu[ci]].0)
        );
        let _ = writeln!(w, "        <ssd:Connectors>");
        let mut seen = std::collections::HashSet::new();
        for v in &md.variables {
            // Every output (to record), the inputs a connection drives and the parameters the
            // SSV binds. An input left open keeps its start value and is no connector: an SSP
            // tool may take every input connector for a connected one (fmpy 0.3.32's SSP
            // simulator then feeds it the previous input's source).
            let bound = params[ci].contains_key(&v.name);
            let connected_input = v.causality == Causality::Input
                && spec
                    .connections
                    .iter()
                    .any(|(_, to)| to.component == *cname && to.variable == v.name);
            let wanted = bound || connected_input || v.causality == Causality::Output;
            if !wanted || v.is_array || !seen.insert(v.name.clone()) {
                continue;
            }
            let Some(t) = ssp_type(v.ty) else { continue };
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Parameter | Causality::StructuralParameter => "parameter",
                Causality::CalculatedParameter => "calculatedParameter",
                _ => "unspecified",
            };
            let _ = write!(
                w,
                r#"          <ssd:Connector name="{}" kind="{kind}">"#,
                attr(&v.name)
            );
            match (t, md.effective_unit(v)) {
                ("Real", Some(u)) if md.unit_definition(&u).is_some_and(|d| d.has_base_unit) => {
                    let d = md.unit_definition(&u).expect("checked");
                    if let Some(prev) = units.get(&u) {
                        if *prev != d.exponents {
                            return Err(Error::system(format!(
                                "unit `{u}` has two definitions among the FMUs; SSP needs one"
                            )));
                        }
                    } else {
                        units.insert(u.clone(), d.exponents);
                        unit_defs.push(d.clone());
                    }
                    let _ = write!(w, r#"<ssc:Real unit="{}"/>"#, attr(&u));
                }
                // SSP 1.0's Enumeration names an ssd:Enumerations entry; the FMU knows the type.
                ("Enumeration", _) => {}
                (t, _) => {
                    let _ = write!(w, "<ssc:{t}/>");
                }
            }
            let _ = writeln!(w, "</ssd:Connector>");
        }
        let _ = writeln!(w, "        </ssd:Connectors>");
        if !order[ci].is_empty() {
            let file = format!("resources/{cname}.ssv");
            let _ = writeln!(
                w,
                r#"        <ssd:ParameterBindings><ssd:ParameterBinding source="{}"/></ssd:ParameterBindings>"#,
                attr(&file)
            );
            ssvs.push((file, ssv(cname, md, &order[ci], &params[ci])));
        }
        let _ = writeln!(w, "      </ssd:Component>");
    }
    let _ = writeln!(w, "    </ssd:Elements>");
    if !spec.connections.is_empty() {
        let _ = writeln!(w, "    <ssd:Connections>");
        for (from, to) in &spec.connections {
            let _ = writeln!(
                w,
                r#"      <ssd:Connection startElement="{}" startConnector="{}" endElement="{}" endConnector="{}"/>"#,
                attr(&from.component),
                attr(&from.variable),
                attr(&to.component),
                attr(&to.variable)
            );
        }
        let _ = writeln!(w, "    </ssd:Connections>");
    }
    if let Some(h) = exp.step {
        let _ = writeln!(w, "    <ssd:Annotations>");
        let _ = writeln!(
            w,
            r#"      <ssc:Annotation type="{OMS_ANNOTATION}"><oms:Annotations xmlns:oms="{NS_OMS}"><oms:SimulationInformation><oms:FixedStepMaster description="oms-ma" stepSize="{h:?}"/></oms:SimulationInformation></oms:Annotations></ssc:Annotation>"#
        );
        let _ = writeln!(w, "    </ssd:Annotations>");
    }
    let _ = writeln!(w, "  </ssd:System>");
    if !unit_defs.is_empty() {
        let _ = writeln!(w, "  <ssd:Units>");
        for u in &unit_defs {
            let _ = write!(w, r#"    <ssc:Unit name="{}"><ssc:BaseUnit"#, attr(&u.name));
            for (k, e) in ["kg", "m", "s", "A", "K", "mol", "cd", "rad"]
                .iter()
                .zip(u.exponents)
            {
                if e != 0 {
                    let _ = write!(w, r#" {k}="{e}""#);
                }
            }
            if u.factor != 1.0 {
                let _ = write!(w, r#" factor="{:?}""#, u.factor);
            }
            if u.offset != 0.0 {
                let _ = write!(w, r#" offset="{:?}""#, u.offset);
            }
            let _ = writeln!(w, "/></ssc:Unit>");
        }
        let _ = writeln!(w, "  </ssd:Units>");
    }
    let _ = write!(
        w,
        r#"  <ssd:DefaultExperiment startTime="{:?}" stopTime="{:?}""#,
        exp.start_time, exp.stop_time
    );
    if exp.step.is_some()
        || exp.output_interval.is_some()
        || exp.max_step.is_some()
        || exp.active_max_step.is_some()
    {
        let _ = writeln!(w, ">");
        let _ = writeln!(w, "    <ssd:Annotations>");
        let _ = write!(
            w,
            r#"      <ssc:Annotation type="{AAB_ANNOTATION}"><aab:Experiment xmlns:aab="{NS_AAB}""#
        );
        if let Some(h) = exp.step {
            let _ = write!(w, r#" stepSize="{h:?}""#);
        }
        if let Some(dt) = exp.output_interval {
            let _ = write!(w, r#" outputInterval="{dt:?}""#);
        }
        if let Some(h) = exp.max_step {
            let _ = write!(w, r#" maxStep="{h:?}""#);
        }
        if let Some(h) = exp.active_max_step {
            let _ = write!(w, r#" activeMaxStep="{h:?}""#);
        }
        let _ = writeln!(w, "/></ssc:Annotation>");
        let _ = writeln!(w, "    </ssd:Annotations>");
        let _ = writeln!(w, "  </ssd:DefaultExperiment>");
    } else {
        let _ = writeln!(w, "/>");
    }
    let _ = writeln!(w, "</ssd:SystemStructureDescription>");
    Ok(SspFiles { ssd, ssvs, fmus })
}

/// The parameter set of one component.
fn ssv(
    component: &str,
    md: &ModelDescription,
    order: &[String],
    values: &BTreeMap<String, Value>,
) -> String {
    let mut s = String::new();
    let _ = writeln!(s, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        s,
        r#"<ssv:ParameterSet xmlns:ssv="{NS_SSV}" version="1.0" name="{}">"#,
        attr(component)
    );
    let _ = writeln!(s, "  <ssv:Parameters>");
    for name in order {
        let (Some(v), Some(value)) = (md.variable(name), values.get(name)) else {
            continue;
        };
        let Some(t) = ssp_type(v.ty) else { continue };
        // An SSV Enumeration value is the item name (the SSV schema says so).
        let text = match value {
            Value::Int(i) if v.ty == VarType::Enumeration => md
                .enumeration_items(v)
                .iter()
                .find(|(_, x)| x == i)
                .map(|(n, _)| n.clone())
                .unwrap_or_else(|| i.to_string()),
            other => schema_text(other),
        };
        let _ = writeln!(
            s,
            r#"    <ssv:Parameter name="{}"><ssv:{t} value="{}"/></ssv:Parameter>"#,
            attr(name),
            attr(&text)
        );
    }
    let _ = writeln!(s, "  </ssv:Parameters>");
    let _ = writeln!(s, "</ssv:ParameterSet>");
    s
}

/// Write the `.ssp` archive: the SSD at its root, the SSVs and the FMUs under `resources/`.
pub fn write_ssp(path: &Path, files: &SspFiles) -> Result<()> {
    let werr = |e: std::io::Error| Error::write(path, e);
    let zerr = |e: zip::result::ZipError| Error::write(path, std::io::Error::other(e));
    let f = std::fs::File::create(path).map_err(werr)?;
    let mut z = zip::ZipWriter::new(f);
    let opts: zip::write::SimpleFileOptions = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    z.start_file("SystemStructure.ssd", opts).map_err(zerr)?;
    z.write_all(files.ssd.as_bytes()).map_err(werr)?;
    for (entry, text) in &files.ssvs {
        z.start_file(entry.as_str(), opts).map_err(zerr)?;
        z.write_all(text.as_bytes()).map_err(werr)?;
    }
    // An FMU is itself a zip: stored, not compressed again.
    let stored = opts.compression_method(zip::CompressionMethod::Stored);
    for (entry, fmu) in &files.fmus {
        let bytes = std::fs::read(fmu).map_err(|e| Error::io(fmu, e))?;
        z.start_file(entry.as_str(), stored).map_err(zerr)?;
        z.write_all(&bytes).map_err(werr)?;
    }
    z.finish().map_err(zerr)?;
    Ok(())
}
