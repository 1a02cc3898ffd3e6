//! FMU-level benchmarks through the C ABI of the built `.so` (loaded by the master's importer,
//! `aab_master::fmu`, whose calls are thin wrappers over the FMI 3.0 functions):
//! - `bearing_do_step/{1us,10us,100us}`: one `fmi3DoStep` of ActiveAuxiliaryBearing;
//! - `rotor_do_step/{free,contact}`: one `fmi3DoStep` of RotorAMB at 1 µs, levitated (AMBs on)
//!   and in contact after a drop (`contact` restores the FMU state before every step; the
//!   restore alone is `rotor_restore_state`, subtract it);
//! - `coupled_step/{rigid,pid}`: one Gauss-Seidel communication step of the rotor drop at 1 µs
//!   through `aab_master::run` (slope of run time against step count, so the set-up and the
//!   initialisation drop out);
//! - `instantiate_initialise/{bearing,rotor}`: instantiate + enter/exit initialisation mode.
//!
//! Needs `target/fmu/*.fmu` (`bash scripts/build-fmus.sh`), or `AAB_FMU_DIR`.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant};

use aab_drop::case_spec;
use aab_drop::{Case, Coupling, Settings};
use aab_master::{Algorithm, Fmu, Instance, Options, Sink, System, Value, VarRef, VarType};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, SamplingMode};

fn fmu_dir() -> PathBuf {
    std::env::var_os("AAB_FMU_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("target/fmu"))
}

fn load(name: &str) -> Arc<Fmu> {
    let p = fmu_dir().join(format!("{name}.fmu"));
    Fmu::load(&p).unwrap_or_else(|e| panic!("{}: {e} (run scripts/build-fmus.sh)", p.display()))
}

fn vr(i: &Instance, name: &str) -> u32 {
    i.md()
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

/// Instantiate, set Float64 values, initialise.
fn started(fmu: &Arc<Fmu>, params: &[(&str, f64)]) -> Instance {
    let mut i = Instance::new(fmu.clone(), "bench", false).expect("instantiate");
    for &(n, v) in params {
        let r = vr(&i, n);
        i.set(VarType::Float64, &[r], &[Value::Float(v)])
            .expect("set");
    }
    i.enter_initialization_mode(0.0, None).expect("enter init");
    i.exit_initialization_mode().expect("exit init");
    i
}

fn bearing_do_step(c: &mut Criterion) {
    let fmu = load("ActiveAuxiliaryBearing");
    let mut g = c.benchmark_group("bearing_do_step");
    for (label, h) in [("1us", 1e-6), ("10us", 1e-5), ("100us", 1e-4)] {
        let mut i = started(&fmu, &[("contactForce.y", -100.0)]);
        let mut t = 0.0;
        g.bench_function(label, |b| {
            b.iter(|| {
                i.do_step(t, h, true).expect("step");
                t += h;
            })
        });
    }
    g.finish();
}

/// Step a dropped rotor (fixed bearings) until it touches; returns the instance in contact.
fn rotor_in_contact(fmu: &Arc<Fmu>, h: f64) -> (Instance, f64) {
    let mut i = started(fmu, &[("amb.failureTime", 0.0)]);
    let fa = vr(&i, "auxBearingA.contactForce.y");
    let fb = vr(&i, "auxBearingB.contactForce.y");
    let mut out = Vec::new();
    let mut t = 0.0;
    for _ in 0..2_000_000 {
        i.do_step(t, h, true).expect("step");
        t += h;
        i.get(VarType::Float64, &[fa, fb], &mut out).expect("get");
        if out.iter().any(|v| v.as_f64() != 0.0) {
            return (i, t);
        }
    }
    panic!("the dropped rotor never touched");
}

fn rotor_do_step(c: &mut Criterion) {
    let fmu = load("RotorAMB");
    let h = 1e-6;
    let mut g = c.benchmark_group("rotor_do_step");
    {
        let mut i = started(&fmu, &[]);
        let mut t = 0.0;
        g.bench_function("free", |b| {
            b.iter(|| {
                i.do_step(t, h, true).expect("step");
                t += h;
            })
        });
    }
    let (mut i, t) = rotor_in_contact(&fmu, h);
    i.save_state(0).expect("save");
    g.bench_function("contact", |b| {
        b.iter(|| {
            i.restore_state(0).expect("restore");
            i.do_step(t, h, false).expect("step");
        })
    });
    g.finish();
    c.bench_function("rotor_restore_state", |b| {
        b.iter(|| i.restore_state(0).expect("restore"))
    });
}

struct Null;
impl Sink for Null {
    fn header(&mut self, _: &[VarRef]) -> aab_master::Result<()> {
        Ok(())
    }
    fn row(&mut self, _: f64, _: &[Value]) -> aab_master::Result<()> {
        Ok(())
    }
}

fn coupled_step(c: &mut Criterion) {
    let dir = fmu_dir();
    let (rotor, bearing) = (
        dir.join("RotorAMB.fmu"),
        dir.join("ActiveAuxiliaryBearing.fmu"),
    );
    let h = 1e-6;
    let mut g = c.benchmark_group("coupled_step");
    g.sampling_mode(SamplingMode::Linear)
        .sample_size(10)
        .measurement_time(Duration::from_secs(20));
    for case in [Case::Rigid, Case::Pid] {
        let settings = Settings {
            failure_time: 0.0,
            stop_time: 1.0,
            step: h,
            output_interval: h,
            algorithm: Algorithm::GaussSeidel,
            tolerance: aab_master::DEFAULT_TOLERANCE,
            coupling: Coupling::Contract,
        };
        let spec = case_spec(case, &rotor, &bearing, &settings);
        g.bench_function(BenchmarkId::from_parameter(case.name()), |b| {
            b.iter_custom(|iters| {
                let mut sys = System::build(&spec, false).expect("system");
                let mut opts = Options::fixed(Algorithm::GaussSeidel, 0.0, iters as f64 * h, h);
                opts.progress = false;
                let t0 = Instant::now();
                aab_master::run(&mut sys, &[], &opts, &mut Null).expect("run");
                t0.elapsed()
            })
        });
    }
    g.finish();
}

fn instantiate_initialise(c: &mut Criterion) {
    let mut g = c.benchmark_group("instantiate_initialise");
    for (label, name) in [("bearing", "ActiveAuxiliaryBearing"), ("rotor", "RotorAMB")] {
        let fmu = load(name);
        g.bench_function(label, |b| b.iter_with_large_drop(|| started(&fmu, &[])));
    }
    g.finish();
}

criterion_group!(
    benches,
    bearing_do_step,
    rotor_do_step,
    coupled_step,
    instantiate_initialise
);
criterion_main!(benches);
