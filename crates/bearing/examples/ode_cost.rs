//! Cost of the hybrid ODE's evaluations (Model Exchange): one derivative, one set of event
//! indicators and one event update of both axes, at states in contact, with cavities open and
//! with the play operator dragged. `cargo run --release -p aab-bearing --example ode_cost`.
use aab_bearing::ode::Play;
use aab_bearing::*;
use std::hint::black_box;
use std::time::Instant;

/// Mean wall time of `f` over `n` calls [µs].
fn time(n: usize, mut f: impl FnMut()) -> f64 {
    f();
    let start = Instant::now();
    for _ in 0..n {
        f();
    }
    start.elapsed().as_secs_f64() / n as f64 * 1e6
}

fn main() {
    let mut hysteretic = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    hysteretic.piezo.hysteresis = true;
    hysteretic.piezo.hysteresis_width = 0.5;
    let load = |fx: f64, pull: f64| BearingInput {
        contact_force: [fx, -0.3 * fx],
        actuator_disturbance: [pull, 0.0, 0.3 * pull, 0.0],
    };
    let cases = [
        ("contact", BearingParams::default(), load(3e3, 0.0), 30),
        ("cavitating", BearingParams::default(), load(0.0, -2e4), 150),
        ("play operator on", hysteretic, load(3e3, 0.0), 100),
    ];
    for (name, p, input, steps) in cases {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        for _ in 0..steps {
            b.step(&input, 1e-6).unwrap();
        }
        let mut open = b.cavities_open();
        let mut play = Play::default();
        b.clone().ode_update(&mut open, &mut play, &input).unwrap();
        let mut dx = vec![0.0; b.ode_len()];
        let mut z = vec![0.0; b.ode_indicator_len()];
        let mut x = vec![0.0; b.ode_len()];
        b.ode_state(&mut x);
        let n = 20_000;
        let t_dx = time(n, || {
            b.ode_derivatives(&open, &play, &input, black_box(&mut dx))
                .unwrap()
        });
        let t_z = time(n, || {
            b.ode_indicators(&open, &play, &input, black_box(&mut z))
                .unwrap()
        });
        let mut c = b.clone();
        let t_set = time(n, || c.set_ode_state(black_box(&x), &open).unwrap());
        let t_up = time(n / 10, || {
            let (mut o, mut q) = (open.clone(), play);
            b.clone().ode_update(&mut o, &mut q, &input).unwrap();
        });
        println!(
            "{name:>16}: derivatives {t_dx:6.2} µs, indicators {t_z:6.2} µs, set states \
             {t_set:6.2} µs, event update (with a clone) {t_up:6.2} µs"
        );
    }
}
