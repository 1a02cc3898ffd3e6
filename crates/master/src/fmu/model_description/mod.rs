//! `modelDescription.xml` of FMI 3.0 and FMI 2.0, read with quick-xml into one model.
//!
//! FMI 2.0 maps onto the FMI 3.0 vocabulary: `Real` is Float64, `Integer` Int32, `Boolean`,
//! `String` and `Enumeration` keep their names; the `guid` is the instantiation token; a
//! `SimpleType` is a type definition. The master's algorithms see one model whatever the version.
//!
//! This file holds the model; the reading is leaf first: `xml.rs` (an element's attributes),
//! `elements.rs` (one function per element, from its attributes to its part of the model),
//! `read.rs` (the walk over the document that hands each element to its function, and the
//! resolution of `<ModelStructure>` at the end).

mod elements;
mod read;
mod xml;

use std::collections::HashMap;
use std::fmt;
use std::path::Path;

use crate::error::{Error, Result};
pub(crate) use crate::version::FmiVersion;

/// The FMI 3.0 variable types (FMI 2.0 types are mapped onto them, see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Float32,
    Float64,
    Int8,
    UInt8,
    Int16,
    UInt16,
    Int32,
    UInt32,
    Int64,
    UInt64,
    Boolean,
    String,
    Binary,
    Enumeration,
    Clock,
}

impl VarType {
    /// An FMI 2.0 type element of `ScalarVariable` or `SimpleType`.
    fn from_fmi2_element(name: &str) -> Option<Self> {
        Some(match name {
            "Real" => VarType::Float64,
            "Integer" => VarType::Int32,
            "Boolean" => VarType::Boolean,
            "String" => VarType::String,
            "Enumeration" => VarType::Enumeration,
            _ => return None,
        })
    }
    /// The type's name as the FMU's own standard spells it.
    pub fn name_in(self, version: FmiVersion) -> &'static str {
        match (version, self) {
            (FmiVersion::V2, VarType::Float64) => "Real",
            (FmiVersion::V2, VarType::Int32) => "Integer",
            _ => self.name(),
        }
    }
    fn from_element(name: &str) -> Option<Self> {
        Some(match name {
            "Float32" => VarType::Float32,
            "Float64" => VarType::Float64,
            "Int8" => VarType::Int8,
            "UInt8" => VarType::UInt8,
            "Int16" => VarType::Int16,
            "UInt16" => VarType::UInt16,
            "Int32" => VarType::Int32,
            "UInt32" => VarType::UInt32,
            "Int64" => VarType::Int64,
            "UInt64" => VarType::UInt64,
            "Boolean" => VarType::Boolean,
            "String" => VarType::String,
            "Binary" => VarType::Binary,
            "Enumeration" => VarType::Enumeration,
            "Clock" => VarType::Clock,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            VarType::Float32 => "Float32",
            VarType::Float64 => "Float64",
            VarType::Int8 => "Int8",
            VarType::UInt8 => "UInt8",
            VarType::Int16 => "Int16",
            VarType::UInt16 => "UInt16",
            VarType::Int32 => "Int32",
            VarType::UInt32 => "UInt32",
            VarType::Int64 => "Int64",
            VarType::UInt64 => "UInt64",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
            VarType::Binary => "Binary",
            VarType::Enumeration => "Enumeration",
            VarType::Clock => "Clock",
        }
    }
    pub(crate) fn is_float(self) -> bool {
        matches!(self, VarType::Float32 | VarType::Float64)
    }
    /// Whether the master can get, set, connect and record values of this type.
    pub(crate) fn is_value_type(self) -> bool {
        !matches!(self, VarType::Binary | VarType::Clock)
    }
}

impl fmt::Display for VarType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    StructuralParameter,
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "structuralParameter" => Causality::StructuralParameter,
            "parameter" => Causality::Parameter,
            "calculatedParameter" => Causality::CalculatedParameter,
            "input" => Causality::Input,
            "output" => Causality::Output,
            "local" => Causality::Local,
            "independent" => Causality::Independent,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Causality::StructuralParameter => "structuralParameter",
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "constant" => Variability::Constant,
            "fixed" => Variability::Fixed,
            "tunable" => Variability::Tunable,
            "discrete" => Variability::Discrete,
            "continuous" => Variability::Continuous,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

impl Initial {
    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "exact" => Initial::Exact,
            "approx" => Initial::Approx,
            "calculated" => Initial::Calculated,
            _ => return None,
        })
    }
    pub fn name(self) -> &'static str {
        match self {
            Initial::Exact => "exact",
            Initial::Approx => "approx",
            Initial::Calculated => "calculated",
        }
    }
}

/// One `<Float64 .../>` (or other type) element of `<ModelVariables>`.
#[derive(Debug, Clone)]
pub struct ModelVariable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    /// The start value as written in the XML (a String's `<Start value>` for strings).
    pub start: Option<String>,
    pub unit: Option<String>,
    pub(crate) declared_type: Option<String>,
    pub description: Option<String>,
    pub min: Option<String>,
    pub max: Option<String>,
    pub nominal: Option<f64>,
    /// Has `<Dimension>` children: an array variable, listed but not connected or recorded.
    pub is_array: bool,
    /// The `derivative` attribute as written: the state this variable is the derivative of
    /// (FMI 3.0 its value reference, FMI 2.0 its 1-based index); resolved into
    /// [`ModelDescription::states`].
    pub(crate) derivative: Option<u64>,
}

impl ModelVariable {
    /// Whether the master may set this variable before initialization (FMI 3.0, 2.4.7.4).
    /// FMI 2.0 (2.2.7) gives the same rule.
    pub(crate) fn settable_before_init(&self) -> bool {
        (self.variability != Variability::Constant
            && matches!(self.initial, Some(Initial::Exact) | Some(Initial::Approx)))
            || self.causality == Causality::Input
            || self.causality == Causality::StructuralParameter
    }
}

/// A `<Float64Type>` (etc.) of `<TypeDefinitions>`.
#[derive(Debug, Clone)]
pub(crate) struct TypeDefinition {
    pub name: String,
    pub unit: Option<String>,
    pub nominal: Option<f64>,
    /// Items of an `EnumerationType`: (name, value).
    pub items: Vec<(String, i64)>,
}

/// A `<Unit>` of `<UnitDefinitions>` with its SI base-unit exponents.
#[derive(Debug, Clone, PartialEq)]
pub struct UnitDefinition {
    pub name: String,
    /// Exponents of kg, m, s, A, K, mol, cd, rad.
    pub exponents: [i32; 8],
    pub factor: f64,
    pub offset: f64,
    pub(crate) has_base_unit: bool,
}

/// The `<CoSimulation>` element (FMI 2.0 spells the state flags `...FMUstate`; they land in the
/// same fields).
#[derive(Debug, Clone, Default)]
pub struct CoSimulation {
    pub model_identifier: String,
    pub needs_execution_tool: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub provides_directional_derivatives: bool,
    pub can_handle_variable_communication_step_size: bool,
    pub fixed_internal_step_size: Option<f64>,
    pub provides_intermediate_update: bool,
    pub has_event_mode: bool,
}

/// The `<ModelExchange>` element (FMI 2.0 spells the state flag `canGetAndSetFMUstate`).
#[derive(Debug, Clone, Default)]
pub struct ModelExchangeInfo {
    pub model_identifier: String,
    pub needs_completed_integrator_step: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_be_instantiated_only_once_per_process: bool,
    pub provides_directional_derivatives: bool,
}

#[derive(Debug, Clone, Default)]
pub struct DefaultExperiment {
    pub start_time: Option<f64>,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    pub step_size: Option<f64>,
}

/// What the master needs from `modelDescription.xml`.
#[derive(Debug, Clone)]
pub struct ModelDescription {
    /// The `fmiVersion` attribute as written.
    pub fmi_version: String,
    /// Which ABI the binary has.
    pub version: FmiVersion,
    pub model_name: String,
    /// FMI 3.0 `instantiationToken`, FMI 2.0 `guid`: passed to instantiation.
    pub instantiation_token: String,
    pub description: Option<String>,
    pub generation_tool: Option<String>,
    /// The `<CoSimulation>` element; `None` for an FMU that offers Model Exchange only.
    pub co_simulation: CoSimulation,
    pub has_co_simulation: bool,
    pub(crate) has_model_exchange: bool,
    /// The `<ModelExchange>` element, when the FMU offers Model Exchange.
    pub model_exchange: Option<ModelExchangeInfo>,
    pub has_scheduled_execution: bool,
    pub variables: Vec<ModelVariable>,
    pub(crate) type_definitions: Vec<TypeDefinition>,
    pub units: Vec<UnitDefinition>,
    pub default_experiment: Option<DefaultExperiment>,
    /// Number of event indicators: FMI 3.0's `<EventIndicator>` elements of `<ModelStructure>`,
    /// FMI 2.0's `numberOfEventIndicators`.
    pub event_indicator_count: usize,
    /// Indices into `variables` of the continuous-state derivatives, in state-vector order
    /// (FMI 3.0 `<ContinuousStateDerivative>`, FMI 2.0 `<Derivatives><Unknown>`): their count is
    /// the number of continuous states.
    pub derivatives: Vec<usize>,
    /// Per derivative (parallel to `derivatives`): the index into `variables` of its state
    /// (the derivative's `derivative` attribute), `None` when it names none.
    pub(crate) states: Vec<Option<usize>>,
    /// Per derivative (parallel to `derivatives`): the indices of the variables (states,
    /// inputs) it depends on, `None` when the description does not say (then it may depend on
    /// every known, FMI 3.0 2.4.8, FMI 2.0 2.2.8).
    pub(crate) derivative_dependencies: Vec<Option<Vec<usize>>>,
    /// Per output of `<ModelStructure>` (index into `variables`): the indices of the variables
    /// it depends on directly, `None` when the description does not say (then, per FMI 3.0
    /// 2.4.8 and FMI 2.0 2.2.8, it may depend on every input).
    pub output_dependencies: Vec<(usize, Option<Vec<usize>>)>,
    /// Indices into `variables` of the outputs `<ModelStructure>` lists (FMI 2.0 only: its
    /// 1-based `index`, checked to name an output).
    pub(crate) structure_outputs: Vec<usize>,
    /// The names of `<LogCategories>`, in order.
    pub log_categories: Vec<String>,
    by_name: HashMap<String, usize>,
}

impl ModelDescription {
    /// The variable with this name.
    pub fn variable(&self, name: &str) -> Option<&ModelVariable> {
        self.by_name.get(name).map(|&i| &self.variables[i])
    }
    pub(crate) fn variable_index(&self, name: &str) -> Option<usize> {
        self.by_name.get(name).copied()
    }
    /// Number of continuous states (Model Exchange).
    pub fn n_continuous_states(&self) -> usize {
        self.derivatives.len()
    }
    /// The model identifier of the binary: the Co-Simulation one, else the Model Exchange one
    /// (one binary serves both where an FMU offers both).
    pub fn model_identifier(&self) -> &str {
        if self.has_co_simulation {
            &self.co_simulation.model_identifier
        } else {
            self.model_exchange
                .as_ref()
                .map(|m| m.model_identifier.as_str())
                .unwrap_or("")
        }
    }
    /// Whether output `output` (index into `variables`) may depend directly on input `input`.
    pub(crate) fn output_depends_on(&self, output: usize, input: usize) -> bool {
        match self.output_dependencies.iter().find(|(o, _)| *o == output) {
            Some((_, Some(deps))) => deps.contains(&input),
            _ => true,
        }
    }
    pub(crate) fn type_definition(&self, name: &str) -> Option<&TypeDefinition> {
        self.type_definitions.iter().find(|t| t.name == name)
    }
    /// The unit of a variable: its own `unit`, else that of its declared type.
    pub fn effective_unit(&self, v: &ModelVariable) -> Option<String> {
        v.unit.clone().or_else(|| {
            v.declared_type
                .as_deref()
                .and_then(|t| self.type_definition(t))
                .and_then(|t| t.unit.clone())
        })
    }
    pub fn effective_nominal(&self, v: &ModelVariable) -> Option<f64> {
        v.nominal.or_else(|| {
            v.declared_type
                .as_deref()
                .and_then(|t| self.type_definition(t))
                .and_then(|t| t.nominal)
        })
    }
    pub(crate) fn unit_definition(&self, name: &str) -> Option<&UnitDefinition> {
        self.units.iter().find(|u| u.name == name)
    }
    /// Items of the enumeration type of variable `v`.
    pub fn enumeration_items(&self, v: &ModelVariable) -> &[(String, i64)] {
        v.declared_type
            .as_deref()
            .and_then(|t| self.type_definition(t))
            .map(|t| t.items.as_slice())
            .unwrap_or(&[])
    }

    /// Parse the XML text; `path` names the FMU in error messages.
    pub fn parse(xml: &str, path: &Path) -> Result<Self> {
        read::parse(xml, path)
    }
}

fn malformed(path: &Path, reason: impl Into<String>) -> Error {
    Error::MalformedXml {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const MD: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{abc}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Force" unit="N"/>
    <EnumerationType name="Mode"><Item name="off" value="0"/><Item name="on" value="1"/></EnumerationType>
  </TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <Float64 name="f" valueReference="1" causality="input" declaredType="Force" start="0"/>
    <Float64 name="x" valueReference="2" causality="output" unit="m"/>
    <Boolean name="on" valueReference="3" causality="parameter" variability="fixed" start="true"/>
    <Enumeration name="mode" valueReference="4" causality="parameter" variability="tunable" declaredType="Mode" start="1"/>
    <String name="label" valueReference="5" causality="parameter" variability="fixed"><Start value="a&amp;b"/></String>
    <Float64 name="arr" valueReference="6" causality="output"><Dimension start="3"/></Float64>
  </ModelVariables>
  <ModelStructure><Output valueReference="2"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_variables_types_and_units() {
        let md = ModelDescription::parse(MD, Path::new("t.fmu")).unwrap();
        assert_eq!(md.co_simulation.model_identifier, "M");
        assert!(md.co_simulation.can_get_and_set_fmu_state);
        assert!(!md.co_simulation.can_serialize_fmu_state);
        let f = md.variable("f").unwrap();
        assert_eq!(f.causality, Causality::Input);
        assert_eq!(md.effective_unit(f).as_deref(), Some("N"));
        assert_eq!(md.unit_definition("N").unwrap().exponents[..3], [1, 1, -2]);
        let on = md.variable("on").unwrap();
        assert_eq!(on.ty, VarType::Boolean);
        assert_eq!(on.initial, Some(Initial::Exact));
        assert_eq!(md.variable("x").unwrap().initial, Some(Initial::Calculated));
        assert_eq!(md.variable("label").unwrap().start.as_deref(), Some("a&b"));
        assert_eq!(md.enumeration_items(md.variable("mode").unwrap()).len(), 2);
        assert!(md.variable("arr").unwrap().is_array);
        assert!(!md.variable("x").unwrap().is_array);
    }

    /// An FMI 2.0 description in the shape pythonfmu and the FMI 2.0 standard (2.2) write it.
    const MD2: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="M2" guid="{0123-guid}" generationTool="t">
  <CoSimulation modelIdentifier="M2" canGetAndSetFMUstate="true" canSerializeFMUstate="true"
    canHandleVariableCommunicationStepSize="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions><Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Force"><Real unit="N" nominal="10"/></SimpleType>
    <SimpleType name="Mode"><Enumeration><Item name="off" value="1"/><Item name="on" value="2"/></Enumeration></SimpleType>
  </TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="f" valueReference="1" causality="input"><Real declaredType="Force" start="0"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="2" causality="output" description="position"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="2" causality="output"><Integer/></ScalarVariable>
    <ScalarVariable name="on" valueReference="3" causality="parameter" variability="fixed"><Boolean start="true"/></ScalarVariable>
    <ScalarVariable name="mode" valueReference="4" causality="parameter" variability="tunable"><Enumeration declaredType="Mode" start="2"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="5" causality="parameter" variability="fixed"><String start="a&amp;b"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="3"/><Unknown index="4" dependencies="2"/></Outputs></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_fmi2_scalar_variables_types_and_flags() {
        let md = ModelDescription::parse(MD2, Path::new("t2.fmu")).unwrap();
        assert_eq!(md.version, FmiVersion::V2);
        assert_eq!(md.instantiation_token, "{0123-guid}");
        let cs = &md.co_simulation;
        assert_eq!(cs.model_identifier, "M2");
        assert!(cs.can_get_and_set_fmu_state && cs.can_serialize_fmu_state);
        assert!(cs.can_handle_variable_communication_step_size);
        let f = md.variable("f").unwrap();
        assert_eq!((f.ty, f.causality), (VarType::Float64, Causality::Input));
        assert_eq!(f.start.as_deref(), Some("0"));
        assert_eq!(md.effective_unit(f).as_deref(), Some("N"));
        assert_eq!(md.effective_nominal(f), Some(10.0));
        let x = md.variable("x").unwrap();
        assert_eq!((x.ty, x.value_reference), (VarType::Float64, 2));
        assert_eq!(x.initial, Some(Initial::Calculated));
        assert_eq!(x.description.as_deref(), Some("position"));
        // Value references are per type in FMI 2.0: an Integer may share 2 with a Real.
        let n = md.variable("n").unwrap();
        assert_eq!((n.ty, n.value_reference), (VarType::Int32, 2));
        assert_eq!(n.variability, Variability::Discrete);
        assert_eq!(VarType::Int32.name_in(FmiVersion::V2), "Integer");
        let on = md.variable("on").unwrap();
        assert_eq!(
            (on.ty, on.initial),
            (VarType::Boolean, Some(Initial::Exact))
        );
        let mode = md.variable("mode").unwrap();
        assert_eq!(mode.ty, VarType::Enumeration);
        assert_eq!(md.enumeration_items(mode)[1], ("on".to_string(), 2));
        assert_eq!(md.variable("label").unwrap().start.as_deref(), Some("a&b"));
        assert_eq!(md.structure_outputs, vec![2, 3]);
        let de = md.default_experiment.as_ref().unwrap();
        assert_eq!((de.stop_time, de.step_size), (Some(2.0), Some(0.01)));
    }

    #[test]
    fn refuses_bad_fmi2_structure_and_missing_guid() {
        let not_output = MD2.replace("<Unknown index=\"3\"/>", "<Unknown index=\"2\"/>");
        let e = ModelDescription::parse(&not_output, Path::new("t")).unwrap_err();
        assert!(e.to_string().contains("not an output"), "{e}");
        let outside = MD2.replace("<Unknown index=\"3\"/>", "<Unknown index=\"8\"/>");
        let e = ModelDescription::parse(&outside, Path::new("t")).unwrap_err();
        assert!(e.to_string().contains("outside 1..7"), "{e}");
        let no_guid = MD2.replace("guid=\"{0123-guid}\"", "");
        let e = ModelDescription::parse(&no_guid, Path::new("t")).unwrap_err();
        assert!(e.to_string().contains("no guid"), "{e}");
        let untyped = MD2.replace("<Boolean start=\"true\"/>", "");
        assert!(ModelDescription::parse(&untyped, Path::new("t")).is_err());
    }

    #[test]
    fn refuses_other_versions_and_missing_cosimulation() {
        for v in ["1.0", "2.1", "4.0", ""] {
            let other = MD.replace("fmiVersion=\"3.0\"", &format!("fmiVersion=\"{v}\""));
            assert!(
                matches!(
                    ModelDescription::parse(&other, Path::new("t")),
                    Err(Error::UnsupportedVersion { .. })
                ),
                "fmiVersion {v}"
            );
        }
        let neither = MD.replace(
            r#"<CoSimulation modelIdentifier="M" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>"#,
            "",
        );
        assert!(matches!(
            ModelDescription::parse(&neither, Path::new("t")),
            Err(Error::NoInterface { .. })
        ));
        let broken = MD.replace("</ModelVariables>", "");
        assert!(matches!(
            ModelDescription::parse(&broken, Path::new("t")),
            Err(Error::MalformedXml { .. })
        ));
    }
    /// A Model Exchange-only description in the shape pythonfmu3 writes it (FMI 3.0, 2.4.8).
    const MD_ME: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Ball" instantiationToken="{t}">
  <ModelExchange modelIdentifier="Ball" needsCompletedIntegratorStep="true" canGetAndSetFMUState="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <Float64 name="h" valueReference="1" causality="output" initial="exact" start="1"/>
    <Float64 name="der(h)" valueReference="2" derivative="1"/>
    <Float64 name="v" valueReference="3" causality="output" initial="exact" start="0"/>
    <Float64 name="der(v)" valueReference="4" derivative="3"/>
    <Float64 name="u" valueReference="5" causality="input" start="0"/>
    <Float64 name="y" valueReference="6" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1"/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="6" dependencies="5 1"/>
    <ContinuousStateDerivative valueReference="2"/>
    <ContinuousStateDerivative valueReference="4"/>
    <EventIndicator valueReference="1"/>
  </ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn parses_model_exchange_states_indicators_and_dependencies() {
        let md = ModelDescription::parse(MD_ME, Path::new("me.fmu")).unwrap();
        assert!(!md.has_co_simulation && md.has_model_exchange);
        let me = md.model_exchange.as_ref().unwrap();
        assert!(me.needs_completed_integrator_step && me.can_get_and_set_fmu_state);
        assert_eq!(md.model_identifier(), "Ball");
        assert_eq!(md.n_continuous_states(), 2);
        assert_eq!(md.event_indicator_count, 1);
        let idx = |n: &str| md.variable_index(n).unwrap();
        assert_eq!(md.derivatives, vec![idx("der(h)"), idx("der(v)")]);
        // no attribute: may depend on everything; "": on nothing; a list: on what it names
        assert!(md.output_depends_on(idx("h"), idx("u")));
        assert!(!md.output_depends_on(idx("v"), idx("u")));
        assert!(md.output_depends_on(idx("y"), idx("u")));
        let no_u = MD_ME.replace(r#"dependencies="5 1""#, r#"dependencies="1""#);
        let md = ModelDescription::parse(&no_u, Path::new("me.fmu")).unwrap();
        assert!(!md.output_depends_on(idx("y"), idx("u")));
        let dangling = MD_ME.replace(
            r#"<ContinuousStateDerivative valueReference="4"/>"#,
            r#"<ContinuousStateDerivative valueReference="40"/>"#,
        );
        let e = ModelDescription::parse(&dangling, Path::new("t")).unwrap_err();
        assert!(e.to_string().contains("names no variable"), "{e}");
    }

    #[test]
    fn parses_fmi2_derivatives_and_number_of_event_indicators() {
        let me2 = MD2
            .replace(
                r#"generationTool="t">"#,
                r#"generationTool="t" numberOfEventIndicators="3">
  <ModelExchange modelIdentifier="M2" needsCompletedIntegratorStep="false"/>"#,
            )
            .replace(
                "<ModelStructure>",
                r#"<ModelStructure><Derivatives><Unknown index="3"/></Derivatives>"#,
            );
        let md = ModelDescription::parse(&me2, Path::new("t2.fmu")).unwrap();
        assert!(md.has_co_simulation && md.has_model_exchange);
        assert_eq!(md.event_indicator_count, 3);
        assert_eq!(md.derivatives, vec![2]);
        // FMI 2.0 dependencies are 1-based indices: "2" is `f`, index 1
        assert!(md.output_depends_on(3, 1));
        assert!(!md.output_depends_on(3, 0));
        let bad = me2.replace(
            r#"numberOfEventIndicators="3""#,
            r#"numberOfEventIndicators="x""#,
        );
        assert!(ModelDescription::parse(&bad, Path::new("t")).is_err());
    }
}
