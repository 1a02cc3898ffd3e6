//! SI units known to the generator, with their base-unit exponents for `<UnitDefinitions>`.

/// Exponents of the SI base units (and rad) of a unit; the factor is always 1 (SI throughout).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub struct BaseUnit {
    pub kg: i8,
    pub m: i8,
    pub s: i8,
    pub a: i8,
    pub k: i8,
    pub rad: i8,
}

const fn u(kg: i8, m: i8, s: i8, a: i8, rad: i8) -> BaseUnit {
    BaseUnit {
        kg,
        m,
        s,
        a,
        k: 0,
        rad,
    }
}

/// Every unit a variable table may name. Names follow the FMI/Modelica convention (`N.s/m`).
pub const UNITS: &[(&str, BaseUnit)] = &[
    ("1", u(0, 0, 0, 0, 0)),
    ("s", u(0, 0, 1, 0, 0)),
    ("m", u(0, 1, 0, 0, 0)),
    ("m/s", u(0, 1, -1, 0, 0)),
    ("m/s2", u(0, 1, -2, 0, 0)),
    ("s/m", u(0, -1, 1, 0, 0)),
    ("m3", u(0, 3, 0, 0, 0)),
    ("kg", u(1, 0, 0, 0, 0)),
    ("kg.m", u(1, 1, 0, 0, 0)),
    ("kg.m2", u(1, 2, 0, 0, 0)),
    ("kg/m3", u(1, -3, 0, 0, 0)),
    ("N", u(1, 1, -2, 0, 0)),
    ("N/m", u(1, 0, -2, 0, 0)),
    ("N.s/m", u(1, 0, -1, 0, 0)),
    ("N/(m.s)", u(1, 0, -3, 0, 0)),
    ("N/V", u(0, -1, 1, 1, 0)),
    ("N.m", u(1, 2, -2, 0, 0)),
    ("Pa", u(1, -1, -2, 0, 0)),
    ("Pa.s", u(1, -1, -1, 0, 0)),
    ("V", u(1, 2, -3, -1, 0)),
    ("A", u(0, 0, 0, 1, 0)),
    ("rad", u(0, 0, 0, 0, 1)),
    ("rad/s", u(0, 0, -1, 0, 1)),
    ("Hz", u(0, 0, -1, 0, 0)),
    // Time derivatives and integrals of the above, for Model Exchange states.
    ("m.s", u(0, 1, 1, 0, 0)),
    ("m3/s", u(0, 3, -1, 0, 0)),
    ("m3/s2", u(0, 3, -2, 0, 0)),
    ("Pa/s", u(1, -1, -3, 0, 0)),
    ("N/s", u(1, 1, -3, 0, 0)),
    ("V/s", u(1, 2, -4, -1, 0)),
    ("rad/s2", u(0, 0, -2, 0, 1)),
];

pub fn lookup(name: &str) -> Option<BaseUnit> {
    UNITS.iter().find(|(n, _)| *n == name).map(|(_, b)| *b)
}
