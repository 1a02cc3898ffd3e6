//! The plants of the robustness study: the Table 1 and 2 parameters varied by ±30 %, one at a
//! time and at random corners of the box (docs/control.md, section 3).

use aab_bearing::BearingParams;

/// FMU names of the Table 1 and Table 2 parameters that the robustness study varies by ±30 %.
pub const TABLE_PARAMETERS: [&str; 25] = [
    // Table 1
    "line.actuatorChamber.length",
    "line.bearingChamber.length",
    "line.actuatorChamber.diameter",
    "line.bearingChamber.diameter",
    "line.internal.length",
    "line.internal.innerDiameter",
    "line.internal.outerDiameter",
    "line.internal.poissonRatio",
    "line.internal.youngsModulus",
    "line.external.length",
    "line.external.innerDiameter",
    "line.external.outerDiameter",
    "line.external.poissonRatio",
    "line.external.youngsModulus",
    "fluid.bulkModulus",
    "fluid.viscosity",
    "fluid.density",
    // Table 2
    "seal.stiffness",
    "seal.damping",
    "isolator.stiffness",
    "isolator.damping",
    "piezo.mass",
    "piezo.stiffness",
    "piezo.damping",
    "plug.mass",
];

/// A perturbed plant: `factors[i]` multiplies [`TABLE_PARAMETERS`]`[i]`.
pub fn perturbed(p: &BearingParams, factors: &[f64; 25]) -> BearingParams {
    let mut q = p.clone();
    for (name, f) in TABLE_PARAMETERS.iter().zip(factors) {
        let v = q.get(name).unwrap_or(f64::NAN);
        // Every name is in PARAMETERS (tested), so set cannot fail.
        let _ = q.set(name, v * f);
    }
    q
}

/// The ±30 % plant set: the nominal plant, each parameter alone at 0.7 and 1.3 (50 plants),
/// and `corners` random corners of the 25-dimensional box (every factor 0.7 or 1.3, drawn
/// with a fixed xorshift seed so the set is reproducible). A plant whose pipe would have an
/// outer diameter not above its inner diameter is skipped (not a pipe: the external pipe's
/// outer diameter ×0.7 equals its inner diameter, 3.36 mm). Every plant in the set is valid.
pub fn plant_set(p: &BearingParams, corners: usize) -> Vec<(String, BearingParams)> {
    let mut out = vec![("nominal".to_string(), p.clone())];
    for i in 0..25 {
        for f in [0.7, 1.3] {
            let mut fac = [1.0; 25];
            fac[i] = f;
            let q = perturbed(p, &fac);
            if q.validate().is_ok() {
                out.push((format!("{} x{f}", TABLE_PARAMETERS[i]), q));
            }
        }
    }
    let mut bits = Xorshift64(0x9E37_79B9_7F4A_7C15);
    let mut n = 0;
    while n < corners {
        let mut fac = [1.0; 25];
        for f in fac.iter_mut() {
            *f = if bits.next_u64() & 1 == 0 { 0.7 } else { 1.3 };
        }
        let q = perturbed(p, &fac);
        if q.validate().is_ok() {
            n += 1;
            out.push((format!("corner {n}"), q));
        }
    }
    out
}

/// Marsaglia's xorshift64 (shifts 13, 7, 17): a fixed seed gives the same corners on every
/// machine, which is all the plant set needs of a generator.
struct Xorshift64(u64);

impl Xorshift64 {
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
}
