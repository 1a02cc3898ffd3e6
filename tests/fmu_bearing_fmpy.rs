//! fmpy, the reference FMI tool for Python, validates ActiveAuxiliaryBearing.fmu and
//! simulates it in Co-Simulation; its outputs match the Rust engine driven directly with the
//! same input. Also: independent instances, bit-identical reruns, FMU-state round trips.

mod fmu_common;
use fmu_common::*;

use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use std::process::Command;

const NAME: &str = "ActiveAuxiliaryBearing";

#[test]
fn fmpy_validate_finds_no_problem() {
    let out = Command::new(repo().join(".venv/bin/fmpy"))
        .arg("validate")
        .arg(fmu_path(NAME))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("No problems found"), "{text}");
}

/// Contact force of the test: a 2 kN half-sine of 1 ms from 0.5 ms on, along x, and a
/// steady 300 N along y (the axes see different inputs, so a swapped axis would show).
fn force(t: f64) -> [f64; 2] {
    let fx = if (5e-4..1.5e-3).contains(&t) {
        2000.0 * (std::f64::consts::PI * (t - 5e-4) / 1e-3).sin()
    } else {
        0.0
    };
    [fx, 300.0]
}

#[test]
fn fmpy_simulation_matches_the_rust_engine_at_three_steps() {
    let stop: f64 = 4e-3;
    for h in [1e-6f64, 1e-5, 1e-4] {
        let n = (stop / h).round() as usize;
        let names = [
            "displacement.x",
            "displacement.y",
            "actuator.xNeg.displacement",
        ];
        let rows = fmpy_simulate(
            NAME,
            h,
            stop,
            &["contactForce.x", "contactForce.y"],
            |t| force(t).to_vec(),
            &names,
            "",
        );

        let mut engine = ActiveAuxiliaryBearing::new(&BearingParams::default()).unwrap();
        let mut worst = 0.0f64;
        let mut scale = 0.0f64;
        for (k, row) in rows.iter().enumerate() {
            let out = engine.output();
            let ours = [
                out.displacement[0],
                out.displacement[1],
                out.actuator_displacement[0],
            ];
            for j in 0..3 {
                worst = worst.max((row[1 + j] - ours[j]).abs());
                if std::env::var("DBG").is_ok() && k % (n / 8) == 0 {
                    println!("k={k} j={j} fmpy={} rust={}", row[1 + j], ours[j]);
                }
                scale = scale.max(ours[j].abs());
            }
            if k < n {
                let input = BearingInput {
                    contact_force: force(k as f64 * h),
                    actuator_disturbance: [0.0; 4],
                };
                engine.step(&input, h).unwrap();
            }
        }
        // Same binary arithmetic on both sides; the only difference is fmpy interpolating the
        // input table at its own time grid, which at the table's nodes reproduces the values
        // up to the rounding of t (1 ulp, ~1e-16 relative in the force). Measured: 1e-13 of
        // the peak; 1e-10 leaves room for that rounding and still catches any real mismatch
        // (a one-step input shift is ~1e-3 of the peak).
        println!("h = {h:e}: max |fmpy - rust| = {worst:e} (peak {scale:e})");
        assert!(scale > 1e-6, "the input must move the bearing");
        assert!(
            worst <= 1e-10 * scale,
            "h = {h:e}: {worst:e} vs peak {scale:e}"
        );
    }
}

fn run(i: &Inst, f: u32, x: u32, t0: f64, steps: usize, h: f64) -> Vec<u64> {
    (0..steps)
        .map(|k| {
            let t = t0 + k as f64 * h;
            assert_eq!(i.set(&[f], &[force(t)[0]]), OK);
            assert_eq!(i.step(t, h), OK, "{:?}", i.messages());
            i.get(&[x]).1[0].to_bits()
        })
        .collect()
}

#[test]
fn instances_are_independent_and_reruns_bit_identical() {
    let fmu = Fmu::load(NAME);
    let (f, x) = (fmu.vr("contactForce.x"), fmu.vr("displacement.x"));
    let a = fmu.instantiate("a");
    let b = fmu.instantiate("b");
    // b's bearing is twice as heavy.
    assert_eq!(b.set(&[fmu.vr("bearing.mass")], &[0.36]), OK);
    a.init();
    b.init();
    // Interleaved stepping: a and b must not see each other.
    let mut ra = Vec::new();
    let mut rb = Vec::new();
    for k in 0..200 {
        ra.extend(run(&a, f, x, k as f64 * 1e-5, 1, 1e-5));
        rb.extend(run(&b, f, x, k as f64 * 1e-5, 1, 1e-5));
    }
    assert_ne!(ra, rb, "different parameters must give different results");
    let a2 = fmu.instantiate("a2");
    a2.init();
    assert_eq!(
        run(&a2, f, x, 0.0, 200, 1e-5),
        ra,
        "same run twice: bit-identical"
    );
}

#[test]
fn fmu_state_round_trips_are_bit_identical() {
    let fmu = Fmu::load(NAME);
    let (f, x) = (fmu.vr("contactForce.x"), fmu.vr("displacement.x"));
    let i = fmu.instantiate("a");
    i.init();
    run(&i, f, x, 0.0, 80, 1e-5);
    let s = i.get_state();
    let first = run(&i, f, x, 80e-5, 100, 1e-5);
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i, f, x, 80e-5, 100, 1e-5), first);
    // Serialised, into a fresh instance.
    let bytes = i.serialize(s);
    let j = fmu.instantiate("fresh");
    let (st, s2) = j.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", j.messages());
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(run(&j, f, x, 80e-5, 100, 1e-5), first);
    assert_eq!(i.free_state(s), OK);
    assert_eq!(j.free_state(s2), OK);
    // A freed state is no longer accepted.
    assert_eq!(i.set_state(s), ERROR);
}
