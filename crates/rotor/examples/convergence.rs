//! Convergence of a rotor drop (AMBs fail at 1 ms, first impact at ≈ 11 ms) with respect to
//! the communication step and the contact substep:
//! `cargo run --release -p aab-rotor --example convergence [T_END]`.
use aab_rotor::*;
use std::time::Instant;

fn run(p: &RotorParams, h: f64, t_end: f64) -> (RotorOutput, f64, f64) {
    let mut r = RotorAmb::new(p).unwrap();
    let inp = RotorInput::default();
    let n = (t_end / h).round() as usize;
    let mut fmax: f64 = 0.0;
    let start = Instant::now();
    for i in 0..n {
        r.step(&inp, i as f64 * h, h).unwrap();
        let o = r.output();
        fmax = fmax.max(o.peak_normal_force[0]).max(o.peak_normal_force[1]);
    }
    (r.output(), fmax, start.elapsed().as_secs_f64())
}

fn main() {
    let t_end: f64 = std::env::args()
        .nth(1)
        .map(|a| a.parse().unwrap())
        .unwrap_or(0.012);
    let base = RotorParams {
        amb_failure_time: 1e-3,
        ..Default::default()
    };
    let reference = RotorParams {
        solver_contact_step: 0.0625e-6,
        solver_max_step: 2e-6,
        ..base.clone()
    };
    let (oref, fref, _) = run(&reference, 2e-6, t_end);
    println!(
        "reference (h = base substep = 2 µs, contact substep 62.5 ns): A = {:?} m, v = {:?} m/s, peak f_n = {fref:.3} N",
        oref.rotor_displacement[0], oref.rotor_velocity[0]
    );
    let err = |o: &RotorOutput| {
        let d = [
            o.rotor_displacement[0][0] - oref.rotor_displacement[0][0],
            o.rotor_displacement[0][1] - oref.rotor_displacement[0][1],
        ];
        let v = [
            o.rotor_velocity[0][0] - oref.rotor_velocity[0][0],
            o.rotor_velocity[0][1] - oref.rotor_velocity[0][1],
        ];
        (
            (d[0] * d[0] + d[1] * d[1]).sqrt(),
            (v[0] * v[0] + v[1] * v[1]).sqrt(),
        )
    };
    println!("| contact substep (h = 10 µs) | position error at A, t = {t_end} s | velocity error | peak normal force | cpu |");
    println!("| --- | --- | --- | --- | --- |");
    for cs in [0.25e-6, 0.5e-6, 1e-6, 2e-6, 5e-6, 10e-6] {
        let p = RotorParams {
            solver_contact_step: cs,
            ..base.clone()
        };
        let (o, fm, cpu) = run(&p, 10e-6, t_end);
        let (ep, ev) = err(&o);
        println!(
            "| {:.3} µs | {ep:.3e} m | {ev:.3e} m/s | {fm:.2} N | {cpu:.3} s |",
            cs * 1e6
        );
    }
    println!("| communication step h (defaults) | position error at A | velocity error | peak normal force | cpu |");
    println!("| --- | --- | --- | --- | --- |");
    for h in [1e-6, 2e-6, 5e-6, 10e-6, 20e-6, 50e-6, 100e-6, 1e-3] {
        let (o, fm, cpu) = run(&base, h, t_end);
        let (ep, ev) = err(&o);
        println!(
            "| {:.0} µs | {ep:.3e} m | {ev:.3e} m/s | {fm:.2} N | {cpu:.3} s |",
            h * 1e6
        );
    }
}
