//! FMI 3.0 `modelDescription.xml` (FMI 3.0 §2.4).

use super::{
    close, common_attributes, empty, enumeration_items, enumeration_types, finish,
    initial_unknowns, log_categories_and_experiment, me_common_attributes, me_rows,
    me_type_attributes, open, outputs, real, start_document, type_attributes, unit_definitions,
};
use crate::variables::{Kind, TIME_VR};
use crate::{instantiation_token, Model};

/// The whole FMI 3.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let defaults = M::default();
    let me_rows = me_rows::<M>();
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
    // The same capabilities for both interfaces: one instance type serves them.
    if let Some(me) = crate::me::declaration_of::<M>() {
        empty(
            &mut w,
            "ModelExchange",
            &[
                ("modelIdentifier", info.model_identifier.to_string()),
                (
                    "needsCompletedIntegratorStep",
                    me.needs_completed_integrator_step.to_string(),
                ),
                ("canGetAndSetFMUState", "true".into()),
                ("canSerializeFMUState", "true".into()),
                ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
                ("needsExecutionTool", "false".into()),
                (
                    "providesDirectionalDerivatives",
                    M::PROVIDES_DIRECTIONAL_DERIVATIVES.to_string(),
                ),
                ("providesAdjointDerivatives", "false".into()),
                ("providesPerElementDependencies", "false".into()),
            ],
        );
    }
    let mut cs = vec![
        ("modelIdentifier", info.model_identifier.to_string()),
        ("canHandleVariableCommunicationStepSize", "true".into()),
        ("canGetAndSetFMUState", "true".into()),
        ("canSerializeFMUState", "true".into()),
        ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
        ("needsExecutionTool", "false".into()),
        (
            "providesDirectionalDerivatives",
            M::PROVIDES_DIRECTIONAL_DERIVATIVES.to_string(),
        ),
        ("providesAdjointDerivatives", "false".into()),
        ("providesPerElementDependencies", "false".into()),
        ("providesIntermediateUpdate", "false".into()),
        (
            "mightReturnEarlyFromDoStep",
            M::MIGHT_RETURN_EARLY.to_string(),
        ),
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
    for r in &me_rows {
        let mut attrs = me_common_attributes(r);
        if let Some(i) = r.derivative_of {
            attrs.push(("derivative", me_rows[i].vr.to_string()));
        }
        attrs.extend(me_type_attributes(r));
        empty(&mut w, "Float64", &attrs);
    }
    close(&mut w, "ModelVariables");

    // Without direct feedthrough an output depends on no input at the same instant: a
    // dependency list of the inputs it does follow (`Model::output_dependencies`, often none)
    // says so (FMI 3.0 §2.4.8); otherwise the attribute is left out, which declares a
    // dependency on every known. The continuous states, knowns too under Model Exchange, are
    // left out of these lists: OMSimulator (b3cd4589) reads FMI 3.0 dependencies as FMI 2.0
    // indices and refuses an FMU whose list names a value reference beyond its variable count
    // (the states', 100+ in our FMUs). The FMI 2.0 twin lists them (`xml/fmi2.rs`).
    // A model that declares its sparsity (`ModelExchange::with_dependencies`) lists the states
    // too, as the standard has it: an output computed from the states depends on them under
    // Model Exchange; no input is listed, so the Co-Simulation meaning (no direct
    // feedthrough) stays visible. Those state value references lie below the variable count
    // (`check_model_exchange`), which OMSimulator's reading as positions accepts.
    let me = crate::me::declaration_of::<M>();
    let state_vr = |i: usize| me.map_or(0, |m| m.state_vr) + i as u32;
    let deps = |vr: u32| {
        let mut a = vec![("valueReference", vr.to_string())];
        if !M::DIRECT_FEEDTHROUGH {
            let declared = me
                .filter(|m| m.derivative_dependencies.is_some())
                .and_then(|m| m.output_states(vr))
                .unwrap_or(&[]);
            let mut known: Vec<u32> = M::output_dependencies(vr).to_vec();
            known.extend(declared.iter().map(|&i| state_vr(i)));
            known.sort_unstable();
            let list: Vec<String> = known.iter().map(u32::to_string).collect();
            a.push(("dependencies", list.join(" ")));
        }
        a
    };
    open(&mut w, "ModelStructure", &[]);
    for v in outputs(vars) {
        empty(&mut w, "Output", &deps(v.vr));
    }
    let derivatives = me_rows.iter().filter(|r| r.derivative_of.is_some());
    let declared = me.and_then(|m| m.derivative_dependencies.as_ref());
    for (i, r) in derivatives.clone().enumerate() {
        let mut a = vec![("valueReference", r.vr.to_string())];
        if let Some(d) = declared.map(|d| &d[i]) {
            let mut known: Vec<(u32, &str)> =
                d.inputs.iter().map(|&vr| (vr, d.input_kind(vr))).collect();
            known.extend(d.states.iter().map(|&j| (state_vr(j), d.state_kind(j))));
            known.sort_unstable();
            let list: Vec<String> = known.iter().map(|k| k.0.to_string()).collect();
            let kinds: Vec<&str> = known.iter().map(|k| k.1).collect();
            a.push(("dependencies", list.join(" ")));
            a.push(("dependenciesKind", kinds.join(" ")));
        }
        empty(&mut w, "ContinuousStateDerivative", &a);
    }
    // Initial values follow the parameters (outputs read in Initialization Mode are those of
    // the parameters set so far): no dependency list, i.e. all of them. The states and their
    // derivatives are computed in initialization too (initial = calculated).
    let states = me_rows.iter().take(me.map_or(0, |m| m.n_states()));
    let initial = initial_unknowns(vars)
        .map(|v| v.vr)
        .chain(states.chain(derivatives).map(|r| r.vr));
    for vr in initial {
        empty(
            &mut w,
            "InitialUnknown",
            &[("valueReference", vr.to_string())],
        );
    }
    for r in me_rows.iter().skip(2 * me.map_or(0, |m| m.n_states())) {
        empty(
            &mut w,
            "EventIndicator",
            &[("valueReference", r.vr.to_string())],
        );
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    finish(w)
}
