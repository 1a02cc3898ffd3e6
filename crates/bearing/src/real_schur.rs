//! The real Schur form A = Q T Qᵀ of a real square matrix: Q orthogonal, T upper
//! quasi-triangular with a 2×2 diagonal block for each complex pair and 1×1 blocks for the real
//! eigenvalues (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.4–7.5: Householder
//! reduction to Hessenberg form, then the Francis double-shift QR iteration).
//!
//! Written for the modal basis ([`crate::modal`]) of an n ≈ 50 matrix, where it is built
//! once per mode on first use: row-major storage whose row updates (the reflections applied
//! from the left, and to Qᵀ) run over contiguous memory, 3×3 reflections written out, no
//! allocation inside the iteration. A 2×2 block with real eigenvalues is split into two 1×1
//! blocks by one rotation, so every 2×2 block holds a complex pair.

use num_complex::Complex64;

/// Francis iterations allowed per eigenvalue before the iteration counts as not converged
/// (two to four are typical; LAPACK's dlahqr allows 30 per deflated block).
const ITERATIONS_PER_EIGENVALUE: usize = 30;
/// Every this many iterations without deflation, one step takes exceptional shifts, which
/// break the cycles a Francis step can fall into (dlahqr takes them at 10 and 20).
const EXCEPTIONAL_EVERY: usize = 10;

/// A diagonal block of T: rows and columns `start..start + dim`, dim 1 (a real eigenvalue)
/// or 2 (a complex pair).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DiagBlock {
    /// First row and column.
    pub start: usize,
    /// 1 or 2.
    pub dim: usize,
    /// The eigenvalue, for a pair the one with positive imaginary part.
    pub eigenvalue: Complex64,
}

/// A = Q T Qᵀ, see the module doc.
#[derive(Clone, Debug, PartialEq)]
pub struct RealSchur {
    /// Dimension.
    pub n: usize,
    /// T, row-major n × n, exactly zero below the diagonal blocks.
    pub t: Vec<f64>,
    /// Qᵀ, row-major n × n: row k is the k-th Schur vector.
    pub qt: Vec<f64>,
    /// The diagonal blocks of T in order.
    pub blocks: Vec<DiagBlock>,
}

/// The reflection P = I − τ v vᵀ (v₀ = 1) with P x = β e₁ (LAPACK's dlarfg): x becomes v,
/// the answer is (τ, β); τ = 0 (P = I) where x is already a multiple of e₁.
fn reflector(x: &mut [f64]) -> (f64, f64) {
    let alpha = x[0];
    let tail: f64 = x[1..].iter().map(|v| v * v).sum();
    if tail == 0.0 {
        x[0] = 1.0;
        return (0.0, alpha);
    }
    let beta = -(alpha * alpha + tail).sqrt().copysign(alpha);
    let scale = 1.0 / (alpha - beta);
    x[0] = 1.0;
    for v in &mut x[1..] {
        *v *= scale;
    }
    ((beta - alpha) / beta, beta)
}

/// Rows `r0..r0 + v.len()` of the row-major `m` (row length `n`), columns `c0..n`, ← P · them.
fn reflect_rows(m: &mut [f64], n: usize, r0: usize, c0: usize, v: &[f64], tau: f64, w: &mut [f64]) {
    let w = &mut w[c0..n];
    w.fill(0.0);
    for (k, &vk) in v.iter().enumerate() {
        let row = &m[(r0 + k) * n + c0..(r0 + k + 1) * n];
        for (wj, &x) in w.iter_mut().zip(row) {
            *wj += vk * x;
        }
    }
    for (k, &vk) in v.iter().enumerate() {
        let f = tau * vk;
        let row = &mut m[(r0 + k) * n + c0..(r0 + k + 1) * n];
        for (x, &wj) in row.iter_mut().zip(w.iter()) {
            *x -= f * wj;
        }
    }
}

/// Columns `c0..c0 + v.len()` of the row-major `m`, rows `0..r1`, ← them · P.
fn reflect_cols(m: &mut [f64], n: usize, r1: usize, c0: usize, v: &[f64], tau: f64) {
    for i in 0..r1 {
        let row = &mut m[i * n + c0..i * n + c0 + v.len()];
        // Four partial sums, so the dot product vectorises.
        let mut acc = [0.0; 4];
        let mut rc = row.chunks_exact(4);
        let mut vc = v.chunks_exact(4);
        for (x, y) in (&mut rc).zip(&mut vc) {
            for l in 0..4 {
                acc[l] += x[l] * y[l];
            }
        }
        let tail: f64 = rc
            .remainder()
            .iter()
            .zip(vc.remainder())
            .map(|(x, y)| x * y)
            .sum();
        let s = tau * ((acc[0] + acc[1]) + (acc[2] + acc[3]) + tail);
        for (x, &vk) in row.iter_mut().zip(v) {
            *x -= s * vk;
        }
    }
}

/// Rows r and r + 1 of the row-major `m`, columns `c0..n`, ← G · them, G = [[c, s], [−s, c]].
fn rotate_rows(m: &mut [f64], n: usize, r: usize, c0: usize, c: f64, s: f64) {
    let (top, bottom) = m[r * n..(r + 2) * n].split_at_mut(n);
    for (x, y) in top[c0..].iter_mut().zip(&mut bottom[c0..]) {
        let (a, b) = (*x, *y);
        *x = c * a + s * b;
        *y = c * b - s * a;
    }
}

/// Columns r and r + 1 of the row-major `m`, rows `0..r1`, ← them · Gᵀ.
fn rotate_cols(m: &mut [f64], n: usize, r1: usize, r: usize, c: f64, s: f64) {
    for i in 0..r1 {
        let (a, b) = (m[i * n + r], m[i * n + r + 1]);
        m[i * n + r] = c * a + s * b;
        m[i * n + r + 1] = c * b - s * a;
    }
}

/// The 3×3 reflection (v = [1, v1, v2], τ) from the left on rows k..k+3 of the row-major `m`,
/// columns `c0..n`.
#[inline]
fn reflect3_rows(m: &mut [f64], n: usize, k: usize, c0: usize, v1: f64, v2: f64, tau: f64) {
    let (r0, rest) = m[k * n..(k + 3) * n].split_at_mut(n);
    let (r1, r2) = rest.split_at_mut(n);
    reflect3_slices(&mut r0[c0..], &mut r1[c0..], &mut r2[c0..], v1, v2, tau);
}

/// [`reflect3_rows`] on three equal-length slices. Not inlined: as arguments the slices are
/// known not to alias, and the loop vectorises.
#[inline(never)]
fn reflect3_slices(r0: &mut [f64], r1: &mut [f64], r2: &mut [f64], v1: f64, v2: f64, tau: f64) {
    let len = r0.len();
    let (r1, r2) = (&mut r1[..len], &mut r2[..len]);
    let (t1, t2) = (tau * v1, tau * v2);
    for j in 0..len {
        let s = r0[j] + v1 * r1[j] + v2 * r2[j];
        r0[j] -= tau * s;
        r1[j] -= t1 * s;
        r2[j] -= t2 * s;
    }
}

/// The 3×3 reflection from the right on columns k..k+3 of the row-major `m`, rows `0..r1`.
#[inline]
fn reflect3_cols(m: &mut [f64], n: usize, r1: usize, k: usize, v1: f64, v2: f64, tau: f64) {
    // Two rows at a time: the two rows' sums are independent and pair up in SIMD lanes.
    let mut pairs = m[..r1 * n].chunks_exact_mut(2 * n);
    for two in &mut pairs {
        let (ra, rb) = two.split_at_mut(n);
        let (a, b) = (&mut ra[k..k + 3], &mut rb[k..k + 3]);
        let sa = tau * (a[0] + v1 * a[1] + v2 * a[2]);
        let sb = tau * (b[0] + v1 * b[1] + v2 * b[2]);
        a[0] -= sa;
        b[0] -= sb;
        a[1] -= sa * v1;
        b[1] -= sb * v1;
        a[2] -= sa * v2;
        b[2] -= sb * v2;
    }
    let last = pairs.into_remainder();
    if !last.is_empty() {
        let x = &mut last[k..k + 3];
        let s = tau * (x[0] + v1 * x[1] + v2 * x[2]);
        x[0] -= s;
        x[1] -= s * v1;
        x[2] -= s * v2;
    }
}

impl RealSchur {
    /// The real Schur form of the row-major n × n `a`, or None where `a` has another length,
    /// the iteration does not converge or it meets a non-finite number.
    pub fn new(a: &[f64], n: usize) -> Option<Self> {
        if a.len() != n * n || a.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let mut t = a.to_vec();
        let mut w = vec![0.0; n];
        // Hessenberg form: T ← P_k T P_k column by column (P_k symmetric, acting on rows and
        // columns k + 1..n), each P_k kept (its τ, and v from offset k n in `vs`).
        let mut vs = vec![0.0; n * n];
        let mut taus = vec![0.0; n];
        // A reflection spans column k's rows k + 1 down to its last non-zero only: where A is
        // sparse (the lines are chains), the first ones are short.
        let mut lens = vec![0; n];
        for k in 0..n.saturating_sub(2) {
            let m = (k + 1..n)
                .rev()
                .find(|&i| t[i * n + k] != 0.0)
                .map_or(0, |i| i - k);
            lens[k] = m;
            if m < 2 {
                continue;
            }
            let v = &mut vs[k * n..k * n + m];
            for i in 0..m {
                v[i] = t[(k + 1 + i) * n + k];
            }
            let (tau, beta) = reflector(v);
            taus[k] = tau;
            if tau == 0.0 {
                continue;
            }
            reflect_rows(&mut t, n, k + 1, k + 1, v, tau, &mut w);
            reflect_cols(&mut t, n, n, k + 1, v, tau);
            t[(k + 1) * n + k] = beta;
            for i in k + 2..k + 1 + m {
                t[i * n + k] = 0.0;
            }
        }
        // Q = P_0 P_1 ⋯ P_{n−3}, from the last factor back: P_k then acts on the trailing
        // block k + 1..n only (2/3 of the work of accumulating forwards, LAPACK's dorghr).
        let mut q = vec![0.0; n * n];
        for i in 0..n {
            q[i * n + i] = 1.0;
        }
        for k in (0..n.saturating_sub(2)).rev() {
            if taus[k] != 0.0 {
                let v = &vs[k * n..k * n + lens[k]];
                reflect_rows(&mut q, n, k + 1, k + 1, v, taus[k], &mut w);
            }
        }
        let qt: Vec<f64> = (0..n * n).map(|k| q[(k % n) * n + k / n]).collect();
        let mut s = RealSchur {
            n,
            t,
            qt,
            blocks: Vec::new(),
        };
        s.francis()?;
        s.standardise()?;
        Some(s)
    }

    #[inline]
    fn at(&self, i: usize, j: usize) -> f64 {
        self.t[i * self.n + j]
    }

    /// Francis double-shift QR on the Hessenberg T (GVL Alg. 7.5.1/7.5.2), deflating at
    /// negligible subdiagonals (|h_{l,l−1}| ≤ ε (|h_{l−1,l−1}| + |h_{l,l}|)).
    fn francis(&mut self) -> Option<()> {
        let n = self.n;
        if n < 3 {
            return Some(());
        }
        let norm = self.t.iter().map(|x| x.abs()).fold(0.0, f64::max);
        let eps = f64::EPSILON;
        let mut hi = n - 1;
        let mut iter = 0;
        let mut budget = ITERATIONS_PER_EIGENVALUE * n;
        loop {
            // The active window l..=hi: the last negligible subdiagonal above hi.
            let mut l = hi;
            while l > 0 {
                let sub = self.at(l, l - 1).abs();
                let mut diag = self.at(l - 1, l - 1).abs() + self.at(l, l).abs();
                if diag == 0.0 {
                    diag = norm;
                }
                if sub <= eps * diag {
                    self.t[l * n + l - 1] = 0.0;
                    break;
                }
                l -= 1;
            }
            if l + 1 >= hi {
                // A 1×1 (l = hi) or 2×2 (l = hi − 1) block has split off.
                if l < 2 {
                    return Some(());
                }
                hi = l - 1;
                iter = 0;
                continue;
            }
            if budget == 0 {
                return None;
            }
            budget -= 1;
            iter += 1;
            // Shifts: the eigenvalues of the trailing 2×2 (sum s, product p), or exceptional.
            let (s, p) = if iter % EXCEPTIONAL_EVERY == 0 {
                let e = self.at(hi, hi - 1).abs() + self.at(hi - 1, hi - 2).abs();
                let a = 0.75 * e + self.at(hi, hi);
                (2.0 * a, a * a + 0.4375 * e * e)
            } else {
                let (a, b) = (self.at(hi - 1, hi - 1), self.at(hi - 1, hi));
                let (c, d) = (self.at(hi, hi - 1), self.at(hi, hi));
                (a + d, a * d - b * c)
            };
            // First column of (H − λ₁)(H − λ₂) restricted to the window.
            let (h00, h01, h10) = (self.at(l, l), self.at(l, l + 1), self.at(l + 1, l));
            let (h11, h21) = (self.at(l + 1, l + 1), self.at(l + 2, l + 1));
            let mut x = h00 * h00 + h01 * h10 - s * h00 + p;
            let mut y = h10 * (h00 + h11 - s);
            let mut z = h10 * h21;
            for k in l..hi - 1 {
                let mut u = [x, y, z];
                let (tau, beta) = reflector(&mut u);
                if tau != 0.0 {
                    let c0 = if k > l { k - 1 } else { l };
                    reflect3_rows(&mut self.t, n, k, c0, u[1], u[2], tau);
                    reflect3_cols(&mut self.t, n, (k + 4).min(hi + 1), k, u[1], u[2], tau);
                    reflect3_rows(&mut self.qt, n, k, 0, u[1], u[2], tau);
                    if k > l {
                        self.t[k * n + k - 1] = beta;
                        self.t[(k + 1) * n + k - 1] = 0.0;
                        self.t[(k + 2) * n + k - 1] = 0.0;
                    }
                }
                x = self.at(k + 1, k);
                y = self.at(k + 2, k);
                if k + 3 <= hi {
                    z = self.at(k + 3, k);
                }
            }
            // The bulge's last 2-vector: a rotation of rows/columns hi − 1, hi.
            let r = x.hypot(y);
            if r > 0.0 {
                let (c, sn) = (x / r, y / r);
                let k = hi - 1;
                rotate_rows(&mut self.t, n, k, k - 1, c, sn);
                rotate_cols(&mut self.t, n, hi + 1, k, c, sn);
                rotate_rows(&mut self.qt, n, k, 0, c, sn);
                self.t[k * n + k - 1] = r;
                self.t[hi * n + k - 1] = 0.0;
            }
        }
    }

    /// Splits the 2×2 blocks with real eigenvalues (one rotation each) and lists the blocks.
    fn standardise(&mut self) -> Option<()> {
        let n = self.n;
        let mut i = 0;
        while i < n {
            if i + 1 == n || self.at(i + 1, i) == 0.0 {
                self.blocks.push(DiagBlock {
                    start: i,
                    dim: 1,
                    eigenvalue: Complex64::new(self.at(i, i), 0.0),
                });
                i += 1;
                continue;
            }
            let (a, b) = (self.at(i, i), self.at(i, i + 1));
            let (c, d) = (self.at(i + 1, i), self.at(i + 1, i + 1));
            let half = 0.5 * (a - d);
            let disc = half * half + b * c;
            let mean = 0.5 * (a + d);
            if disc < 0.0 {
                self.blocks.push(DiagBlock {
                    start: i,
                    dim: 2,
                    eigenvalue: Complex64::new(mean, (-disc).sqrt()),
                });
                i += 2;
                continue;
            }
            // Real eigenvalues: λ₁ (the one away from the mean in the direction of a − d, no
            // cancellation) and its eigenvector, the larger of (b, λ₁ − a) and (λ₁ − d, c).
            let lam = mean + disc.sqrt().copysign(half);
            let (p, q) = if b.abs() + (lam - a).abs() >= (lam - d).abs() + c.abs() {
                (b, lam - a)
            } else {
                (lam - d, c)
            };
            let r = p.hypot(q);
            if r.is_nan() || r <= 0.0 {
                return None;
            }
            // G = [[cs, sn], [−sn, cs]] maps the eigenvector (p, q) to e₁: Gᵀ e₁ ∝ (p, q).
            let (cs, sn) = (p / r, q / r);
            rotate_rows(&mut self.t, n, i, i, cs, sn);
            rotate_cols(&mut self.t, n, i + 2, i, cs, sn);
            rotate_rows(&mut self.qt, n, i, 0, cs, sn);
            self.t[(i + 1) * n + i] = 0.0;
            for k in 0..2 {
                self.blocks.push(DiagBlock {
                    start: i + k,
                    dim: 1,
                    eigenvalue: Complex64::new(self.at(i + k, i + k), 0.0),
                });
            }
            i += 2;
        }
        Some(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ‖QᵀQ − I‖_max, ‖Q T Qᵀ − A‖_max / ‖A‖_max and whether T is zero below its blocks.
    fn check(a: &[f64], n: usize) -> RealSchur {
        let s = RealSchur::new(a, n).expect("converges");
        let (q, t) = (&s.qt, &s.t);
        let amax = a.iter().map(|x| x.abs()).fold(0.0, f64::max);
        for i in 0..n {
            for j in 0..n {
                let qq: f64 = (0..n).map(|k| q[i * n + k] * q[j * n + k]).sum();
                let e = if i == j { 1.0 } else { 0.0 };
                // Orthogonal to round-off: a few hundred reflections, each exact to ~ε.
                assert!((qq - e).abs() < 1e-13, "QQᵀ[{i},{j}] = {qq}");
                // (Q T Qᵀ)_ij = Σ_kl Q_ik T_kl Q_jl, with Q_ik = qt[k][i].
                let mut x = 0.0;
                for k in 0..n {
                    for l in 0..n {
                        x += q[k * n + i] * t[k * n + l] * q[l * n + j];
                    }
                }
                // Backward stable: ‖QTQᵀ − A‖ ≈ n ε ‖A‖; 1e-13 leaves a factor ~10 at n = 50.
                assert!((x - a[i * n + j]).abs() < 1e-13 * amax, "A[{i},{j}]");
            }
        }
        let mut row = 0;
        for b in &s.blocks {
            assert_eq!(b.start, row);
            for i in b.start + b.dim..n {
                for j in b.start..b.start + b.dim {
                    assert_eq!(t[i * n + j], 0.0, "T[{i},{j}] below the blocks");
                }
            }
            row += b.dim;
        }
        assert_eq!(row, n);
        s
    }

    /// A known spectrum hidden by a similarity: S D S⁻¹ with D block-diagonal (pairs σ ± iω
    /// as [[σ, ω], [−ω, σ]], real λ) and S = I + a strictly upper triangular part, whose
    /// inverse is exact by back-substitution; the Schur form finds D's eigenvalues.
    #[test]
    fn recovers_a_known_spectrum() {
        let pairs = [(-1.0, 30.0), (-0.5, 7.0), (-3.0, 1.0), (-0.01, 100.0)];
        let reals = [-2.0, -40.0, 0.0, 5.0, -2.5];
        let n = 2 * pairs.len() + reals.len();
        let mut d = vec![0.0; n * n];
        for (k, &(s, w)) in pairs.iter().enumerate() {
            let i = 2 * k;
            d[i * n + i] = s;
            d[(i + 1) * n + i + 1] = s;
            d[i * n + i + 1] = w;
            d[(i + 1) * n + i] = -w;
        }
        for (k, &l) in reals.iter().enumerate() {
            let i = 2 * pairs.len() + k;
            d[i * n + i] = l;
        }
        let mut sm = vec![0.0; n * n];
        for i in 0..n {
            sm[i * n + i] = 1.0;
            for j in i + 1..n {
                sm[i * n + j] = 0.3 * ((i * 5 + j * 3) as f64).sin();
            }
        }
        // S⁻¹ column by column (unit upper triangular back-substitution).
        let mut si = vec![0.0; n * n];
        for c in 0..n {
            for i in (0..n).rev() {
                let mut x = if i == c { 1.0 } else { 0.0 };
                for j in i + 1..n {
                    x -= sm[i * n + j] * si[j * n + c];
                }
                si[i * n + c] = x;
            }
        }
        let mul = |x: &[f64], y: &[f64]| -> Vec<f64> {
            let mut z = vec![0.0; n * n];
            for i in 0..n {
                for k in 0..n {
                    for j in 0..n {
                        z[i * n + j] += x[i * n + k] * y[k * n + j];
                    }
                }
            }
            z
        };
        let a = mul(&mul(&sm, &d), &si);
        let s = check(&a, n);
        let mut found: Vec<Complex64> = s.blocks.iter().map(|b| b.eigenvalue).collect();
        let mut expected: Vec<Complex64> = pairs
            .iter()
            .map(|&(s, w)| Complex64::new(s, w))
            .chain(reals.iter().map(|&l| Complex64::new(l, 0.0)))
            .collect();
        let key =
            |z: &Complex64| (z.re * 1e3).round() as i64 * 1_000_000 + (z.im * 1e3).round() as i64;
        found.sort_by_key(key);
        expected.sort_by_key(key);
        assert_eq!(found.len(), expected.len());
        for (f, e) in found.iter().zip(&expected) {
            // Simple eigenvalues, separated by ≥ 0.5, of a matrix with cond(S) ≈ 10 and
            // ‖A‖ ≈ 100: accurate to ~cond(S)² ε ‖A‖ ≈ 1e-12; 1e-10 leaves room.
            assert!((f - e).norm() < 1e-10, "{f} vs {e}");
        }
        for b in &s.blocks {
            assert_eq!(b.dim == 2, b.eigenvalue.im != 0.0, "{b:?}");
        }
    }

    /// A matrix in which 2×2 blocks with real eigenvalues appear and must be split, and
    /// small and degenerate sizes.
    #[test]
    fn splits_real_pairs_and_handles_small_sizes() {
        let a = [4.0, 1.0, 2.0, 3.0];
        let s = check(&a, 2);
        assert_eq!(s.blocks.len(), 2);
        let mut l: Vec<f64> = s.blocks.iter().map(|b| b.eigenvalue.re).collect();
        l.sort_by(f64::total_cmp);
        // Eigenvalues 2 and 5 of [[4, 1], [2, 3]], to round-off.
        assert!(
            (l[0] - 2.0).abs() < 1e-14 && (l[1] - 5.0).abs() < 1e-14,
            "{l:?}"
        );
        let rot = [0.0, 1.0, -1.0, 0.0];
        let s = check(&rot, 2);
        assert_eq!(s.blocks.len(), 1);
        assert_eq!(s.blocks[0].eigenvalue, Complex64::new(0.0, 1.0));
        check(&[3.0], 1);
        assert!(RealSchur::new(&[], 0).unwrap().blocks.is_empty());
        // A companion matrix (eigenvalues 1, 2, 3, 4: x⁴ − 10x³ + 35x² − 50x + 24).
        let c = [
            10.0, -35.0, 50.0, -24.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0,
        ];
        let s = check(&c, 4);
        let mut l: Vec<f64> = s.blocks.iter().map(|b| b.eigenvalue.re).collect();
        l.sort_by(f64::total_cmp);
        for (k, x) in l.iter().enumerate() {
            // The companion matrix's eigenvalues are sensitive (condition ~100): 1e-12.
            assert!((x - (k + 1) as f64).abs() < 1e-12, "{l:?}");
        }
        assert!(RealSchur::new(&[f64::NAN], 1).is_none());
        assert!(RealSchur::new(&[1.0, 2.0, 3.0], 2).is_none(), "not 2 × 2");
    }
}
