//! RotorAMB.fmu as Model Exchange: fmpy integrates the rotor's ODE with CVode, in FMI 3.0 and
//! FMI 2.0, for a drop onto fixed auxiliary bearings (displacement inputs 0), and meets our own
//! Co-Simulation engine at a small step: first contact time and peak contact forces, within
//! bounds derived from CVode's tolerance. `fmpy validate` passes for both descriptions.

mod fmu_common;
use fmu_common::*;

use aab_rotor::{RotorAmb, RotorInput, RotorParams, G0};
use std::path::PathBuf;
use std::process::Command;

fn fmus() -> [(&'static str, PathBuf); 2] {
    let fmi2 = repo().join("target/fmu/fmi2/RotorAMB.fmu");
    assert!(fmi2.exists(), "run `bash scripts/build-fmus.sh` first");
    [("FMI 3.0", fmu_path("RotorAMB")), ("FMI 2.0", fmi2)]
}

#[test]
fn fmpy_validate_passes_for_both_versions() {
    for (version, fmu) in fmus() {
        let out = Command::new(repo().join(".venv/bin/fmpy"))
            .arg("validate")
            .arg(&fmu)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{version}: {text}");
        assert!(text.contains("No problems found"), "{version}: {text}");
    }
}

/// CVode's relative tolerance for the runs (absolute: this times each state's nominal).
const RTOL: f64 = 1e-6;
/// Output interval of fmpy and step of the Co-Simulation reference [s]: both sample the
/// contact force on the same grid.
const GRID: f64 = 1e-6;
const NAMES: [&str; 4] = [
    "auxBearingA.gap",
    "auxBearingB.gap",
    "auxBearingA.normalForce",
    "auxBearingB.normalForce",
];

/// What the comparison reads from a run: first contact time at A, peak normal forces at A, B.
#[derive(Debug)]
struct Drop {
    onset: f64,
    peak: [f64; 2],
}

fn fmpy_me(fmu: &PathBuf, stop: f64, start_values: &str) -> Drop {
    let dir = std::env::temp_dir().join(format!("aab-fmpy-me-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join(format!("{}.csv", fmu.parent().unwrap().ends_with("fmi2")));
    let st = Command::new(repo().join(".venv/bin/python"))
        .arg(repo().join("tests/python/fmpy_me.py"))
        .arg(fmu)
        .arg(stop.to_string())
        .arg(GRID.to_string())
        .arg(RTOL.to_string())
        .arg(&out)
        .args(NAMES)
        .env("AAB_FMPY_START_VALUES", start_values)
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let rows: Vec<Vec<f64>> = std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    let _ = std::fs::remove_file(&out);
    assert!(
        rows.len() > (stop / GRID) as usize,
        "one row per output point at least"
    );
    // CVode lands on the root of the gap indicator (the event row, recorded by fmpy) to a few
    // ulp of t: the gap there is of order 1e-17 m; 1e-12 m is 1e-11 s of the 0.1 m/s approach.
    let onset = rows
        .iter()
        .find(|r| r[1] <= 1e-12)
        .expect("the rotor reaches bearing A")[0];
    let peak = [
        rows.iter().map(|r| r[3]).fold(0.0, f64::max),
        rows.iter().map(|r| r[4]).fold(0.0, f64::max),
    ];
    Drop { onset, peak }
}

/// The Co-Simulation engine at the grid step, with substeps small enough that its own error
/// is far below the comparison's bounds: contactStep 10 ns, (ω_c Δt)² ≈ 1e-7 of the force;
/// maxStep 0.1 µs, so that a time event inside a substep is put on a tick of 3 ns. The onset
/// is interpolated linearly between the two samples around it (error h² g/(8 v) ≈ 1e-11 s).
fn cs(params: &RotorParams, stop: f64) -> Drop {
    let p = RotorParams {
        solver_max_step: 1e-7,
        solver_contact_step: 1e-8,
        ..params.clone()
    };
    let mut r = RotorAmb::new(&p).unwrap();
    let input = RotorInput::default();
    let n = (stop / GRID).round() as usize;
    let gap = |r: &RotorAmb| {
        let d = r.output().rotor_displacement[0];
        p.clearance - d[0].hypot(d[1])
    };
    let (mut onset, mut peak, mut z0) = (None, [0.0f64; 2], gap(&r));
    for k in 0..n {
        r.step(&input, k as f64 * GRID, GRID).unwrap();
        let t = (k + 1) as f64 * GRID;
        let z = gap(&r);
        if onset.is_none() && z <= 0.0 {
            onset = Some(t - GRID * z / (z - z0));
        }
        z0 = z;
        for (peak, f) in peak.iter_mut().zip(r.output().normal_force) {
            *peak = peak.max(f);
        }
    }
    Drop {
        onset: onset.expect("the rotor reaches bearing A"),
        peak,
    }
}

/// Bounds from CVode's tolerance: its error control keeps the local error at RTOL relative
/// (absolute RTOL × nominal), and the global error of this neutral, lightly damped system
/// within a decade of it (measured: at most 0.4 and 3.4 of the RTOL terms below).
/// * The first contact time is a relative tolerance on the fall time T: 10 RTOL T.
/// * The peak force follows the penetration, so its relative error is the position error at
///   the contact, RTOL times the clearance (the scale of the modal nominals), over the peak
///   penetration δ_peak (eq. (3)-(4) at the peak force): 10 RTOL c/δ_peak. Both runs sample
///   the force on the same grid, at onsets 1e-8 s apart, so the sampling adds nothing
///   measurable.
fn assert_agree(case: &str, version: &str, me: &Drop, cs: &Drop, params: &RotorParams) {
    let model = aab_rotor::model::Model::new(params).unwrap();
    let dt = (me.onset - cs.onset).abs();
    let dt_tol = 10.0 * RTOL * cs.onset;
    println!(
        "{case}, {version}: first contact ME {:.9} s, CS {:.9} s: {dt:.2e} s (bound {dt_tol:.2e})",
        me.onset, cs.onset
    );
    assert!(
        dt <= dt_tol,
        "{case}, {version}: first contact {me:?} vs {cs:?}"
    );
    for b in 0..2 {
        let delta = model.law.hertz.penetration(cs.peak[b]);
        let rel = (me.peak[b] - cs.peak[b]).abs() / cs.peak[b];
        let tol = 10.0 * RTOL * params.clearance / delta;
        println!(
            "{case}, {version}: peak normal force {} ME {:.4} N, CS {:.4} N: {rel:.2e} (bound \
             {tol:.2e}, δ_peak {delta:.3e} m)",
            ["A", "B"][b],
            me.peak[b],
            cs.peak[b]
        );
        assert!(cs.peak[b] > 100.0, "{case}: the drop must hit bearing {b}");
        assert!(rel <= tol, "{case}, {version}: peak {b}: {me:?} vs {cs:?}");
    }
}

/// The AMBs off from the start: the rotor falls through the clearance and bounces on A and B.
#[test]
fn model_exchange_drop_matches_co_simulation() {
    let params = RotorParams {
        amb_failure_time: 0.0,
        ..Default::default()
    };
    let stop = 12e-3;
    let reference = cs(&params, stop);
    for (version, fmu) in fmus() {
        let me = fmpy_me(&fmu, stop, "amb.failureTime=0");
        assert_agree("drop", version, &me, &reference, &params);
    }
}

/// The time events: the AMBs fail at 1 ms, a 2 g downward shock acts from 3 ms for 6 ms (the
/// rotor meets the bearings during it). The event times lie off fmpy's output grid: for an
/// event on an output point fmpy asks CVode for the next point 1e-19 s away, which CVode
/// refuses ("tout too close to t0"). They lie inside a tick of the engine too: the engine
/// takes the body acceleration at a substep's end with the shock acting when the shock starts
/// exactly there, and so ramps the shock in over that substep, which puts the start up to half
/// a substep early (1.4e-7 s on the onset here for a start mid-way in a 1 µs substep).
#[test]
fn model_exchange_drop_with_time_events_matches_co_simulation() {
    let params = RotorParams {
        amb_failure_time: 1.00013e-3,
        shock_acceleration: -2.0 * G0,
        shock_start: 3.00021e-3,
        shock_duration: 6e-3,
        ..Default::default()
    };
    let stop = 10e-3;
    let reference = cs(&params, stop);
    let start = format!(
        "amb.failureTime={:?},shock.acceleration={:?},shock.start={:?},shock.duration={:?}",
        params.amb_failure_time,
        params.shock_acceleration,
        params.shock_start,
        params.shock_duration
    );
    for (version, fmu) in fmus() {
        let me = fmpy_me(&fmu, stop, &start);
        assert_agree("time events", version, &me, &reference, &params);
    }
}
