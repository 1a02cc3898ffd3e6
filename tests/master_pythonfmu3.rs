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

/// PyRotor.fmu, exported by pythonfmu3 from tests/master_support/pyrotor.py into `d`.
fn build_pyrotor(d: &Path) -> std::path::PathBuf {
    let py = venv_python();
    std::fs::copy(
        repo().join("tests/master_support/pyrotor.py"),
        d.join("pyrotor.py"),
    )
    .unwrap();
    let o = std::process::Command::new(&py)
        .current_dir(d)
        .args(["-m", "pythonfmu3", "build", "-f", "pyrotor.py", "-d"])
        .arg(d)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "pythonfmu3 build failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let rotor = d.join("PyRotor.fmu");
    assert!(rotor.is_file());
    rotor
}

#[test]
fn pythonfmu3_rotor_rests_on_the_active_auxiliary_bearing() {
    let d = scratch("pythonfmu3");
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let rotor = build_pyrotor(&d);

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

/// The master library runs a Python FMU without changing the process environment (a change
/// while another thread reads it is undefined behaviour). The library is run in a child process
/// (this test binary, the test below) whose PYTHONPATH the parent sets up, as `aab`'s `main`
/// would; there a thread reads the environment all along the run.
#[test]
fn the_library_runs_a_python_fmu_without_touching_the_environment() {
    let d = scratch("pythonfmu3-env");
    let rotor = build_pyrotor(&d);
    let py = venv_python();
    let site = aab::fmu::python_env::site_packages_of(&py).expect("the venv's site-packages");
    let o = std::process::Command::new(std::env::current_exe().unwrap())
        .args([
            "--exact",
            "python_fmu_in_process",
            "--ignored",
            "--nocapture",
            "--test-threads",
            "1",
        ])
        .env("PYTHONPATH", &site)
        .env("AAB_PYTHON", &py)
        .env("AAB_TEST_PYROTOR", &rotor)
        .current_dir(repo())
        .output()
        .unwrap();
    let out = format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "{out}");
    assert!(out.contains("1 passed"), "the child ran the test: {out}");
}

#[test]
#[ignore = "run in a child process by the_library_runs_a_python_fmu_without_touching_the_environment"]
fn python_fmu_in_process() {
    use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
    let rotor = std::env::var_os("AAB_TEST_PYROTOR").expect("set by the parent test");
    let before = std::env::var_os("PYTHONPATH");
    let done = AtomicBool::new(false);
    let reads = AtomicU64::new(0);
    std::thread::scope(|scope| {
        let watcher = scope.spawn(|| {
            while !done.load(Ordering::Relaxed) {
                assert_eq!(
                    std::env::var_os("PYTHONPATH"),
                    before,
                    "the environment changed during the run"
                );
                reads.fetch_add(1, Ordering::Relaxed);
            }
        });
        let mut spec = aab::system::SystemSpec::default();
        spec.add_component("R", Path::new(&rotor)).unwrap();
        let result = aab::system::System::build(&spec, false).and_then(|mut sys| {
            let opts = aab::master::Options {
                progress: false,
                ..aab::master::Options::fixed(aab::master::Algorithm::GaussSeidel, 0.0, 0.01, 1e-4)
            };
            let record = sys.all_outputs();
            let mut rec = aab::master::Recording::default();
            aab::master::run(&mut sys, &record, &opts, &mut rec)
        });
        done.store(true, Ordering::Relaxed);
        watcher.join().unwrap();
        let stats = result.unwrap();
        assert_eq!(stats.accepted_steps, 100);
    });
    assert!(reads.load(Ordering::Relaxed) > 0);
    assert_eq!(std::env::var_os("PYTHONPATH"), before);
}
