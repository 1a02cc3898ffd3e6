//! The walk over `modelDescription.xml`: each element, by its parent (and where that is
//! ambiguous its grandparent) and the FMI version, goes to its function in `elements.rs`;
//! `<ModelStructure>`, which names variables by index or value reference, is resolved once
//! every variable is known.

use std::path::Path;

use quick_xml::events::Event;
use quick_xml::Reader;

use super::elements;
use super::xml::{attrs_of, Attrs};
use super::{malformed, Causality, FmiVersion, ModelDescription, ModelVariable, VarType};
use crate::error::{Error, Result};

/// Parse the XML text; `path` names the FMU in error messages.
pub(super) fn parse(xml: &str, path: &Path) -> Result<ModelDescription> {
    let mut reader = Reader::from_str(xml);
    reader.config_mut().trim_text(true);
    let mut stack: Vec<String> = Vec::new();
    let mut walk = Walk::new(path);
    loop {
        let ev = reader
            .read_event()
            .map_err(|e| malformed(path, format!("{e} at byte {}", reader.error_position())))?;
        let (e, empty) = match ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                stack.pop();
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = String::from_utf8_lossy(e.local_name().as_ref()).into_owned();
        let a = attrs_of(xml, &e, path)?;
        walk.element(&stack, &name, a)?;
        if !empty {
            stack.push(name);
        }
    }
    walk.finish(&stack)
}

/// What the walk has read so far.
struct Walk<'p, 'x> {
    path: &'p Path,
    /// Set by the root element.
    md: Option<ModelDescription>,
    /// FMI 2.0: the elements that differ from FMI 3.0 take their own arms in `element`.
    fmi2: bool,
    saw_cs: bool,
    saw_me: bool,
    /// FMI 2.0 `ScalarVariable` / `SimpleType` attributes until their type element comes.
    pending: Option<Attrs<'x>>,
    /// FMI 2.0 `<Outputs><Unknown index>`, 1-based.
    fmi2_outputs: Vec<usize>,
    /// (output, dependencies) of <ModelStructure> as written: FMI 3.0 value references,
    /// FMI 2.0 1-based indices; resolved to variable indices at the end.
    raw_deps: Vec<(u64, Option<Vec<u64>>)>,
    /// (derivative, dependencies) as written, like `raw_deps`.
    raw_derivatives: Vec<(u64, Option<Vec<u64>>)>,
}

impl<'p, 'x> Walk<'p, 'x> {
    fn new(path: &'p Path) -> Self {
        Walk {
            path,
            md: None,
            fmi2: false,
            saw_cs: false,
            saw_me: false,
            pending: None,
            fmi2_outputs: Vec::new(),
            raw_deps: Vec::new(),
            raw_derivatives: Vec::new(),
        }
    }

    /// Element `name` with attributes `a`, inside the open elements `stack` (outermost first).
    fn element(&mut self, stack: &[String], name: &str, a: Attrs<'x>) -> Result<()> {
        let path = self.path;
        let fmi2 = self.fmi2;
        let Some(parent) = stack.last().map(String::as_str) else {
            if name != "fmiModelDescription" {
                return Err(malformed(
                    path,
                    format!("root element is <{name}>, expected <fmiModelDescription>"),
                ));
            }
            let md = elements::root(&a, path)?;
            self.fmi2 = md.version == FmiVersion::V2;
            self.md = Some(md);
            return Ok(());
        };
        let Some(md) = self.md.as_mut() else {
            return Err(malformed(path, "no <fmiModelDescription> root"));
        };
        let grandparent = stack.len().checked_sub(2).map(|i| stack[i].as_str());
        let is_type = |p: &str| VarType::from_element(p).is_some();
        // The arms are tried in order: an FMI 2.0 arm comes before the FMI 3.0 arm of the same
        // parent, and `<ModelVariables>` takes any child the arms before it leave.
        match (parent, name) {
            ("fmiModelDescription", "CoSimulation") => {
                self.saw_cs = true;
                md.co_simulation = elements::co_simulation(&a, fmi2, path)?;
            }
            ("fmiModelDescription", "ModelExchange") => {
                self.saw_me = true;
                md.model_exchange = Some(elements::model_exchange(&a, fmi2, path)?);
                md.has_model_exchange = true;
            }
            ("LogCategories", "Category") => {
                if let Some(name) = a.owned("name") {
                    md.log_categories.push(name);
                }
            }
            ("fmiModelDescription", "ScheduledExecution") => md.has_scheduled_execution = true,
            ("fmiModelDescription", "DefaultExperiment") => {
                md.default_experiment = Some(elements::default_experiment(&a, path)?);
            }
            ("UnitDefinitions", "Unit") => md.units.push(elements::unit(&a, path)?),
            ("Unit", "BaseUnit") => {
                if let Some(u) = md.units.last_mut() {
                    elements::base_unit(u, &a, path)?;
                }
            }
            ("TypeDefinitions", "SimpleType") if fmi2 => {
                elements::untyped(&self.pending, path)?;
                self.pending = Some(a);
            }
            ("SimpleType", element) if fmi2 => {
                let simple_type = self.pending.take().unwrap_or_default();
                let t = elements::fmi2_simple_type(&simple_type, element, &a, path)?;
                md.type_definitions.push(t);
            }
            ("ModelVariables", "ScalarVariable") if fmi2 => {
                elements::untyped(&self.pending, path)?;
                self.pending = Some(a);
            }
            ("ScalarVariable", element) if fmi2 => {
                // Other children (Annotations) are no part of the model.
                if let Some(ty) = VarType::from_fmi2_element(element) {
                    let scalar_variable = self.pending.take();
                    let v = elements::fmi2_scalar_variable(scalar_variable, ty, element, &a, path)?;
                    elements::add_variable(md, v, path)?;
                }
            }
            ("Outputs", "Unknown") if fmi2 => {
                let index: usize =
                    elements::structure_key(&a, "index", "<Outputs><Unknown>", path)?;
                self.fmi2_outputs.push(index);
                let deps = elements::dependency_list(&a, path)?;
                self.raw_deps.push((index as u64, deps));
            }
            ("Derivatives", "Unknown") if fmi2 => {
                let index = elements::structure_key(&a, "index", "<Derivatives><Unknown>", path)?;
                let deps = elements::dependency_list(&a, path)?;
                self.raw_derivatives.push((index, deps));
            }
            ("ModelStructure", "Output" | "ContinuousStateDerivative" | "EventIndicator")
                if !fmi2 =>
            {
                let what = format!("<{name}>");
                let vr = elements::structure_key(&a, "valueReference", &what, path)?;
                match name {
                    "Output" => self
                        .raw_deps
                        .push((vr, elements::dependency_list(&a, path)?)),
                    "ContinuousStateDerivative" => self
                        .raw_derivatives
                        .push((vr, elements::dependency_list(&a, path)?)),
                    _ => md.event_indicator_count += 1,
                }
            }
            ("TypeDefinitions", element) if element.ends_with("Type") => {
                md.type_definitions
                    .push(elements::type_definition(element, &a, path)?);
            }
            ("EnumerationType" | "Enumeration", "Item") => {
                let item = elements::enumeration_item(&a, path)?;
                if let Some(t) = md.type_definitions.last_mut() {
                    t.items.push(item);
                }
            }
            ("ModelVariables", element) => {
                let ty = VarType::from_element(element).ok_or_else(|| {
                    malformed(path, format!("unknown variable element <{element}>"))
                })?;
                let v = elements::variable(ty, &a, path)?;
                elements::add_variable(md, v, path)?;
            }
            (p, "Dimension") if is_type(p) && grandparent == Some("ModelVariables") => {
                if let Some(v) = md.variables.last_mut() {
                    v.is_array = true;
                }
            }
            ("String" | "Binary", "Start") if grandparent == Some("ModelVariables") => {
                if let Some(v) = md.variables.last_mut() {
                    elements::start(v, &a);
                }
            }
            (p, "Alias") if is_type(p) => elements::alias(md, &a),
            _ => {}
        }
        Ok(())
    }

    /// The model, once the document has ended with the elements `stack` still open.
    fn finish(self, stack: &[String]) -> Result<ModelDescription> {
        let path = self.path;
        let mut md = self
            .md
            .ok_or_else(|| malformed(path, "no <fmiModelDescription> element"))?;
        elements::untyped(&self.pending, path)?;
        md.structure_outputs = fmi2_structure_outputs(&md.variables, &self.fmi2_outputs, path)?;
        if let Some(open) = stack.first() {
            return Err(malformed(path, format!("unclosed element <{open}>")));
        }
        let fmi2 = self.fmi2;
        let find = |raw, what| resolve(&md.variables, fmi2, raw, what, path);
        let find_all = |deps: Option<Vec<u64>>| -> Result<Option<Vec<usize>>> {
            deps.map(|list| {
                list.into_iter()
                    .map(|d| find(d, "dependency"))
                    .collect::<Result<Vec<_>>>()
            })
            .transpose()
        };
        let n = self.raw_derivatives.len();
        let (mut derivatives, mut derivative_dependencies) =
            (Vec::with_capacity(n), Vec::with_capacity(n));
        for (raw, deps) in self.raw_derivatives {
            derivatives.push(find(raw, "derivative")?);
            derivative_dependencies.push(find_all(deps)?);
        }
        let mut output_dependencies = Vec::with_capacity(self.raw_deps.len());
        for (raw, deps) in self.raw_deps {
            output_dependencies.push((find(raw, "output")?, find_all(deps)?));
        }
        // A derivative's state by its `derivative` attribute; one that names no variable is
        // no state the master can seed (its Jacobian column is then differenced).
        md.states = derivatives
            .iter()
            .map(|&d| {
                md.variables[d]
                    .derivative
                    .and_then(|raw| resolve(&md.variables, fmi2, raw, "state", path).ok())
            })
            .collect();
        md.derivatives = derivatives;
        md.derivative_dependencies = derivative_dependencies;
        md.output_dependencies = output_dependencies;
        md.has_co_simulation = self.saw_cs;
        if !self.saw_cs && !self.saw_me {
            return Err(Error::NoInterface {
                path: path.to_path_buf(),
            });
        }
        Ok(md)
    }
}

/// FMI 2.0 (2.2.8) `<ModelStructure><Outputs>`: 1-based indices into the ScalarVariable list,
/// each of an output; as indices into `variables`.
fn fmi2_structure_outputs(
    variables: &[ModelVariable],
    indices: &[usize],
    path: &Path,
) -> Result<Vec<usize>> {
    indices
        .iter()
        .map(|&index| {
            let i = index.wrapping_sub(1);
            match variables.get(i) {
                Some(v) if v.causality == Causality::Output => Ok(i),
                Some(v) => Err(malformed(
                    path,
                    format!(
                        "<ModelStructure><Outputs> index {index} names `{}`, which is not an output",
                        v.name
                    ),
                )),
                None => Err(malformed(
                    path,
                    format!(
                        "<ModelStructure><Outputs> index {index} is outside 1..{}",
                        variables.len()
                    ),
                )),
            }
        })
        .collect()
}

/// The variable (index into `variables`) that `raw`, the `what` of `<ModelStructure>`, names:
/// FMI 2.0 by a 1-based index into the ScalarVariable list, FMI 3.0 by value reference.
fn resolve(
    variables: &[ModelVariable],
    fmi2: bool,
    raw: u64,
    what: &str,
    path: &Path,
) -> Result<usize> {
    let found = if fmi2 {
        usize::try_from(raw)
            .ok()
            .and_then(|i| i.checked_sub(1))
            .filter(|&i| i < variables.len())
    } else {
        variables
            .iter()
            .position(|v| u64::from(v.value_reference) == raw)
    };
    found.ok_or_else(|| {
        malformed(
            path,
            format!(
                "<ModelStructure> {what} {} {raw} names no variable",
                if fmi2 { "index" } else { "valueReference" }
            ),
        )
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_structure_names_variables_by_index_in_fmi2_and_by_value_reference_in_fmi3() {
        let md = parse(
            r#"<fmiModelDescription fmiVersion="3.0" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <Float64 name="u" valueReference="10" causality="input"/>
    <Float64 name="y" valueReference="20" causality="output"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="20" dependencies="10"/></ModelStructure>
</fmiModelDescription>"#,
            Path::new("t"),
        )
        .unwrap();
        assert_eq!(md.output_dependencies, vec![(1, Some(vec![0]))]);
        let vars = &md.variables;
        assert_eq!(
            resolve(vars, false, 10, "output", Path::new("t")).unwrap(),
            0
        );
        assert_eq!(resolve(vars, true, 2, "output", Path::new("t")).unwrap(), 1);
        for (fmi2, raw) in [(true, 0), (true, 3), (false, 1)] {
            let e = resolve(vars, fmi2, raw, "output", Path::new("t")).unwrap_err();
            assert!(
                e.to_string().contains("names no variable"),
                "{fmi2} {raw}: {e}"
            );
        }
    }

    #[test]
    fn a_dimension_counts_only_on_a_variable_of_model_variables() {
        let md = parse(
            r#"<fmiModelDescription fmiVersion="3.0" instantiationToken="{t}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <String name="s" valueReference="1"><Start value="a"/></String>
    <Float64 name="x" valueReference="2"><Alias name="x2"/></Float64>
  </ModelVariables>
  <TypeDefinitions><Float64Type name="F"><Dimension start="2"/></Float64Type></TypeDefinitions>
  <ModelStructure><Float64><Dimension start="2"/></Float64></ModelStructure>
</fmiModelDescription>"#,
            Path::new("t"),
        )
        .unwrap();
        let s = md.variable("s").unwrap();
        assert_eq!((s.start.as_deref(), s.is_array), (Some("a"), false));
        // the Dimensions outside <ModelVariables> leave the last variable (the alias) scalar
        let x2 = md.variable("x2").unwrap();
        assert_eq!((x2.value_reference, x2.is_array), (2, false));
    }
}
