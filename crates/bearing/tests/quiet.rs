//! Long exact substeps in quiet phases (`aab_bearing::quiet`): a long step where nothing can
//! change a mode is the same interval on the 5 µs event grid to round-off, and a switch inside
//! a would-be long substep (a force that arrives, a slow drift into saturation) is not skipped.
use aab_bearing::engine::H_SUB_MAX;
use aab_bearing::*;

fn input(fx: f64, fy: f64) -> BearingInput {
    BearingInput {
        contact_force: [fx, fy],
        actuator_disturbance: [0.0; 4],
    }
}

fn pid() -> BearingParams {
    BearingParams {
        control_on: true,
        ..BearingParams::default()
    }
}

/// `b` advanced by `h` in steps of the event grid (5 µs each: one substep, never a long one).
fn on_the_grid(b: &ActiveAuxiliaryBearing, u: &BearingInput, h: f64) -> ActiveAuxiliaryBearing {
    let mut g = b.clone();
    let n = (h / H_SUB_MAX).round() as usize;
    for _ in 0..n {
        g.step(u, H_SUB_MAX).unwrap();
    }
    assert_eq!(g.long_substeps_taken(), b.long_substeps_taken());
    g
}

/// The largest difference of the physical states of both axes relative to the largest entry
/// of each component over both (so that a component of small size is compared at its size).
fn rel_diff(a: &ActiveAuxiliaryBearing, b: &ActiveAuxiliaryBearing) -> f64 {
    let mut worst = 0.0f64;
    for axis in 0..2 {
        let (x, y) = (
            a.axis_state(axis).unwrap().to_vec(),
            b.axis_state(axis).unwrap().to_vec(),
        );
        let scale = x
            .iter()
            .chain(&y)
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(f64::MIN_POSITIVE);
        for (p, q) in x.iter().zip(&y) {
            worst = worst.max((p - q).abs() / scale);
        }
    }
    worst
}

/// Tolerance of a long step against the grid: the grid's 2^k updates each round off by about
/// cond(V) ε of the state (cond(V) ≤ 1e3 for the default parameters, `tests/modal.rs`), the
/// long one once; 2^12 grid updates give ≈ 4e3 · 1e3 · 2.2e-16 ≈ 1e-9 of the state's size,
/// and a settled state's size is its equilibrium's (the transient has decayed).
const TOL: f64 = 1e-8;

/// At rest (PID on, a load the preload holds) a step of 4096 substeps takes long substeps and
/// ends where the grid ends, to round-off, in the same mode.
#[test]
fn a_long_quiet_step_is_the_grid_to_round_off() {
    let mut b = ActiveAuxiliaryBearing::new(&pid()).unwrap();
    let u = input(300.0, -200.0);
    // Let the transient of the load settle (50 ms, far beyond its slowest decay).
    b.step(&u, 0.05).unwrap();
    let h = 4096.0 * H_SUB_MAX;
    let grid = on_the_grid(&b, &u, h);
    let before = b.long_substeps_taken();
    b.step(&u, h).unwrap();
    assert!(
        b.long_substeps_taken() > before,
        "the settled step took no long substep"
    );
    assert!(
        b.long_substeps_taken() - before <= 4096 / 8,
        "{} long substeps for 4096 grid substeps",
        b.long_substeps_taken() - before
    );
    assert_eq!(b.regimes(), grid.regimes());
    let d = rel_diff(&b, &grid);
    assert!(d < TOL, "long step off the grid by {d:e} of the state");
}

/// A force that arrives (beyond the preload: a plug lifts off) while the bearing is at rest: the
/// step of its arrival takes the grid where the bound fails, so the switch is located as on the
/// grid (same mode at the end, the same state to round-off) and not skipped by a long substep.
#[test]
fn a_force_that_arrives_is_not_skipped() {
    let mut b = ActiveAuxiliaryBearing::new(&pid()).unwrap();
    b.step(&input(0.0, 0.0), 0.05).unwrap();
    let quiet = b.regimes();
    let push = input(0.0, 4000.0);
    let h = 1024.0 * H_SUB_MAX;
    let grid = on_the_grid(&b, &push, h);
    assert_ne!(grid.regimes(), quiet, "the push should change the mode");
    b.step(&push, h).unwrap();
    assert_eq!(b.regimes(), grid.regimes());
    let d = rel_diff(&b, &grid);
    assert!(d < TOL, "off the grid by {d:e}");
}

/// A slow drift into the end stop: a load that grows by 5 % of itself per step of 82 ms (each
/// 2^14 grid substeps) pushes the bearing slowly to its housing's end stop (at 200 µm, which
/// the default bearing reaches under about 3.5 kN). Far from it the steps take long
/// substeps; as it nears, the bound fails and the grid locates the switch: the end stop is
/// reached in the same step as on the grid, every step before agrees in mode, and the state
/// after it is the grid's to round-off.
#[test]
fn a_slow_drift_into_the_end_stop_is_not_skipped() {
    let mut b = ActiveAuxiliaryBearing::new(&pid()).unwrap();
    let mut g = b.clone();
    let h = 16384.0 * H_SUB_MAX;
    let mut stopped_at = None;
    for k in 0..80 {
        let u = input(0.0, 300.0 * 1.05f64.powi(k));
        g = on_the_grid(&g, &u, h);
        b.step(&u, h).unwrap();
        assert_eq!(b.regimes(), g.regimes(), "step {k}");
        if g.regimes().iter().any(|m| m.stop != 0) {
            stopped_at = Some(k);
            break;
        }
    }
    assert!(stopped_at.is_some(), "the load should reach the end stop");
    assert!(b.long_substeps_taken() > 0, "no long substep on the way");
    let d = rel_diff(&b, &g);
    assert!(d < TOL, "off the grid by {d:e}");
}
