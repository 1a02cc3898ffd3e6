//! The matrix-vector kernel of the substep update `Φ s + Γ0 u0 + Γ1 Δu` (and `Γ1 Ψ_c F`).
//!
//! Every entry is summed column after column, `y_i += A_ij x_j` for the columns of the
//! first matrix, then of the second, …, starting from `A_i0 x_0` (or from `y_i` to accumulate):
//! the operation order of nalgebra's `gemv` with α = 1 called once per matrix (β = 0, then 1),
//! so the results are the same to the bit. What differs is only the loop order: a block of
//! rows is kept in registers over all the columns (nalgebra loads and stores the whole of y
//! once per column, with run-time strides), and the block is a fixed-size array that the
//! compiler vectorises.

/// Rows kept in registers at once (8 SSE2 accumulators; the remainder in halving blocks).
const BLOCK: usize = 16;

/// `y ← Σ_p A_p x_p` (`accumulate`: `y ← Σ_p A_p x_p + y`) for the leading `y.len()` rows of
/// the column-major matrices `parts[p].0`, each with `ld` rows and (at least) `x_p.len()`
/// columns.
pub(crate) fn mat_vec(y: &mut [f64], ld: usize, parts: &[(&[f64], &[f64])], accumulate: bool) {
    debug_assert!(y.len() <= ld && parts.iter().all(|(a, x)| a.len() >= ld * x.len()));
    let mut i0 = 0;
    let mut rest = y;
    for b in [BLOCK, 8, 4, 2, 1] {
        while rest.len() >= b {
            let (head, tail) = rest.split_at_mut(b);
            match b {
                BLOCK => block::<BLOCK>(head, i0, ld, parts, accumulate),
                8 => block::<8>(head, i0, ld, parts, accumulate),
                4 => block::<4>(head, i0, ld, parts, accumulate),
                2 => block::<2>(head, i0, ld, parts, accumulate),
                _ => block::<1>(head, i0, ld, parts, accumulate),
            }
            rest = tail;
            i0 += b;
        }
    }
}

/// Rows `i0 .. i0 + B` of [`mat_vec`] into `y` (length B).
#[inline(always)]
fn block<const B: usize>(
    y: &mut [f64],
    i0: usize,
    ld: usize,
    parts: &[(&[f64], &[f64])],
    accumulate: bool,
) {
    let mut acc = [0.0; B];
    let mut started = accumulate;
    if accumulate {
        acc.copy_from_slice(y);
    }
    for &(a, x) in parts {
        for (col, &xj) in a.chunks_exact(ld).zip(x) {
            let c: &[f64; B] = col[i0..i0 + B].try_into().expect("block rows");
            if started {
                for r in 0..B {
                    acc[r] += c[r] * xj;
                }
            } else {
                for r in 0..B {
                    acc[r] = c[r] * xj;
                }
                started = true;
            }
        }
    }
    y.copy_from_slice(&acc);
}

#[cfg(test)]
mod tests {
    use super::mat_vec;
    use nalgebra::{DMatrix, DVector};

    /// Bit for bit nalgebra's `gemv` (α = 1, β = 0 then 1, one call per matrix) on matrices and
    /// vectors whose products round (entries of every magnitude), for every count of leading
    /// rows (each block size and remainder).
    #[test]
    fn same_bits_as_nalgebra_gemv() {
        let n = 37;
        let mat = |m: usize, k: f64| {
            DMatrix::<f64>::from_fn(n, m, |i, j| {
                ((i * m + j) as f64 * k).sin() * 10f64.powi((i % 5) as i32 - 2)
            })
        };
        let (a, g) = (mat(n, 0.7), mat(9, 1.9));
        let x = DVector::<f64>::from_fn(n, |j, _| (j as f64 * 1.3).cos() / 3.0);
        let u = DVector::<f64>::from_fn(9, |j, _| (j as f64 * 2.1).sin() * 1e3);
        let mut want = DVector::<f64>::zeros(n);
        want.gemv(1.0, &a, &x, 0.0);
        want.gemv(1.0, &g, &u, 1.0);
        let mut again = want.clone();
        again.gemv(1.0, &g, &u, 1.0);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        for rows in 0..=n {
            let mut got = vec![f64::NAN; rows];
            let parts = [(a.as_slice(), x.as_slice()), (g.as_slice(), u.as_slice())];
            mat_vec(&mut got, n, &parts, false);
            assert_eq!(bits(&got), bits(&want.as_slice()[..rows]), "{rows} rows");
            mat_vec(&mut got, n, &parts[1..], true);
            assert_eq!(
                bits(&got),
                bits(&again.as_slice()[..rows]),
                "{rows} rows, accumulated"
            );
        }
    }
}
