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
//! The eigenvalues are those of the real Schur form (nalgebra's Francis QR); each cluster's
//! subspace comes from block inverse iteration at the cluster's centre, on the Hessenberg form
//! of A (O(n²) per shift), and an SVD of its real and imaginary parts. A decomposition is
//! accepted only if cond₁(V) ≤ [`COND_MAX`] and V⁻¹AV is block-diagonal to round-off
//! (off-block part ≤ [`RESIDUAL_MAX`] of ‖A‖); otherwise (a defective or nearly defective
//! eigenvalue) the caller keeps the dense update.

use nalgebra::DMatrix;
use num_complex::Complex64;

/// Largest accepted condition number ‖V‖₁‖V⁻¹‖₁ of the modal basis: the round-off of a modal
/// update relative to the dense one is ~cond(V) × 1e-16 of the state per step, so 1e4 keeps
/// it at 1e-12 per step (the default parameters' bases: see the engine's tests).
pub const COND_MAX: f64 = 1.0e4;
/// Accepted off-block part of V⁻¹AV relative to ‖A‖ (Frobenius), over cond(V): a few
/// thousand ulps, what a backward-stable decomposition of an n ≈ 50 matrix reaches.
const RESIDUAL_MAX: f64 = 1.0e-12;
/// Eigenvalues closer than this relative to their size share a block: inverse iteration
/// separates two eigenvectors by the ratio of the eigenvalues' distance to the shift, and a
/// 1e-3 gap with [`SWEEPS`] sweeps leaves less than 1e-15 of one in the other.
const CLUSTER_GAP: f64 = 1.0e-3;
/// Eigenvalues within this of 0 relative to ‖A‖ are one cluster (conserved quantities).
const ZERO_GAP: f64 = 1.0e-9;
/// Block inverse-iteration sweeps per cluster.
const SWEEPS: usize = 12;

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

/// Deterministic start vectors of inverse iteration: no invariant subspace is orthogonal to
/// them in practice, and a rebuilt basis is bit-identical.
fn start_vectors(n: usize, k: usize) -> DMatrix<Complex64> {
    DMatrix::from_fn(n, k, |i, j| {
        let t = (i + 1) as f64 * (j as f64 + 1.7);
        Complex64::new(1.0 + 0.5 * (1.3 * t).sin(), 0.8 * (0.37 * t).cos())
    })
}

/// Orthonormal columns spanning those of `y` (Gram-Schmidt twice, which is as accurate as
/// Householder for a few columns).
fn orthonormal(mut y: DMatrix<Complex64>) -> Option<DMatrix<Complex64>> {
    for j in 0..y.ncols() {
        for _ in 0..2 {
            for i in 0..j {
                let qi = y.column(i).clone_owned();
                let c = qi.dotc(&y.column(j));
                let mut col = y.column_mut(j);
                col -= qi * c;
            }
        }
        let s = y.column(j).norm();
        if !(s.is_finite() && s > 0.0) {
            return None;
        }
        let mut col = y.column_mut(j);
        col /= Complex64::new(s, 0.0);
    }
    Some(y)
}

/// (H − μI) of an upper Hessenberg H (row-major), factorised with partial pivoting between
/// adjacent rows: O(n²) to build and to solve, against the O(n³) of a dense LU per cluster.
struct HessenbergLu {
    n: usize,
    /// U, row-major.
    u: Vec<Complex64>,
    /// The multiplier of each elimination step and whether it swapped rows k and k + 1.
    l: Vec<(Complex64, bool)>,
}

impl HessenbergLu {
    /// None if (H − μI) is singular to working precision (a zero pivot).
    fn new(h: &[f64], n: usize, mu: Complex64) -> Option<Self> {
        let mut u: Vec<Complex64> = h.iter().map(|&x| Complex64::new(x, 0.0)).collect();
        for i in 0..n {
            u[i * n + i] -= mu;
        }
        let mut l = Vec::with_capacity(n.saturating_sub(1));
        for k in 0..n.saturating_sub(1) {
            let swap = u[(k + 1) * n + k].norm() > u[k * n + k].norm();
            if swap {
                for j in k..n {
                    u.swap(k * n + j, (k + 1) * n + j);
                }
            }
            let p = u[k * n + k];
            if p == Complex64::new(0.0, 0.0) {
                return None;
            }
            let m = u[(k + 1) * n + k] / p;
            for j in k + 1..n {
                let t = u[k * n + j];
                u[(k + 1) * n + j] -= m * t;
            }
            u[(k + 1) * n + k] = Complex64::new(0.0, 0.0);
            l.push((m, swap));
        }
        (n == 0 || u[n * n - 1] != Complex64::new(0.0, 0.0)).then_some(HessenbergLu { n, u, l })
    }

    /// b ← (H − μI)⁻¹ b.
    fn solve(&self, b: &mut [Complex64]) {
        let n = self.n;
        for (k, &(m, swap)) in self.l.iter().enumerate() {
            if swap {
                b.swap(k, k + 1);
            }
            let t = b[k];
            b[k + 1] -= m * t;
        }
        for i in (0..n).rev() {
            let row = &self.u[i * n..(i + 1) * n];
            let mut acc = b[i];
            for j in i + 1..n {
                acc -= row[j] * b[j];
            }
            b[i] = acc / row[i];
        }
    }
}

/// A real orthonormal basis (n × dim) of the invariant subspace of the upper Hessenberg `h`
/// (row-major n × n) for the eigenvalues `cluster` (each complex pair once, by its member with
/// positive imaginary part).
fn cluster_basis(
    h: &[f64],
    n: usize,
    cluster: &[Complex64],
    others: &[Complex64],
    dim: usize,
) -> Option<DMatrix<f64>> {
    let k = cluster.len();
    let centre = cluster.iter().sum::<Complex64>() / k as f64;
    // Shift off the cluster by the geometric mean of its radius and its distance to the
    // nearest other eigenvalue (at least a few ulps of ‖A‖, so the LU has no zero pivot):
    // each sweep damps the other eigenvalues by √(radius / gap), while (A − μI) stays far
    // from singular to working precision even for a defective eigenvalue, which round-off
    // splits into ±√(ε‖A‖).
    let norm = h.iter().map(|c| c.abs()).fold(0.0, f64::max).max(1.0);
    let radius = cluster
        .iter()
        .map(|l| (l - centre).norm())
        .fold(0.0, f64::max);
    let gap = others
        .iter()
        .map(|l| (l - centre).norm())
        .fold(f64::INFINITY, f64::min);
    let off = (radius * gap).sqrt().min(0.5 * gap).max(norm * 1e-13);
    let mu = centre + Complex64::new(off, off);
    let lu = HessenbergLu::new(h, n, mu)?;
    let mut y = orthonormal(start_vectors(n, k))?;
    let mut col = vec![Complex64::new(0.0, 0.0); n];
    for _ in 0..SWEEPS {
        for j in 0..k {
            for i in 0..n {
                col[i] = y[(i, j)];
            }
            lu.solve(&mut col);
            for i in 0..n {
                y[(i, j)] = col[i];
            }
        }
        y = orthonormal(y)?;
    }
    // The real subspace spanned by the real and imaginary parts, through its largest
    // singular vectors (a real eigenvector's imaginary part is parallel to its real part).
    let mut ri = DMatrix::<f64>::zeros(n, 2 * k);
    for j in 0..k {
        for i in 0..n {
            ri[(i, j)] = y[(i, j)].re;
            ri[(i, k + j)] = y[(i, j)].im;
        }
    }
    let svd = ri.svd(true, false);
    let u = svd.u?;
    let mut idx: Vec<usize> = (0..svd.singular_values.len()).collect();
    idx.sort_by(|&p, &q| svd.singular_values[q].total_cmp(&svd.singular_values[p]));
    let s0 = svd.singular_values[idx[0]];
    // The subspace has exactly `dim` real dimensions: the next singular value is round-off.
    if dim > idx.len() || svd.singular_values[idx[dim - 1]] <= 1e-6 * s0 {
        return None;
    }
    Some(DMatrix::from_fn(n, dim, |i, j| u[(i, idx[j])]))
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
        let mut vm = DMatrix::<f64>::zeros(n, n);
        let mut dims = Vec::new();
        let mut col = 0;
        if r > 0 {
            let ar = DMatrix::from_fn(r, r, |i, j| a[(rest[i], rest[j])]);
            let anorm = ar.norm();
            let schur = nalgebra::Schur::try_new(ar.clone(), f64::EPSILON, 100 * r)
                .ok_or("the Schur iteration did not converge")?;
            let eig: Vec<Complex64> = schur.complex_eigenvalues().iter().copied().collect();
            if eig.iter().any(|l| !(l.re.is_finite() && l.im.is_finite())) {
                return Err("a non-finite eigenvalue".into());
            }
            // Clusters: the transitive closure of "closer than CLUSTER_GAP" (union-find).
            let mut parent: Vec<usize> = (0..eig.len()).collect();
            fn root(p: &mut [usize], mut i: usize) -> usize {
                while p[i] != i {
                    p[i] = p[p[i]];
                    i = p[i];
                }
                i
            }
            for i in 0..eig.len() {
                for j in 0..i {
                    let d = (eig[i] - eig[j]).norm();
                    let size = eig[i].norm().max(eig[j].norm());
                    if d <= CLUSTER_GAP * size || size <= ZERO_GAP * anorm {
                        let (ri, rj) = (root(&mut parent, i), root(&mut parent, j));
                        parent[ri] = rj;
                    }
                }
            }
            // Inverse iteration on the Hessenberg form H = Qᵀ A Q (O(n²) per shift), the
            // subspaces mapped back by Q (orthogonal: they stay orthonormal).
            let (q_h, hm) = ar.clone().hessenberg().unpack();
            let h: Vec<f64> = (0..r * r).map(|k| hm[(k / r, k % r)]).collect();
            let mut qs: Vec<DMatrix<f64>> = Vec::new();
            for c in 0..eig.len() {
                if root(&mut parent, c) != c {
                    continue;
                }
                let members: Vec<Complex64> = (0..eig.len())
                    .filter(|&i| root(&mut parent, i) == c)
                    .map(|i| eig[i])
                    .collect();
                // A cluster off the real axis has its mirror image as another cluster, whose
                // real subspace it shares (taken once, from the upper half-plane); one that
                // reaches the real axis (real eigenvalues, or a pair split off a defective
                // real one) is its own mirror image.
                let (dim, members) = if members.iter().all(|l| l.im < 0.0) {
                    continue;
                } else if members.iter().all(|l| l.im > 0.0) {
                    (2 * members.len(), members)
                } else {
                    (members.len(), members)
                };
                let others: Vec<Complex64> = (0..eig.len())
                    .filter(|&i| root(&mut parent, i) != c)
                    .map(|i| eig[i])
                    .collect();
                qs.push(
                    &q_h * cluster_basis(&h, r, &members, &others, dim).ok_or_else(|| {
                        format!("no invariant subspace for the cluster {members:?}")
                    })?,
                );
            }
            // The 2×2 blocks first, then the larger ones, then the 1×1: the step's kernel
            // takes the pairs in one vectorised pass.
            qs.sort_by_key(|q| match q.ncols() {
                2 => 0,
                1 => 2,
                _ => 1,
            });
            for q in &qs {
                let dim = q.ncols();
                for j in 0..dim {
                    for (i, &ri) in rest.iter().enumerate() {
                        vm[(ri, col + j)] = q[(i, j)];
                    }
                }
                dims.push(dim);
                col += dim;
            }
            if col != r {
                return Err(format!("{col} modal coordinates for {r} states"));
            }
        }
        for i in (0..n).filter(|&i| decoupled[i]) {
            vm[(i, col)] = 1.0;
            dims.push(1);
            col += 1;
        }
        let wm = vm.clone().lu().try_inverse().ok_or("a singular basis")?;
        let norm1 = |x: &DMatrix<f64>| {
            (0..x.ncols())
                .map(|j| x.column(j).iter().map(|v| v.abs()).sum::<f64>())
                .fold(0.0, f64::max)
        };
        let cond = norm1(&vm) * norm1(&wm);
        if !(cond.is_finite() && cond <= COND_MAX) {
            return Err(format!("cond(V) = {cond:e}"));
        }
        let lam = &wm * a * &vm;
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
            v: (0..n * n).map(|k| vm[(k / n, k % n)]).collect(),
            w_cols: wm.as_slice().to_vec(),
            v_cols: vm.as_slice().to_vec(),
            wb: (0..n * m).map(|k| wbm[(k / m, k % m)]).collect(),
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

    /// A damped, non-symmetric test system with complex pairs, real eigenvalues and a
    /// decoupled state: V ZOH of the modal form equals the dense matrix exponential's.
    #[test]
    fn modal_step_matches_the_matrix_exponential() {
        let n = 7;
        let mut a = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j) as f64).sin() * 100.0);
        for j in 0..n {
            a[(6, j)] = 0.0;
            a[(j, 6)] = 0.0;
        }
        a[(6, 6)] = -3.0;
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

    /// A row read through the step is the row of the stepped state: r · apply(z, u) =
    /// row_through(r) · (z, u), on the test system of the test above.
    #[test]
    fn a_row_through_the_step_reads_the_stepped_state() {
        let n = 7;
        let mut a = DMatrix::from_fn(n, n, |i, j| ((i * 7 + j) as f64).sin() * 100.0);
        for j in 0..n {
            a[(6, j)] = 0.0;
            a[(j, 6)] = 0.0;
        }
        a[(6, 6)] = -3.0;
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
