//! One function per element of `modelDescription.xml`: from the element's attributes (and,
//! where FMI 2.0 splits an element in two, those of its type child) to its part of the model.
//! Each returns the error the element earns on its own; what needs the whole document (the
//! indices and value references of `<ModelStructure>`) is resolved by `read.rs` at the end.

use std::collections::HashMap;
use std::path::Path;

use super::xml::{flag, float_attr, Attrs};
use super::{
    malformed, Causality, CoSimulation, DefaultExperiment, FmiVersion, Initial, ModelDescription,
    ModelExchangeInfo, ModelVariable, TypeDefinition, UnitDefinition, VarType, Variability,
};
use crate::error::{Error, Result};

/// `<fmiModelDescription>`: the version, the instantiation token, the names; an empty model.
pub(super) fn root(a: &Attrs, path: &Path) -> Result<ModelDescription> {
    let version = a.owned("fmiVersion").unwrap_or_default();
    let Some(major) = FmiVersion::from_attribute(&version) else {
        return Err(Error::UnsupportedVersion {
            path: path.to_path_buf(),
            version: if version.is_empty() {
                "(none given)".into()
            } else {
                version
            },
        });
    };
    let token_key = major.instantiation_token_attribute();
    let token = a
        .owned(token_key)
        .ok_or_else(|| malformed(path, format!("fmiModelDescription has no {token_key}")))?;
    let event_indicator_count = match major {
        FmiVersion::V2 => a
            .get("numberOfEventIndicators")
            .map(|s| {
                s.trim().parse::<usize>().map_err(|_| {
                    malformed(
                        path,
                        format!("numberOfEventIndicators=\"{s}\" is not a count"),
                    )
                })
            })
            .transpose()?
            .unwrap_or(0),
        // FMI 3.0 lists them in <ModelStructure> instead: counted there.
        FmiVersion::V3 => 0,
    };
    Ok(ModelDescription {
        fmi_version: version,
        version: major,
        model_name: a.owned("modelName").unwrap_or_default(),
        instantiation_token: token,
        description: a.owned("description"),
        generation_tool: a.owned("generationTool"),
        co_simulation: CoSimulation::default(),
        has_co_simulation: false,
        has_model_exchange: false,
        model_exchange: None,
        has_scheduled_execution: false,
        variables: Vec::new(),
        type_definitions: Vec::new(),
        units: Vec::new(),
        default_experiment: None,
        event_indicator_count,
        derivatives: Vec::new(),
        states: Vec::new(),
        derivative_dependencies: Vec::new(),
        output_dependencies: Vec::new(),
        structure_outputs: Vec::new(),
        log_categories: Vec::new(),
        by_name: HashMap::new(),
    })
}

/// A capability flag's name in the FMU's version: FMI 2.0 spells the state flags `...FMUstate`
/// and the directional derivatives in the singular.
fn capability(fmi2: bool, fmi3_name: &'static str) -> &'static str {
    match (fmi2, fmi3_name) {
        (true, "canGetAndSetFMUState") => "canGetAndSetFMUstate",
        (true, "canSerializeFMUState") => "canSerializeFMUstate",
        (true, "providesDirectionalDerivatives") => "providesDirectionalDerivative",
        (_, name) => name,
    }
}

/// The `modelIdentifier` of `<CoSimulation>` or `<ModelExchange>` (`element`): it names the
/// binary's file, so it may not reach outside `binaries/`.
fn model_identifier(a: &Attrs, element: &str, path: &Path) -> Result<String> {
    let id = a
        .owned("modelIdentifier")
        .ok_or_else(|| malformed(path, format!("<{element}> has no modelIdentifier")))?;
    if id.is_empty() || id.contains('/') || id.contains("..") {
        return Err(malformed(path, format!("invalid modelIdentifier `{id}`")));
    }
    Ok(id)
}

/// `<CoSimulation>`.
pub(super) fn co_simulation(a: &Attrs, fmi2: bool, path: &Path) -> Result<CoSimulation> {
    let model_identifier = model_identifier(a, "CoSimulation", path)?;
    let has = |name| flag(a, capability(fmi2, name));
    Ok(CoSimulation {
        model_identifier,
        needs_execution_tool: has("needsExecutionTool"),
        can_be_instantiated_only_once_per_process: has("canBeInstantiatedOnlyOncePerProcess"),
        can_get_and_set_fmu_state: has("canGetAndSetFMUState"),
        can_serialize_fmu_state: has("canSerializeFMUState"),
        provides_directional_derivatives: has("providesDirectionalDerivatives"),
        can_handle_variable_communication_step_size: has("canHandleVariableCommunicationStepSize"),
        fixed_internal_step_size: float_attr(a, "fixedInternalStepSize", path)?,
        provides_intermediate_update: has("providesIntermediateUpdate"),
        has_event_mode: has("hasEventMode"),
    })
}

/// `<ModelExchange>`.
pub(super) fn model_exchange(a: &Attrs, fmi2: bool, path: &Path) -> Result<ModelExchangeInfo> {
    let model_identifier = model_identifier(a, "ModelExchange", path)?;
    let has = |name| flag(a, capability(fmi2, name));
    Ok(ModelExchangeInfo {
        model_identifier,
        needs_completed_integrator_step: has("needsCompletedIntegratorStep"),
        can_get_and_set_fmu_state: has("canGetAndSetFMUState"),
        can_be_instantiated_only_once_per_process: has("canBeInstantiatedOnlyOncePerProcess"),
        provides_directional_derivatives: has("providesDirectionalDerivatives"),
    })
}

/// `<DefaultExperiment>`.
pub(super) fn default_experiment(a: &Attrs, path: &Path) -> Result<DefaultExperiment> {
    Ok(DefaultExperiment {
        start_time: float_attr(a, "startTime", path)?,
        stop_time: float_attr(a, "stopTime", path)?,
        tolerance: float_attr(a, "tolerance", path)?,
        step_size: float_attr(a, "stepSize", path)?,
    })
}

/// `<Unit>` of `<UnitDefinitions>`: dimensionless until its `<BaseUnit>` comes.
pub(super) fn unit(a: &Attrs, path: &Path) -> Result<UnitDefinition> {
    let name = a
        .owned("name")
        .ok_or_else(|| malformed(path, "<Unit> without name"))?;
    Ok(UnitDefinition {
        name,
        exponents: [0; 8],
        factor: 1.0,
        offset: 0.0,
        has_base_unit: false,
    })
}

/// `<BaseUnit>` of a `<Unit>`, into that unit: the exponents it names, its factor and offset.
pub(super) fn base_unit(u: &mut UnitDefinition, a: &Attrs, path: &Path) -> Result<()> {
    let keys = ["kg", "m", "s", "A", "K", "mol", "cd", "rad"];
    for (i, k) in keys.iter().enumerate() {
        if let Some(v) = a.get(k) {
            u.exponents[i] = v
                .trim()
                .parse()
                .map_err(|_| malformed(path, format!("BaseUnit {k}=\"{v}\" not an integer")))?;
        }
    }
    u.factor = float_attr(a, "factor", path)?.unwrap_or(1.0);
    u.offset = float_attr(a, "offset", path)?.unwrap_or(0.0);
    u.has_base_unit = true;
    Ok(())
}

/// A type definition named `name`, from the attributes that carry its unit and nominal: FMI
/// 3.0's `<Float64Type>` itself, FMI 2.0's type child of a `<SimpleType>`. Its type is checked
/// by the caller but not kept: a variable has its own.
fn type_definition_of(name: String, a: &Attrs, path: &Path) -> Result<TypeDefinition> {
    Ok(TypeDefinition {
        name,
        unit: a.owned("unit"),
        nominal: float_attr(a, "nominal", path)?,
        items: Vec::new(),
    })
}

/// FMI 3.0 `<Float64Type>` (etc., the element `element`) of `<TypeDefinitions>`.
pub(super) fn type_definition(element: &str, a: &Attrs, path: &Path) -> Result<TypeDefinition> {
    if element
        .strip_suffix("Type")
        .and_then(VarType::from_element)
        .is_none()
    {
        return Err(malformed(
            path,
            format!("unknown type definition <{element}>"),
        ));
    }
    let name = a
        .owned("name")
        .ok_or_else(|| malformed(path, format!("<{element}> without name")))?;
    type_definition_of(name, a, path)
}

/// FMI 2.0 `<SimpleType>` (attributes `simple_type`) with its type child `element`
/// (attributes `a`).
pub(super) fn fmi2_simple_type(
    simple_type: &Attrs,
    element: &str,
    a: &Attrs,
    path: &Path,
) -> Result<TypeDefinition> {
    if VarType::from_fmi2_element(element).is_none() {
        return Err(malformed(
            path,
            format!("unknown SimpleType element <{element}>"),
        ));
    }
    let name = simple_type
        .owned("name")
        .ok_or_else(|| malformed(path, "<SimpleType> without name"))?;
    type_definition_of(name, a, path)
}

/// `<Item>` of an enumeration type: (name, value).
pub(super) fn enumeration_item(a: &Attrs, path: &Path) -> Result<(String, i64)> {
    let name = a.owned("name").unwrap_or_default();
    let value = a
        .parsed::<i64>("value")
        .ok_or_else(|| malformed(path, "enumeration <Item> without value"))?;
    Ok((name, value))
}

/// An FMI 2.0 `ScalarVariable` or `SimpleType` still waiting for its type element is malformed.
pub(super) fn untyped(pending: &Option<Attrs>, path: &Path) -> Result<()> {
    match pending {
        Some(p) => Err(malformed(
            path,
            format!(
                "`{}` has no type element (Real, Integer, Boolean, String or Enumeration)",
                p.get("name").unwrap_or("")
            ),
        )),
        None => Ok(()),
    }
}

/// A variable of type `ty`: FMI 3.0's `<Float64>` (etc.), or FMI 2.0's `<ScalarVariable>` and
/// its type element in one attribute set (see [`fmi2_scalar_variable`]).
pub(super) fn variable(ty: VarType, a: &Attrs, path: &Path) -> Result<ModelVariable> {
    let name = a
        .owned("name")
        .ok_or_else(|| malformed(path, format!("a <{ty}> variable without name")))?;
    let vr = a.parsed::<u32>("valueReference").ok_or_else(|| {
        malformed(
            path,
            format!("variable `{name}` has no valid valueReference"),
        )
    })?;
    let causality = match a.get("causality") {
        None => Causality::Local,
        Some(c) => Causality::parse(c).ok_or_else(|| {
            malformed(path, format!("variable `{name}`: unknown causality `{c}`"))
        })?,
    };
    let default_variability = if ty.is_float() {
        Variability::Continuous
    } else {
        Variability::Discrete
    };
    let variability = match a.get("variability") {
        None => default_variability,
        Some(c) => Variability::parse(c).ok_or_else(|| {
            malformed(
                path,
                format!("variable `{name}`: unknown variability `{c}`"),
            )
        })?,
    };
    let initial =
        match a.get("initial") {
            None => default_initial(causality, variability),
            Some(c) => Some(Initial::parse(c).ok_or_else(|| {
                malformed(path, format!("variable `{name}`: unknown initial `{c}`"))
            })?),
        };
    let start = a.owned("start");
    let is_array = start.as_deref().is_some_and(|s| {
        ty.is_value_type() && ty != VarType::String && s.split_whitespace().count() > 1
    });
    Ok(ModelVariable {
        name,
        value_reference: vr,
        ty,
        causality,
        variability,
        initial,
        start,
        unit: a.owned("unit"),
        declared_type: a.owned("declaredType"),
        description: a.owned("description"),
        min: a.owned("min"),
        max: a.owned("max"),
        nominal: float_attr(a, "nominal", path)?,
        is_array,
        derivative: a.parsed::<u64>("derivative"),
    })
}

/// FMI 2.0 `<ScalarVariable>` (attributes `scalar_variable`, `None` when the type element
/// `element` stands outside one) with its type element (attributes `a`) of type `ty`.
pub(super) fn fmi2_scalar_variable<'x>(
    scalar_variable: Option<Attrs<'x>>,
    ty: VarType,
    element: &str,
    a: &Attrs<'x>,
    path: &Path,
) -> Result<ModelVariable> {
    // The variable's own attributes and its type element's (start, unit, ...) make one
    // attribute set; FMI 2.0 keeps their names apart.
    let mut all = scalar_variable
        .ok_or_else(|| malformed(path, format!("<{element}> outside a ScalarVariable")))?;
    all.extend(a.clone());
    variable(ty, &all, path)
}

/// Default of `initial` per FMI 3.0 table 22 (FMI 2.0, 2.2.7, has the same defaults).
fn default_initial(c: Causality, v: Variability) -> Option<Initial> {
    use Causality as C;
    use Variability as V;
    match (c, v) {
        (C::Parameter | C::StructuralParameter, V::Fixed | V::Tunable) => Some(Initial::Exact),
        (C::CalculatedParameter, V::Fixed | V::Tunable) => Some(Initial::Calculated),
        (C::Input, _) => None,
        (C::Output | C::Local, V::Constant) => Some(Initial::Exact),
        (C::Output | C::Local, _) => Some(Initial::Calculated),
        _ => None,
    }
}

/// A new variable of the model; a second of the same name is malformed.
pub(super) fn add_variable(md: &mut ModelDescription, v: ModelVariable, path: &Path) -> Result<()> {
    if md.by_name.contains_key(&v.name) {
        return Err(malformed(path, format!("duplicate variable `{}`", v.name)));
    }
    md.by_name.insert(v.name.clone(), md.variables.len());
    md.variables.push(v);
    Ok(())
}

/// `<Start>` of an FMI 3.0 `<String>` or `<Binary>` variable, into that variable: its start
/// value; a second one makes it an array.
pub(super) fn start(v: &mut ModelVariable, a: &Attrs) {
    if let Some(s) = a.get("value") {
        if v.start.is_some() {
            v.is_array = true;
        }
        v.start = Some(s.to_owned());
    }
}

/// `<Alias>` of the last variable: a copy under the alias's name (and description, if it
/// has one); an alias whose name is taken is left out.
pub(super) fn alias(md: &mut ModelDescription, a: &Attrs) {
    if let (Some(orig), Some(alias)) = (md.variables.last().cloned(), a.get("name")) {
        let mut v = orig;
        v.name = alias.to_owned();
        if let Some(d) = a.get("description") {
            v.description = Some(d.to_owned());
        }
        if !md.by_name.contains_key(&v.name) {
            md.by_name.insert(v.name.clone(), md.variables.len());
            md.variables.push(v);
        }
    }
}

/// The `what` (an element of `<ModelStructure>`) names its variable by `key`: FMI 3.0 by
/// `valueReference`, FMI 2.0 by `index` (1-based into the variables); read here, resolved by
/// `read.rs` once every variable is known.
pub(super) fn structure_key<T: std::str::FromStr>(
    a: &Attrs,
    key: &str,
    what: &str,
    path: &Path,
) -> Result<T> {
    a.parsed::<T>(key)
        .ok_or_else(|| malformed(path, format!("{what} without a valid {key}")))
}

/// The `dependencies` attribute of an output of `<ModelStructure>`: `None` when absent (every
/// known may be a dependency).
pub(super) fn dependency_list(a: &Attrs, path: &Path) -> Result<Option<Vec<u64>>> {
    a.get("dependencies")
        .map(|s| {
            s.split_whitespace()
                .map(|d| {
                    d.parse::<u64>().map_err(|_| {
                        malformed(
                            path,
                            format!("dependencies=\"{s}\" is not a list of numbers"),
                        )
                    })
                })
                .collect()
        })
        .transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> &'static Path {
        Path::new("t.fmu")
    }

    fn err(r: Result<impl std::fmt::Debug>) -> String {
        r.unwrap_err().to_string()
    }

    fn md3() -> ModelDescription {
        root(
            &Attrs::of(&[("fmiVersion", "3.0"), ("instantiationToken", "{t}")]),
            p(),
        )
        .unwrap()
    }

    #[test]
    fn root_names_a_missing_version_and_the_token_attribute_of_its_version() {
        let e = root(&Attrs::of(&[("instantiationToken", "{t}")]), p()).unwrap_err();
        assert!(e.to_string().contains("(none given)"), "{e}");
        // an FMI 2.0 description carries a guid, not an instantiationToken
        let e = err(root(
            &Attrs::of(&[("fmiVersion", "2.0"), ("instantiationToken", "{t}")]),
            p(),
        ));
        assert!(e.contains("has no guid"), "{e}");
        // FMI 3.0 counts its event indicators in <ModelStructure>, not in the attribute
        let md = root(
            &Attrs::of(&[
                ("fmiVersion", "3.0"),
                ("instantiationToken", "{t}"),
                ("numberOfEventIndicators", "4"),
            ]),
            p(),
        )
        .unwrap();
        assert_eq!(md.event_indicator_count, 0);
        let md = root(
            &Attrs::of(&[
                ("fmiVersion", "2.0"),
                ("guid", "{g}"),
                ("numberOfEventIndicators", " 4 "),
            ]),
            p(),
        )
        .unwrap();
        assert_eq!(
            (md.event_indicator_count, md.instantiation_token.as_str()),
            (4, "{g}")
        );
    }

    #[test]
    fn capability_flags_are_read_in_the_spelling_of_the_fmus_version() {
        let a = Attrs::of(&[
            ("modelIdentifier", "M"),
            ("canGetAndSetFMUState", "true"),
            ("canSerializeFMUstate", "true"),
            ("providesDirectionalDerivative", "1"),
        ]);
        let cs3 = co_simulation(&a, false, p()).unwrap();
        assert!(cs3.can_get_and_set_fmu_state);
        assert!(!cs3.can_serialize_fmu_state && !cs3.provides_directional_derivatives);
        let cs2 = co_simulation(&a, true, p()).unwrap();
        assert!(!cs2.can_get_and_set_fmu_state);
        assert!(cs2.can_serialize_fmu_state && cs2.provides_directional_derivatives);
        let me2 = model_exchange(&a, true, p()).unwrap();
        assert!(!me2.can_get_and_set_fmu_state && me2.provides_directional_derivatives);
    }

    #[test]
    fn a_model_identifier_may_not_leave_the_binaries_folder() {
        for id in ["", "../M", "a/b"] {
            let a = Attrs::of(&[("modelIdentifier", id)]);
            let e = err(co_simulation(&a, false, p()));
            assert!(e.contains("invalid modelIdentifier"), "{id}: {e}");
            assert!(model_exchange(&a, false, p()).is_err(), "{id}");
        }
        let e = err(model_exchange(&Attrs::of(&[]), false, p()));
        assert!(e.contains("<ModelExchange> has no modelIdentifier"), "{e}");
    }

    #[test]
    fn a_fixed_internal_step_size_that_is_no_number_is_refused() {
        let a = Attrs::of(&[("modelIdentifier", "M"), ("fixedInternalStepSize", "h")]);
        assert!(err(co_simulation(&a, false, p())).contains("is not a number"));
    }

    #[test]
    fn a_base_unit_sets_the_exponents_it_names_and_defaults_factor_and_offset() {
        let mut u = unit(&Attrs::of(&[("name", "N")]), p()).unwrap();
        assert!(!u.has_base_unit);
        base_unit(
            &mut u,
            &Attrs::of(&[("kg", "1"), ("m", " 1"), ("s", "-2")]),
            p(),
        )
        .unwrap();
        assert_eq!(u.exponents, [1, 1, -2, 0, 0, 0, 0, 0]);
        assert_eq!((u.factor, u.offset, u.has_base_unit), (1.0, 0.0, true));
        let e = err(base_unit(&mut u, &Attrs::of(&[("rad", "0.5")]), p()));
        assert!(e.contains("BaseUnit rad=\"0.5\" not an integer"), "{e}");
        assert!(unit(&Attrs::of(&[]), p()).is_err());
    }

    #[test]
    fn type_definitions_of_both_versions() {
        let t = type_definition(
            "Float64Type",
            &Attrs::of(&[("name", "F"), ("unit", "N")]),
            p(),
        )
        .unwrap();
        assert_eq!(t.unit.as_deref(), Some("N"));
        let e = err(type_definition(
            "RealType",
            &Attrs::of(&[("name", "F")]),
            p(),
        ));
        assert!(e.contains("unknown type definition <RealType>"), "{e}");
        let e = err(type_definition("Int8Type", &Attrs::of(&[]), p()));
        assert!(e.contains("<Int8Type> without name"), "{e}");
        // FMI 2.0: the name on <SimpleType>, the rest on its type child
        let s = Attrs::of(&[("name", "F")]);
        let t = fmi2_simple_type(&s, "Real", &Attrs::of(&[("nominal", "10")]), p()).unwrap();
        assert_eq!((t.name.as_str(), t.nominal), ("F", Some(10.0)));
        let e = err(fmi2_simple_type(&s, "Float64", &Attrs::of(&[]), p()));
        assert!(e.contains("unknown SimpleType element <Float64>"), "{e}");
        let e = err(fmi2_simple_type(
            &Attrs::of(&[]),
            "Real",
            &Attrs::of(&[]),
            p(),
        ));
        assert!(e.contains("<SimpleType> without name"), "{e}");
    }

    #[test]
    fn an_enumeration_item_needs_a_value_but_not_a_name() {
        let item = enumeration_item(&Attrs::of(&[("value", " -3 ")]), p()).unwrap();
        assert_eq!(item, (String::new(), -3));
        let e = err(enumeration_item(&Attrs::of(&[("name", "on")]), p()));
        assert!(e.contains("enumeration <Item> without value"), "{e}");
    }

    #[test]
    fn a_variable_takes_the_defaults_of_its_type_and_causality() {
        let a = Attrs::of(&[("name", "v"), ("valueReference", " 7 ")]);
        let f = variable(VarType::Float64, &a, p()).unwrap();
        assert_eq!(f.value_reference, 7);
        assert_eq!(
            (f.causality, f.variability, f.initial),
            (
                Causality::Local,
                Variability::Continuous,
                Some(Initial::Calculated)
            )
        );
        let i = variable(VarType::Int32, &a, p()).unwrap();
        assert_eq!(i.variability, Variability::Discrete);
        let e = err(variable(
            VarType::Float64,
            &Attrs::of(&[("name", "v")]),
            p(),
        ));
        assert!(
            e.contains("variable `v` has no valid valueReference"),
            "{e}"
        );
        let e = err(variable(VarType::Float64, &Attrs::of(&[]), p()));
        assert!(e.contains("a <Float64> variable without name"), "{e}");
        let bad = Attrs::of(&[("name", "v"), ("valueReference", "1"), ("causality", "in")]);
        let e = err(variable(VarType::Float64, &bad, p()));
        assert!(e.contains("variable `v`: unknown causality `in`"), "{e}");
    }

    #[test]
    fn a_start_of_several_values_makes_an_array_except_for_a_string() {
        let a = Attrs::of(&[("name", "v"), ("valueReference", "1"), ("start", "1 2")]);
        assert!(variable(VarType::Float64, &a, p()).unwrap().is_array);
        assert!(!variable(VarType::String, &a, p()).unwrap().is_array);
        // FMI 3.0 <String><Start value/>: a second one makes an array of strings
        let mut s = variable(
            VarType::String,
            &Attrs::of(&[("name", "s"), ("valueReference", "2")]),
            p(),
        )
        .unwrap();
        start(&mut s, &Attrs::of(&[("value", "a b")]));
        assert!(!s.is_array);
        start(&mut s, &Attrs::of(&[("value", "c")]));
        assert_eq!((s.start.as_deref(), s.is_array), (Some("c"), true));
    }

    #[test]
    fn an_fmi2_scalar_variable_joins_its_attributes_with_its_type_elements() {
        let sv = Attrs::of(&[
            ("name", "x"),
            ("valueReference", "3"),
            ("causality", "output"),
        ]);
        let real = Attrs::of(&[("unit", "m")]);
        let v = fmi2_scalar_variable(Some(sv), VarType::Float64, "Real", &real, p()).unwrap();
        assert_eq!((v.name.as_str(), v.unit.as_deref()), ("x", Some("m")));
        let e = err(fmi2_scalar_variable(
            None,
            VarType::Float64,
            "Real",
            &real,
            p(),
        ));
        assert!(e.contains("<Real> outside a ScalarVariable"), "{e}");
        let e = err(untyped(&Some(Attrs::of(&[("name", "x")])), p()));
        assert!(e.contains("`x` has no type element"), "{e}");
    }

    #[test]
    fn the_initial_defaults_follow_fmi3_table_22() {
        use Causality as C;
        use Variability as V;
        assert_eq!(
            default_initial(C::Parameter, V::Fixed),
            Some(Initial::Exact)
        );
        assert_eq!(
            default_initial(C::CalculatedParameter, V::Tunable),
            Some(Initial::Calculated)
        );
        assert_eq!(default_initial(C::Input, V::Continuous), None);
        assert_eq!(
            default_initial(C::Output, V::Constant),
            Some(Initial::Exact)
        );
        assert_eq!(
            default_initial(C::Local, V::Discrete),
            Some(Initial::Calculated)
        );
        assert_eq!(default_initial(C::Independent, V::Continuous), None);
    }

    #[test]
    fn a_duplicate_variable_is_refused_but_an_alias_of_a_taken_name_is_left_out() {
        let mut md = md3();
        let v = |name| {
            variable(
                VarType::Float64,
                &Attrs::of(&[("name", name), ("valueReference", "1")]),
                p(),
            )
            .unwrap()
        };
        add_variable(&mut md, v("x"), p()).unwrap();
        let e = err(add_variable(&mut md, v("x"), p()));
        assert!(e.contains("duplicate variable `x`"), "{e}");
        alias(
            &mut md,
            &Attrs::of(&[("name", "y"), ("description", "y is x")]),
        );
        alias(
            &mut md,
            &Attrs::of(&[("name", "x"), ("description", "taken")]),
        );
        assert_eq!(md.variables.len(), 2);
        let y = md.variable("y").unwrap();
        assert_eq!(
            (y.value_reference, y.description.as_deref()),
            (1, Some("y is x"))
        );
        assert_eq!(md.variable("x").unwrap().description, None);
    }

    #[test]
    fn model_structure_keys_and_dependency_lists() {
        let a = Attrs::of(&[("valueReference", "x"), ("dependencies", "1 x")]);
        let e = err(structure_key::<u64>(&a, "valueReference", "<Output>", p()));
        assert!(e.contains("<Output> without a valid valueReference"), "{e}");
        let e = err(dependency_list(&a, p()));
        assert!(
            e.contains("dependencies=\"1 x\" is not a list of numbers"),
            "{e}"
        );
        assert_eq!(dependency_list(&Attrs::of(&[]), p()).unwrap(), None);
        let none = Attrs::of(&[("dependencies", " ")]);
        assert_eq!(dependency_list(&none, p()).unwrap(), Some(vec![]));
    }
}
