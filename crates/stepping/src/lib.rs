//! Step-size numerics shared by the bearing and the rotor engine: how a communication step
//! from a master is counted in substeps, and which substep a discretisation is built for.
//!
//! Masters compute the communication step as `t_next - t`, so a nominal step arrives with the
//! round-off of t in its last bits. Counted exactly, such a step takes an extra femtosecond
//! piece; keyed by its exact bits, every new value costs new matrix exponentials.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

/// Relative tolerance within which a communication step counts as a whole number of substeps.
/// A master's `t_next - t` is off its nominal step by the round-off of t (ulp(t) / h = 1e-11
/// at t = 0.5 s, h = 10 µs). What the tolerance drops is at most 1e-9 of the step, below the
/// 5e-9 that [`canonical_step`] already allows.
pub const COUNT_TOL: f64 = 1e-9;

/// `x` rounded to the nearest integer when within [`COUNT_TOL`] of it (relative).
pub fn snap_count(x: f64) -> f64 {
    let r = x.round();
    if (x - r).abs() <= COUNT_TOL * r.max(1.0) {
        r
    } else {
        x
    }
}

/// The substep a discretisation is built for: `h` rounded to 9 significant decimal digits.
///
/// Over 1e5 steps of 1 µs a master's `t_next - t` takes 19 different values. A step of at
/// least 1e-14 s written with at most 9 significant digits (1e-6, 2.5e-5) maps to itself
/// exactly (the scale 10^k, k ≤ 22, is exact); any other is advanced over a substep within
/// 5e-9 relative of the true one. Non-finite, non-positive and
/// extreme (beyond 1e±300) steps are returned unchanged.
pub fn canonical_step(h: f64) -> f64 {
    if !(h.is_finite() && h > 0.0) {
        return h;
    }
    let k = 8 - h.log10().floor() as i32;
    if !(0..=300).contains(&k) {
        return h;
    }
    let den = 10f64.powi(k);
    let q = (h * den).round() / den;
    if q > 0.0 && (q - h).abs() <= 1e-8 * h {
        q
    } else {
        h
    }
}

/// A bound on the work of one communication step, so that a call from an importer returns in
/// bounded time whatever step it asks for (h = 100 s costs about 50 s of wall time unbounded;
/// h = 1e300 would never end).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WorkBound {
    /// Internal substeps one step may take; what a substep is, is the engine's to say. At
    /// least one is always taken.
    pub max_substeps: u64,
    /// What a step that needs more does: `true`, it ends early at the last substep boundary
    /// within the bound, with the state there (FMI 3.0's early return, FMI 2.0's
    /// `fmi2Discard` with `fmi2LastSuccessfulTime`); `false`, it is refused with the state
    /// unchanged (FMI 3.0's `fmi3Discard`).
    pub stop_early: bool,
}

impl WorkBound {
    /// No bound: every step is taken whole.
    pub const UNBOUNDED: WorkBound = WorkBound {
        max_substeps: u64::MAX,
        stop_early: false,
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_masters_round_off_counts_as_whole_substeps() {
        let h = 1e-5;
        for k in 0..10_000 {
            let t0 = 0.5 + k as f64 * h;
            let hk = (t0 + h) - t0;
            // 2 substeps of 5 µs, whatever the round-off of t.
            assert_eq!(snap_count(hk / 5e-6), 2.0, "k = {k}: {hk:e}");
        }
        // A real fraction stays: 2.5 substeps are not 2 or 3.
        assert_eq!(snap_count(2.5), 2.5);
        // The tolerance is relative to the count: 1e6 + 1e-4 is a whole count, 1 + 1e-4 is not.
        assert_eq!(snap_count(1e6 + 1e-4), 1e6);
        assert_eq!(snap_count(1.0 + 1e-4), 1.0 + 1e-4);
        // Below one the tolerance is absolute (1e-9).
        assert_eq!(snap_count(1e-10), 0.0);
        assert_eq!(snap_count(1e-8), 1e-8);
    }

    #[test]
    fn canonical_step_keys_the_round_off_of_one_step_to_one_value() {
        let h = 1e-6;
        let mut keys = std::collections::BTreeSet::new();
        let mut raw = std::collections::BTreeSet::new();
        for k in 0..100_000 {
            let t0 = k as f64 * h;
            let hk = (t0 + h) - t0;
            raw.insert(hk.to_bits());
            keys.insert(canonical_step(hk).to_bits());
        }
        assert!(raw.len() > 10, "the test must exercise the round-off");
        assert_eq!(keys.len(), 1);
        assert_eq!(f64::from_bits(*keys.iter().next().unwrap()), 1e-6);
    }

    #[test]
    fn canonical_step_keeps_short_decimals_and_moves_others_by_at_most_5e_9() {
        for h in [1e-14, 1e-6, 2.5e-5, 5e-6, 0.01, 10.0, 123456789.0] {
            assert_eq!(canonical_step(h), h, "{h:e}");
        }
        let mut x = 0.1234567891234f64;
        for _ in 0..1000 {
            x = (x * 7.3 + 0.31).fract() + 1e-9;
            for scale in [1e-12, 1e-6, 1e-3, 1.0, 1e3] {
                let h = x * scale;
                let q = canonical_step(h);
                assert!((q - h).abs() <= 5e-9 * h, "{h:e} -> {q:e}");
            }
        }
        for h in [0.0, -1e-6, f64::NAN, f64::INFINITY, 1e-310, 1e305] {
            let q = canonical_step(h);
            assert!(q.to_bits() == h.to_bits(), "{h:e} -> {q:e}");
        }
    }
}
