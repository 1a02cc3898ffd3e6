//! The levitated rotor at rest over long communication steps (issue 24, item 4): one
//! `RotorAmb::step` of 100 s with quiet substeps (long exact substeps out of contact), against
//! today's short substeps over 1 s (10⁵ base substeps of solver.maxStep; their cost grows with
//! the step, 100 s is 100 times that). Each iteration steps a clone of an engine that has
//! taken one step already, so the one-off builds (the discretisation ladder, the Lyapunov
//! bound and the quiet rungs, as an FMU builds them once per run) are outside the timing; the
//! first of them, `quiet_first_step`, is a fresh engine's first 1 ms step.
//! `cargo bench -p aab-rotor --bench quiet_step`.

use aab_rotor::{RotorAmb, RotorInput, RotorParams};
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::Duration;

fn quiet_step(c: &mut Criterion) {
    let input = RotorInput::default();
    let warm = |quiet: bool| {
        let mut r = RotorAmb::new(&RotorParams::default()).unwrap();
        r.set_quiet_steps(quiet);
        r.step(&input, 0.0, 1.0).unwrap();
        r
    };
    let mut g = c.benchmark_group("rotor_at_rest");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    let quiet = warm(true);
    g.bench_function("quiet_100s", |b| {
        b.iter(|| {
            let mut r = quiet.clone();
            r.step(&input, 1.0, 100.0).unwrap();
            black_box(r.output())
        })
    });
    let short = warm(false);
    g.bench_function("short_1s", |b| {
        b.iter(|| {
            let mut r = short.clone();
            r.step(&input, 1.0, 1.0).unwrap();
            black_box(r.output())
        })
    });
    g.bench_function("quiet_first_step", |b| {
        b.iter(|| {
            let mut r = RotorAmb::new(&RotorParams::default()).unwrap();
            r.step(&input, 0.0, 1e-3).unwrap();
            black_box(r.output())
        })
    });
    g.finish();
}

criterion_group!(benches, quiet_step);
criterion_main!(benches);
