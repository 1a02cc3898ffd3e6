//! The declaration of one real-valued model parameter, the one shape both physics crates
//! (`aab-bearing`, `aab-rotor`) list their parameters in and the FMI export layer makes an FMU
//! parameter of (`aab_fmi_export::Variable::real_parameter`). A leaf: it knows nothing of FMI,
//! so the physics crates depend on it and stay apart from the FMI glue.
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

    /// The description on one line: trimmed, line breaks as spaces (what a model description
    /// shows).
    pub fn description_line(&self) -> String {
        self.description.trim().replace('\n', " ")
    }
}

/// The spec of field path `field` in `specs`.
pub fn by_field<'a>(specs: &'a [ParamSpec], field: &str) -> Option<&'a ParamSpec> {
    specs.iter().find(|s| s.field == field)
}

/// The spec of FMU name `name` in `specs`.
pub fn by_name<'a>(specs: &'a [ParamSpec], name: &str) -> Option<&'a ParamSpec> {
    specs.iter().find(|s| s.name == name)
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
    fn specs_are_found_by_field_and_by_name() {
        assert_eq!(by_field(&SPECS, "amb_kp").map(|s| s.name), Some("amb.kp"));
        assert_eq!(
            by_name(&SPECS, "piezo.transformRatio").map(|s| s.field),
            Some("piezo.transform_ratio")
        );
        assert_eq!(by_field(&SPECS, "amb.kp"), None);
        assert_eq!(by_name(&SPECS, "amb_kp"), None);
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
