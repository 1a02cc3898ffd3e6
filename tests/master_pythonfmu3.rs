//! A third-party rotor, exported with PyPI's pythonfmu3 (its binary needs libpython from the
//! host: the master detects that and preloads it), co-simulates with our ActiveAuxiliaryBearing
//! FMU through `aab` and gives the physically expected answer: at rest the rotor's weight m g
//! presses on the bearing, and the bearing sits where the bearing alone sits under that force.

mod master_support;

use master_support::*;
use std::path::Path;

fn last_row(path: &Path) -> (Vec<String>, Vec<f64>) {
    let (h, rows) = read_csv(path);
    (h, rows.last().unwrap().clone())
}

/// Settled displacement.y of the bearing alone under a constant contactForce.y.
fn bearing_alone(dir: &Path, bearing: &Path, force_y: f64) -> f64 {
    let out = dir.join(format!("alone{force_y}.csv"));
    let o = aab()
        .args([
            "simulate",
            "--fmu",
            &format!("A={}", bearing.display()),
            "--set",
            &format!("A.contactForce.y={force_y}"),
            "--stop-time",
            "0.3",
            "--step",
            "1e-5",
            "--output-interval",
            "1e-3",
            "--record",
            "A.displacement.y",
            "--output",
            out.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    last_row(&out).1[1]
}

#[test]
fn pythonfmu3_rotor_rests_on_the_active_auxiliary_bearing() {
    let d = scratch("pythonfmu3");
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let rotor = pythonfmu3_rotor(&d);

    let (mass, g, clearance, kc) = (10.0, 9.81, 0.5e-3, 2.0e7);
    let weight = mass * g;
    let out = d.join("coupled.csv");
    let mut args: Vec<String> = vec![
        "simulate".into(),
        "--fmu".into(),
        format!("R={}", rotor.display()),
        "--fmu".into(),
        format!("A={}", bearing.display()),
        "--stop-time".into(),
        "0.3".into(),
        "--step".into(),
        "1e-5".into(),
        "--output-interval".into(),
        "1e-3".into(),
        "--output".into(),
        out.to_string_lossy().into_owned(),
    ];
    for ax in ["x", "y"] {
        for (from, to) in [
            (
                format!("R.auxBearingA.contactForce.{ax}"),
                format!("A.contactForce.{ax}"),
            ),
            (
                format!("A.displacement.{ax}"),
                format!("R.auxBearingA.displacement.{ax}"),
            ),
            (
                format!("A.velocity.{ax}"),
                format!("R.auxBearingA.velocity.{ax}"),
            ),
        ] {
            args.push("--connect".into());
            args.push(format!("{from}={to}"));
        }
    }
    let o = aab().args(&args).output().unwrap();
    assert!(o.status.success(), "aab failed: {}", stderr(&o));
    let (h, rows) = read_csv(&out);
    let last = rows.last().unwrap();
    let get = |n: &str| {
        last[h
            .iter()
            .position(|x| x == n)
            .unwrap_or_else(|| panic!("{n}"))]
    };

    // The rotor dropped onto the bearing (it started touching, at rest) and came to rest:
    // the force on the bearing is the weight, straight down.
    let fy = get("R.auxBearingA.contactForce.y");
    let fx = get("R.auxBearingA.contactForce.x");
    assert!(
        (fy + weight).abs() < 1e-3 * weight,
        "contact force {fy} vs weight {weight}"
    );
    assert!(fx.abs() < 1e-6 * weight, "no sideways force: {fx}");
    let peak = column(&h, &rows, "R.auxBearingA.contactForce.y")
        .iter()
        .fold(0.0f64, |m, v| m.max(-v));
    assert!(
        peak > 1.05 * weight,
        "an impact transient before rest: peak {peak}"
    );

    // The bearing's static stiffness, measured on the bearing alone at two forces.
    let d1 = bearing_alone(&d, &bearing, -0.5 * weight);
    let d2 = bearing_alone(&d, &bearing, -1.5 * weight);
    let k_static = weight / (d1 - d2);
    assert!(k_static > 0.0);
    let expected = d1 + (d2 - d1) * 0.5; // the response at the weight, by linearity
    let dy = get("A.displacement.y");
    eprintln!(
        "pythonfmu3 rotor: force {fy:.6} N (weight {weight} N), bearing y {dy:e} m, \
         alone {expected:e} m, static stiffness {k_static:e} N/m"
    );
    assert!(
        (dy - expected).abs() < 2e-3 * expected.abs(),
        "bearing displacement {dy:e} vs force/static stiffness {expected:e}"
    );
    // The rotor sits one clearance plus the contact deflection below the bearing centre.
    let yr = get("R.rotorA.y");
    let want = dy - clearance - weight / kc;
    assert!(
        (yr - want).abs() < 1e-3 * weight / kc,
        "rotor y {yr:e} vs {want:e}"
    );
}
