//! Replays one window of the coupled 10 µs drop (`tests/support/coupled_drop.rs`) on the rotor
//! alone, many times: the workload for `perf record` / `perf stat` of the rotor's step (the
//! bench `drop_step` times the same windows).
//! `cargo run --release -p aab-rotor --example drop_replay -- contact 20`
//! (window free | drop | contact | all, repetitions).

#[path = "../tests/support/coupled_drop.rs"]
mod coupled_drop;

use std::hint::black_box;
use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let window = args.next().unwrap_or_else(|| "all".into());
    let reps: usize = args.next().map_or(20, |r| r.parse().expect("repetitions"));
    let (a, b) = match window.as_str() {
        "free" => (0, 1000),
        "drop" => (1000, 2000),
        "contact" => (2000, 5000),
        "all" => (0, 5000),
        w => panic!("unknown window {w}"),
    };
    let d = coupled_drop::run(5000, &[a]);
    let replay = |r: &mut aab_rotor::RotorAmb| {
        for (i, input) in d.inputs[a..b].iter().enumerate() {
            r.step(input, (a + i) as f64 * coupled_drop::H, coupled_drop::H)
                .unwrap();
            black_box(r.output());
        }
    };
    // One replay builds the window's discretisations (an FMU builds them once per run);
    // `clone_from` the window's start then keeps them.
    let mut r = d.rotors[0].clone();
    replay(&mut r);
    let mut wall = 0.0;
    for _ in 0..reps {
        r.clone_from(&d.rotors[0]);
        let t0 = Instant::now();
        replay(&mut r);
        wall += t0.elapsed().as_secs_f64();
    }
    println!(
        "{window}: {:.3} µs per step ({} steps × {reps})",
        wall / (reps * (b - a)) as f64 * 1e6,
        b - a
    );
}
