//! FMI 2.0 `modelDescription.xml` (FMI 2.0.5 §2.2), from the same table as the FMI 3.0 one:
//! the same names, value references, units, bounds and start values, in FMI 2.0's form.
//!
//! What differs from FMI 3.0: a `guid` (the instantiation token, so a stale description is
//! refused the same way), `ScalarVariable` elements with a typed child (`Real`, `Integer`,
//! `Boolean`, `String`, `Enumeration`), enumeration types as `SimpleType`, and `ModelStructure`
//! naming variables by their 1-based index in `ModelVariables` (the independent variable `time`
//! is index 1).

use super::{
    causality, close, empty, enumeration_types, finish, initial, initial_unknowns, open, outputs,
    real, start_document, unit_definitions, variability,
};
use crate::logging::LogCategory;
use crate::variables::{Kind, TIME_VR};
use crate::{instantiation_token, Model};

/// The whole FMI 2.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let defaults = M::default();
    let mut w = start_document();
    open(
        &mut w,
        "fmiModelDescription",
        &[
            ("fmiVersion", "2.0".into()),
            ("modelName", info.model_name.into()),
            ("guid", instantiation_token::<M>()),
            ("description", info.description.into()),
            ("author", info.author.into()),
            ("version", info.version.into()),
            ("license", "MIT OR Apache-2.0".into()),
            (
                "generationTool",
                format!("aab-fmi-export {}", env!("CARGO_PKG_VERSION")),
            ),
            ("variableNamingConvention", "structured".into()),
            ("numberOfEventIndicators", "0".into()),
        ],
    );
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", info.model_identifier.to_string()),
            ("needsExecutionTool", "false".into()),
            ("canHandleVariableCommunicationStepSize", "true".into()),
            ("canInterpolateInputs", "false".into()),
            ("maxOutputDerivativeOrder", "0".into()),
            ("canRunAsynchronuously", "false".into()),
            ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
            // The FMU allocates with Rust's allocator and never calls allocateMemory.
            ("canNotUseMemoryManagementFunctions", "true".into()),
            ("canGetAndSetFMUstate", "true".into()),
            ("canSerializeFMUstate", "true".into()),
            ("providesDirectionalDerivative", "false".into()),
        ],
    );
    unit_definitions(&mut w, vars);

    let enums = enumeration_types(vars);
    if !enums.is_empty() {
        open(&mut w, "TypeDefinitions", &[]);
        for (name, items) in enums {
            open(&mut w, "SimpleType", &[("name", name.into())]);
            open(&mut w, "Enumeration", &[]);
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
            close(&mut w, "Enumeration");
            close(&mut w, "SimpleType");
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
    open(
        &mut w,
        "ScalarVariable",
        &[
            ("name", "time".into()),
            ("valueReference", TIME_VR.to_string()),
            ("description", "Simulation time".into()),
            ("causality", "independent".into()),
            ("variability", "continuous".into()),
        ],
    );
    empty(&mut w, "Real", &[("unit", "s".into())]);
    close(&mut w, "ScalarVariable");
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
        let mut typed: Vec<(&str, String)> = Vec::new();
        let element = match &v.kind {
            Kind::Float64 {
                unit,
                min,
                max,
                get,
                ..
            } => {
                if let Some(u) = unit {
                    typed.push(("unit", (*u).into()));
                }
                if let Some(m) = min {
                    typed.push(("min", real(*m)));
                }
                if let Some(m) = max {
                    typed.push(("max", real(*m)));
                }
                if start {
                    typed.push(("start", real(get(&defaults))));
                }
                "Real"
            }
            Kind::Int32 { min, max, get, .. } => {
                if let Some(m) = min {
                    typed.push(("min", m.to_string()));
                }
                if let Some(m) = max {
                    typed.push(("max", m.to_string()));
                }
                if start {
                    typed.push(("start", get(&defaults).to_string()));
                }
                "Integer"
            }
            Kind::Enumeration { type_name, get, .. } => {
                typed.push(("declaredType", (*type_name).into()));
                if start {
                    typed.push(("start", get(&defaults).to_string()));
                }
                "Enumeration"
            }
            Kind::Boolean { get, .. } => {
                if start {
                    typed.push(("start", get(&defaults).to_string()));
                }
                "Boolean"
            }
            Kind::String { get, .. } => {
                if start {
                    typed.push(("start", get(&defaults)));
                }
                "String"
            }
        };
        open(&mut w, "ScalarVariable", &attrs);
        empty(&mut w, element, &typed);
        close(&mut w, "ScalarVariable");
    }
    close(&mut w, "ModelVariables");

    // 1-based positions in ModelVariables: time first, then the table in order.
    let index = |vr: u32| {
        let i = vars
            .iter()
            .position(|v| v.vr == vr)
            .expect("a variable of the table");
        (i + 2).to_string()
    };
    open(&mut w, "ModelStructure", &[]);
    open(&mut w, "Outputs", &[]);
    for v in outputs(vars) {
        let mut a = vec![("index", index(v.vr))];
        // See the FMI 3.0 generator: without direct feedthrough no output depends on an input.
        if !M::DIRECT_FEEDTHROUGH {
            a.push(("dependencies", String::new()));
        }
        empty(&mut w, "Unknown", &a);
    }
    close(&mut w, "Outputs");
    let initial: Vec<_> = initial_unknowns(vars).collect();
    if !initial.is_empty() {
        open(&mut w, "InitialUnknowns", &[]);
        for v in initial {
            empty(&mut w, "Unknown", &[("index", index(v.vr))]);
        }
        close(&mut w, "InitialUnknowns");
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    finish(w)
}
