//! The integration core against analytic solutions: a linear oscillator, a stiff
//! Prothero–Robinson problem, a bouncing ball (state events with reinitialisation), a switch
//! by time events, and an error of the model that must reach the caller.

use std::cell::RefCell;

use super::integrator::{integrate, EventEnd, Hybrid, PointEnd, SolverChoice, StepEnd, Tolerances};
use crate::error::{Error, Result};

/// A closure-free hybrid ODE for the tests: derivatives, indicators, an event reset.
struct Model {
    n: usize,
    nz: usize,
    f: fn(&mut Model, f64, &[f64], &mut [f64]),
    g: fn(&Model, f64, &[f64], &mut [f64]),
    reset: fn(&mut Model, f64, &mut [f64]) -> EventEnd,
    /// Free parameter the event handler may change (the mode of a switch).
    mode: f64,
    events: Vec<f64>,
    fail_after: Option<f64>,
}

impl Hybrid for Model {
    fn n_states(&self) -> usize {
        self.n
    }
    fn n_indicators(&self) -> usize {
        self.nz
    }
    fn derivatives(&mut self, t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        if self.fail_after.is_some_and(|tf| t > tf) {
            return Err(Error::system(format!("test model fails at t={t}")));
        }
        (self.f)(self, t, x, dx);
        Ok(())
    }
    fn indicators(&mut self, t: f64, x: &[f64], z: &mut [f64]) -> Result<()> {
        (self.g)(self, t, x, z);
        Ok(())
    }
    fn completed_step(&mut self, _t: f64, _x: &[f64]) -> Result<StepEnd> {
        Ok(StepEnd::default())
    }
    fn event(&mut self, t: f64, x: &mut [f64]) -> Result<EventEnd> {
        self.events.push(t);
        Ok((self.reset)(self, t, x))
    }
}

fn no_roots(_: &Model, _: f64, _: &[f64], _: &mut [f64]) {}
fn no_reset(_: &mut Model, _: f64, _: &mut [f64]) -> EventEnd {
    EventEnd::default()
}

fn model(n: usize, f: fn(&mut Model, f64, &[f64], &mut [f64])) -> Model {
    Model {
        n,
        nz: 0,
        f,
        g: no_roots,
        reset: no_reset,
        mode: 0.0,
        events: Vec::new(),
        fail_after: None,
    }
}

/// Run and collect (t, x) at the communication points.
fn run(
    m: Model,
    x0: &[f64],
    t_end: f64,
    h: f64,
    rtol: f64,
    first: Option<f64>,
    stop_at_points: bool,
) -> (Model, Vec<(f64, Vec<f64>)>, super::integrator::Counts) {
    let cell = RefCell::new(m);
    let tol = Tolerances {
        rtol,
        atol: vec![rtol; x0.len()],
    };
    let mut pts = Vec::new();
    let counts = integrate(
        &cell,
        0.0,
        x0,
        t_end,
        h,
        &tol,
        SolverChoice::default(),
        first,
        stop_at_points,
        &mut |_, t, x| {
            pts.push((t, x.to_vec()));
            Ok(PointEnd::default())
        },
    )
    .unwrap();
    (cell.into_inner(), pts, counts)
}

#[test]
fn linear_oscillator_follows_cos_and_sin() {
    // x'' = -ω² x, x(0) = 1, x'(0) = 0: x = cos ωt, v = -ω sin ωt; five periods.
    fn f(_: &mut Model, _t: f64, x: &[f64], dx: &mut [f64]) {
        let w2 = (2.0 * std::f64::consts::PI).powi(2);
        dx[0] = x[1];
        dx[1] = -w2 * x[0];
    }
    let rtol = 1e-8;
    let (_, pts, counts) = run(model(2, f), &[1.0, 0.0], 5.0, 0.05, rtol, None, false);
    assert_eq!(pts.len(), 100);
    assert_eq!(pts.last().unwrap().0, 5.0);
    let w = 2.0 * std::f64::consts::PI;
    let worst = pts
        .iter()
        .map(|(t, x)| (x[0] - (w * t).cos()).abs())
        .fold(0.0, f64::max);
    // BDF's local error is held to rtol per step; over the ~10^3 steps of five periods the
    // global (mostly phase) error grows to about steps × rtol = 1e-5; 1e-4 leaves a factor 10.
    assert!(
        worst < 1e-4,
        "max |x - cos| = {worst:e} in {} steps",
        counts.steps
    );
    // and it is an error control, not luck: a looser tolerance is measurably worse
    let (_, loose, _) = run(model(2, f), &[1.0, 0.0], 5.0, 0.05, 1e-4, None, false);
    let worst_loose = loose
        .iter()
        .map(|(t, x)| (x[0] - (w * t).cos()).abs())
        .fold(0.0, f64::max);
    assert!(worst_loose > worst * 10.0, "{worst_loose:e} vs {worst:e}");
}

#[test]
fn stiff_prothero_robinson_takes_few_steps() {
    // y' = -λ (y - cos t) - sin t, y(0) = 1: y = cos t. λ = 1e6 makes an explicit method
    // take steps below 2/λ = 2 µs, 5e6 of them over 10 s; BDF follows cos t with large steps.
    fn f(_: &mut Model, t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -1e6 * (x[0] - t.cos()) - t.sin();
    }
    let (_, pts, counts) = run(model(1, f), &[1.0], 10.0, 0.5, 1e-6, None, false);
    let worst = pts
        .iter()
        .map(|(t, x)| (x[0] - t.cos()).abs())
        .fold(0.0, f64::max);
    // The smooth solution is tracked to about rtol (the stiff error is damped at once).
    assert!(worst < 1e-5, "{worst:e}");
    assert!(counts.steps < 2000, "{} steps", counts.steps);
}

/// Bouncing ball: h' = v, v' = -g; indicator h; at h = 0, v ← -e v.
const G: f64 = 9.81;
const E: f64 = 0.8;

fn ball_f(_: &mut Model, _t: f64, x: &[f64], dx: &mut [f64]) {
    dx[0] = x[1];
    dx[1] = -G;
}
fn ball_g(_: &Model, _t: f64, x: &[f64], z: &mut [f64]) {
    z[0] = x[0];
}
fn ball_reset(_: &mut Model, _t: f64, x: &mut [f64]) -> EventEnd {
    if x[1] < 0.0 {
        x[1] *= -E;
    }
    x[0] = x[0].max(0.0);
    EventEnd::default()
}

#[test]
fn bouncing_ball_bounces_at_the_analytic_times() {
    // Both ways of meeting the communication points: interpolated, and stopped at each.
    for stop in [false, true] {
        bouncing_ball(stop);
    }
}

fn bouncing_ball(stop_at_points: bool) {
    let h0 = 1.0;
    let m = Model {
        nz: 1,
        g: ball_g,
        reset: ball_reset,
        ..model(2, ball_f)
    };
    let (m, pts, counts) = run(m, &[h0, 0.0], 2.5, 0.01, 1e-8, None, stop_at_points);
    // First impact at sqrt(2 h0 / g); then flights of 2 v_k / g with v_k = e^k v_1.
    let t1 = (2.0 * h0 / G).sqrt();
    let v1 = G * t1;
    let mut expected = vec![t1];
    let mut v = v1;
    while *expected.last().unwrap() < 2.4 {
        v *= E;
        expected.push(expected.last().unwrap() + 2.0 * v / G);
    }
    expected.retain(|&t| t < 2.5);
    assert_eq!(
        m.events.len(),
        expected.len(),
        "{:?} vs {expected:?}",
        m.events
    );
    assert_eq!(counts.state_events as usize, expected.len());
    for (got, want) in m.events.iter().zip(&expected) {
        // The root is located on the dense output of a solution held to rtol = 1e-8; each
        // bounce inherits the error of the last one (a time error δ changes v by g δ): 1e-6
        // over four bounces is two decades above the solver's error.
        assert!((got - want).abs() < 1e-6, "bounce at {got} vs {want}");
    }
    // Energy after the k-th bounce: the apex height is e^(2k) h0.
    let after_first = pts
        .iter()
        .filter(|(t, _)| *t > t1 && *t < expected[1])
        .map(|(_, x)| x[0])
        .fold(0.0, f64::max);
    assert!((after_first - E * E * h0).abs() < 1e-3, "{after_first}");
    assert!(pts.iter().all(|(_, x)| x[0] > -1e-6));
}

#[test]
fn time_events_switch_at_the_scheduled_times() {
    // x' = mode; mode = +1 until the time event at 0.35, then -1; x(1) = 0.35 - 0.65.
    fn f(m: &mut Model, _t: f64, _x: &[f64], dx: &mut [f64]) {
        dx[0] = m.mode;
    }
    fn reset(m: &mut Model, _t: f64, _x: &mut [f64]) -> EventEnd {
        m.mode = -1.0;
        EventEnd::default()
    }
    let m = Model {
        reset,
        mode: 1.0,
        ..model(1, f)
    };
    let (m, pts, counts) = run(m, &[0.0], 1.0, 0.1, 1e-6, Some(0.35), false);
    assert_eq!(m.events, vec![0.35]);
    assert_eq!(counts.time_events, 1);
    // A piecewise linear solution is exact for BDF up to round-off of the sums of steps.
    let last = pts.last().unwrap();
    assert!((last.1[0] - (-0.3)).abs() < 1e-9, "{:?}", last);
}

#[test]
fn an_error_of_the_model_reaches_the_caller() {
    fn f(_: &mut Model, _t: f64, x: &[f64], dx: &mut [f64]) {
        dx[0] = -x[0];
    }
    let m = Model {
        fail_after: Some(0.5),
        ..model(1, f)
    };
    let cell = RefCell::new(m);
    let tol = Tolerances {
        rtol: 1e-6,
        atol: vec![1e-6],
    };
    let e = integrate(
        &cell,
        0.0,
        &[1.0],
        1.0,
        0.1,
        &tol,
        SolverChoice::default(),
        None,
        false,
        &mut |_, _, _| Ok(PointEnd::default()),
    )
    .unwrap_err();
    assert!(e.to_string().contains("test model fails"), "{e}");
}

/// The decay chain x₁ → x₂ → … → x₅ (rates k_i spread over four decades: stiff), with its own
/// Jacobian (lower bidiagonal): the sparse and the dense LU and the differenced Jacobian.
struct Chain {
    k: Vec<f64>,
    vals: Vec<f64>,
}

impl Chain {
    fn pattern(&self) -> (Vec<usize>, Vec<usize>) {
        let (mut row_ptr, mut cols) = (vec![0], Vec::new());
        for i in 0..self.k.len() {
            if i > 0 {
                cols.push(i - 1);
            }
            cols.push(i);
            row_ptr.push(cols.len());
        }
        (row_ptr, cols)
    }
}

impl Hybrid for Chain {
    fn n_states(&self) -> usize {
        self.k.len()
    }
    fn n_indicators(&self) -> usize {
        0
    }
    fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        for i in 0..x.len() {
            dx[i] = -self.k[i] * x[i] + if i > 0 { self.k[i - 1] * x[i - 1] } else { 0.0 };
        }
        Ok(())
    }
    fn indicators(&mut self, _t: f64, _x: &[f64], _z: &mut [f64]) -> Result<()> {
        Ok(())
    }
    fn completed_step(&mut self, _t: f64, _x: &[f64]) -> Result<StepEnd> {
        Ok(StepEnd::default())
    }
    fn event(&mut self, _t: f64, _x: &mut [f64]) -> Result<EventEnd> {
        Ok(EventEnd::default())
    }
    fn jacobian_pattern(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        Some(self.pattern())
    }
    fn eval_jacobian(&mut self, _t: f64, _x: &[f64]) -> Result<()> {
        self.vals.clear();
        for i in 0..self.k.len() {
            if i > 0 {
                self.vals.push(self.k[i - 1]);
            }
            self.vals.push(-self.k[i]);
        }
        Ok(())
    }
    fn jacobian_times(&self, v: &[f64], y: &mut [f64]) {
        let (row_ptr, cols) = self.pattern();
        for i in 0..y.len() {
            y[i] = (row_ptr[i]..row_ptr[i + 1])
                .map(|p| self.vals[p] * v[cols[p]])
                .sum();
        }
    }
}

/// Bateman's solution of the chain from x(0) = e₁: x_n(t) = (∏_{i<n} k_i) Σ_{j≤n}
/// e^{-k_j t} / ∏_{l≤n, l≠j} (k_l − k_j).
fn bateman(k: &[f64], n: usize, t: f64) -> f64 {
    let prod: f64 = k[..n].iter().product();
    (0..=n)
        .map(|j| {
            let den: f64 = (0..=n).filter(|&l| l != j).map(|l| k[l] - k[j]).product();
            (-k[j] * t).exp() / den
        })
        .sum::<f64>()
        * prod
}

#[test]
fn sparse_and_dense_lu_and_differenced_jacobian_give_the_same_solution() {
    use super::integrator::LinearAlgebra;
    let k = vec![1.0, 1e4, 30.0, 1e3, 3.0];
    let x0 = [1.0, 0.0, 0.0, 0.0, 0.0];
    let rtol = 1e-6;
    let mut runs = Vec::new();
    for (assembled, linear) in [
        (true, LinearAlgebra::Sparse),
        (true, LinearAlgebra::Dense),
        (false, LinearAlgebra::Dense),
    ] {
        let cell = RefCell::new(Chain {
            k: k.clone(),
            vals: Vec::new(),
        });
        let tol = Tolerances {
            rtol,
            atol: vec![rtol; 5],
        };
        let mut pts = Vec::new();
        let counts = integrate(
            &cell,
            0.0,
            &x0,
            5.0,
            0.05,
            &tol,
            SolverChoice { assembled, linear },
            None,
            false,
            &mut |_, t, x| {
                pts.push((t, x.to_vec()));
                Ok(PointEnd::default())
            },
        )
        .unwrap();
        assert_eq!(counts.solver, Some(SolverChoice { assembled, linear }));
        runs.push(pts);
    }
    for pts in &runs {
        assert_eq!(pts.len(), 100);
        // The global error of BDF with a local tolerance of rtol (relative, and absolute rtol
        // on these O(1) states) over the few hundred steps: 100 rtol, as the tests above.
        for (t, x) in pts {
            for (n, xn) in x.iter().enumerate() {
                let e = bateman(&k, n, *t);
                assert!(
                    (xn - e).abs() <= 100.0 * rtol,
                    "x{n}({t}) = {xn}, Bateman {e}"
                );
            }
        }
    }
    // The sparse and the dense LU factorise the same Newton matrix: the same steps, the
    // solutions apart by round-off, far below the tolerance.
    for ((_, a), (_, b)) in runs[0].iter().zip(&runs[1]) {
        for (p, q) in a.iter().zip(b) {
            assert!((p - q).abs() <= 1e-3 * rtol, "sparse {p} vs dense {q}");
        }
    }
}

/// n states all driven by their sum, x_i' = −s Σ_j x_j, with its own (dense) Jacobian −s 𝟙𝟙ᵀ
/// (eigenvalues −n s and 0, n − 1 times), optionally with a NaN entry. For c s far above 1/ε
/// the Newton matrix I − c J rounds to c s 𝟙𝟙ᵀ, of rank one: singular to working precision at
/// every step size until h falls below ~1/(ε s). n = 120 makes faer's sparse LU take its
/// supernodal path (dense blocks), n = 2 its simplicial one.
struct AllCoupled {
    n: usize,
    s: f64,
    nan_entry: Option<usize>,
    vals: Vec<f64>,
}

impl Hybrid for AllCoupled {
    fn n_states(&self) -> usize {
        self.n
    }
    fn n_indicators(&self) -> usize {
        0
    }
    fn derivatives(&mut self, _t: f64, x: &[f64], dx: &mut [f64]) -> Result<()> {
        let d = -self.s * x.iter().sum::<f64>();
        dx.fill(d);
        Ok(())
    }
    fn indicators(&mut self, _t: f64, _x: &[f64], _z: &mut [f64]) -> Result<()> {
        Ok(())
    }
    fn completed_step(&mut self, _t: f64, _x: &[f64]) -> Result<StepEnd> {
        Ok(StepEnd::default())
    }
    fn event(&mut self, _t: f64, _x: &mut [f64]) -> Result<EventEnd> {
        Ok(EventEnd::default())
    }
    fn jacobian_pattern(&self) -> Option<(Vec<usize>, Vec<usize>)> {
        let n = self.n;
        let row_ptr = (0..=n).map(|i| i * n).collect();
        let cols = (0..n * n).map(|k| k % n).collect();
        Some((row_ptr, cols))
    }
    fn eval_jacobian(&mut self, _t: f64, _x: &[f64]) -> Result<()> {
        self.vals = vec![-self.s; self.n * self.n];
        if let Some(k) = self.nan_entry {
            self.vals[k] = f64::NAN;
        }
        Ok(())
    }
    fn jacobian_times(&self, v: &[f64], y: &mut [f64]) {
        let n = self.n;
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = (0..n).map(|j| self.vals[i * n + j] * v[j]).sum();
        }
    }
}

fn run_all_coupled(m: AllCoupled, linear: super::integrator::LinearAlgebra) -> Result<()> {
    let n = m.n;
    let cell = RefCell::new(m);
    let tol = Tolerances {
        rtol: 1e-6,
        atol: vec![1e-6; n],
    };
    let x0: Vec<f64> = (0..n).map(|i| 1.0 / (1.0 + i as f64)).collect();
    integrate(
        &cell,
        0.0,
        &x0,
        1.0,
        0.1,
        &tol,
        SolverChoice {
            assembled: true,
            linear,
        },
        None,
        false,
        &mut |_, _, _| Ok(PointEnd::default()),
    )
    .map(|_| ())
}

// Regression (issue 25): a Newton matrix singular to working precision, through faer's sparse
// LU (simplicial for n = 2; supernodal for the dense n = 120, faer taking that path above 40
// flops per entry of the factors, about n/2 for a dense block) and the dense one, must end the
// run with an error, not a panic, and in bounded time: diffsol cuts the step on every failed
// Newton iteration until c s falls below 1/ε, where the −n s mode asks for steps of ~1/s and
// the smallest step ends it.
#[test]
fn singular_newton_matrix_is_an_error_not_a_panic() {
    use super::integrator::LinearAlgebra;
    for n in [2, 120] {
        for linear in [LinearAlgebra::Sparse, LinearAlgebra::Dense] {
            let m = AllCoupled {
                n,
                s: 1e40,
                nan_entry: None,
                vals: Vec::new(),
            };
            let e = run_all_coupled(m, linear).unwrap_err().to_string();
            assert!(
                e.contains("singular to working precision"),
                "{n} {linear:?}: {e}"
            );
        }
    }
}

// Regression (issue 25): a NaN entry in a model's own Jacobian (its right-hand side finite)
// must be refused with an error naming it, before the LU, sparse or dense.
#[test]
fn nan_in_the_jacobian_is_an_error_not_a_panic() {
    use super::integrator::LinearAlgebra;
    for n in [2, 120] {
        for linear in [LinearAlgebra::Sparse, LinearAlgebra::Dense] {
            let m = AllCoupled {
                n,
                s: 1.0,
                nan_entry: Some(1),
                vals: Vec::new(),
            };
            let e = run_all_coupled(m, linear).unwrap_err().to_string();
            assert!(
                e.contains("Jacobian of the right-hand side is not finite") && e.contains("row 0"),
                "{n} {linear:?}: {e}"
            );
        }
    }
}
