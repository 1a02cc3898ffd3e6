//! Per-step cost of the engine: `cargo run --release -p aab-rotor --example bench`.
use aab_rotor::*;
use std::time::Instant;

fn time_steps(r: &mut RotorAmb, t0: f64, h: f64, n: usize) -> (f64, f64) {
    let inp = RotorInput::default();
    let start = Instant::now();
    for i in 0..n {
        r.step(&inp, t0 + i as f64 * h, h).unwrap();
    }
    (
        start.elapsed().as_secs_f64() / n as f64 * 1e6,
        t0 + n as f64 * h,
    )
}

fn main() {
    for &h in &[1e-6, 10e-6, 100e-6, 1e-3] {
        let p = RotorParams::default();
        let mut r = RotorAmb::new(&p).unwrap();
        let n = (0.02 / h) as usize;
        let _ = time_steps(&mut r, 0.0, h, 10); // build the ladders
        let (us, _) = time_steps(&mut r, 10.0 * h, h, n);
        println!("levitated, h = {:>6.0e} s: {us:8.2} µs per step", h);
    }
    for &h in &[1e-6, 10e-6, 100e-6, 1e-3] {
        // Rotor resting on (speed 0) / rubbing in (500 rad/s) the auxiliary bearings after a drop.
        for &speed in &[0.0, 500.0] {
            let p = RotorParams {
                amb_failure_time: 0.0,
                speed,
                unbalance: 0.0,
                ..Default::default()
            };
            let mut r = RotorAmb::new(&p).unwrap();
            let (_, t) = time_steps(&mut r, 0.0, 10e-6, 30_000);
            let n = (0.02 / h) as usize;
            let s0 = r.stats();
            let (us, _) = time_steps(&mut r, t, h, n.max(5));
            let s1 = r.stats();
            println!(
                "in contact (speed {speed}), h = {:>6.0e} s: {us:8.2} µs per step ({:.2} µs per µs simulated); per step {:.1} substeps, {:.1} contact solves, {:.2} Newton iterations per solve",
                h,
                us / (h * 1e6),
                (s1.substeps - s0.substeps) as f64 / n.max(5) as f64,
                (s1.contact_substeps - s0.contact_substeps) as f64 / n.max(5) as f64,
                (s1.newton_iterations - s0.newton_iterations) as f64 / (s1.contact_substeps - s0.contact_substeps).max(1) as f64
            );
        }
    }
    let law = aab_rotor::model::Model::new(&RotorParams::default())
        .unwrap()
        .law;
    let start = Instant::now();
    let mut acc = 0.0;
    for i in 0..1_000_000 {
        acc += law.hertz.force(1e-7 + 1e-13 * i as f64).0;
    }
    println!(
        "Hertz f(δ): {:.3} µs per call ({acc:.1})",
        start.elapsed().as_secs_f64()
    );
    // Model Exchange: one evaluation of f (what an importer's solver calls per stage), free
    // and in contact at both bearings after a drop.
    for (what, fail, steps) in [("levitated", 1e9, 0), ("in contact", 0.0, 30_000)] {
        let p = RotorParams {
            amb_failure_time: fail,
            ..Default::default()
        };
        let mut r = RotorAmb::new(&p).unwrap();
        let (_, t) = time_steps(&mut r, 0.0, 10e-6, steps);
        let modes = aab_rotor::ode::Modes::at(&p, t);
        let input = RotorInput::default();
        let mut dx = vec![0.0; r.ode_len()];
        let n = 200_000;
        let start = Instant::now();
        let mut acc = 0.0;
        for _ in 0..n {
            r.ode_derivatives(&input, modes, &mut dx);
            acc += dx[0];
        }
        println!(
            "ODE derivative ({what}, normal forces {:?} N): {:.3} µs per call ({acc:.1e})",
            r.output().normal_force,
            start.elapsed().as_secs_f64() / n as f64 * 1e6
        );
    }
}
