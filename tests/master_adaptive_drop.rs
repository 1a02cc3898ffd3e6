//! The adaptive master on the rotor drop: what it locates and what it reports.

mod master_support;

use master_support::*;
use std::path::Path;

/// Writes the gentle drop's `drop.ssp` with `coupling` into `dir` (the demo itself kept short:
/// only the system file is wanted).
fn drop_ssp(dir: &Path, coupling: &str) -> std::path::PathBuf {
    let o = aab()
        .args(["demo", "--out", dir.to_str().unwrap()])
        .args(["--scenario", "gentle", "--coupling", coupling])
        .args(["--stop-time", "0.001", "--no-step-check", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    dir.join("drop.ssp")
}

/// The peak contact force of `aab simulate SSP ARGS` to 50 ms, from its drop summary.
fn peak(ssp: &Path, json: &Path, args: &[&str]) -> f64 {
    let o = aab()
        .arg("simulate")
        .arg(ssp)
        .args(["--stop-time", "0.05", "--quiet"])
        .args(args)
        .arg("--summary-json")
        .arg(json)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    s["drop"]["peak_contact_force_N"].as_f64().unwrap()
}

/// The bug: with the contract wiring and steps up to 1 ms, the rotor's first impact began and
/// ended inside one step, so every coupled signal (the contact forces, the bearings'
/// displacements) read 0 or its rest value at both ends, the master saw no contact event, and
/// the rotor hit a bearing held at its displacement of the step's start for the whole impact:
/// a peak of 1589 N, twice the converged 785 N. The rotor's in-step peak rising from 0 is now
/// an event, located like a coupled contact force's.
///
/// Reference: the interface-Jacobian drop at a fixed 2.5 µs, within 0.3 % of the converged
/// peak (the step ladder of docs/benchmarks.md: +0.65 % at 10 µs, −0.28 % at 5 µs). The
/// adaptive run locates the impact to its smallest step (0.1 µs) and keeps the change of every
/// coupled signal within 1e-3 of its scale per step, so its own error is a fraction of a per
/// cent; 1.5 % covers both and is 70 times smaller than the bug's +102 %.
#[test]
fn a_contact_inside_one_adaptive_step_is_located() {
    let d = scratch("adaptive_drop_hidden_contact");
    let contract = drop_ssp(&d.join("contract"), "contract");
    let ij = drop_ssp(&d.join("ij"), "interface-jacobian");
    let adaptive = peak(
        &contract,
        &d.join("adaptive.json"),
        &["--algorithm", "adaptive", "--step", "1e-3"],
    );
    // Without a summary the peaks are watched all the same: the largest recorded in-step peak
    // of the same run (the same steps) is the summary's, bit for bit.
    let csv = d.join("adaptive.csv");
    let o = aab()
        .arg("simulate")
        .arg(&contract)
        .args(["--stop-time", "0.05", "--quiet", "--algorithm", "adaptive"])
        .args(["--step", "1e-3", "--output", csv.to_str().unwrap()])
        .args(["--record", "rotor.auxBearingA.peakContactForce"])
        .args(["--record", "rotor.auxBearingB.peakContactForce"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let (_, rows) = read_csv(&csv);
    let largest = rows
        .iter()
        .flat_map(|r| r[1..].iter().copied())
        .fold(f64::NEG_INFINITY, f64::max);
    assert_eq!(largest, adaptive);
    let reference = peak(&ij, &d.join("reference.json"), &["--step", "2.5e-6"]);
    let dev = (adaptive - reference).abs() / reference;
    assert!(
        dev < 0.015,
        "adaptive peak {adaptive} N against {reference} N ({:.2} %)",
        100.0 * dev
    );
}

/// The default `drop.ssp` (interface-Jacobian wiring, its 10 µs step and its `maxStep`) under
/// `--algorithm adaptive` with no other flag steps on the dyadic ladder: long steps while the
/// rotor is levitated (out of contact), the impact on the base rung, where the bearing's
/// prediction is for the step the rotor takes. Its peak is then the fixed 10 µs run's, which
/// is within 1 % of the converged one (+0.65 %, docs/benchmarks.md).
///
/// Reference: the same file at a fixed 2.5 µs (within 0.3 % of the converged peak, the step
/// table of docs/benchmarks.md); 1 % is the accuracy the 10 µs step is chosen for. The ladder
/// reaches the fixed 10 µs run's peak to 1e-5 (measured: 790.3710 N against 790.3703 N; the
/// steps before the impact differ, the contact itself is on the same 10 µs steps).
#[test]
fn the_default_drop_ssp_adaptive_steps_long_out_of_contact_and_keeps_the_peak() {
    let d = scratch("adaptive_drop_ladder");
    let ij = drop_ssp(&d.join("ij"), "interface-jacobian");
    let json = d.join("ladder.json");
    let ladder = peak(&ij, &json, &["--algorithm", "adaptive"]);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    let largest = s["max_step_taken"].as_f64().unwrap();
    assert!(largest > 1e-4, "long steps out of contact: {largest}");
    assert!(
        s["steps"].as_u64().unwrap() < 5000,
        "fewer steps than 5000 fixed ones: {s}"
    );
    let fixed = peak(&ij, &d.join("fixed.json"), &[]);
    assert!(
        (ladder - fixed).abs() < 1e-5 * fixed,
        "ladder {ladder} N, fixed 10 µs {fixed} N"
    );
    let reference = peak(&ij, &d.join("reference.json"), &["--step", "2.5e-6"]);
    let dev = (ladder - reference).abs() / reference;
    assert!(
        dev < 0.01,
        "ladder peak {ladder} N against {reference} N ({:.2} %)",
        100.0 * dev
    );
}
