//! The declaration of one model parameter, the one shape both physics crates (`aab-bearing`,
//! `aab-rotor`) list their parameters in and the FMI export layer makes an FMU parameter of
//! (`aab_fmi_export::Variable::real_parameter` and its siblings): [`ParamSpec`] for a real
//! parameter, [`BoolSpec`], [`IntSpec`] and [`EnumSpec`] for the others, each with its name,
//! field, default, bounds or items and description in one row. A leaf: it knows nothing of
//! FMI, so the physics crates depend on it and stay apart from the FMI glue.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// Name, Rust field, unit, default, bounds (inclusive) and description of one real-valued
/// parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSpec {
    /// The FMU's structured name, e.g. `piezo.transformRatio`, `amb.kp` (contract.md).
    pub name: &'static str,
    /// The field path in the model's parameter struct, e.g. `piezo.transform_ratio`, `amb_kp`.
    pub field: &'static str,
    /// SI unit string (`1` for dimensionless).
    pub unit: &'static str,
    /// Default value (the paper's or a documented choice).
    pub default: f64,
    /// Smallest physically meaningful value.
    pub min: f64,
    /// Largest physically meaningful value.
    pub max: f64,
    /// Symbol, meaning and source; may span lines (a doc comment's), see
    /// [`ParamSpec::description_line`].
    pub description: &'static str,
}

impl ParamSpec {
    /// Whether `v` is a value of this parameter: finite and within its bounds.
    pub fn admits(&self, v: f64) -> bool {
        v.is_finite() && (self.min..=self.max).contains(&v)
    }

    /// Why `v` is no value of this parameter (not finite, or outside its bounds), or `None`
    /// where it [admits](Self::admits) it: the one wording of both models' refusals.
    pub fn refusal(&self, v: f64) -> Option<String> {
        if !v.is_finite() {
            Some("must be finite".into())
        } else if !self.admits(v) {
            Some(format!(
                "must lie in [{:e}, {:e}] {}",
                self.min, self.max, self.unit
            ))
        } else {
            None
        }
    }

    /// The description on one line: trimmed, line breaks as spaces (what a model description
    /// shows).
    pub fn description_line(&self) -> String {
        self.description.trim().replace('\n', " ")
    }
}

/// Name, Rust field, default and description of one Boolean parameter (a switch).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoolSpec {
    /// The FMU's structured name, e.g. `line.cavitation` (contract.md).
    pub name: &'static str,
    /// The field path in the model's parameter struct, e.g. `line.cavitation`.
    pub field: &'static str,
    /// Default value.
    pub default: bool,
    /// What the switch turns on, on one line (what a model description shows).
    pub description: &'static str,
}

/// Name, Rust field, default, bounds (inclusive) and description of one integer parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntSpec {
    /// The FMU's structured name, e.g. `line.segments` (contract.md).
    pub name: &'static str,
    /// The field path in the model's parameter struct.
    pub field: &'static str,
    /// Default value.
    pub default: i32,
    /// Smallest allowed value.
    pub min: i32,
    /// Largest allowed value.
    pub max: i32,
    /// Meaning, on one line.
    pub description: &'static str,
}

impl IntSpec {
    /// Whether `v` is a value of this parameter: within its bounds.
    pub fn admits(&self, v: i64) -> bool {
        (i64::from(self.min)..=i64::from(self.max)).contains(&v)
    }
}

/// One item of an enumeration: its value, name and description.
pub type EnumItem = (i64, &'static str, &'static str);

/// Name, Rust field, enumeration type, items, default and description of one enumeration
/// parameter (a choice among named items).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnumSpec {
    /// The FMU's structured name, e.g. `controller` (contract.md).
    pub name: &'static str,
    /// The field path in the model's parameter struct.
    pub field: &'static str,
    /// The name of the enumeration type (`ControllerType`).
    pub type_name: &'static str,
    /// `(value, name, description)` of each item, in the order of their values.
    pub items: &'static [EnumItem],
    /// The default item's value.
    pub default: i64,
    /// Meaning, on one line.
    pub description: &'static str,
}

impl EnumSpec {
    /// The item of value `value`, if there is one.
    pub fn item(&self, value: i64) -> Option<&'static EnumItem> {
        self.items.iter().find(|(v, _, _)| *v == value)
    }
}

/// The first of `specs` whose value (the same position in `values`) it refuses: the spec, the
/// value and the [reason](ParamSpec::refusal).
pub fn first_refused<'a>(
    specs: &'a [ParamSpec],
    values: &[f64],
) -> Option<(&'a ParamSpec, f64, String)> {
    specs
        .iter()
        .zip(values)
        .find_map(|(s, &v)| s.refusal(v).map(|why| (s, v, why)))
}

/// The spec of field path `field` in `specs` (a list of one kind of spec); a `const fn`, so
/// that a table naming a field by its path finds its spec when it is compiled
/// (`aab_fmi_export::spec_parameter!` and its siblings).
macro_rules! by_field {
    ($(#[$doc:meta])* $fn:ident, $spec:ty) => {
        $(#[$doc])*
        pub const fn $fn<'a>(specs: &'a [$spec], field: &str) -> Option<&'a $spec> {
            let mut i = 0;
            while i < specs.len() {
                if str_eq(specs[i].field, field) {
                    return Some(&specs[i]);
                }
                i += 1;
            }
            None
        }
    };
}

by_field!(
    /// The real parameter of field path `field` in `specs`.
    by_field,
    ParamSpec
);
by_field!(
    /// The Boolean parameter of field path `field` in `specs`.
    bool_by_field,
    BoolSpec
);
by_field!(
    /// The integer parameter of field path `field` in `specs`.
    int_by_field,
    IntSpec
);
by_field!(
    /// The enumeration parameter of field path `field` in `specs`.
    enum_by_field,
    EnumSpec
);

/// `a == b` in a constant context (`PartialEq` is not `const`).
const fn str_eq(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len() != b.len() {
        return false;
    }
    let mut i = 0;
    while i < a.len() {
        if a[i] != b[i] {
            return false;
        }
        i += 1;
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    const SPECS: [ParamSpec; 2] = [
        ParamSpec {
            name: "amb.kp",
            field: "amb_kp",
            unit: "N/m",
            default: 1.0,
            min: 0.0,
            max: 2.0,
            description: " k_p: a gain\n over two lines\n",
        },
        ParamSpec {
            name: "piezo.transformRatio",
            field: "piezo.transform_ratio",
            unit: "N/V",
            default: 1.0,
            min: 0.0,
            max: 2.0,
            description: "one line",
        },
    ];

    #[test]
    fn specs_are_found_by_field() {
        assert_eq!(by_field(&SPECS, "amb_kp").map(|s| s.name), Some("amb.kp"));
        assert_eq!(
            by_field(&SPECS, "piezo.transform_ratio").map(|s| s.name),
            Some("piezo.transformRatio")
        );
        // The FMU name is not the field path; a prefix is not the path.
        assert_eq!(by_field(&SPECS, "amb.kp"), None);
        assert_eq!(by_field(&SPECS, "amb_k"), None);
        const FOUND: Option<&ParamSpec> = by_field(&SPECS, "amb_kp");
        assert_eq!(FOUND, Some(&SPECS[0]));
    }

    #[test]
    fn other_kinds_are_found_by_field_and_bounded() {
        const SEGMENTS: [IntSpec; 1] = [IntSpec {
            name: "line.segments",
            field: "line.segments",
            default: 4,
            min: 1,
            max: 64,
            description: "segments",
        }];
        const ITEMS: [EnumItem; 2] = [(1, "a", "first"), (2, "b", "second")];
        const CHOICE: [EnumSpec; 1] = [EnumSpec {
            name: "choice",
            field: "choice_field",
            type_name: "ChoiceType",
            items: &ITEMS,
            default: 1,
            description: "a choice",
        }];
        const SWITCH: [BoolSpec; 1] = [BoolSpec {
            name: "pid.enabled",
            field: "control_on",
            default: false,
            description: "a switch",
        }];
        assert_eq!(int_by_field(&SEGMENTS, "line.segments"), Some(&SEGMENTS[0]));
        assert_eq!(enum_by_field(&CHOICE, "choice"), None);
        assert_eq!(enum_by_field(&CHOICE, "choice_field"), Some(&CHOICE[0]));
        assert_eq!(bool_by_field(&SWITCH, "control_on"), Some(&SWITCH[0]));
        assert_eq!(bool_by_field(&SWITCH, "pid.enabled"), None);
        assert!(SEGMENTS[0].admits(1) && SEGMENTS[0].admits(64));
        assert!(!SEGMENTS[0].admits(0) && !SEGMENTS[0].admits(65));
        assert_eq!(CHOICE[0].item(2), Some(&(2, "b", "second")));
        assert_eq!(CHOICE[0].item(3), None);
    }

    #[test]
    fn the_first_refused_value_and_why() {
        assert_eq!(SPECS[0].refusal(1.0), None);
        assert_eq!(
            SPECS[0].refusal(f64::NAN).as_deref(),
            Some("must be finite")
        );
        assert_eq!(
            SPECS[1].refusal(3.0).as_deref(),
            Some("must lie in [0e0, 2e0] N/V")
        );
        assert_eq!(first_refused(&SPECS, &[1.0, 2.0]), None);
        let (spec, v, why) = first_refused(&SPECS, &[1.0, -1.0]).unwrap();
        assert_eq!(
            (spec.name, v, why.as_str()),
            ("piezo.transformRatio", -1.0, "must lie in [0e0, 2e0] N/V")
        );
    }

    #[test]
    fn admits_finite_values_within_the_bounds() {
        assert!(SPECS[0].admits(0.0) && SPECS[0].admits(2.0) && SPECS[0].admits(1.5));
        assert!(!SPECS[0].admits(-1e-300) && !SPECS[0].admits(2.0000001));
        assert!(!SPECS[0].admits(f64::NAN) && !SPECS[0].admits(f64::INFINITY));
    }

    /// A doc comment's lines (each with its leading space) become one line; a one-line
    /// description is itself.
    #[test]
    fn the_description_line_joins_the_lines() {
        assert_eq!(SPECS[0].description_line(), "k_p: a gain  over two lines");
        assert_eq!(SPECS[1].description_line(), "one line");
    }
}
