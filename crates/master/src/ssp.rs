//! System Structure and Parameterization (SSP 1.0): `.ssd` files and `.ssp` archives.
//!
//! Read: the components of the root system (`ssd:Component` with `source`, the same FMU may be
//! used by several components), their parameter values (`ssd:ParameterBindings` with inline
//! `ssd:ParameterValues`/`ssv:ParameterSet` or an `.ssv` file as `source`, optionally with a
//! `prefix`), parameter bindings of the system itself (names `COMPONENT.VAR`), the connections
//! between components, and `ssd:DefaultExperiment` (start and stop time; the communication
//! step and output interval from the master's own `org.aab.master` annotation, which
//! `ssp_write.rs` writes). Nested systems and connections to the system's own connectors are
//! refused with a message.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::error::{Error, Result};
use crate::fmu::archive::{unzip_into, TempDir};
use crate::system::{SystemSpec, VarRef};

/// A system read from SSP; holds the unpacked archive (if any) while the FMUs are in use.
pub struct SspSystem {
    pub spec: SystemSpec,
    _tmp: Option<TempDir>,
}

fn bad(path: &Path, reason: impl Into<String>) -> Error {
    Error::Ssp {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

/// Read `.ssp` (zip with `SystemStructure.ssd`) or `.ssd`.
pub fn load(path: &Path) -> Result<SspSystem> {
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.is_dir() {
        let ssd = path.join("SystemStructure.ssd");
        let spec = read_ssd(&ssd, path)?;
        return Ok(SspSystem { spec, _tmp: None });
    }
    let mut head = [0u8; 4];
    {
        use std::io::Read;
        let mut f = std::fs::File::open(path).map_err(|e| Error::io(path, e))?;
        let _ = f.read(&mut head);
    }
    if &head == b"PK\x03\x04" {
        let tmp = TempDir::new("aab-ssp")?;
        unzip_into(path, tmp.path())?;
        let ssd = tmp.path().join("SystemStructure.ssd");
        if !ssd.is_file() {
            return Err(bad(
                path,
                "the archive has no SystemStructure.ssd at its root",
            ));
        }
        let spec = read_ssd(&ssd, tmp.path())?;
        return Ok(SspSystem {
            spec,
            _tmp: Some(tmp),
        });
    }
    let base = path.parent().unwrap_or(Path::new(".")).to_path_buf();
    let spec = read_ssd(path, &base)?;
    Ok(SspSystem { spec, _tmp: None })
}

type Attrs = HashMap<String, String>;

fn attrs(e: &BytesStart<'_>, path: &Path) -> Result<Attrs> {
    let mut out = HashMap::new();
    for a in e.attributes() {
        let a = a.map_err(|err| bad(path, format!("bad attribute: {err}")))?;
        let key = String::from_utf8_lossy(a.key.local_name().as_ref()).into_owned();
        let v = a
            .unescape_value()
            .map_err(|err| bad(path, format!("bad attribute value: {err}")))?
            .into_owned();
        out.insert(key, v);
    }
    Ok(out)
}

/// Resolve an SSP `source` URI relative to `base`.
fn resolve_source(base: &Path, source: &str, path: &Path) -> Result<PathBuf> {
    let s = source.strip_prefix("file:").unwrap_or(source);
    let s = s.strip_prefix("./").unwrap_or(s);
    if s.contains("://") {
        return Err(bad(
            path,
            format!("source `{source}`: only local files are supported"),
        ));
    }
    let p = Path::new(s);
    Ok(if p.is_absolute() {
        p.to_path_buf()
    } else {
        base.join(p)
    })
}

/// Parameters of an `ssv:ParameterSet` (inline or a file): (name, value text).
fn parameter_set(
    reader: &mut Reader<&[u8]>,
    path: &Path,
    end_depth: usize,
) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    let mut depth = end_depth;
    let mut current: Option<String> = None;
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| bad(path, format!("malformed XML: {e}")))?;
        let empty = matches!(ev, Event::Empty(_));
        match ev {
            Event::Start(e) | Event::Empty(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                let a = attrs(&e, path)?;
                match name.as_str() {
                    "Parameter" => current = a.get("name").cloned(),
                    "Real" | "Float64" | "Float32" | "Integer" | "Int8" | "Int16" | "Int32"
                    | "Int64" | "UInt8" | "UInt16" | "UInt32" | "UInt64" | "Boolean" | "String"
                    | "Enumeration" => {
                        if let (Some(p), Some(v)) = (current.as_ref(), a.get("value")) {
                            out.push((p.clone(), v.clone()));
                        }
                    }
                    _ => {}
                }
                if !empty {
                    depth += 1;
                }
            }
            Event::End(_) => {
                if depth == end_depth {
                    return Ok(out);
                }
                depth -= 1;
            }
            Event::Eof => return Ok(out),
            _ => {}
        }
    }
}

/// Largest `.ssd`/`.ssv` file read. A `source` may name any local path: without the cap and
/// the regular-file check, `/dev/zero` or a FIFO would make the reader exhaust memory or
/// hang (found by fuzzing, docs/hardening.md).
const MAX_XML_BYTES: u64 = 64 << 20;

fn read_xml_file(file: &Path) -> Result<String> {
    use std::io::Read;
    let meta = std::fs::metadata(file).map_err(|e| Error::io(file, e))?;
    if !meta.is_file() {
        return Err(bad(file, "not a regular file"));
    }
    let f = std::fs::File::open(file).map_err(|e| Error::io(file, e))?;
    let mut text = String::new();
    f.take(MAX_XML_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| Error::io(file, e))?;
    if text.len() as u64 > MAX_XML_BYTES {
        return Err(bad(file, format!("larger than {MAX_XML_BYTES} bytes")));
    }
    Ok(text)
}

fn read_ssv_file(file: &Path) -> Result<Vec<(String, String)>> {
    let text = read_xml_file(file)?;
    let mut reader = Reader::from_str(&text);
    reader.config_mut().trim_text(true);
    parameter_set(&mut reader, file, 0)
}

fn read_ssd(ssd: &Path, base: &Path) -> Result<SystemSpec> {
    let text = read_xml_file(ssd)?;
    let mut reader = Reader::from_str(&text);
    reader.config_mut().trim_text(true);
    let mut spec = SystemSpec::default();
    let mut stack: Vec<String> = Vec::new();
    let mut component: Option<String> = None;
    let mut system_depth = 0usize;
    let mut binding_prefix: Option<String> = None;
    let mut saw_root = false;
    // Inside `ssc:Annotation type="org.aab.master"` of the default experiment.
    let mut aab_annotation = false;
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| bad(ssd, format!("malformed XML: {e}")))?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e.clone(), false),
            Event::Empty(e) => (e.clone(), true),
            Event::End(e) => {
                let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
                if name == "Component" {
                    component = None;
                }
                if name == "System" {
                    system_depth -= 1;
                }
                if name == "Annotation" {
                    aab_annotation = false;
                }
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let a = attrs(&e, ssd)?;
        match name.as_str() {
            "SystemStructureDescription" => saw_root = true,
            "System" => {
                system_depth += 1;
                if system_depth > 1 {
                    return Err(bad(
                        ssd,
                        "nested systems are not supported; flatten the system",
                    ));
                }
            }
            "Component" => {
                let cname = a
                    .get("name")
                    .cloned()
                    .ok_or_else(|| bad(ssd, "a Component without name"))?;
                let source = a
                    .get("source")
                    .ok_or_else(|| bad(ssd, format!("component `{cname}` has no source")))?;
                if let Some(t) = a.get("type") {
                    if t != "application/x-fmu-sharedlibrary" {
                        return Err(bad(
                            ssd,
                            format!("component `{cname}` has type `{t}`; only FMUs are supported"),
                        ));
                    }
                }
                let p = resolve_source(base, source, ssd)?;
                if spec.components.iter().any(|(n, _)| *n == cname) {
                    return Err(bad(ssd, format!("duplicate component name `{cname}`")));
                }
                spec.add_component(&cname, &p)?;
                if !empty {
                    component = Some(cname);
                }
            }
            "ParameterBinding" => {
                binding_prefix = a.get("prefix").cloned();
                if let Some(src) = a.get("source") {
                    let file = resolve_source(base, src, ssd)?;
                    let params = read_ssv_file(&file)?;
                    add_params(
                        &mut spec,
                        component.as_deref(),
                        binding_prefix.as_deref(),
                        params,
                        ssd,
                    )?;
                }
            }
            "ParameterSet" if !empty => {
                let params = parameter_set(&mut reader, ssd, 0)?;
                add_params(
                    &mut spec,
                    component.as_deref(),
                    binding_prefix.as_deref(),
                    params,
                    ssd,
                )?;
                // parameter_set consumed the closing tag
                continue;
            }
            "Connection" => {
                let get = |k: &str| a.get(k).cloned();
                let (se, sc, ee, ec) = (
                    get("startElement"),
                    get("startConnector"),
                    get("endElement"),
                    get("endConnector"),
                );
                let (Some(sc), Some(ec)) = (sc, ec) else {
                    return Err(bad(ssd, "a Connection without startConnector/endConnector"));
                };
                let (Some(se), Some(ee)) = (se, ee) else {
                    return Err(bad(
                        ssd,
                        format!(
                            "connection {sc} -> {ec} involves a connector of the system itself; \
                             only connections between components are supported"
                        ),
                    ));
                };
                spec.connections.push((
                    VarRef {
                        component: se,
                        variable: sc,
                    },
                    VarRef {
                        component: ee,
                        variable: ec,
                    },
                ));
            }
            "DefaultExperiment" if stack.len() == 1 => {
                let num = |k: &str| -> Result<Option<f64>> {
                    a.get(k)
                        .map(|s| {
                            s.trim()
                                .parse::<f64>()
                                .map_err(|_| bad(ssd, format!("{k}=\"{s}\" is not a number")))
                        })
                        .transpose()
                };
                spec.start_time = num("startTime")?;
                spec.stop_time = num("stopTime")?;
            }
            "Annotation" if stack.len() == 3 && stack[1] == "DefaultExperiment" => {
                aab_annotation =
                    a.get("type").map(String::as_str) == Some(crate::ssp_write::AAB_ANNOTATION);
            }
            "Experiment" if aab_annotation => {
                let num = |k: &str| -> Result<Option<f64>> {
                    a.get(k)
                        .map(|s| {
                            s.trim()
                                .parse::<f64>()
                                .ok()
                                .filter(|v| v.is_finite() && *v > 0.0)
                                .ok_or_else(|| {
                                    bad(ssd, format!("{k}=\"{s}\" is not a positive number"))
                                })
                        })
                        .transpose()
                };
                spec.step = num("stepSize")?;
                spec.output_interval = num("outputInterval")?;
                spec.tolerance = num("tolerance")?;
                spec.max_step = num("maxStep")?;
                spec.active_max_step = num("activeMaxStep")?;
            }
            "Interface" if aab_annotation => {
                let (Some(c), Some(i)) = (a.get("component"), a.get("interface")) else {
                    return Err(bad(
                        ssd,
                        "<aab:Interface> needs component=\"NAME\" and interface=\"me|cs\"",
                    ));
                };
                let i = i.parse().map_err(|e: String| bad(ssd, e))?;
                spec.interfaces.push((c.clone(), i));
            }
            _ => {}
        }
        if !empty {
            stack.push(name);
        }
    }
    if !saw_root {
        return Err(bad(ssd, "no <ssd:SystemStructureDescription> root element"));
    }
    if !stack.is_empty() {
        return Err(bad(ssd, format!("unclosed element <{}>", stack[0])));
    }
    Ok(spec)
}

fn add_params(
    spec: &mut SystemSpec,
    component: Option<&str>,
    prefix: Option<&str>,
    params: Vec<(String, String)>,
    ssd: &Path,
) -> Result<()> {
    for (name, value) in params {
        let name = match prefix {
            Some(p) => name.strip_prefix(p).unwrap_or(&name).to_string(),
            None => name,
        };
        let r = match component {
            Some(c) => VarRef {
                component: c.to_string(),
                variable: name,
            },
            None => VarRef::parse(&name).map_err(|_| {
                bad(
                    ssd,
                    format!("system parameter `{name}` must be named COMPONENT.VARIABLE"),
                )
            })?,
        };
        spec.parameters.push((r, value));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_components_parameters_and_connections() {
        let dir = TempDir::new("aab-ssd-test").unwrap();
        let ssd = dir.path().join("s.ssd");
        std::fs::write(
            dir.path().join("b.ssv"),
            r#"<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="p">
  <ssv:Parameters><ssv:Parameter name="seal.stiffness"><ssv:Real value="2e6"/></ssv:Parameter></ssv:Parameters>
</ssv:ParameterSet>"#,
        )
        .unwrap();
        std::fs::write(
            &ssd,
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
  xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="s">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="A" type="application/x-fmu-sharedlibrary" source="resources/bearing.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="a">
                <ssv:Parameters>
                  <ssv:Parameter name="pid.enabled"><ssv:Boolean value="false"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="B" source="resources/bearing.fmu">
        <ssd:ParameterBindings><ssd:ParameterBinding source="b.ssv"/></ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="A" startConnector="displacement.x" endElement="B" endConnector="contactForce.x"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.5">
    <ssd:Annotations>
      <ssc:Annotation type="org.other.tool"><o:Experiment xmlns:o="urn:o" stepSize="7"/></ssc:Annotation>
      <ssc:Annotation type="org.aab.master"><aab:Experiment xmlns:aab="urn:aab:master:1" stepSize="1e-6" outputInterval="1e-5" maxStep="1.28e-4"/></ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>"#,
        )
        .unwrap();
        let s = load(&ssd).unwrap();
        assert_eq!(s.spec.components.len(), 2);
        assert_eq!(
            s.spec.components[1].1,
            dir.path().join("resources/bearing.fmu")
        );
        assert_eq!(s.spec.parameters.len(), 2);
        assert_eq!(s.spec.parameters[0].0.to_string(), "A.pid.enabled");
        assert_eq!(s.spec.parameters[0].1, "false");
        assert_eq!(s.spec.parameters[1].0.to_string(), "B.seal.stiffness");
        assert_eq!(s.spec.connections[0].1.to_string(), "B.contactForce.x");
        assert_eq!(s.spec.stop_time, Some(0.5));
        // Only the master's own annotation sets the step; another tool's is ignored.
        assert_eq!(s.spec.step, Some(1e-6));
        assert_eq!(s.spec.output_interval, Some(1e-5));
        // the adaptive ladder's top rung; no top rung in contact given
        assert_eq!(s.spec.max_step, Some(1.28e-4));
        assert_eq!(s.spec.active_max_step, None);
    }
}
