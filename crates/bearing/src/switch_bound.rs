//! The mode check of a modal axis by a conservative bound (issue 15, route 1): most substeps
//! end far from every switching threshold, and proving that costs one weighted norm of the
//! change of z (n operations) instead of the four exact switching rows (4 n).
//!
//! Each switching function is one sum R_j · z plus a constant ([`ModalMode::thresholds`]),
//! and each component of the mode depends on one of them and keeps its value on an interval
//! of it ([`AxisModel::regime_of`]: a half-line for contact, [−U, U] or a half-line for the
//! PID, an interval for the end stop). An exact check at z records how far each function is
//! from the threshold its component keeps, per unit σ_j of its row: the margin
//! ([`SwitchBox`]). A piece from z to z' moves row j's real sum by at most
//! σ_j Σ_k ω_k |z'_k − z_k| ([`ModalMode::changes`]), and the sums the exact rows give
//! are within their round-off (`ROUND_OFF` σ_j Σ_k ω_k |z_k|) of the real ones. While the
//! pieces' changes since the check and both round-offs stay below the margin, the exact rows
//! would find the current mode: the decision, and with it the result, is the exact check's.
//! Otherwise the exact rows are taken, which also renew the margin.

use crate::modal_axis::ModalMode;
use crate::model::{AxisModel, Regime};

/// Relative round-off of a row's sum over n terms, allowed as a fraction of Σ |R_jk||z_k|:
/// n ε ≈ 6e-15 for the 54 coordinates of the default line; 1e-13 covers n ≤ 900.
const ROUND_OFF: f64 = 1e-13;
/// Relative allowance for the round-off of a sum over the n coordinates (n ε ≈ 6e-15 for
/// n = 54), as the node pressure bound's.
const SUM_SLACK: f64 = 1e-12;
/// Relative allowance for the rounding of a switching function's constant (one addition).
const ADD_SLACK: f64 = 1e-15;

/// What is known of the switching sums of an axis at its current z, see the module doc.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SwitchBox {
    /// The margin of the last exact check: the smallest distance of a switching function to
    /// the threshold of the current mode's component, per unit of σ_j of its row (+∞ where
    /// no row constrains).
    margin: f64,
    /// Σ of the pieces' changes Σ_k ω_k |Δz_k| since (each row moved by at most σ_j this).
    moved: f64,
    /// An upper bound of Σ_k ω_k |z_k| at the exact check's z and at the current z.
    size_then: f64,
    size_now: f64,
    /// A lower bound of every absolute node pressure at the current z [Pa] (NaN: not known):
    /// the node pressure bound ([`ModalMode::pressure_deviation_bound`]) where the cavity
    /// check last took it, less each piece's largest node pressure change since
    /// ([`ModalMode::changes`]).
    pub pressure_low: f64,
}

/// The distance of each switching function to the threshold its component of `mode` keeps
/// (0 or negative where the mode does not hold), per row [N_L, N_R, u_lin, x_b], from the
/// functions `f` ([`AxisModel::switching_functions`]' order): `mode` holds at f' if each row's
/// functions move by less than its distance (the components of [`AxisModel::regime_of`]).
fn distances(model: &AxisModel, f: &[f64; 6], mode: Regime) -> [f64; 4] {
    let side = |lifted: bool, v: f64| if lifted { -v } else { v };
    let sat = if !model.params.control_on {
        f64::INFINITY
    } else {
        match mode.sat {
            0 => (-f[2]).min(f[3]),
            1 => f[2],
            _ => -f[3],
        }
    };
    let stop = if model.params.end_stop.stiffness == 0.0 {
        f64::INFINITY
    } else {
        match mode.stop {
            0 => (-f[4]).min(f[5]),
            1 => f[4],
            _ => -f[5],
        }
    };
    [side(mode.lift_l, f[0]), side(mode.lift_r, f[1]), sat, stop]
}

/// The mode at `z_new`, a candidate piece from `z_old` in `mode` (whose modal form is `mm`),
/// and what is known at `z_new`. `old` is what is known at `z_old` (None: nothing, the exact
/// rows are taken). The mode is the one [`ModalMode::switching`] and [`AxisModel::regime_of`]
/// give.
pub fn regime_at(
    model: &AxisModel,
    mm: &ModalMode,
    mode: Regime,
    z_old: &[f64],
    z_new: &[f64],
    old: Option<&SwitchBox>,
) -> (Regime, SwitchBox) {
    let mut pressure_low = f64::NAN;
    if let Some(b) = old {
        let (w, wp) = mm.changes(z_new, z_old);
        let w = w * (1.0 + SUM_SLACK);
        pressure_low = b.pressure_low - wp * (1.0 + SUM_SLACK);
        let moved = (b.moved + w) * (1.0 + SUM_SLACK);
        let size_now = (b.size_now + w) * (1.0 + SUM_SLACK);
        // The exact rows at z_new differ from those at the check by at most σ_j times the
        // real change plus both round-offs.
        if moved + ROUND_OFF * (b.size_then + size_now) < b.margin {
            let next = SwitchBox {
                moved,
                size_now,
                pressure_low,
                ..*b
            };
            return (mode, next);
        }
    }
    let f = ModalMode::thresholds(model, mm.switching_sums(z_new));
    let next = model.regime_of(&f, mode);
    let sigma = mm.switch_scale();
    let d = distances(model, &f, mode);
    // A function's own rounding (fl(c + sum), the sign exact) is within ε of its value.
    // A NaN (a non-finite z) leaves no margin.
    let margin = (0..4)
        .filter(|&j| sigma[j] > 0.0)
        .map(|j| d[j] * (1.0 - ADD_SLACK) / sigma[j])
        .fold(f64::INFINITY, |m, x| if x >= m { m } else { x });
    let margin = if margin.is_nan() {
        f64::NEG_INFINITY
    } else {
        margin
    };
    let size = mm.switch_size(z_new) * (1.0 + SUM_SLACK);
    let known = SwitchBox {
        margin: if next == mode {
            margin
        } else {
            f64::NEG_INFINITY
        },
        moved: 0.0,
        size_then: size,
        size_now: size,
        pressure_low,
    };
    (next, known)
}

/// How far `mode` holds around `z` for sure: the smallest distance of a switching function at
/// z to the threshold of `mode`'s component, per unit σ_j of its row, less the round-off of the
/// exact rows at z. A z' with Σ_k ω_k |z'_k − z_k| below it ([`ModalMode::changes`]) is in
/// `mode` (the same argument as [`regime_at`]'s); negative or −∞ where `mode` does not hold at
/// z (or z is not finite).
pub fn sure_margin(model: &AxisModel, mm: &ModalMode, mode: Regime, z: &[f64]) -> f64 {
    let f = ModalMode::thresholds(model, mm.switching_sums(z));
    if model.regime_of(&f, mode) != mode {
        return f64::NEG_INFINITY;
    }
    let sigma = mm.switch_scale();
    let d = distances(model, &f, mode);
    let margin = (0..4)
        .filter(|&j| sigma[j] > 0.0)
        .map(|j| d[j] * (1.0 - ADD_SLACK) / sigma[j])
        .fold(f64::INFINITY, |m, x| if x >= m { m } else { x });
    let size = mm.switch_size(z) * (1.0 + SUM_SLACK);
    let sure = margin - ROUND_OFF * size;
    if sure.is_nan() {
        f64::NEG_INFINITY
    } else {
        sure
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::BearingParams;

    /// Along paths of z that cross each kind of threshold (lift-off of either plug, PID
    /// saturation either way, the end stop), in pieces small and large, the mode `regime_at`
    /// gives is at every point the exact rows' (the bound never hides a switch), and most
    /// pieces far from a threshold are decided by the bound alone.
    #[test]
    fn the_bound_decides_as_the_exact_rows() {
        let mut p = BearingParams {
            control_on: true,
            ..BearingParams::default()
        };
        p.end_stop.stiffness = 1e8;
        let model = AxisModel::new(&p);
        let mode = Regime::default();
        let mm = ModalMode::new(&model, mode).expect("the default mode has a modal form");
        let l = &model.layout;
        let n = l.n;
        // Physical end states (scaled ξ from physical x), each beyond one threshold.
        let scaled = |set: &[(usize, f64)]| -> Vec<f64> {
            let mut xi = vec![0.0; n];
            for &(i, v) in set {
                xi[i] = v * model.scale[i];
            }
            let mut z = vec![0.0; n];
            mm.basis.to_modal(&xi, &mut z);
            z
        };
        let ends = [
            scaled(&[(l.xb, 1e-3)]),
            scaled(&[(l.xb, -1e-3)]),
            scaled(&[(l.xpl, -1e-3)]),
            scaled(&[(l.xpr, -1e-3)]),
            // The plugs follow the bearing: only the end stop is reached.
            scaled(&[(l.xb, 3e-4), (l.xpl, 3e-4), (l.xpr, -3e-4)]),
            scaled(&[(l.z, 1.0), (l.w, -1.0)]),
        ];
        // And for each row, the path along its largest coefficient's coordinate, where the
        // bound is tight (σ_j ω_k |Δz_k| = |R_j Δz|), to twice the threshold's distance: a
        // margin any wider than the true one would skip the switch.
        let mut ends = ends.to_vec();
        let unit = |k: usize| -> Vec<f64> { (0..n).map(|i| f64::from(u8::from(i == k))).collect() };
        let rest = ModalMode::thresholds(&model, mm.switching_sums(&vec![0.0; n]));
        let d = distances(&model, &rest, mode);
        for j in 0..4 {
            let (k, r) =
                (0..n)
                    .map(|k| (k, mm.switching_sums(&unit(k))[j]))
                    .fold(
                        (0, 0.0f64),
                        |a, b| if b.1.abs() > a.1.abs() { b } else { a },
                    );
            // Contact is lost downwards, the PID and the end stop are reached upwards.
            let toward = if j < 2 { -1.0 } else { 1.0 };
            let mut z = vec![0.0; n];
            z[k] = toward * 2.0 * d[j] / r;
            ends.push(z);
        }
        let exact = |z: &[f64]| model.regime_of(&mm.switching(&model, z), mode);
        let (mut skipped, mut points) = (0, 0);
        for end in &ends {
            for pieces in [7usize, 100, 2000] {
                let mut z = vec![0.0; n];
                let mut known: Option<SwitchBox> = None;
                for k in 1..=pieces {
                    let t = k as f64 / pieces as f64;
                    let z_new: Vec<f64> = end.iter().map(|e| e * t).collect();
                    let (next, b) = regime_at(&model, &mm, mode, &z, &z_new, known.as_ref());
                    assert_eq!(next, exact(&z_new), "end {end:?}, piece {k} of {pieces}");
                    points += 1;
                    skipped += usize::from(b.moved > 0.0);
                    if next != mode {
                        break;
                    }
                    (z, known) = (z_new, Some(b));
                }
            }
        }
        assert!(
            ends.iter().all(|e| exact(e) != mode),
            "every path crosses a threshold"
        );
        // The fine paths spend most of their pieces far from the threshold.
        assert!(
            skipped * 2 > points,
            "{skipped} of {points} decided by the bound"
        );
    }
}
