//! The rotor's cost per 10 µs communication step in the coupled drop (issue 15):
//! `RotorAmb::step` and `output()` replayed on the inputs the bearings gave it in the coupled run
//! (`tests/support/coupled_drop.rs`), in three windows: `free` (levitated, 0-10 ms), `drop`
//! (AMBs off, falling, 10-20 ms), `contact` (landing and contact, 20-50 ms). One iteration is one
//! step (the window's time divided by its steps; resetting the rotor to the window's start is
//! outside the timing, and keeps the discretisations that a first replay built, as an FMU builds
//! them once per run). `cargo bench -p aab-rotor --bench drop_step`.

#[path = "../tests/support/coupled_drop.rs"]
mod coupled_drop;

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use std::time::{Duration, Instant};

fn drop_step(c: &mut Criterion) {
    let windows = [
        ("free", 0, 1000),
        ("drop", 1000, 2000),
        ("contact", 2000, 5000),
    ];
    let keep: Vec<usize> = windows.iter().map(|w| w.1).collect();
    let d = coupled_drop::run(5000, &keep);
    let mut g = c.benchmark_group("rotor_drop_step");
    g.sample_size(20).measurement_time(Duration::from_secs(5));
    for (k, &(name, a, b)) in windows.iter().enumerate() {
        let start = &d.rotors[k];
        let replay = |r: &mut aab_rotor::RotorAmb| {
            for (i, input) in d.inputs[a..b].iter().enumerate() {
                r.step(input, (a + i) as f64 * coupled_drop::H, coupled_drop::H)
                    .unwrap();
                black_box(r.output());
            }
        };
        let mut r = start.clone();
        replay(&mut r);
        g.bench_function(name, |bch| {
            bch.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                let mut done = 0u64;
                while done < iters {
                    r.clone_from(start);
                    let t0 = Instant::now();
                    replay(&mut r);
                    total += t0.elapsed();
                    done += (b - a) as u64;
                }
                total.mul_f64(iters as f64 / done as f64)
            })
        });
    }
    g.finish();
    let r = d.rotors[2].clone();
    c.bench_function("rotor_output", |bch| bch.iter(|| black_box(r.output())));
}

criterion_group!(benches, drop_step);
criterion_main!(benches);
