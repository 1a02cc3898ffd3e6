//! FMI 3.0 `modelDescription.xml` (FMI 3.0 §2.4).

use super::{
    close, common_attributes, empty, enumeration_items, enumeration_types, finish,
    initial_unknowns, log_categories_and_experiment, open, outputs, real, start_document,
    type_attributes, unit_definitions,
};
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
            enumeration_items(&mut w, items);
            close(&mut w, "EnumerationType");
        }
        close(&mut w, "TypeDefinitions");
    }
    log_categories_and_experiment(&mut w, info);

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
        let mut attrs = common_attributes(v);
        attrs.extend(type_attributes(v, &defaults));
        let element = match &v.kind {
            Kind::Float64 { .. } => "Float64",
            Kind::Int32 { .. } => "Int32",
            Kind::Enumeration { .. } => "Enumeration",
            Kind::Boolean { .. } => "Boolean",
            Kind::String { get, .. } => {
                if v.has_start() {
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
