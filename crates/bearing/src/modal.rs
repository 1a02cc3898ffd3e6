//! The real block-diagonal (modal) form of a linear system and its exact zero-order hold.
//!
//! For ẋ = A x + B u with A = V Λ V⁻¹ and Λ block-diagonal, the modal coordinates z = V⁻¹ x
//! obey ż = Λ z + (V⁻¹B) u, and the ZOH over a step t is exact per block Λ_b:
//! z_b(t) = e^{Λ_b t} z_b + ∫₀ᵗ e^{Λ_b τ}dτ (V⁻¹B)_b u, from the exponential of the small
//! augmented block [[Λ_b, (V⁻¹B)_b], [0, 0]] t (Van Loan, as in [`crate::zoh`]). A block is
//! the real invariant subspace of one cluster of eigenvalues: 2×2 for a complex pair, 1×1 for
//! a real eigenvalue, larger where eigenvalues nearly coincide (the two lines' modes that the
//! bearing hardly couples, the lines' volume invariants at λ = 0), which keeps V well
//! conditioned where single eigenvectors would be nearly parallel. A step then costs Σ d_b²
//! (≈ 2n) plus n per non-zero input instead of the dense [Φ Γ]'s n (n + m); V does not depend
//! on t, so a new step size costs small exponentials only.
//!
//! The real Schur form A = Q T Qᵀ ([`crate::real_schur`]) gives the eigenvalues (T's diagonal
//! blocks), which are clustered; a block diagonalisation of T by small Sylvester equations
//! between blocks of different clusters (Bavely–Stewart) gives each cluster's invariant
//! subspace as columns of Q Y, orthonormalised per cluster: real arithmetic throughout, one
//! O(n³) Schur form and O(n³) products, no iteration beyond the Schur form's. A decomposition is
//! accepted only if cond₁(V) ≤ [`COND_MAX`] and V⁻¹AV is block-diagonal to round-off
//! (off-block part ≤ `RESIDUAL_MAX` of ‖A‖); otherwise (a defective or nearly defective
//! eigenvalue) the caller keeps the dense update.

use crate::real_schur::{DiagBlock, RealSchur};
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Largest accepted condition number ‖V‖₁‖V⁻¹‖₁ of the modal basis: the round-off of a modal
/// update relative to the dense one is ~cond(V) × 1e-16 of the state per step, so 1e4 keeps
/// it at 1e-12 per step (the default parameters' bases: see the engine's tests).
pub const COND_MAX: f64 = 1.0e4;
/// Accepted off-block part of V⁻¹AV relative to ‖A‖ (Frobenius), over cond(V): a few
/// thousand ulps, what a backward-stable decomposition of an n ≈ 50 matrix reaches.
const RESIDUAL_MAX: f64 = 1.0e-12;
/// Eigenvalues closer than this relative to their size share a block: the Sylvester equation
/// that separates two clusters divides by their distance, so V's condition grows as its
/// inverse; 1e-3 splits what is well apart and leaves the rest to one block (the acceptance
/// checks catch what is left ill-conditioned).
const CLUSTER_GAP: f64 = 1.0e-3;
/// Eigenvalues within this of 0 relative to ‖A‖ are one cluster (conserved quantities).
const ZERO_GAP: f64 = 1.0e-9;

/// A diagonal block of Λ: coordinates start..start + dim.
#[derive(Clone, Debug, PartialEq)]
struct Block {
    start: usize,
    dim: usize,
    /// Λ_b, row-major dim × dim.
    lam: Vec<f64>,
}

/// The modal basis of one (A, B): V, V⁻¹, the blocks of Λ and V⁻¹ B.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalBasis {
    /// State dimension.
    pub n: usize,
    /// Input dimension.
    pub m: usize,
    /// The diagonal blocks, in coordinate order.
    blocks: Vec<Block>,
    /// V, row-major: x_i = V[i, :] · z.
    v: Vec<f64>,
    /// V⁻¹, column-major: a change δ of x_i changes z by δ · V⁻¹[:, i].
    w_cols: Vec<f64>,
    /// V, column-major: x = Σ_k z_k V[:, k], a sum of columns whose inner loop vectorises.
    v_cols: Vec<f64>,
    /// V⁻¹ B, row-major (n × m).
    wb: Vec<f64>,
    /// cond₁(V) = ‖V‖₁ ‖V⁻¹‖₁.
    cond: f64,
}

/// The exact ZOH of a [`ModalBasis`] over one step t, laid out for [`ModalStep::apply`]: each
/// block's exponential in a fixed-size form where its dimension is a common one, so that the
/// products unroll without per-element bounds checks or loop counters.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalStep {
    /// State dimension.
    n: usize,
    /// The leading 2×2 blocks (coordinates 0..2 pairs.len()), per pair its exponential
    /// column-major, [e₀₀, e₁₀, e₀₁, e₁₁]: z' = (column 0) z₀ + (column 1) z₁, which
    /// vectorises as two products of pairs.
    pairs: Vec<[f64; 4]>,
    /// The 4×4 blocks (two nearly coincident pairs, e.g. the two lines' modes): their first
    /// coordinate and e^{Λ_b t}, column-major (likewise a sum of four scaled columns).
    quads: Vec<(usize, [f64; 16])>,
    /// The 1×1 blocks (real eigenvalues, decoupled states): coordinate and e^{λt}.
    singles: Vec<(usize, f64)>,
    /// The 3×3 blocks (λ = 0 of the lines' volume invariants with the PID's integrator):
    /// first coordinate and e^{Λ_b t}, row-major.
    triples: Vec<(usize, [f64; 9])>,
    /// (start, dim) of each other block.
    blocks: Vec<(usize, usize)>,
    /// e^{Λ_b t} of each other block, row-major, one after the other.
    e: Vec<f64>,
    /// Γ_z = ∫₀ᵗ e^{Λτ}dτ V⁻¹B, column-major (one contiguous column per input).
    gamma_cols: Vec<f64>,
}

/// X with T₁ X − X T₂ = R, for diagonal blocks T₁ (p × p) and T₂ (q × q) of a real Schur form
/// (p, q ≤ 2; all row-major): the pq × pq Kronecker system by Gaussian elimination with
/// partial pivoting. None where it is singular to working precision (T₁ and T₂ share an
/// eigenvalue, which the clustering rules out).
fn sylvester(t1: &[f64; 4], p: usize, t2: &[f64; 4], q: usize, r: &[f64; 4]) -> Option<[f64; 4]> {
    // Sizes as constants, so each case's loops unroll.
    match (p, q) {
        (1, 1) => sylvester_sized::<1, 1>(t1, t2, r),
        (1, 2) => sylvester_sized::<1, 2>(t1, t2, r),
        (2, 1) => sylvester_sized::<2, 1>(t1, t2, r),
        _ => sylvester_sized::<2, 2>(t1, t2, r),
    }
}

/// [`sylvester`] for p = P, q = Q.
fn sylvester_sized<const P: usize, const Q: usize>(
    t1: &[f64; 4],
    t2: &[f64; 4],
    r: &[f64; 4],
) -> Option<[f64; 4]> {
    let m = P * Q;
    let mut k = [[0.0; 4]; 4];
    let mut x = [0.0; 4];
    for a in 0..P {
        for b in 0..Q {
            let row = a * Q + b;
            for c in 0..P {
                k[row][c * Q + b] += t1[a * P + c];
            }
            for c in 0..Q {
                k[row][a * Q + c] -= t2[c * Q + b];
            }
            x[row] = r[row];
        }
    }
    let mut scale = 0.0f64;
    for row in &k[..m] {
        for v in &row[..m] {
            scale = scale.max(v.abs());
        }
    }
    for col in 0..m {
        let mut piv = col;
        for i in col + 1..m {
            if k[i][col].abs() > k[piv][col].abs() {
                piv = i;
            }
        }
        k.swap(col, piv);
        x.swap(col, piv);
        let d = k[col][col];
        if d.is_nan() || d.abs() <= f64::EPSILON * scale {
            return None;
        }
        for i in col + 1..m {
            let f = k[i][col] / d;
            for j in col + 1..m {
                k[i][j] -= f * k[col][j];
            }
            x[i] -= f * x[col];
        }
    }
    for i in (0..m).rev() {
        let mut s = x[i];
        for j in i + 1..m {
            s -= k[i][j] * x[j];
        }
        x[i] = s / k[i][i];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// Orthonormal columns spanning `cols` (Gram-Schmidt twice, which is as accurate as
/// Householder for a few columns); false where a column is in the span of the others to
/// within 1e-6 of its length (the subspace would have fewer dimensions than its eigenvalues).
fn orthonormalise(cols: &mut [Vec<f64>]) -> bool {
    for j in 0..cols.len() {
        let (done, rest) = cols.split_at_mut(j);
        let c = &mut rest[0];
        let before = dot(c, c).sqrt();
        for _ in 0..2 {
            for qi in done.iter() {
                let f = dot(qi, c);
                for (x, &y) in c.iter_mut().zip(qi) {
                    *x -= f * y;
                }
            }
        }
        let s = dot(c, c).sqrt();
        if !(s.is_finite() && s > 1e-6 * before) {
            return false;
        }
        for x in c.iter_mut() {
            *x /= s;
        }
    }
    true
}

/// The diagonal block `b` of the row-major r × r `t`, row-major in the leading b.dim².
fn diag_block(t: &[f64], r: usize, b: &DiagBlock) -> [f64; 4] {
    let mut o = [0.0; 4];
    for p in 0..b.dim {
        for q in 0..b.dim {
            o[p * b.dim + q] = t[(b.start + p) * r + b.start + q];
        }
    }
    o
}

/// One cluster's part of the basis over the coupled states: orthonormal columns of V that
/// span its real invariant subspace, and the matching rows of V⁻¹.
struct Subspace {
    cols: Vec<Vec<f64>>,
    rows: Vec<Vec<f64>>,
}

/// The real invariant subspaces of the clusters of A = Q T Qᵀ (`cluster[k]`: the cluster of
/// diagonal block k), as orthonormal columns per cluster, in the order of the clusters' first
/// blocks.
///
/// Block diagonalisation (Bavely & Stewart): T Y = Y M with Y unit upper block triangular and
/// M_IJ = 0 wherever the blocks I and J belong to different clusters, so that A (QY)_c =
/// (QY)_c M_cc for the columns of each cluster c. Column block J, for I = J − 1 down to 0,
/// with R_IJ = Σ_{I<K<J} (Y_IK M_KJ − T_IK Y_KJ) − T_IJ (everything in it already known):
/// T_II Y_IJ − Y_IJ T_JJ − M_IJ = R_IJ, solved by Y_IJ = 0, M_IJ = −R_IJ within a cluster
/// and by M_IJ = 0 and the small Sylvester equation for Y_IJ across clusters, whose
/// eigenvalues are apart. O(r³/6) in all, real arithmetic.
fn cluster_subspaces(schur: &RealSchur, cluster: &[usize]) -> Result<Vec<Subspace>, String> {
    let (r, t, diag) = (schur.n, &schur.t, &schur.blocks);
    // Y column-major (yc[col r + k] = Y_k,col): the sums over k below read it contiguously.
    let mut yc = vec![0.0; r * r];
    for i in 0..r {
        yc[i * r + i] = 1.0;
    }
    // M_KJ of the current column block J (rows K of J's cluster), two columns per row.
    let mut m_col = vec![0.0; 2 * r];
    for (jb, bj) in diag.iter().enumerate() {
        let (cj, dj) = (bj.start, bj.dim);
        let tjj = diag_block(t, r, bj);
        for ib in (0..jb).rev() {
            let bi = &diag[ib];
            let (ri, di) = (bi.start, bi.dim);
            let mut rhs = [0.0; 4];
            for p in 0..di {
                let row = ri + p;
                let t_row = &t[row * r + ri + di..row * r + cj];
                for q in 0..dj {
                    let col = cj + q;
                    rhs[p * dj + q] =
                        -t[row * r + col] - dot4(t_row, &yc[col * r + ri + di..col * r + cj]);
                }
            }
            for bk in diag[ib + 1..jb]
                .iter()
                .zip(&cluster[ib + 1..jb])
                .filter(|&(_, &c)| c == cluster[jb])
                .map(|(b, _)| b)
            {
                for p in 0..di {
                    for q in 0..dj {
                        for k in bk.start..bk.start + bk.dim {
                            rhs[p * dj + q] += yc[k * r + ri + p] * m_col[2 * k + q];
                        }
                    }
                }
            }
            if cluster[ib] == cluster[jb] {
                for p in 0..di {
                    for q in 0..dj {
                        m_col[2 * (ri + p) + q] = -rhs[p * dj + q];
                    }
                }
            } else {
                let x = sylvester(&diag_block(t, r, bi), di, &tjj, dj, &rhs).ok_or_else(|| {
                    format!(
                        "the eigenvalues {} and {} do not separate",
                        bi.eigenvalue, bj.eigenvalue
                    )
                })?;
                for p in 0..di {
                    for q in 0..dj {
                        yc[(cj + q) * r + ri + p] = x[p * dj + q];
                    }
                }
            }
        }
    }
    // Y⁻¹ =: X, unit upper triangular, row by row from X Y = I:
    // X_ij = −Σ_{i≤k<j} X_ik Y_kj (O(r³/6)).
    let mut x = vec![0.0; r * r];
    for i in 0..r {
        let xi = &mut x[i * r..(i + 1) * r];
        xi[i] = 1.0;
        for j in i + 1..r {
            xi[j] = -dot4(&xi[i..j], &yc[j * r + i..j * r + j]);
        }
    }
    // Q Y, and (QY)⁻¹ = Y⁻¹ Qᵀ = X Qᵀ: two products of r × r matrices. `qt` row-major is Q
    // column-major; `x` row-major is Xᵀ column-major.
    let q = DMatrix::from_column_slice(r, r, &schur.qt);
    let u_all = &q * DMatrix::from_column_slice(r, r, &yc);
    // Zᵀ = Q Xᵀ, column-major: column l is row l of Z, contiguous.
    let z_t = &q * DMatrix::from_column_slice(r, r, &x);
    // Per cluster c (Schur-order columns S_c): U_c = (Q Y)[:, S_c], orthonormalised to V_c.
    let mut groups: Vec<(usize, Vec<usize>)> = Vec::new();
    for (bj, &c) in diag.iter().zip(cluster) {
        let g = match groups.iter().position(|(gc, _)| *gc == c) {
            Some(g) => g,
            None => {
                groups.push((c, Vec::new()));
                groups.len() - 1
            }
        };
        groups[g].1.extend(bj.start..bj.start + bj.dim);
    }
    // V_c = U_c R_c⁻¹ with R_c = V_cᵀ U_c (U_c lies in the span of the orthonormal V_c), so
    // the rows of V⁻¹ = R Pᵀ Y⁻¹ Qᵀ for cluster c are R_c Z[S_c, :].
    groups
        .into_iter()
        .map(|(_, idx)| {
            let u: Vec<Vec<f64>> = idx
                .iter()
                .map(|&l| u_all.column(l).as_slice().to_vec())
                .collect();
            let mut cols = u.clone();
            if !orthonormalise(&mut cols) {
                return Err(format!(
                    "a degenerate invariant subspace of {} columns",
                    cols.len()
                ));
            }
            let rows = cols
                .iter()
                .map(|vj| {
                    let mut row = vec![0.0; r];
                    for (ul, &l) in u.iter().zip(&idx) {
                        let f = dot(vj, ul);
                        for (a, &b) in row.iter_mut().zip(z_t.column(l).as_slice()) {
                            *a += f * b;
                        }
                    }
                    row
                })
                .collect();
            Ok(Subspace { cols, rows })
        })
        .collect()
}

/// a · b with four partial sums (which vectorise), for the decomposition's long products.
fn dot4(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ac, bc) = (a.chunks_exact(4), b.chunks_exact(4));
    let tail: f64 = ac
        .remainder()
        .iter()
        .zip(bc.remainder())
        .map(|(x, y)| x * y)
        .sum();
    for (x, y) in ac.zip(bc) {
        for l in 0..4 {
            acc[l] += x[l] * y[l];
        }
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3]) + tail
}

impl ModalBasis {
    /// The modal basis of (A, B), or None where A has no well-conditioned real block form
    /// (defective or nearly defective eigenvalues: see the module doc).
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<Self> {
        Self::decompose(a, b).ok()
    }

    /// [`ModalBasis::new`], or why (A, B) has no accepted basis.
    pub fn decompose(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Result<Self, String> {
        let n = a.nrows();
        let m = b.ncols();
        // States that nothing drives and that drive nothing (e.g. the PID's states with the
        // controller off) are their own 1×1 blocks, exactly.
        let decoupled: Vec<bool> = (0..n)
            .map(|i| (0..n).all(|j| j == i || (a[(i, j)] == 0.0 && a[(j, i)] == 0.0)))
            .collect();
        let rest: Vec<usize> = (0..n).filter(|&i| !decoupled[i]).collect();
        let r = rest.len();
        // V and V⁻¹ (both from the one decomposition, see `cluster_subspaces`).
        let mut vm = DMatrix::<f64>::zeros(n, n);
        let mut wm = DMatrix::<f64>::zeros(n, n);
        let mut dims = Vec::new();
        let mut col = 0;
        if r > 0 {
            let a_rows: Vec<f64> = rest
                .iter()
                .flat_map(|&i| rest.iter().map(move |&j| a[(i, j)]))
                .collect();
            let anorm = a_rows.iter().map(|x| x * x).sum::<f64>().sqrt();
            let schur = RealSchur::new(&a_rows, r).ok_or("the Schur iteration did not converge")?;
            let diag = &schur.blocks;
            // Clusters of diagonal blocks: the transitive closure of "an eigenvalue of one
            // closer than CLUSTER_GAP to one of the other" (union-find). A 2×2 block holds a
            // pair and its mirror image, so each is compared with the other's λ and λ̄.
            // In squares (no square roots in the n² comparisons).
            let close = |x: Complex64, y: Complex64| {
                let size2 = x.norm_sqr().max(y.norm_sqr());
                (x - y).norm_sqr() <= CLUSTER_GAP * CLUSTER_GAP * size2
                    || size2 <= ZERO_GAP * ZERO_GAP * anorm * anorm
            };
            let mut parent: Vec<usize> = (0..diag.len()).collect();
            fn root(p: &mut [usize], mut i: usize) -> usize {
                while p[i] != i {
                    p[i] = p[p[i]];
                    i = p[i];
                }
                i
            }
            for i in 0..diag.len() {
                for j in 0..i {
                    let (x, y) = (diag[i].eigenvalue, diag[j].eigenvalue);
                    if close(x, y) || close(x, y.conj()) {
                        let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
                        parent[ri] = rj;
                    }
                }
            }
            let cluster: Vec<usize> = (0..diag.len()).map(|i| root(&mut parent, i)).collect();
            let mut groups = cluster_subspaces(&schur, &cluster)?;
            // The 2×2 blocks first, then the larger ones, then the 1×1: the step's kernel
            // takes the pairs in one vectorised pass.
            groups.sort_by_key(|g| match g.cols.len() {
                2 => 0,
                1 => 2,
                _ => 1,
            });
            for g in &groups {
                for (j, (vj, wj)) in g.cols.iter().zip(&g.rows).enumerate() {
                    for ((&ri, &v), &w) in rest.iter().zip(vj).zip(wj) {
                        vm[(ri, col + j)] = v;
                        wm[(col + j, ri)] = w;
                    }
                }
                dims.push(g.cols.len());
                col += g.cols.len();
            }
            if col != r {
                return Err(format!("{col} modal coordinates for {r} states"));
            }
        }
        for i in (0..n).filter(|&i| decoupled[i]) {
            vm[(i, col)] = 1.0;
            wm[(col, i)] = 1.0;
            dims.push(1);
            col += 1;
        }
        let norm1 = |x: &DMatrix<f64>| {
            (0..x.ncols())
                .map(|j| x.column(j).iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        let cond = norm1(&vm) * norm1(&wm);
        if !(cond.is_finite() && cond <= COND_MAX) {
            return Err(format!("cond(V) = {cond:e}"));
        }
        // Λ = V⁻¹ (A V), A V through A's non-zeros (A is sparse: the lines are chains).
        let mut av = DMatrix::<f64>::zeros(n, n);
        for j in 0..n {
            for i in 0..n {
                let aij = a[(i, j)];
                if aij != 0.0 {
                    for k in 0..n {
                        av[(i, k)] += aij * vm[(j, k)];
                    }
                }
            }
        }
        let lam = &wm * av;
        let mut off = lam.clone();
        let mut blocks = Vec::with_capacity(dims.len());
        let mut s = 0;
        for &d in &dims {
            let mut bl = Vec::with_capacity(d * d);
            for i in s..s + d {
                for j in s..s + d {
                    bl.push(lam[(i, j)]);
                    off[(i, j)] = 0.0;
                }
            }
            blocks.push(Block {
                start: s,
                dim: d,
                lam: bl,
            });
            s += d;
        }
        let off_rel = off.norm() / (cond * a.norm().max(f64::MIN_POSITIVE));
        // Also refuses a NaN.
        if off_rel.is_nan() || off_rel > RESIDUAL_MAX {
            return Err(format!("off-block part {off_rel:e} of cond(V) ‖A‖"));
        }
        let wbm = &wm * b;
        Ok(ModalBasis {
            n,
            m,
            blocks,
            v: vm.transpose().as_slice().to_vec(),
            w_cols: wm.as_slice().to_vec(),
            v_cols: vm.as_slice().to_vec(),
            wb: wbm.transpose().as_slice().to_vec(),
            cond,
        })
    }

    /// cond₁(V) of the basis.
    pub fn cond(&self) -> f64 {
        self.cond
    }

    /// Dimensions of the diagonal blocks.
    pub fn block_dims(&self) -> Vec<usize> {
        self.blocks.iter().map(|b| b.dim).collect()
    }

    /// The diagonal blocks in coordinate order: (first coordinate, dimension, Λ_b row-major).
    pub fn blocks(&self) -> impl Iterator<Item = (usize, usize, &[f64])> {
        self.blocks
            .iter()
            .map(|b| (b.start, b.dim, b.lam.as_slice()))
    }

    /// g = V⁻¹B u, the input's image in the modal coordinates (ż = Λ z + g).
    pub fn input_image(&self, u: &[f64], g: &mut [f64]) {
        for (gi, row) in g[..self.n].iter_mut().zip(self.wb.chunks_exact(self.m)) {
            *gi = row.iter().zip(u).map(|(w, u)| w * u).sum();
        }
    }

    /// Row i of V: x_i = row · z.
    #[inline]
    pub fn v_row(&self, i: usize) -> &[f64] {
        &self.v[i * self.n..(i + 1) * self.n]
    }

    /// Column i of V⁻¹: the change of z per unit change of x_i.
    #[inline]
    pub fn w_col(&self, i: usize) -> &[f64] {
        &self.w_cols[i * self.n..(i + 1) * self.n]
    }

    /// The row cᵀV that reads cᵀx from z.
    pub fn row_of(&self, c: &[f64]) -> Vec<f64> {
        let n = self.n;
        let mut r = vec![0.0; n];
        for (i, &ci) in c.iter().enumerate() {
            if ci != 0.0 {
                for (rk, &vk) in r.iter_mut().zip(self.v_row(i)) {
                    *rk += ci * vk;
                }
            }
        }
        r
    }

    /// x = V z.
    pub fn to_state(&self, z: &[f64], x: &mut [f64]) {
        axpy_columns(&self.v_cols, z, &mut x[..self.n]);
    }

    /// z = V⁻¹ x.
    pub fn to_modal(&self, x: &[f64], z: &mut [f64]) {
        axpy_columns(&self.w_cols, x, &mut z[..self.n]);
    }

    /// The exact ZOH over the step `t`.
    pub fn step(&self, t: f64) -> ModalStep {
        let (n, m) = (self.n, self.m);
        let (mut pairs, mut quads, mut e, mut others) =
            (Vec::new(), Vec::new(), Vec::new(), Vec::new());
        let (mut singles, mut triples) = (Vec::new(), Vec::new());
        let mut gamma_cols = vec![0.0; n * m];
        for bl in &self.blocks {
            let d = bl.dim;
            let mut aug = DMatrix::<f64>::zeros(d + m, d + m);
            for i in 0..d {
                for j in 0..d {
                    aug[(i, j)] = bl.lam[i * d + j] * t;
                }
                for j in 0..m {
                    aug[(i, d + j)] = self.wb[(bl.start + i) * m + j] * t;
                }
            }
            let ex = aug.exp();
            if d == 2 && bl.start == 2 * pairs.len() {
                pairs.push([ex[(0, 0)], ex[(1, 0)], ex[(0, 1)], ex[(1, 1)]]);
            } else if d == 4 {
                quads.push((bl.start, std::array::from_fn(|k| ex[(k % 4, k / 4)])));
            } else if d == 1 {
                singles.push((bl.start, ex[(0, 0)]));
            } else if d == 3 {
                triples.push((bl.start, std::array::from_fn(|k| ex[(k / 3, k % 3)])));
            } else {
                others.push((bl.start, d));
                for i in 0..d {
                    for j in 0..d {
                        e.push(ex[(i, j)]);
                    }
                }
            }
            for i in 0..d {
                for j in 0..m {
                    gamma_cols[j * n + bl.start + i] = ex[(i, d + j)];
                }
            }
        }
        ModalStep {
            n,
            pairs,
            quads,
            singles,
            triples,
            blocks: others,
            e,
            gamma_cols,
        }
    }
}

/// out = Σ_k a_k · cols[k] (column-major, one column per entry of `a`).
fn axpy_columns(cols: &[f64], a: &[f64], out: &mut [f64]) {
    out.fill(0.0);
    for (col, &ak) in cols.chunks_exact(out.len()).zip(a) {
        for (o, &c) in out.iter_mut().zip(col) {
            *o += c * ak;
        }
    }
}

/// a · b.
#[inline]
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(p, q)| p * q).sum()
}

/// One leading 2×2 block (column-major `e`): entry i is e_i0 z0 + e_i1 z1 (a sum of two
/// terms is the same in either order), as two products of pairs.
#[inline(always)]
fn pair(e: &[f64; 4], z: &[f64], o: &mut [f64]) {
    let (z0, z1) = (z[0], z[1]);
    let (a, b) = ([e[0] * z0, e[1] * z0], [e[2] * z1, e[3] * z1]);
    o[0] = a[0] + b[0];
    o[1] = a[1] + b[1];
}

/// One 4×4 block (column-major `e`): entry i is ((e_i0 z0 + e_i1 z1) + e_i2 z2) + e_i3 z3,
/// summed column by column.
#[inline(always)]
fn quad(e: &[f64; 16], z: &[f64], o: &mut [f64]) {
    let zb = &z[..4];
    let mut acc = [0.0f64; 4];
    for i in 0..4 {
        acc[i] = e[i] * zb[0];
    }
    for (j, &zj) in zb.iter().enumerate().skip(1) {
        let col = &e[4 * j..4 * j + 4];
        for i in 0..4 {
            acc[i] += col[i] * zj;
        }
    }
    o[..4].copy_from_slice(&acc);
}

impl ModalStep {
    /// out = e^{Λt} z + Γ_z u (no allocation). Each entry is summed in the order of the
    /// block's row (left to right), then the inputs' columns in input order, whatever the
    /// block's layout: the result does not depend on how the blocks are stored.
    #[inline]
    pub fn apply(&self, z: &[f64], u: &[f64], out: &mut [f64]) {
        let n = self.n;
        let (out, z) = (&mut out[..n], &z[..n]);
        let p = 2 * self.pairs.len();
        for ((o, zz), e) in out[..p]
            .chunks_exact_mut(2)
            .zip(z[..p].chunks_exact(2))
            .zip(&self.pairs)
        {
            pair(e, zz, o);
        }
        for (s, e) in &self.quads {
            quad(e, &z[*s..], &mut out[*s..]);
        }
        self.other_blocks(z, out);
        self.add_inputs(u, out);
    }

    /// [`ModalStep::apply`] of two states at once (the bearing's two axes in one mode): one
    /// pass over the exponentials for both, each result the one `apply` gives.
    pub fn apply2(&self, z: [&[f64]; 2], u: [&[f64]; 2], out: [&mut [f64]; 2]) {
        let n = self.n;
        let [o0, o1] = out;
        let (o0, o1, z0, z1) = (&mut o0[..n], &mut o1[..n], &z[0][..n], &z[1][..n]);
        let p = 2 * self.pairs.len();
        for ((((a, b), za), zb), e) in o0[..p]
            .chunks_exact_mut(2)
            .zip(o1[..p].chunks_exact_mut(2))
            .zip(z0[..p].chunks_exact(2))
            .zip(z1[..p].chunks_exact(2))
            .zip(&self.pairs)
        {
            pair(e, za, a);
            pair(e, zb, b);
        }
        for (s, e) in &self.quads {
            quad(e, &z0[*s..], &mut o0[*s..]);
            quad(e, &z1[*s..], &mut o1[*s..]);
        }
        self.other_blocks(z0, o0);
        self.other_blocks(z1, o1);
        self.add_inputs(u[0], o0);
        self.add_inputs(u[1], o1);
    }

    /// A row r read after the step: r · z' = (rᵀ e^{Λt}) · z + (rᵀ Γ_z) · u; returns the two
    /// rows (n and m entries). O(n): each block's rows once.
    pub fn row_through(&self, r: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let n = self.n;
        let r = &r[..n];
        let mut out = vec![0.0; n];
        for (q, e) in self.pairs.iter().enumerate() {
            let (r0, r1) = (r[2 * q], r[2 * q + 1]);
            // Column-major: column j is e[2j..2j + 2].
            out[2 * q] = r0 * e[0] + r1 * e[1];
            out[2 * q + 1] = r0 * e[2] + r1 * e[3];
        }
        for (s, e) in &self.quads {
            for j in 0..4 {
                out[s + j] = dot(&r[*s..*s + 4], &e[4 * j..4 * j + 4]);
            }
        }
        for &(s, e) in &self.singles {
            out[s] = r[s] * e;
        }
        for (s, e) in &self.triples {
            for j in 0..3 {
                out[s + j] = (0..3).map(|i| r[s + i] * e[3 * i + j]).sum();
            }
        }
        let mut k = 0;
        for &(s, d) in &self.blocks {
            // Row-major: entry (i, j) is e[k + i d + j].
            for j in 0..d {
                out[s + j] = (0..d).map(|i| r[s + i] * self.e[k + i * d + j]).sum();
            }
            k += d * d;
        }
        let gamma = self.gamma_cols.chunks_exact(n).map(|c| dot(r, c)).collect();
        (out, gamma)
    }

    /// The blocks other than the leading pairs and the 4×4 ones: out = e^{Λ_b t} z there.
    #[inline]
    fn other_blocks(&self, z: &[f64], out: &mut [f64]) {
        for &(s, e) in &self.singles {
            out[s] = e * z[s];
        }
        for (s, e) in &self.triples {
            let (o, zb) = (&mut out[*s..*s + 3], &z[*s..*s + 3]);
            for i in 0..3 {
                o[i] = e[3 * i] * zb[0] + e[3 * i + 1] * zb[1] + e[3 * i + 2] * zb[2];
            }
        }
        let mut k = 0;
        for &(s, d) in &self.blocks {
            match d {
                1 => out[s] = self.e[k] * z[s],
                2 => {
                    let e = &self.e[k..k + 4];
                    let (z0, z1) = (z[s], z[s + 1]);
                    out[s] = e[0] * z0 + e[1] * z1;
                    out[s + 1] = e[2] * z0 + e[3] * z1;
                }
                3 => {
                    let (e, zb) = (&self.e[k..k + 9], &z[s..s + 3]);
                    for i in 0..3 {
                        out[s + i] = e[3 * i] * zb[0] + e[3 * i + 1] * zb[1] + e[3 * i + 2] * zb[2];
                    }
                }
                _ => {
                    for i in 0..d {
                        out[s + i] = dot(&self.e[k + i * d..k + (i + 1) * d], &z[s..s + d]);
                    }
                }
            }
            k += d * d;
        }
    }

    /// out += Γ_z u: the non-zero inputs two at a time, one pass over `out` per pair of
    /// columns, each entry still adding the first column's term and then the second's.
    #[inline]
    fn add_inputs(&self, u: &[f64], out: &mut [f64]) {
        let n = self.n;
        let mut cols = self
            .gamma_cols
            .chunks_exact(n)
            .zip(u)
            .filter(|(_, &a)| a != 0.0);
        while let Some((c0, &a0)) = cols.next() {
            match cols.next() {
                Some((c1, &a1)) => {
                    for ((o, &g0), &g1) in out.iter_mut().zip(c0).zip(c1) {
                        *o = (*o + g0 * a0) + g1 * a1;
                    }
                }
                None => {
                    for (o, &g0) in out.iter_mut().zip(c0) {
                        *o += g0 * a0;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::zoh::Discrete;

    /// A damped, non-symmetric n × n test matrix with complex pairs and real eigenvalues; with
    /// `decoupled`, its last state is decoupled from the others (eigenvalue −3).
    fn test_system(n: usize, decoupled: bool) -> DMatrix<f64> {
        let mut a = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j) as f64).sin() * 100.0);
        if decoupled {
            for j in 0..n {
                a[(n - 1, j)] = 0.0;
                a[(j, n - 1)] = 0.0;
            }
            a[(n - 1, n - 1)] = -3.0;
        }
        a
    }

    /// On the decoupled test system: V ZOH of the modal form equals the dense matrix
    /// exponential's.
    #[test]
    fn modal_step_matches_the_matrix_exponential() {
        let n = 7;
        let a = test_system(n, true);
        let b = DMatrix::from_fn(n, 2, |i, j| (i + j) as f64 + 1.0);
        let basis = ModalBasis::new(&a, &b).expect("well-conditioned test system");
        let x: Vec<f64> = (0..n).map(|i| i as f64 - 3.0).collect();
        let u = [0.5, -1.0];
        for t in [1e-15, 1e-9, 1e-4, 1e-3] {
            let d = Discrete::new(&a, &b, t);
            let mut dense = vec![0.0; n];
            d.apply(&x, &u, &mut dense);
            let st = basis.step(t);
            let (mut z, mut z1, mut x1) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
            basis.to_modal(&x, &mut z);
            st.apply(&z, &u, &mut z1);
            basis.to_state(&z1, &mut x1);
            let scale = dense.iter().map(|v| v.abs()).fold(0.0, f64::max);
            // Both are exact to round-off times the conditioning: cond(V) × 1e-16 for the
            // modal one, ‖A t‖ × 1e-16 for the exponential; 1e-11 of the state bounds both.
            for i in 0..n {
                assert!(
                    (x1[i] - dense[i]).abs() <= 1e-11 * scale,
                    "t={t} i={i}: {} vs {}",
                    x1[i],
                    dense[i]
                );
            }
        }
    }

    /// V⁻¹ comes from the decomposition (Y⁻¹Qᵀ), not from inverting V: V⁻¹ V = I to round-off
    /// on the test systems, with and without decoupled states, and on the bearing's default
    /// mode with the PID (clusters of 1, 2, 3 and 4 dimensions).
    #[test]
    fn the_basis_inverse_inverts_it() {
        let n = 7;
        let (a, coupled) = (test_system(n, true), test_system(n, false));
        let p = crate::BearingParams {
            control_on: true,
            ..crate::BearingParams::default()
        };
        let (bearing, bb) =
            crate::model::AxisModel::new(&p).continuous(crate::model::Regime::default());
        for (a, b) in [
            (a, DMatrix::from_element(n, 1, 1.0)),
            (coupled, DMatrix::from_element(n, 1, 1.0)),
            (bearing, bb),
        ] {
            let basis = ModalBasis::new(&a, &b).expect("an accepted basis");
            assert!(basis.block_dims().len() > 1);
            let n = basis.n;
            let (mut x, mut z) = (vec![0.0; n], vec![0.0; n]);
            for k in 0..n {
                let mut e = vec![0.0; n];
                e[k] = 1.0;
                basis.to_state(&e, &mut x);
                basis.to_modal(&x, &mut z);
                for i in 0..n {
                    // Exact to cond(V) n ε ≈ 1e-14 × cond(V) (cond(V) ≤ 1e3 here).
                    assert!(
                        (z[i] - e[i]).abs() <= 1e-13 * basis.cond(),
                        "n={n}: (V⁻¹V)[{i},{k}] = {}",
                        z[i]
                    );
                }
            }
        }
    }

    /// A row read through the step is the row of the stepped state: r · apply(z, u) =
    /// row_through(r) · (z, u), on the decoupled test system.
    #[test]
    fn a_row_through_the_step_reads_the_stepped_state() {
        let n = 7;
        let a = test_system(n, true);
        let b = DMatrix::from_fn(n, 2, |i, j| (i + j) as f64 + 1.0);
        let basis = ModalBasis::new(&a, &b).expect("well-conditioned test system");
        let st = basis.step(1e-3);
        let z: Vec<f64> = (0..n).map(|i| 0.3 * i as f64 - 1.0).collect();
        let r: Vec<f64> = (0..n).map(|i| (i as f64 * 1.7).cos()).collect();
        let u = [0.5, -1.0];
        let mut z1 = vec![0.0; n];
        st.apply(&z, &u, &mut z1);
        let (rz, ru) = st.row_through(&r);
        let (stepped, through) = (dot(&r, &z1), dot(&rz, &z) + dot(&ru, &u));
        // The same products summed in another order: round-off of terms of order 1-10.
        assert!(
            (stepped - through).abs() <= 1e-12 * (1.0 + stepped.abs()),
            "{stepped} {through}"
        );
    }

    /// Two identical decoupled oscillators (a repeated pair with independent eigenvectors,
    /// where single eigenvectors from inverse iteration would be parallel) share one 4×4
    /// block, and its update is exact.
    #[test]
    fn a_repeated_pair_is_one_block_and_exact() {
        let mut a = DMatrix::<f64>::zeros(4, 4);
        for k in 0..2 {
            a[(2 * k, 2 * k + 1)] = 1.0;
            a[(2 * k + 1, 2 * k)] = -4.0;
            a[(2 * k + 1, 2 * k + 1)] = -0.1;
        }
        let b = DMatrix::from_element(4, 1, 1.0);
        let basis = ModalBasis::new(&a, &b).expect("the pair's invariant subspace");
        assert_eq!(basis.block_dims(), vec![4]);
        {
            let d = Discrete::new(&a, &b, 0.1);
            let x = [1.0, -2.0, 0.5, 3.0];
            let (mut z, mut z1, mut x1, mut dense) = ([0.0; 4], [0.0; 4], [0.0; 4], [0.0; 4]);
            basis.to_modal(&x, &mut z);
            basis.step(0.1).apply(&z, &[1.0], &mut z1);
            basis.to_state(&z1, &mut x1);
            d.apply(&x, &[1.0], &mut dense);
            // States of order 1, an orthonormal block basis: both updates are exact to a few
            // ulps; 1e-10 leaves room for the exponentials' own round-off (‖A t‖ ≈ 0.2).
            for i in 0..4 {
                assert!((x1[i] - dense[i]).abs() < 1e-10, "{i}");
            }
            // A row read through the 4×4 block's step reads the stepped state (the same
            // products in another order: a few ulps of terms of order 1).
            let r = [0.3, -1.1, 0.7, 2.0];
            let (rz, ru) = basis.step(0.1).row_through(&r);
            let through = dot(&rz, &z) + dot(&ru, &[1.0]);
            assert!((dot(&r, &z1) - through).abs() < 1e-13, "{through}");
        }
    }
}
