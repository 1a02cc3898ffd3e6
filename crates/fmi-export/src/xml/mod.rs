//! `modelDescription.xml` of each FMI version, generated from the variable table and
//! [`crate::ModelInfo`]: [`fmi3`] and [`fmi2`] share the helpers here and nothing else.

pub mod fmi2;
pub mod fmi3;

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use crate::logging::LogCategory;
use crate::units;
use crate::variables::{Causality, Initial, Kind, Variability, Variable};
use crate::{Model, ModelInfo};

pub use fmi2::model_description as model_description_fmi2;
pub use fmi3::model_description;

pub(crate) fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

pub(crate) fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Constant => "constant",
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

pub(crate) fn initial(i: Initial) -> &'static str {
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

pub(crate) type W = Writer<Vec<u8>>;

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).expect("write to Vec");
}

pub(crate) fn open(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).expect("write to Vec");
}

pub(crate) fn close(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name)))
        .expect("write to Vec");
}

/// A writer with the XML declaration written.
pub(crate) fn start_document() -> W {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("write to Vec");
    w
}

/// The finished document as text, with a final newline.
pub(crate) fn finish(w: W) -> String {
    let mut s = String::from_utf8(w.into_inner()).expect("XML is UTF-8");
    s.push('\n');
    s
}

/// `<UnitDefinitions>`: "s" for the independent variable, then every unit a Float64 variable
/// names, in table order (the same element in both versions).
pub(crate) fn unit_definitions<M: Model>(w: &mut W, vars: &[Variable<M>]) {
    let mut used: Vec<&str> = vec!["s"];
    let me_units = me_rows::<M>().into_iter().filter_map(|r| r.unit);
    let table_units = vars.iter().filter_map(|v| match v.kind {
        Kind::Float64 { unit, .. } => unit,
        _ => None,
    });
    for u in table_units.chain(me_units) {
        if !used.contains(&u) {
            used.push(u);
        }
    }
    open(w, "UnitDefinitions", &[]);
    for u in &used {
        let b = units::lookup(u).expect("units checked by check_table and check_model_exchange");
        open(w, "Unit", &[("name", (*u).into())]);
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
        empty(w, "BaseUnit", &attrs);
        close(w, "Unit");
    }
    close(w, "UnitDefinitions");
}

/// `(value, name, description)` of each item of an enumeration type.
type Items = &'static [(i64, &'static str, &'static str)];

/// The enumeration types the table uses, each once: `(name, items)`.
pub(crate) fn enumeration_types<M>(vars: &[Variable<M>]) -> Vec<(&'static str, Items)> {
    let mut out: Vec<(&'static str, Items)> = Vec::new();
    for v in vars {
        if let Kind::Enumeration {
            type_name, items, ..
        } = &v.kind
        {
            if !out.iter().any(|(n, _)| n == type_name) {
                out.push((type_name, items));
            }
        }
    }
    out
}

/// The outputs and initial unknowns of `ModelStructure` (the same variables in both versions).
pub(crate) fn outputs<M>(vars: &[Variable<M>]) -> impl Iterator<Item = &Variable<M>> {
    vars.iter().filter(|v| v.causality == Causality::Output)
}

pub(crate) fn initial_unknowns<M>(vars: &[Variable<M>]) -> impl Iterator<Item = &Variable<M>> {
    vars.iter().filter(|v| {
        matches!(
            v.causality,
            Causality::Output | Causality::CalculatedParameter
        ) && v.effective_initial() != Some(Initial::Exact)
    })
}

/// The `Item`s of one enumeration type (the same element in both versions).
pub(crate) fn enumeration_items(w: &mut W, items: Items) {
    for (value, item, description) in items {
        empty(
            w,
            "Item",
            &[
                ("name", (*item).into()),
                ("value", value.to_string()),
                ("description", (*description).into()),
            ],
        );
    }
}

/// `<LogCategories>` and `<DefaultExperiment>`, which both versions write alike and in this
/// order.
pub(crate) fn log_categories_and_experiment(w: &mut W, info: &ModelInfo) {
    open(w, "LogCategories", &[]);
    for c in LogCategory::ALL {
        empty(
            w,
            "Category",
            &[
                ("name", c.name().into()),
                ("description", c.description().into()),
            ],
        );
    }
    close(w, "LogCategories");
    let mut experiment = vec![
        ("startTime", real(info.default_start)),
        ("stopTime", real(info.default_stop)),
    ];
    if let Some(tol) = info.default_tolerance {
        experiment.push(("tolerance", real(tol)));
    }
    experiment.push(("stepSize", real(info.default_step)));
    empty(w, "DefaultExperiment", &experiment);
}

/// The attributes every variable has in both versions: name, value reference, description,
/// causality, variability and, where set, initial.
pub(crate) fn common_attributes<M>(v: &Variable<M>) -> Vec<(&'static str, String)> {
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
    attrs
}

/// The type-specific attributes (unit, min, max, declaredType, start) of a variable, with the
/// start read from the default model; FMI 3.0 puts them on the typed element, FMI 2.0 on the
/// typed child of `ScalarVariable`.
pub(crate) fn type_attributes<M>(v: &Variable<M>, defaults: &M) -> Vec<(&'static str, String)> {
    let start = v.has_start();
    let mut a: Vec<(&str, String)> = Vec::new();
    match &v.kind {
        Kind::Float64 {
            unit,
            min,
            max,
            get,
            ..
        } => {
            if let Some(u) = unit {
                a.push(("unit", (*u).into()));
            }
            if let Some(m) = min {
                a.push(("min", real(*m)));
            }
            if let Some(m) = max {
                a.push(("max", real(*m)));
            }
            if start {
                a.push(("start", real(get(defaults))));
            }
        }
        Kind::Int32 { min, max, get, .. } => {
            if let Some(m) = min {
                a.push(("min", m.to_string()));
            }
            if let Some(m) = max {
                a.push(("max", m.to_string()));
            }
            if start {
                a.push(("start", get(defaults).to_string()));
            }
        }
        Kind::Enumeration { type_name, get, .. } => {
            a.push(("declaredType", (*type_name).into()));
            if start {
                a.push(("start", get(defaults).to_string()));
            }
        }
        Kind::Boolean { get, .. } => {
            if start {
                a.push(("start", get(defaults).to_string()));
            }
        }
        // A String's start is an element in FMI 3.0 and an attribute in FMI 2.0: each
        // generator writes it.
        Kind::String { .. } => {}
    }
    a
}

/// What a Model Exchange row of `ModelVariables` needs, for both versions.
pub(crate) struct MeRow<'a> {
    pub name: &'a str,
    pub vr: u32,
    pub description: &'a str,
    pub unit: Option<&'static str>,
    pub nominal: Option<f64>,
    /// A derivative names its state: the position of the state among the rows.
    pub derivative_of: Option<usize>,
}

/// The states, then their derivatives, then the event indicators of `M` (none without Model
/// Exchange), in value-reference order within each group.
pub(crate) fn me_rows<M: Model>() -> Vec<MeRow<'static>> {
    let Some(me) = crate::me::declaration_of::<M>() else {
        return Vec::new();
    };
    let n = me.n_states();
    let mut rows: Vec<MeRow<'static>> = me
        .states
        .iter()
        .enumerate()
        .map(|(i, s)| MeRow {
            name: &s.name,
            vr: me.state_vr + i as u32,
            description: &s.description,
            unit: s.unit,
            nominal: Some(s.nominal),
            derivative_of: None,
        })
        .collect();
    let derivatives = me
        .derivative_names()
        .iter()
        .zip(me.derivative_descriptions());
    for (i, (s, (name, description))) in me.states.iter().zip(derivatives).enumerate() {
        rows.push(MeRow {
            name,
            vr: me.derivative_vr + i as u32,
            description,
            unit: s.derivative_unit,
            nominal: None,
            derivative_of: Some(i),
        });
    }
    for (j, z) in me.indicators.iter().enumerate() {
        rows.push(MeRow {
            name: &z.name,
            vr: me.indicator_vr + j as u32,
            description: &z.description,
            unit: None,
            nominal: None,
            derivative_of: None,
        });
    }
    debug_assert_eq!(rows.len(), 2 * n + me.n_indicators());
    rows
}

/// The attributes of a Model Exchange row common to both versions (FMI 2.0 puts the unit on
/// the `Real` child, the generators split them).
pub(crate) fn me_common_attributes(r: &MeRow) -> Vec<(&'static str, String)> {
    vec![
        ("name", r.name.into()),
        ("valueReference", r.vr.to_string()),
        ("description", r.description.into()),
        ("causality", "local".into()),
        ("variability", "continuous".into()),
    ]
}

/// Unit and nominal of a Model Exchange row.
pub(crate) fn me_type_attributes(r: &MeRow) -> Vec<(&'static str, String)> {
    let mut a = Vec::new();
    if let Some(u) = r.unit {
        a.push(("unit", u.into()));
    }
    if let Some(n) = r.nominal {
        a.push(("nominal", real(n)));
    }
    a
}
