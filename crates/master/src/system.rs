//! A system of FMU instances: components, connections and parameter values, checked.

use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::error::{Error, Result};
use crate::fmu::{Causality, Fmu, Instance, Interface, ModelDescription, Value, VarType};

/// `NAME.VAR`: variable `VAR` of component `NAME`.
#[derive(Debug, Clone, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarRef {
    pub component: String,
    pub variable: String,
}

impl VarRef {
    /// Split at the first dot: the component name cannot contain one, the variable may.
    pub fn parse(s: &str) -> Result<Self> {
        match s.trim().split_once('.') {
            Some((c, v)) if !c.is_empty() && !v.is_empty() => Ok(VarRef {
                component: c.to_string(),
                variable: v.to_string(),
            }),
            _ => Err(Error::system(format!(
                "`{s}` is not of the form NAME.VAR (component name, dot, variable name)"
            ))),
        }
    }

    /// A `NAME.VAR=VALUE` assignment (`--set`): split at the first `=` (a string value may hold
    /// one); the value as written, possibly empty (an empty string).
    pub fn parse_assignment(s: &str) -> Result<(Self, String)> {
        let (r, v) = s
            .split_once('=')
            .ok_or_else(|| Error::system(format!("`{s}` is not of the form NAME.VAR=VALUE")))?;
        Ok((VarRef::parse(r)?, v.to_string()))
    }
}

impl std::fmt::Display for VarRef {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}.{}", self.component, self.variable)
    }
}

/// What a system is made of, before anything is loaded.
#[derive(Debug, Default, Clone)]
pub struct SystemSpec {
    /// Component name and FMU path, in execution order.
    pub components: Vec<(String, PathBuf)>,
    /// (from output, to input).
    pub connections: Vec<(VarRef, VarRef)>,
    /// Parameter or start values, as text, applied in order (later wins).
    pub parameters: Vec<(VarRef, String)>,
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    /// The communication step [s] the system description proposes.
    pub step: Option<f64>,
    /// The recording interval [s] the system description proposes.
    pub output_interval: Option<f64>,
    /// The interface of a component where it is not Co-Simulation (`--interface NAME=me`, the
    /// SSD's `org.aab.master` annotation); later entries win.
    pub interfaces: Vec<(String, Interface)>,
    /// The relative tolerance of the Model Exchange solver the system description proposes.
    pub tolerance: Option<f64>,
    /// The adaptive master's top rung [s] the system description proposes: with it,
    /// `--algorithm adaptive` steps on the dyadic ladder from [`Self::step`]
    /// ([`crate::Ladder`]).
    pub max_step: Option<f64>,
    /// The ladder's top rung while the coupling is active [s] ([`crate::Ladder`]).
    pub active_max_step: Option<f64>,
}

impl SystemSpec {
    pub fn add_component(&mut self, name: &str, path: &Path) -> Result<()> {
        if name.is_empty() || name.contains('.') {
            return Err(Error::system(format!(
                "component name `{name}` must be non-empty and contain no dot"
            )));
        }
        if let Some(c) = self.components.iter_mut().find(|(n, _)| n == name) {
            c.1 = path.to_path_buf();
        } else {
            self.components.push((name.to_string(), path.to_path_buf()));
        }
        Ok(())
    }
}

/// One resolved connection.
#[derive(Debug, Clone)]
pub struct Connection {
    pub from: VarRef,
    pub to: VarRef,
    pub ty: VarType,
    pub(crate) from_comp: usize,
    pub(crate) from_vr: u32,
    pub(crate) to_comp: usize,
    pub(crate) to_vr: u32,
    /// Scale for the coupling-error estimate: the variable's nominal if declared.
    pub nominal: Option<f64>,
}

/// A component: one instance of an FMU.
pub struct Component {
    pub name: String,
    pub instance: Instance,
}

impl Component {
    pub fn md(&self) -> &ModelDescription {
        self.instance.md()
    }
}

/// Loaded, instantiated and checked system.
pub struct System {
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    /// (component, value reference, type, value) to set before initialization.
    pub parameters: Vec<(usize, u32, VarType, Value)>,
}

/// Two unit factors within this relative distance are the same factor: they are decimal
/// literals of modelDescription files (1e-3 written as 0.001 or 1.0E-3 parses to the same double,
/// but a factor computed by an exporter may carry round-off of a few ulps).
const UNIT_FACTOR_RTOL: f64 = 1e-12;

fn units_compatible(
    a_md: &ModelDescription,
    a: Option<&str>,
    b_md: &ModelDescription,
    b: Option<&str>,
) -> bool {
    match (a, b) {
        (Some(x), Some(y)) if x == y => true,
        (Some(x), Some(y)) => {
            // Different names may still be the same unit (same base units, factor, offset).
            match (a_md.unit_definition(x), b_md.unit_definition(y)) {
                (Some(ux), Some(uy)) if ux.has_base_unit && uy.has_base_unit => {
                    ux.exponents == uy.exponents
                        && (ux.factor - uy.factor).abs() <= UNIT_FACTOR_RTOL * ux.factor.abs()
                        && ux.offset == uy.offset
                }
                _ => false,
            }
        }
        // One side without a declared unit: nothing to compare.
        _ => true,
    }
}

impl System {
    /// Load every FMU, instantiate every component and check connections and parameters.
    pub fn build(spec: &SystemSpec, verbose: bool) -> Result<System> {
        if spec.components.is_empty() {
            return Err(Error::system(
                "no components: give an .ssp/.ssd or at least one --fmu NAME=PATH",
            ));
        }
        for (name, _) in &spec.interfaces {
            if !spec.components.iter().any(|(n, _)| n == name) {
                return Err(Error::system(format!(
                    "interface given for `{name}`, which is no component (components: {})",
                    spec.components
                        .iter()
                        .map(|(n, _)| n.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                )));
            }
        }
        let mut loaded: HashMap<PathBuf, Arc<Fmu>> = HashMap::new();
        let mut components = Vec::new();
        for (name, path) in &spec.components {
            let key = std::fs::canonicalize(path).unwrap_or_else(|_| path.clone());
            let fmu = match loaded.get(&key) {
                // An FMU that allows one instance per process gets its own copy of the binary.
                Some(f)
                    if !f
                        .md()
                        .co_simulation
                        .can_be_instantiated_only_once_per_process =>
                {
                    f.clone()
                }
                // A second instance of a once-per-process FMU loads a private copy.
                Some(_) => Fmu::load_private(path)?,
                None => {
                    let f = Fmu::load(path)?;
                    loaded.insert(key, f.clone());
                    f
                }
            };
            let interface = spec
                .interfaces
                .iter()
                .rev()
                .find(|(n, _)| n == name)
                .map_or(Interface::CoSimulation, |(_, i)| *i);
            let instance = Instance::with_interface(fmu, name, verbose, interface)?;
            components.push(Component {
                name: name.clone(),
                instance,
            });
        }
        let index: HashMap<&str, usize> = components
            .iter()
            .enumerate()
            .map(|(i, c)| (c.name.as_str(), i))
            .collect();
        let lookup = |r: &VarRef| -> Result<(usize, &crate::fmu::ModelVariable)> {
            let ci = *index.get(r.component.as_str()).ok_or_else(|| {
                Error::system(format!(
                    "`{r}`: no component `{}` (components: {})",
                    r.component,
                    components
                        .iter()
                        .map(|c| c.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                ))
            })?;
            let md = components[ci].md();
            let v = md.variable(&r.variable).ok_or_else(|| {
                Error::system(format!(
                    "`{r}`: component `{}` ({}) has no variable `{}`",
                    r.component, md.model_name, r.variable
                ))
            })?;
            Ok((ci, v))
        };

        let mut connections = Vec::new();
        let mut driven: BTreeMap<VarRef, VarRef> = BTreeMap::new();
        for (from, to) in &spec.connections {
            let (fc, fv) = lookup(from)?;
            let (tc, tv) = lookup(to)?;
            let refuse =
                |why: String| Error::system(format!("connection {from} -> {to} refused: {why}"));
            if fv.causality != Causality::Output {
                return Err(refuse(format!(
                    "{from} is not an output (causality {})",
                    fv.causality.name()
                )));
            }
            if tv.causality != Causality::Input {
                return Err(refuse(format!(
                    "{to} is not an input (causality {})",
                    tv.causality.name()
                )));
            }
            if fv.ty != tv.ty {
                return Err(refuse(format!(
                    "type {} does not match type {}",
                    fv.ty, tv.ty
                )));
            }
            if !fv.ty.is_value_type() || fv.is_array || tv.is_array {
                return Err(refuse(format!(
                    "{} {}variables cannot be connected by this master",
                    fv.ty,
                    if fv.is_array || tv.is_array {
                        "array "
                    } else {
                        ""
                    }
                )));
            }
            let fmd = components[fc].md();
            let tmd = components[tc].md();
            let fu = fmd.effective_unit(fv);
            let tu = tmd.effective_unit(tv);
            if !units_compatible(fmd, fu.as_deref(), tmd, tu.as_deref()) {
                return Err(refuse(format!(
                    "unit {} does not match unit {}",
                    fu.unwrap_or_default(),
                    tu.unwrap_or_default()
                )));
            }
            if let Some(prev) = driven.insert(to.clone(), from.clone()) {
                return Err(refuse(format!("{to} is already driven by {prev}")));
            }
            connections.push(Connection {
                from: from.clone(),
                to: to.clone(),
                ty: fv.ty,
                from_comp: fc,
                from_vr: fv.value_reference,
                to_comp: tc,
                to_vr: tv.value_reference,
                nominal: fmd
                    .effective_nominal(fv)
                    .or_else(|| tmd.effective_nominal(tv)),
            });
        }

        let mut parameters = Vec::new();
        for (r, text) in &spec.parameters {
            let (ci, v) = lookup(r)?;
            let md = components[ci].md();
            if !v.settable_before_init() {
                return Err(Error::system(format!(
                    "cannot set `{r}`: it is a {} {} variable{}; only parameters, inputs and \
                     variables with initial=exact or approx can be set",
                    v.variability.name(),
                    v.causality.name(),
                    v.initial
                        .map(|i| format!(" (initial={})", i.name()))
                        .unwrap_or_default()
                )));
            }
            if v.is_array {
                return Err(Error::system(format!(
                    "cannot set `{r}`: it is an array variable"
                )));
            }
            let value = Value::parse(v.ty, text, md.enumeration_items(v))
                .map_err(|e| Error::system(format!("cannot set `{r}`: {e}")))?;
            if let Value::Float(x) = value {
                let bound =
                    |s: &Option<String>| s.as_deref().and_then(|s| s.trim().parse::<f64>().ok());
                if let Some(lo) = bound(&v.min) {
                    if x < lo {
                        return Err(Error::system(format!(
                            "cannot set `{r}` to {x}: below its min {lo}"
                        )));
                    }
                }
                if let Some(hi) = bound(&v.max) {
                    if x > hi {
                        return Err(Error::system(format!(
                            "cannot set `{r}` to {x}: above its max {hi}"
                        )));
                    }
                }
            }
            parameters.push((ci, v.value_reference, v.ty, value));
        }
        Ok(System {
            components,
            connections,
            parameters,
        })
    }

    pub fn component_index(&self, name: &str) -> Option<usize> {
        self.components.iter().position(|c| c.name == name)
    }

    /// Resolve `NAME.VAR` to (component, value reference, type) for recording.
    pub fn resolve(&self, r: &VarRef) -> Result<(usize, u32, VarType)> {
        let ci = self
            .component_index(&r.component)
            .ok_or_else(|| Error::system(format!("`{r}`: no component `{}`", r.component)))?;
        let v = self.components[ci]
            .md()
            .variable(&r.variable)
            .ok_or_else(|| {
                Error::system(format!(
                    "`{r}`: component `{}` has no variable `{}`",
                    r.component, r.variable
                ))
            })?;
        if !v.ty.is_value_type() || v.is_array {
            return Err(Error::system(format!(
                "`{r}` cannot be recorded (a {} {}variable)",
                v.ty,
                if v.is_array { "array " } else { "" }
            )));
        }
        Ok((ci, v.value_reference, v.ty))
    }

    /// The value `NAME.VAR` starts the run with, as a number: the last value given for it
    /// (`parameters`), else its start value in the model description.
    pub fn initial_f64(&self, r: &VarRef) -> Option<f64> {
        let ci = self.component_index(&r.component)?;
        let v = self.components[ci].md().variable(&r.variable)?;
        match self
            .parameters
            .iter()
            .rev()
            .find(|(c, vr, _, _)| *c == ci && *vr == v.value_reference)
        {
            Some((_, _, _, value)) => Some(value.as_f64()),
            None => v.start.as_deref()?.trim().parse().ok(),
        }
    }

    /// Every scalar output of every component, in component and declaration order.
    pub fn all_outputs(&self) -> Vec<VarRef> {
        let mut out = Vec::new();
        for c in &self.components {
            for v in &c.md().variables {
                if v.causality == Causality::Output && v.ty.is_value_type() && !v.is_array {
                    let r = VarRef {
                        component: c.name.clone(),
                        variable: v.name.clone(),
                    };
                    // aliases share a value reference: record the first name only (FMI 2.0
                    // numbers each type apart, so an alias also shares the type)
                    if !out.iter().any(|o: &VarRef| {
                        o.component == c.name
                            && c.md()
                                .variable(&o.variable)
                                .map(|x| (x.value_reference, x.ty))
                                == Some((v.value_reference, v.ty))
                    }) {
                        out.push(r);
                    }
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_assignment_splits_at_its_first_equals_sign_and_keeps_the_value_as_written() {
        let (r, v) = VarRef::parse_assignment(" A.pid.enabled=false").unwrap();
        assert_eq!(
            (r.component.as_str(), r.variable.as_str()),
            ("A", "pid.enabled")
        );
        assert_eq!(v, "false");
        let (_, v) = VarRef::parse_assignment("rotor.label=a=b ").unwrap();
        assert_eq!(v, "a=b ");
        let (_, v) = VarRef::parse_assignment("rotor.label=").unwrap();
        assert_eq!(v, "");
        for bad in ["rotor.speed", "speed=1", "=1", ".speed=1"] {
            assert!(VarRef::parse_assignment(bad).is_err(), "{bad}");
        }
    }
}
