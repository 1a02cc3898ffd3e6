//! `modelDescription.xml`, generated from the variable table and [`crate::ModelInfo`].

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::instance::LogCategory;
use crate::variables::{Causality, Initial, Kind, Variability};
use crate::{instantiation_token, units, Model};

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Approx => "approx",
        Initial::Calculated => "calculated",
    }
}

/// Shortest text that parses back to the same double.
pub fn real(x: f64) -> String {
    let s = format!("{x:?}");
    s.strip_suffix(".0").map(str::to_owned).unwrap_or(s)
}

type W = Writer<Vec<u8>>;

fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).expect("write to Vec");
}

fn open(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).expect("write to Vec");
}

fn close(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name)))
        .expect("write to Vec");
}

/// The whole `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let defaults = M::default();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("write to Vec");
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "3.0".into()),
            ("modelName", info.model_name.into()),
            ("description", info.description.into()),
            ("author", info.author.into()),
            ("version", info.version.into()),
            ("license", "MIT OR Apache-2.0".into()),
            ("instantiationToken", instantiation_token::<M>()),
            (
                "generationTool",
                format!("aab-fmi-export {}", env!("CARGO_PKG_VERSION")),
            ),
            ("variableNamingConvention", "structured".into()),
        ],
    );
    let mut cs = vec![
        ("modelIdentifier", info.model_identifier.to_string()),
        ("canHandleVariableCommunicationStepSize", "true".into()),
        ("canGetAndSetFMUState", "true".into()),
        ("canSerializeFMUState", "true".into()),
        ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
        ("needsExecutionTool", "false".into()),
        ("providesDirectionalDerivatives", "false".into()),
        ("providesAdjointDerivatives", "false".into()),
        ("providesPerElementDependencies", "false".into()),
        ("providesIntermediateUpdate", "false".into()),
        ("hasEventMode", "false".into()),
    ];
    if let Some(h) = info.fixed_internal_step_size {
        cs.push(("fixedInternalStepSize", real(h)));
    }
    empty(&mut w, "CoSimulation", &cs);

    // Units actually used, in table order; "s" always, for the independent variable time.
    let mut used: Vec<&str> = vec!["s"];
    for v in vars {
        if let Kind::Float64 { unit: Some(u), .. } = v.kind {
            if !used.contains(&u) {
                used.push(u);
            }
        }
    }
    if !used.is_empty() {
        open(&mut w, "UnitDefinitions", &[]);
        for u in &used {
            let b = units::lookup(u).expect("units checked by check_table");
            open(&mut w, "Unit", &[("name", (*u).into())]);
            let mut attrs = Vec::new();
            for (k, e) in [
                ("kg", b.kg),
                ("m", b.m),
                ("s", b.s),
                ("A", b.a),
                ("K", b.k),
                ("rad", b.rad),
            ] {
                if e != 0 {
                    attrs.push((k, e.to_string()));
                }
            }
            empty(&mut w, "BaseUnit", &attrs);
            close(&mut w, "Unit");
        }
        close(&mut w, "UnitDefinitions");
    }

    let enums: Vec<_> = vars
        .iter()
        .filter_map(|v| match &v.kind {
            Kind::Enumeration {
                type_name, items, ..
            } => Some((*type_name, *items)),
            _ => None,
        })
        .collect();
    if !enums.is_empty() {
        open(&mut w, "TypeDefinitions", &[]);
        let mut seen = Vec::new();
        for (name, items) in enums {
            if seen.contains(&name) {
                continue;
            }
            seen.push(name);
            open(&mut w, "EnumerationType", &[("name", name.into())]);
            for (value, item, description) in items {
                empty(
                    &mut w,
                    "Item",
                    &[
                        ("name", (*item).into()),
                        ("value", value.to_string()),
                        ("description", (*description).into()),
                    ],
                );
            }
            close(&mut w, "EnumerationType");
        }
        close(&mut w, "TypeDefinitions");
    }

    open(&mut w, "LogCategories", &[]);
    for c in LogCategory::ALL {
        empty(
            &mut w,
            "Category",
            &[
                ("name", c.name().into()),
                ("description", c.description().into()),
            ],
        );
    }
    close(&mut w, "LogCategories");

    empty(
        &mut w,
        "DefaultExperiment",
        &[
            ("startTime", real(info.default_start)),
            ("stopTime", real(info.default_stop)),
            ("stepSize", real(info.default_step)),
        ],
    );

    open(&mut w, "ModelVariables", &[]);
    empty(
        &mut w,
        "Float64",
        &[
            ("name", "time".into()),
            ("valueReference", "0".into()),
            ("causality", "independent".into()),
            ("variability", "continuous".into()),
            ("description", "Simulation time".into()),
            ("unit", "s".into()),
        ],
    );
    for v in vars {
        let mut attrs: Vec<(&str, String)> = vec![
            ("name", v.name.into()),
            ("valueReference", v.vr.to_string()),
            ("description", v.description.into()),
            ("causality", causality(v.causality).into()),
            ("variability", variability(v.variability).into()),
        ];
        if let Some(i) = v.initial {
            attrs.push(("initial", initial(i).into()));
        }
        let start = v.has_start();
        let element = match &v.kind {
            Kind::Float64 {
                unit,
                min,
                max,
                get,
                ..
            } => {
                if let Some(u) = unit {
                    attrs.push(("unit", (*u).into()));
                }
                if let Some(m) = min {
                    attrs.push(("min", real(*m)));
                }
                if let Some(m) = max {
                    attrs.push(("max", real(*m)));
                }
                if start {
                    attrs.push(("start", real(get(&defaults))));
                }
                "Float64"
            }
            Kind::Int32 { min, max, get, .. } => {
                if let Some(m) = min {
                    attrs.push(("min", m.to_string()));
                }
                if let Some(m) = max {
                    attrs.push(("max", m.to_string()));
                }
                if start {
                    attrs.push(("start", get(&defaults).to_string()));
                }
                "Int32"
            }
            Kind::Enumeration { type_name, get, .. } => {
                attrs.push(("declaredType", (*type_name).into()));
                if start {
                    attrs.push(("start", get(&defaults).to_string()));
                }
                "Enumeration"
            }
            Kind::Boolean { get, .. } => {
                if start {
                    attrs.push(("start", get(&defaults).to_string()));
                }
                "Boolean"
            }
            Kind::String { get, .. } => {
                if start {
                    open(&mut w, "String", &attrs);
                    empty(&mut w, "Start", &[("value", get(&defaults))]);
                    close(&mut w, "String");
                    continue;
                }
                "String"
            }
        };
        empty(&mut w, element, &attrs);
    }
    close(&mut w, "ModelVariables");

    open(&mut w, "ModelStructure", &[]);
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        empty(&mut w, "Output", &[("valueReference", v.vr.to_string())]);
    }
    for v in vars.iter().filter(|v| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) && v.effective_initial() != Some(Initial::Exact)
    }) {
        empty(
            &mut w,
            "InitialUnknown",
            &[("valueReference", v.vr.to_string())],
        );
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}
