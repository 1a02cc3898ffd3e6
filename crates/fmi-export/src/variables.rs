//! The variable table: the single source of truth for value references, names, types, units and
//! bounds. The FFI layer reads and writes variables through it and `modelDescription.xml` is
//! generated from it, so the two cannot drift apart.

use aab_param_spec::{BoolSpec, EnumSpec, IntSpec, ParamSpec};

/// The value reference of the independent variable `time`, declared by the export layer in
/// every model description (FMI 3.0 and 2.0) and answered by the core with the instance's time;
/// a table may not use it.
pub const TIME_VR: u32 = 0;

/// Causality of a variable (the same words in FMI 3.0 and 2.0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

/// Variability of a variable (FMI 3.0 and 2.0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// The `initial` attribute (FMI 3.0 and 2.0).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Type, accessors and type-specific attributes of one variable.
///
/// Start values are not written here: they are read through `get` from a default-constructed
/// model, so the default lives in exactly one place (the physics crate's `Default`).
pub enum Kind<M> {
    Float64 {
        /// Unit name; every unit used must be known to [`crate::units`].
        unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
        get: fn(&M) -> f64,
        set: Option<fn(&mut M, f64)>,
    },
    Int32 {
        min: Option<i32>,
        max: Option<i32>,
        get: fn(&M) -> i32,
        set: Option<fn(&mut M, i32)>,
    },
    /// An Enumeration (FMI 3.0: `fmi3GetInt64`/`fmi3SetInt64`; FMI 2.0: `fmi2GetInteger`).
    Enumeration {
        /// Name of the enumeration type in `TypeDefinitions`.
        type_name: &'static str,
        /// `(value, name, description)` of each item.
        items: &'static [aab_param_spec::EnumItem],
        get: fn(&M) -> i64,
        set: Option<fn(&mut M, i64)>,
    },
    Boolean {
        get: fn(&M) -> bool,
        set: Option<fn(&mut M, bool)>,
    },
    String {
        get: fn(&M) -> String,
        set: Option<fn(&mut M, &str)>,
    },
}

/// The base type of a variable, as seen by `fmi3Get*`/`fmi3Set*` (FMI 2.0 reads Int32 and
/// Enumeration alike as Integer).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BaseType {
    Float64,
    Int32,
    Int64,
    Boolean,
    String,
}

impl std::fmt::Display for BaseType {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            BaseType::Float64 => "Float64",
            BaseType::Int32 => "Int32",
            BaseType::Int64 => "Int64 (Enumeration)",
            BaseType::Boolean => "Boolean",
            BaseType::String => "String",
        };
        f.write_str(s)
    }
}

/// One row of the variable table.
pub struct Variable<M> {
    pub vr: u32,
    pub name: &'static str,
    pub description: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    /// `None` lets the generator choose the default that the standard requires for the
    /// combination of causality and variability.
    pub initial: Option<Initial>,
    pub kind: Kind<M>,
}

impl<M> Variable<M> {
    pub fn base_type(&self) -> BaseType {
        match self.kind {
            Kind::Float64 { .. } => BaseType::Float64,
            Kind::Int32 { .. } => BaseType::Int32,
            Kind::Enumeration { .. } => BaseType::Int64,
            Kind::Boolean { .. } => BaseType::Boolean,
            Kind::String { .. } => BaseType::String,
        }
    }

    /// The `initial` attribute in effect (explicit, or the standard's default).
    pub fn effective_initial(&self) -> Option<Initial> {
        self.initial.or(match (self.causality, self.variability) {
            (Causality::Parameter, _) | (Causality::Input, _) => Some(Initial::Exact),
            (_, Variability::Constant) => Some(Initial::Exact),
            (Causality::CalculatedParameter, _)
            | (Causality::Output, _)
            | (Causality::Local, _) => Some(Initial::Calculated),
        })
    }

    /// Whether the variable has a start value in the model description.
    pub fn has_start(&self) -> bool {
        !matches!(self.effective_initial(), Some(Initial::Calculated))
    }

    /// A fixed parameter of kind `kind`.
    const fn fixed_parameter(
        vr: u32,
        name: &'static str,
        description: &'static str,
        kind: Kind<M>,
    ) -> Self {
        Variable {
            vr,
            name,
            description,
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: None,
            kind,
        }
    }

    /// Parameter shorthand: fixed Float64 parameter with unit and bounds.
    #[allow(clippy::too_many_arguments)]
    pub const fn parameter(
        vr: u32,
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        min: Option<f64>,
        max: Option<f64>,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> Self {
        let kind = Kind::Float64 {
            unit: Some(unit),
            min,
            max,
            get,
            set: Some(set),
        };
        Variable::fixed_parameter(vr, name, description, kind)
    }

    /// Continuous Float64 input with a unit.
    /// The FMU parameter of a physics crate's [`ParamSpec`]: its FMU name, its description on
    /// one line, its unit and bounds, read and written by `get` and `set` (the model's accessors
    /// of the spec's field; [`crate::spec_parameter!`] writes both from the field path).
    pub fn real_parameter(
        vr: u32,
        spec: &'static ParamSpec,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> Self {
        let line = spec.description_line();
        let description = if line == spec.description {
            spec.description
        } else {
            leak(line)
        };
        Variable::parameter(
            vr,
            spec.name,
            description,
            spec.unit,
            Some(spec.min),
            Some(spec.max),
            get,
            set,
        )
    }

    /// The FMU parameter of a physics crate's [`BoolSpec`]: its FMU name and description, read
    /// and written by `get` and `set` ([`crate::bool_spec_parameter!`]).
    pub const fn boolean_parameter(
        vr: u32,
        spec: &'static BoolSpec,
        get: fn(&M) -> bool,
        set: fn(&mut M, bool),
    ) -> Self {
        let kind = Kind::Boolean {
            get,
            set: Some(set),
        };
        Variable::fixed_parameter(vr, spec.name, spec.description, kind)
    }

    /// The FMU parameter of a physics crate's [`IntSpec`]: its FMU name, description and
    /// bounds (the export layer refuses a value outside them before `set` sees it;
    /// [`crate::int_spec_parameter!`]).
    pub const fn integer_parameter(
        vr: u32,
        spec: &'static IntSpec,
        get: fn(&M) -> i32,
        set: fn(&mut M, i32),
    ) -> Self {
        let kind = Kind::Int32 {
            min: Some(spec.min),
            max: Some(spec.max),
            get,
            set: Some(set),
        };
        Variable::fixed_parameter(vr, spec.name, spec.description, kind)
    }

    /// The FMU parameter of a physics crate's [`EnumSpec`]: its FMU name, description,
    /// enumeration type and items (the export layer refuses a value that is no item before
    /// `set` sees it; [`crate::enum_spec_parameter!`]).
    pub const fn enumeration_parameter(
        vr: u32,
        spec: &'static EnumSpec,
        get: fn(&M) -> i64,
        set: fn(&mut M, i64),
    ) -> Self {
        let kind = Kind::Enumeration {
            type_name: spec.type_name,
            items: spec.items,
            get,
            set: Some(set),
        };
        Variable::fixed_parameter(vr, spec.name, spec.description, kind)
    }

    pub const fn input(
        vr: u32,
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        get: fn(&M) -> f64,
        set: fn(&mut M, f64),
    ) -> Self {
        Variable {
            vr,
            name,
            description,
            causality: Causality::Input,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Float64 {
                unit: Some(unit),
                min: None,
                max: None,
                get,
                set: Some(set),
            },
        }
    }

    /// Continuous Float64 output with a unit.
    pub const fn output(
        vr: u32,
        name: &'static str,
        description: &'static str,
        unit: &'static str,
        get: fn(&M) -> f64,
    ) -> Self {
        Variable {
            vr,
            name,
            description,
            causality: Causality::Output,
            variability: Variability::Continuous,
            initial: None,
            kind: Kind::Float64 {
                unit: Some(unit),
                min: None,
                max: None,
                get,
                set: None,
            },
        }
    }
}

/// Problems with a variable table itself (found by [`check_table`]).
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum TableError {
    #[error("value references must be strictly increasing: {name} has vr {vr} after {prev}")]
    UnsortedReference {
        name: &'static str,
        vr: u32,
        prev: u32,
    },
    #[error("variable name {0:?} appears twice")]
    DuplicateName(&'static str),
    #[error("variable {name}: unit {unit:?} is not in the unit table")]
    UnknownUnit {
        name: &'static str,
        unit: &'static str,
    },
    #[error("variable {name}: {problem}")]
    Inconsistent { name: &'static str, problem: String },
}

/// Checks the invariants the FFI layer relies on: sorted, unique value references (binary
/// search), unique names, known units, settable exactly where causality allows.
pub fn check_table<M: Default>(table: &[Variable<M>]) -> Result<(), TableError> {
    let defaults = M::default();
    let mut names = std::collections::HashSet::new();
    let mut prev: Option<u32> = None;
    for v in table {
        if v.vr == TIME_VR {
            return Err(TableError::Inconsistent {
                name: v.name,
                problem: "value reference 0 is the independent variable time".into(),
            });
        }
        if let Some(p) = prev {
            if v.vr <= p {
                return Err(TableError::UnsortedReference {
                    name: v.name,
                    vr: v.vr,
                    prev: p,
                });
            }
        }
        prev = Some(v.vr);
        if !names.insert(v.name) {
            return Err(TableError::DuplicateName(v.name));
        }
        let settable = match &v.kind {
            Kind::Float64 {
                unit,
                min,
                max,
                get,
                set,
                ..
            } => {
                if let Some(u) = unit {
                    if crate::units::lookup(u).is_none() {
                        return Err(TableError::UnknownUnit {
                            name: v.name,
                            unit: u,
                        });
                    }
                }
                let start = get(&defaults);
                if v.has_start() {
                    if !start.is_finite() {
                        return Err(TableError::Inconsistent {
                            name: v.name,
                            problem: format!("start value {start} is not finite"),
                        });
                    }
                    if min.is_some_and(|m| start < m) || max.is_some_and(|m| start > m) {
                        return Err(TableError::Inconsistent {
                            name: v.name,
                            problem: format!("start {start} outside [{min:?}, {max:?}]"),
                        });
                    }
                }
                set.is_some()
            }
            Kind::Int32 { set, .. } => set.is_some(),
            Kind::Enumeration { set, .. } => set.is_some(),
            Kind::Boolean { set, .. } => set.is_some(),
            Kind::String { set, .. } => set.is_some(),
        };
        let should_set = matches!(v.causality, Causality::Parameter | Causality::Input);
        if settable != should_set {
            return Err(TableError::Inconsistent {
                name: v.name,
                problem: format!(
                    "causality {:?} but setter {}",
                    v.causality,
                    if settable { "present" } else { "absent" }
                ),
            });
        }
    }
    Ok(())
}

/// A string made `'static` for a variable table: names and descriptions formatted from parts.
/// Tables are built once per process (in a `OnceLock`), never per instance, so what this
/// leaks is bounded by the table.
pub fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// The spec of field path `field` among `specs`, for [`crate::spec_parameter!`] and its
/// siblings, which call it in a constant: a table naming a field the physics crate does not
/// declare fails to compile.
macro_rules! spec_of {
    ($(#[$doc:meta])* $fn:ident, $spec:ty, $find:path) => {
        $(#[$doc])*
        pub const fn $fn(specs: &'static [$spec], field: &str) -> &'static $spec {
            match $find(specs, field) {
                Some(spec) => spec,
                None => panic!("the field is not among the declared parameters"),
            }
        }
    };
}

spec_of!(
    /// The real parameter of field path `field`.
    spec_of,
    ParamSpec,
    aab_param_spec::by_field
);
spec_of!(
    /// The Boolean parameter of field path `field`.
    bool_spec_of,
    BoolSpec,
    aab_param_spec::bool_by_field
);
spec_of!(
    /// The integer parameter of field path `field`.
    int_spec_of,
    IntSpec,
    aab_param_spec::int_by_field
);
spec_of!(
    /// The enumeration parameter of field path `field`.
    enum_spec_of,
    EnumSpec,
    aab_param_spec::enum_by_field
);

/// The FMU parameter of the spec of field path `path` in `specs`
/// ([`Variable::real_parameter`]), for a model of type `model` that keeps the parameters in
/// its field `params`: `spec_parameter!(24, aab_bearing::PARAMETERS, Bearing,
/// params.seal.stiffness)`. The spec is found when the table is compiled.
#[macro_export]
macro_rules! spec_parameter {
    ($vr:expr, $specs:expr, $model:ty, $params:ident . $($path:ident).+) => {
        $crate::Variable::real_parameter(
            $vr,
            const { $crate::variables::spec_of($specs, stringify!($($path).+)) },
            |m: &$model| m.$params.$($path).+,
            |m: &mut $model, v: f64| m.$params.$($path).+ = v,
        )
    };
}

/// [`spec_parameter!`](crate::spec_parameter) of a Boolean parameter
/// ([`Variable::boolean_parameter`]): `bool_spec_parameter!(21, aab_bearing::BOOLEAN_PARAMETERS,
/// Bearing, params.control_on)`.
#[macro_export]
macro_rules! bool_spec_parameter {
    ($vr:expr, $specs:expr, $model:ty, $params:ident . $($path:ident).+) => {
        $crate::Variable::boolean_parameter(
            $vr,
            const { $crate::variables::bool_spec_of($specs, stringify!($($path).+)) },
            |m: &$model| m.$params.$($path).+,
            |m: &mut $model, v: bool| m.$params.$($path).+ = v,
        )
    };
}

/// [`spec_parameter!`](crate::spec_parameter) of an integer parameter
/// ([`Variable::integer_parameter`]) whose field is of any integer type: the export layer
/// passes `set` only values within the spec's bounds, which the bounds keep representable.
#[macro_export]
macro_rules! int_spec_parameter {
    ($vr:expr, $specs:expr, $model:ty, $params:ident . $($path:ident).+) => {
        $crate::Variable::integer_parameter(
            $vr,
            const { $crate::variables::int_spec_of($specs, stringify!($($path).+)) },
            |m: &$model| i32::try_from(m.$params.$($path).+).unwrap_or(i32::MAX),
            |m: &mut $model, v: i32| {
                if let Ok(v) = ::core::convert::TryFrom::try_from(v) {
                    m.$params.$($path).+ = v;
                }
            },
        )
    };
}

/// [`spec_parameter!`](crate::spec_parameter) of an enumeration parameter
/// ([`Variable::enumeration_parameter`]) whose field's type converts into its item value
/// (`From`) and back (`TryFrom<i64>`): the export layer passes `set` only item values.
#[macro_export]
macro_rules! enum_spec_parameter {
    ($vr:expr, $specs:expr, $model:ty, $params:ident . $($path:ident).+) => {
        $crate::Variable::enumeration_parameter(
            $vr,
            const { $crate::variables::enum_spec_of($specs, stringify!($($path).+)) },
            |m: &$model| i64::from(m.$params.$($path).+),
            |m: &mut $model, v: i64| {
                if let Ok(v) = ::core::convert::TryFrom::try_from(v) {
                    m.$params.$($path).+ = v;
                }
            },
        )
    };
}

/// Finds a variable by value reference (the table is sorted, see [`check_table`]). Tables are
/// usually dense from their first reference, so the slot `vr` would have there is tried before
/// the binary search: an importer reads and writes a few dozen variables every step.
pub fn find<M>(table: &[Variable<M>], vr: u32) -> Option<&Variable<M>> {
    let first = table.first()?.vr;
    if let Some(v) = vr
        .checked_sub(first)
        .and_then(|i| table.get(usize::try_from(i).ok()?))
    {
        if v.vr == vr {
            return Some(v);
        }
    }
    table
        .binary_search_by_key(&vr, |v| v.vr)
        .ok()
        .map(|i| &table[i])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn var(vr: u32) -> Variable<()> {
        Variable {
            vr,
            name: "v",
            description: "",
            causality: Causality::Output,
            variability: Variability::Discrete,
            initial: None,
            kind: Kind::Boolean {
                get: |_| true,
                set: None,
            },
        }
    }

    /// The slot probe of a dense table and the binary search of a sparse one find the same
    /// variables, and nothing for references below, between and beyond them.
    #[test]
    fn find_in_dense_and_sparse_tables() {
        let dense: Vec<_> = (1..=5).map(var).collect();
        let sparse: Vec<_> = [2, 3, 7, 100, 101].into_iter().map(var).collect();
        for table in [&dense, &sparse] {
            let vrs: Vec<u32> = table.iter().map(|v| v.vr).collect();
            for vr in 0..=110 {
                assert_eq!(
                    find(table, vr).map(|v| v.vr),
                    vrs.contains(&vr).then_some(vr)
                );
            }
            assert!(find(table, u32::MAX).is_none());
        }
        assert!(find::<()>(&[], 1).is_none());
    }
}
