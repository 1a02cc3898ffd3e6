//! Exact zero-order-hold discretisation via the matrix exponential.
//!
//! For ẋ = A x + B u with u held constant over h:
//! x(t+h) = Φ x(t) + Γ u, Φ = e^{Ah}, Γ = ∫₀ʰ e^{Aτ} dτ B, both read from
//! exp([[A, B], [0, 0]] h) (Van Loan). nalgebra's `exp` is Higham's scaling-and-squaring
//! Padé(13) algorithm, accurate to a few ulps times the condition of the problem; it is
//! deterministic, so a rebuilt discretisation is bit-identical.

use nalgebra::DMatrix;

/// Φ (n×n) and Γ (n×m) for one step size.
#[derive(Clone, Debug, PartialEq)]
pub struct Discrete {
    /// State dimension.
    pub n: usize,
    /// Input dimension.
    pub m: usize,
    /// Φ = e^{Ah}, row-major.
    pub phi: Vec<f64>,
    /// Γ = ∫ e^{Aτ}dτ B, row-major.
    pub gamma: Vec<f64>,
    /// [Φ Γ] column by column (n × (n+m), column-major): the kernel's layout. A column-major
    /// product is a sum of scaled columns (axpy), whose inner loop has no reduction and so
    /// vectorises; the row-major dot-product form is 1.9× slower (docs/benchmarks.md).
    cols: Vec<f64>,
}

impl Discrete {
    /// ZOH discretisation of (A, B) with step h.
    pub fn new(a: &DMatrix<f64>, b: &DMatrix<f64>, h: f64) -> Self {
        let n = a.nrows();
        let m = b.ncols();
        let mut aug = DMatrix::<f64>::zeros(n + m, n + m);
        aug.view_mut((0, 0), (n, n)).copy_from(&(a * h));
        aug.view_mut((0, n), (n, m)).copy_from(&(b * h));
        let e = aug.exp();
        let mut phi = Vec::with_capacity(n * n);
        let mut gamma = Vec::with_capacity(n * m);
        for i in 0..n {
            for j in 0..n {
                phi.push(e[(i, j)]);
            }
            for j in 0..m {
                gamma.push(e[(i, n + j)]);
            }
        }
        let mut cols = Vec::with_capacity(n * (n + m));
        for j in 0..n + m {
            cols.extend((0..n).map(|i| e[(i, j)]));
        }
        Discrete {
            n,
            m,
            phi,
            gamma,
            cols,
        }
    }

    /// out = Φ x + Γ u (no allocation).
    #[inline]
    pub fn apply(&self, x: &[f64], u: &[f64], out: &mut [f64]) {
        let n = self.n;
        let out = &mut out[..n];
        out.fill(0.0);
        for (j, col) in self.cols.chunks_exact(n).enumerate() {
            let a = if j < n { x[j] } else { u[j - n] };
            // Skip only input columns: a zero disturbance input is the common case, while
            // a state that happens to be zero (a quiet axis) is not worth a branch per column.
            if j >= n && a == 0.0 {
                continue;
            }
            for (o, &c) in out.iter_mut().zip(col) {
                *o += c * a;
            }
        }
    }

    /// Two independent right-hand sides at once (both axes share Φ, Γ): one pass over Φ for
    /// both. Bit-identical to two calls of [`Discrete::apply`].
    #[inline]
    pub fn apply2(
        &self,
        x0: &[f64],
        u0: &[f64],
        out0: &mut [f64],
        x1: &[f64],
        u1: &[f64],
        out1: &mut [f64],
    ) {
        let n = self.n;
        let (out0, out1) = (&mut out0[..n], &mut out1[..n]);
        out0.fill(0.0);
        out1.fill(0.0);
        for (j, col) in self.cols.chunks_exact(n).enumerate() {
            let (a, b) = if j < n {
                (x0[j], x1[j])
            } else {
                (u0[j - n], u1[j - n])
            };
            match (j >= n && a == 0.0, j >= n && b == 0.0) {
                (true, true) => {}
                (false, true) => {
                    for (o, &c) in out0.iter_mut().zip(col) {
                        *o += c * a;
                    }
                }
                (true, false) => {
                    for (o, &c) in out1.iter_mut().zip(col) {
                        *o += c * b;
                    }
                }
                (false, false) => {
                    for ((o0, o1), &c) in out0.iter_mut().zip(out1.iter_mut()).zip(col) {
                        *o0 += c * a;
                        *o1 += c * b;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Undamped oscillator ẍ = −ω² x + u: Φ is the rotation, Γ = [(1−cos ωh)/ω², sin ωh/ω].
    #[test]
    fn oscillator_exact() {
        let w: f64 = 17709.0;
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, 0.0]);
        let b = DMatrix::from_row_slice(2, 1, &[0.0, 1.0]);
        for h in [1e-6, 1e-5, 1e-3] {
            let d = Discrete::new(&a, &b, h);
            let (s, c) = (w * h).sin_cos();
            let phi = [c, s / w, -w * s, c];
            let gam = [(1.0 - c) / (w * w), s / w];
            // Tolerance: relative 1e-10 of each entry's scale (ω h up to 17.7 rad at 1 ms
            // costs a few digits in the squaring phase; 1e-10 is still far below any
            // physical relevance).
            let scale = [1.0, 1.0 / w, w, 1.0];
            for k in 0..4 {
                assert!((d.phi[k] - phi[k]).abs() < 1e-10 * scale[k], "h={h} k={k}");
            }
            assert!((d.gamma[0] - gam[0]).abs() < 1e-10 / (w * w));
            assert!((d.gamma[1] - gam[1]).abs() < 1e-10 / w);
        }
    }

    #[test]
    fn apply_matches_dense() {
        let a = DMatrix::from_fn(7, 7, |i, j| ((i * 7 + j) as f64).sin() * 100.0);
        let b = DMatrix::from_fn(7, 2, |i, j| (i + j) as f64);
        let d = Discrete::new(&a, &b, 1e-3);
        let x: Vec<f64> = (0..7).map(|i| i as f64 - 3.0).collect();
        let u = [0.5, -1.0];
        let mut out = vec![0.0; 7];
        d.apply(&x, &u, &mut out);
        for i in 0..7 {
            let mut r = 0.0;
            for j in 0..7 {
                r += d.phi[i * 7 + j] * x[j];
            }
            r += d.gamma[i * 2] * u[0] + d.gamma[i * 2 + 1] * u[1];
            assert!((out[i] - r).abs() <= 1e-12 * (1.0 + r.abs()));
        }
        let x1: Vec<f64> = x.iter().map(|v| v * 0.3 + 1.0).collect();
        let (mut o0, mut o1, mut r1) = (vec![0.0; 7], vec![0.0; 7], vec![0.0; 7]);
        d.apply2(&x, &u, &mut o0, &x1, &u, &mut o1);
        d.apply(&x1, &u, &mut r1);
        assert_eq!(o0, out);
        assert_eq!(o1, r1);
    }
}
