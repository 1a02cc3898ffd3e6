//! The lumped line with its modes above a cut-off replaced by their static contribution
//! (`line.mode_cutoff`, issue 25; docs/physics.md, "The line's modes above a cut-off").
//!
//! The ladder of [`crate::model::LumpedLine`] resolves the distributed line of eq. (7) up to a
//! frequency its segments set; its highest modes (above 10 kHz with the default 4 segments)
//! are discretisation, nearly undamped (damping ratios 1e-4 .. 3e-6), far above the
//! specification's 1 kHz band, and they set the step of a stiff solver that runs the model
//! (Model Exchange). Here they are eliminated by singular perturbation.
//!
//! The line alone, driven by its pistons' velocities v = [v_a, v_p] (the states of the
//! mechanics at its two ends), is ẋ_l = A_l x_l + B_l v, x_l its node pressures and branch
//! flows. A_l = V Λ V⁻¹ in real block-diagonal form ([`crate::modal`]), split into the kept
//! blocks S (|λ| ≤ 2π f_c) and the dropped ones F. The dropped modal coordinates follow their
//! static value z_F = −Λ_F⁻¹ (V⁻¹B_l)_F v; the kept ones are exact. In physical coordinates,
//! with P = V_S V⁻¹_S (the projector onto the kept modes along the dropped ones) and
//! D = −V_F Λ_F⁻¹ (V⁻¹B_l)_F:
//!
//! - the line's state is x_l = P x_l, its rate ẋ_l = P (A_l x_l + B_l v) (= A_l P x_l + P B_l v);
//! - the mechanics read the line's pressures at P x_l + D v.
//!
//! Every entry of the physical state is kept (the FMU's state count does not depend on the
//! cut-off): the dropped modes' coordinates are never driven and never read, so a state that
//! starts in the kept subspace (the rest state does) stays in it. They relax at their own
//! rate, ż_b = −|λ_b| z_b (the line's rows get R = −Σ_F |λ_b| V_b V⁻¹_b), rather than sit at
//! eigenvalue 0: a dropped component set from outside decays, and the axis's modal basis keeps
//! them apart from its slow poles (frozen at 0 they shared a cluster with them, and one
//! regime's basis was refused, cond(V) = 2.9e8). The line's stored state is its kept part; the static part D v (driven by velocities,
//! not by the FMU's inputs) is in the forces on the pistons but not in the stored pressures
//! and flows.
//!
//! The line's A_l and B_l do not depend on the regime (lift-off, saturation and the end stop
//! change the mechanics, not the line or its coupling to the pistons), so neither do P and D:
//! every regime's reduced (A, B) shares one kept subspace and a regime switch needs no
//! projection (the state is continuous through it as before). The static part D v feeds
//! through no input of the FMU: B has no entry in the line's rows or in v's dependence on them.

use nalgebra::DMatrix;

/// The line reduction of one model: the projector P and the static part D of the dropped
/// modes (module doc), both in physical line coordinates.
#[derive(Clone, Debug, PartialEq)]
pub struct LineReduction {
    /// P: nl × nl, nl = nn + nb.
    keep: DMatrix<f64>,
    /// D: nl × 2, the line state per unit [v_a, v_p] [Pa s/m, m² per unit].
    static_part: DMatrix<f64>,
    /// R = −Σ_F |λ_b| V_b V⁻¹_b: nl × nl, the dropped coordinates' own rate (see `apply`).
    relax: DMatrix<f64>,
    /// Frequencies |λ|/2π of the kept modal blocks [Hz], ascending.
    pub kept: Vec<f64>,
    /// Frequencies of the dropped blocks [Hz], ascending.
    pub dropped: Vec<f64>,
}

/// The natural frequency of a real block Λ_b (d × d, row-major) [rad/s]: |det Λ_b|^(1/d), the
/// modulus of its eigenvalues where they coincide (a pair: |λ|² = det; a cluster holds
/// eigenvalues within 1e-3 of each other).
fn block_frequency(d: usize, lam: &[f64]) -> f64 {
    let m = DMatrix::from_row_slice(d, d, lam);
    m.determinant().abs().powf(1.0 / d as f64)
}

impl LineReduction {
    /// The reduction of the line whose physical (A_l, B_l) are `a_l` (nl × nl) and `b_l`
    /// (nl × 2), with the energy scaling `scale` of its states (√C of a node, √I of a branch,
    /// which makes the undamped A_l skew-symmetric and its modal basis well conditioned), at
    /// the cut-off `cutoff_hz`. None where no mode lies above the cut-off (the full line);
    /// an error where the line has no accepted modal basis.
    pub fn new(
        a_l: &DMatrix<f64>,
        b_l: &DMatrix<f64>,
        scale: &[f64],
        cutoff_hz: f64,
    ) -> Result<Option<Self>, String> {
        let nl = a_l.nrows();
        let a_s = DMatrix::from_fn(nl, nl, |i, j| a_l[(i, j)] * scale[i] / scale[j]);
        let b_s = DMatrix::from_fn(nl, 2, |i, c| b_l[(i, c)] * scale[i]);
        let basis = crate::modal::ModalBasis::decompose(&a_s, &b_s)?;
        let omega_c = 2.0 * std::f64::consts::PI * cutoff_hz;
        let (mut kept, mut dropped) = (Vec::new(), Vec::new());
        // V (column k = V[:, k]) and V⁻¹ (row k) as matrices for the products below.
        let v = DMatrix::from_fn(nl, nl, |i, k| basis.v_row(i)[k]);
        let w = DMatrix::from_fn(nl, nl, |k, i| basis.w_col(i)[k]);
        let wb = &w * &b_s;
        let mut keep = DMatrix::<f64>::zeros(nl, nl);
        let mut stat = DMatrix::<f64>::zeros(nl, 2);
        let mut relax = DMatrix::<f64>::zeros(nl, nl);
        for (start, d, lam) in basis.blocks() {
            let f = block_frequency(d, lam);
            let vb = v.columns(start, d);
            if f <= omega_c {
                kept.push(f / (2.0 * std::f64::consts::PI));
                keep += vb * w.rows(start, d);
            } else {
                dropped.push(f / (2.0 * std::f64::consts::PI));
                let inv = DMatrix::from_row_slice(d, d, lam)
                    .try_inverse()
                    .ok_or("a dropped block is singular")?;
                stat -= vb * (inv * wb.rows(start, d));
                relax -= f * (vb * w.rows(start, d));
            }
        }
        if dropped.is_empty() {
            return Ok(None);
        }
        kept.sort_by(f64::total_cmp);
        dropped.sort_by(f64::total_cmp);
        // Back to physical coordinates: P = S⁻¹ P_s S, D = S⁻¹ D_s.
        for i in 0..nl {
            for j in 0..nl {
                keep[(i, j)] *= scale[j] / scale[i];
                relax[(i, j)] *= scale[j] / scale[i];
            }
            for c in 0..2 {
                stat[(i, c)] /= scale[i];
            }
        }
        Ok(Some(LineReduction {
            keep,
            static_part: stat,
            relax,
            kept,
            dropped,
        }))
    }

    /// The projector P onto the kept modes (physical line coordinates).
    pub fn projector(&self) -> &DMatrix<f64> {
        &self.keep
    }

    /// The dropped modes' static line state per unit [v_a, v_p], D.
    pub fn static_part(&self) -> &DMatrix<f64> {
        &self.static_part
    }

    /// Reduce the line at `ls` (nl states) of the full (A, B) of one axis, driven by the
    /// piston velocities at `va` (its node 0) and `vp` (its last node): its rows P·, its
    /// columns ·P, its block the dropped coordinates' rates R, and the rows that read it (the
    /// pistons') the dropped modes' static part.
    pub fn apply(
        &self,
        a: &mut DMatrix<f64>,
        b: &mut DMatrix<f64>,
        ls: usize,
        va: usize,
        vp: usize,
    ) {
        let nl = self.keep.nrows();
        let n = a.nrows();
        let reads = a.columns(ls, nl).clone_owned();
        let rows = &self.keep * a.rows(ls, nl);
        a.rows_mut(ls, nl).copy_from(&rows);
        let cols = a.columns(ls, nl) * &self.keep;
        a.columns_mut(ls, nl).copy_from(&cols);
        let mut block = a.view_mut((ls, ls), (nl, nl));
        block += &self.relax;
        let brows = &self.keep * b.rows(ls, nl);
        b.rows_mut(ls, nl).copy_from(&brows);
        let by_velocity = &reads * &self.static_part;
        for i in (0..n).filter(|i| !(ls..ls + nl).contains(i)) {
            a[(i, va)] += by_velocity[(i, 0)];
            a[(i, vp)] += by_velocity[(i, 1)];
        }
    }
}
