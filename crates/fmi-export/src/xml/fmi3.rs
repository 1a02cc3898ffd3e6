//! FMI 3.0 `modelDescription.xml` (FMI 3.0 §2.4).

use super::{
    causality, close, empty, enumeration_types, finish, initial, initial_unknowns, open, outputs,
    real, start_document, unit_definitions, variability,
};
use crate::logging::LogCategory;
use crate::variables::{Kind, TIME_VR};
use crate::{instantiation_token, Model};

/// The whole FMI 3.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let defaults = M::default();
    let mut w = start_document();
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
    unit_definitions(&mut w, vars);

    let enums = enumeration_types(vars);
    if !enums.is_empty() {
        open(&mut w, "TypeDefinitions", &[]);
        for (name, items) in enums {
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
            ("valueReference", TIME_VR.to_string()),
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

    // Without direct feedthrough an output depends on no input at the same instant: an empty
    // dependency list says so (FMI 3.0 §2.4.8); otherwise the attribute is left out, which
    // declares a dependency on every input.
    let deps = |vr: u32| {
        let mut a = vec![("valueReference", vr.to_string())];
        if !M::DIRECT_FEEDTHROUGH {
            a.push(("dependencies", String::new()));
        }
        a
    };
    open(&mut w, "ModelStructure", &[]);
    for v in outputs(vars) {
        empty(&mut w, "Output", &deps(v.vr));
    }
    // Initial values follow the parameters (outputs read in Initialization Mode are those of
    // the parameters set so far): no dependency list, i.e. all of them.
    for v in initial_unknowns(vars) {
        empty(
            &mut w,
            "InitialUnknown",
            &[("valueReference", v.vr.to_string())],
        );
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    finish(w)
}
