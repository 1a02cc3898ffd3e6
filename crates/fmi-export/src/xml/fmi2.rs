//! FMI 2.0 `modelDescription.xml` (FMI 2.0.5 §2.2), from the same table as the FMI 3.0 one:
//! the same names, value references, units, bounds and start values, in FMI 2.0's form.
//!
//! What differs from FMI 3.0: a `guid` (the instantiation token, so a stale description is
//! refused the same way), `ScalarVariable` elements with a typed child (`Real`, `Integer`,
//! `Boolean`, `String`, `Enumeration`), enumeration types as `SimpleType`, and `ModelStructure`
//! naming variables by their 1-based index in `ModelVariables`, and no `time` row (see the
//! comment where `ModelVariables` is written).

use super::{
    close, common_attributes, empty, enumeration_items, enumeration_types, finish,
    initial_unknowns, log_categories_and_experiment, me_common_attributes, me_rows,
    me_type_attributes, open, outputs, start_document, type_attributes, unit_definitions,
};
use crate::variables::Kind;
use crate::{instantiation_token, Model};

/// The whole FMI 2.0 `modelDescription.xml` of model `M`.
pub fn model_description<M: Model>() -> String {
    let info = M::info();
    let vars = M::variables();
    let defaults = M::default();
    let me = crate::me::declaration_of::<M>();
    let me_rows = me_rows::<M>();
    let n_states = me.map_or(0, |m| m.n_states());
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
            (
                "numberOfEventIndicators",
                me.map_or(0, |m| m.n_indicators()).to_string(),
            ),
        ],
    );
    if let Some(me) = me {
        empty(
            &mut w,
            "ModelExchange",
            &[
                ("modelIdentifier", info.model_identifier.to_string()),
                (
                    "completedIntegratorStepNotNeeded",
                    (!me.needs_completed_integrator_step).to_string(),
                ),
                ("needsExecutionTool", "false".into()),
                ("canBeInstantiatedOnlyOncePerProcess", "false".into()),
                ("canNotUseMemoryManagementFunctions", "true".into()),
                ("canGetAndSetFMUstate", "true".into()),
                ("canSerializeFMUstate", "true".into()),
                (
                    "providesDirectionalDerivative",
                    M::PROVIDES_DIRECTIONAL_DERIVATIVES.to_string(),
                ),
            ],
        );
    }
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
            (
                "providesDirectionalDerivative",
                M::PROVIDES_DIRECTIONAL_DERIVATIVES.to_string(),
            ),
        ],
    );
    unit_definitions(&mut w, vars);

    let enums = enumeration_types(vars);
    if !enums.is_empty() {
        open(&mut w, "TypeDefinitions", &[]);
        for (name, items) in enums {
            open(&mut w, "SimpleType", &[("name", name.into())]);
            open(&mut w, "Enumeration", &[]);
            enumeration_items(&mut w, items);
            close(&mut w, "Enumeration");
            close(&mut w, "SimpleType");
        }
        close(&mut w, "TypeDefinitions");
    }
    log_categories_and_experiment(&mut w, info);

    // No `time` row: FMI 2.0 makes the independent variable optional (implicitly `time`, in
    // s, §2.2.7), and OpenModelica's FMI 2.0 import declares a declared one as a Modelica
    // variable `time` that shadows the built-in (OpenModelica issue #13014). The core still
    // answers value reference 0 with the time.
    open(&mut w, "ModelVariables", &[]);
    for v in vars {
        let mut typed = type_attributes(v, &defaults);
        let element = match &v.kind {
            Kind::Float64 { .. } => "Real",
            Kind::Int32 { .. } => "Integer",
            Kind::Enumeration { .. } => "Enumeration",
            Kind::Boolean { .. } => "Boolean",
            Kind::String { get, .. } => {
                if v.has_start() {
                    typed.push(("start", get(&defaults)));
                }
                "String"
            }
        };
        open(&mut w, "ScalarVariable", &common_attributes(v));
        empty(&mut w, element, &typed);
        close(&mut w, "ScalarVariable");
    }
    // 1-based positions in ModelVariables: the table in order, then the Model Exchange rows.
    let me_index = |row: usize| vars.len() + 1 + row;
    for r in &me_rows {
        let mut typed = me_type_attributes(r);
        if let Some(i) = r.derivative_of {
            typed.insert(0, ("derivative", me_index(i).to_string()));
        }
        open(&mut w, "ScalarVariable", &me_common_attributes(r));
        empty(&mut w, "Real", &typed);
        close(&mut w, "ScalarVariable");
    }
    close(&mut w, "ModelVariables");

    let index = |vr: u32| {
        let i = vars
            .iter()
            .position(|v| v.vr == vr)
            .expect("a variable of the table");
        (i + 1).to_string()
    };
    open(&mut w, "ModelStructure", &[]);
    open(&mut w, "Outputs", &[]);
    for v in outputs(vars) {
        let mut a = vec![("index", index(v.vr))];
        // See the FMI 3.0 generator: without direct feedthrough no output depends on an input,
        // only on the continuous states (where Model Exchange has them).
        if !M::DIRECT_FEEDTHROUGH {
            // Ascending indices, as FMI 2.0 requires: the table's inputs come before the states.
            let mut inputs: Vec<usize> = M::output_dependencies(v.vr)
                .iter()
                .map(|&i| index(i).parse().expect("an index"))
                .collect();
            inputs.sort_unstable();
            let declared = crate::me::declaration_of::<M>()
                .filter(|m| m.derivative_dependencies.is_some())
                .and_then(|m| m.output_states(v.vr));
            let states: Vec<usize> = match declared {
                Some(s) => s.to_vec(),
                None => (0..n_states).collect(),
            };
            let all: Vec<String> = inputs
                .iter()
                .map(usize::to_string)
                .chain(states.into_iter().map(|r| me_index(r).to_string()))
                .collect();
            a.push(("dependencies", all.join(" ")));
        }
        empty(&mut w, "Unknown", &a);
    }
    close(&mut w, "Outputs");
    if n_states > 0 {
        open(&mut w, "Derivatives", &[]);
        let declared =
            crate::me::declaration_of::<M>().and_then(|m| m.derivative_dependencies.as_ref());
        for row in n_states..2 * n_states {
            let mut a = vec![("index", me_index(row).to_string())];
            if let Some(d) = declared.map(|d| &d[row - n_states]) {
                // Ascending indices: the table's inputs come before the states.
                let mut known: Vec<(usize, &str)> = d
                    .inputs
                    .iter()
                    .map(|&vr| (index(vr).parse().expect("an index"), d.input_kind(vr)))
                    .collect();
                known.sort_unstable();
                known.extend(d.states.iter().map(|&j| (me_index(j), d.state_kind(j))));
                let list: Vec<String> = known.iter().map(|k| k.0.to_string()).collect();
                let kinds: Vec<&str> = known.iter().map(|k| k.1).collect();
                a.push(("dependencies", list.join(" ")));
                a.push(("dependenciesKind", kinds.join(" ")));
            }
            empty(&mut w, "Unknown", &a);
        }
        close(&mut w, "Derivatives");
    }
    // In index order, as FMI 2.0 requires: the table's, then the states and derivatives
    // (computed in initialization, initial = calculated).
    let initial: Vec<String> = initial_unknowns(vars)
        .map(|v| index(v.vr))
        .chain((0..2 * n_states).map(|row| me_index(row).to_string()))
        .collect();
    if !initial.is_empty() {
        open(&mut w, "InitialUnknowns", &[]);
        for i in initial {
            empty(&mut w, "Unknown", &[("index", i)]);
        }
        close(&mut w, "InitialUnknowns");
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    finish(w)
}
