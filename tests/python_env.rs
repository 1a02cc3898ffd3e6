//! The master library runs a Python FMU without changing the process environment: a change
//! while another thread reads it is undefined behaviour, so PYTHONPATH is set by `aab`'s `main`
//! before any thread starts (src/fmu/python_env.rs), never by the library.
//!
//! Without the test harness (`harness = false`): the test must start single-threaded to set up
//! the environment soundly, which the harness's threads forbid. The binary runs twice: as the
//! parent it builds a pythonfmu3 FMU and starts itself with the venv's site-packages on
//! PYTHONPATH (set for the child by the parent, the way `main` would); as the child it loads,
//! instantiates and runs that FMU through the library while a second thread reads PYTHONPATH
//! throughout, and fails if it ever changes.

mod master_support;

use master_support::*;
use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

const CHILD: &str = "AAB_TEST_PYTHON_ENV_FMU";

fn parent() {
    let d = scratch("python_env");
    let rotor = pythonfmu3_rotor(&d);
    let py = venv_python();
    let site = aab_master::site_packages_of(&py).expect("the venv's site-packages");
    let o = std::process::Command::new(std::env::current_exe().unwrap())
        .env("PYTHONPATH", &site)
        .env("AAB_PYTHON", &py)
        .env(CHILD, &rotor)
        .current_dir(repo())
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "child: {}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.contains("child: 100 steps"), "{out}");
    println!("{}", out.trim());
}

fn child(rotor: &Path) {
    let before = std::env::var_os("PYTHONPATH");
    let done = AtomicBool::new(false);
    let reads = AtomicU64::new(0);
    // The watcher reads once before the run starts (the barrier), so that "it ran" does not
    // depend on how the threads are scheduled.
    let started = std::sync::Barrier::new(2);
    let stats = std::thread::scope(|scope| {
        let watcher = scope.spawn(|| {
            let first = std::env::var_os("PYTHONPATH");
            reads.fetch_add(1, Ordering::Relaxed);
            started.wait();
            assert_eq!(first, before, "the environment changed before the run");
            while !done.load(Ordering::Relaxed) {
                assert_eq!(
                    std::env::var_os("PYTHONPATH"),
                    before,
                    "the environment changed during the run"
                );
                reads.fetch_add(1, Ordering::Relaxed);
            }
        });
        started.wait();
        let mut spec = aab_master::SystemSpec::default();
        spec.add_component("R", rotor).unwrap();
        let result = aab_master::System::build(&spec, false).and_then(|mut sys| {
            let opts = aab_master::Options {
                progress: false,
                ..aab_master::Options::fixed(aab_master::Algorithm::GaussSeidel, 0.0, 0.01, 1e-4)
            };
            let record = sys.all_outputs();
            let mut rec = aab_master::Recording::default();
            aab_master::run(&mut sys, &record, &opts, &mut rec)
        });
        done.store(true, Ordering::Relaxed);
        watcher.join().expect("the environment stayed the same");
        result.expect("the Python FMU runs in-process")
    });
    assert_eq!(stats.accepted_steps, 100);
    assert!(reads.load(Ordering::Relaxed) > 0, "the watcher ran");
    assert_eq!(std::env::var_os("PYTHONPATH"), before);
    println!(
        "child: {} steps, PYTHONPATH read {} times while the library ran, never changed",
        stats.accepted_steps,
        reads.load(Ordering::Relaxed)
    );
}

fn main() {
    match std::env::var_os(CHILD) {
        Some(rotor) => child(Path::new(&rotor)),
        None => {
            parent();
            println!("test python_env ... ok");
        }
    }
}
