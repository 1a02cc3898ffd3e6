//! The hybrid ODE (Model Exchange) against the stepping engine: derivatives as the limit of
//! engine steps, the energy balance, indicator signs against the engine's regimes and cavities,
//! the state conversion, the event update and the play operator's modes.
#![allow(clippy::needless_range_loop)]
use aab_bearing::ode::{Cavities, Play, AXIS_INDICATORS};
use aab_bearing::*;

/// Every damping term and the line's viscous friction off: the model is then conservative.
fn remove_damping(p: &mut BearingParams) {
    p.seal.damping = 0.0;
    p.isolator.damping = 0.0;
    p.piezo.damping = 0.0;
    p.fluid.viscosity = 0.0;
}

/// The engine after `steps` of 1 µs with `input` held, then `after` steps without input.
fn run(
    p: &BearingParams,
    input: BearingInput,
    steps: usize,
    after: usize,
) -> ActiveAuxiliaryBearing {
    let mut b = ActiveAuxiliaryBearing::new(p).unwrap();
    for k in 0..steps + after {
        let i = if k < steps {
            input
        } else {
            BearingInput::default()
        };
        b.step(&i, 1e-6).unwrap();
    }
    b
}

fn bearing_force(f: f64) -> BearingInput {
    BearingInput {
        contact_force: [f, -0.3 * f],
        actuator_disturbance: [0.0; 4],
    }
}

fn pull(f: f64) -> BearingInput {
    BearingInput {
        contact_force: [0.0; 2],
        actuator_disturbance: [f, 0.0, 0.3 * f, 0.0],
    }
}

fn ode_state(b: &ActiveAuxiliaryBearing) -> Vec<f64> {
    let mut x = vec![0.0; b.ode_len()];
    b.ode_state(&mut x);
    x
}

/// The play operators' modes of an engine's state (its outputs sit at the band's edge after a
/// step that moved them): those an event update derives, starting from holding.
fn play_of(b: &ActiveAuxiliaryBearing, input: &BearingInput) -> Play {
    let mut c = b.clone();
    let mut play = Play::default();
    c.ode_update(&mut c.cavities_open(), &mut play, input)
        .unwrap();
    play
}

fn derivatives(b: &ActiveAuxiliaryBearing, input: &BearingInput) -> Vec<f64> {
    let mut dx = vec![0.0; b.ode_len()];
    b.ode_derivatives(&b.cavities_open(), &play_of(b, input), input, &mut dx)
        .unwrap();
    dx
}

/// The energy-scaled norm ‖S v‖ (S the engine's scaling: sqrt of stiffness, mass, compliance,
/// inertance), in which displacements, pressures and flows weigh alike.
fn scaled_norm(b: &ActiveAuxiliaryBearing, v: &[f64]) -> f64 {
    let s = &b.model().scale;
    let n = s.len();
    v.iter()
        .enumerate()
        .map(|(i, x)| (s[i % n] * x).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The states the tests start from: in contact, lifted off (a small preload and a large
/// load), saturated, and with cavities open (a stack pulled out of its line).
fn cases() -> Vec<(&'static str, ActiveAuxiliaryBearing, BearingInput)> {
    let p = BearingParams::default();
    let mut low = p.clone();
    low.seal.preload = 200.0;
    low.line.cavitation = false;
    let contact = run(&p, bearing_force(3e3), 30, 40);
    let lifted = run(&low, bearing_force(1e3), 300, 0);
    let saturated = run(&saturating(), bearing_force(3e3), 200, 0);
    let cavitating = run(&p, pull(-2e4), 150, 0);
    let hysteretic = run(&hysteretic(), bearing_force(3e3), 100, 0);
    let dragged = play_of(&hysteretic, &bearing_force(3e3));
    assert!(dragged.drag[0].iter().any(|&d| d != 0), "{dragged:?}");
    assert_eq!(contact.regimes(), [Default::default(); 2]);
    assert!(lifted.regimes()[0].lift_l, "{:?}", lifted.regimes());
    assert!(saturated.regimes()[0].sat != 0, "{:?}", saturated.regimes());
    assert!(cavitating.cavity_volume() > 0.0);
    vec![
        ("contact", contact, BearingInput::default()),
        ("lifted", lifted, bearing_force(1e3)),
        ("saturated", saturated, bearing_force(3e3)),
        ("cavitating", cavitating, pull(-2e4)),
        ("hysteretic", hysteretic, bearing_force(3e3)),
    ]
}

/// The paper's PID with the play operator at r = 0.5 V: a 3 kN load moves the stack voltages
/// by volts, beyond the band.
fn hysteretic() -> BearingParams {
    let mut p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    p.piezo.hysteresis = true;
    p.piezo.hysteresis_width = 0.5;
    p
}

/// The paper's PID with an amplifier range 1/500 of the paper's (U = 10 N): a 3 kN load
/// saturates it.
fn saturating() -> BearingParams {
    let mut p = BearingParams {
        control_on: true,
        ..BearingParams::default()
    };
    p.piezo.max_voltage /= 500.0;
    p.piezo.hysteresis_width = 0.0;
    p
}

/// (x(h) − x)/h of the engine's exact step tends to the ODE's ẋ with error h/2 ẍ + O(h²): at
/// h = 5 µs/2^k the error halves with h (first order; the ratio is 2 to within the relative
/// size h‖x⃛‖/‖ẍ‖ of the next term, ≤ h ω_max ≈ 5e-3 at the fastest line mode, so 2 ± 0.1),
/// and at the smallest h it is below 1e-3 of ‖ẋ‖. The steps are dyadic, covered exactly by
/// the engine's ladder, and short enough that no regime switches inside them.
#[test]
fn derivatives_are_the_limit_of_engine_steps() {
    for (name, b, input) in cases() {
        let x0 = ode_state(&b);
        let dx = derivatives(&b, &input);
        let norm = scaled_norm(&b, &dx);
        let err = |k: u32| {
            let h = 5e-6 / 2f64.powi(k as i32);
            let mut c = b.clone();
            c.step(&input, h).unwrap();
            assert_eq!(
                c.regimes(),
                b.regimes(),
                "{name}: a regime switched in the step"
            );
            let x1 = ode_state(&c);
            let d: Vec<f64> = (0..x0.len()).map(|i| (x1[i] - x0[i]) / h - dx[i]).collect();
            scaled_norm(&b, &d) / norm
        };
        let (e1, e2, e3) = (err(10), err(11), err(12));
        println!("{name}: relative error {e1:.3e}, {e2:.3e}, {e3:.3e}");
        assert!(e3 < 1e-3, "{name}: {e3:e}");
        for r in [e1 / e2, e2 / e3] {
            assert!((r - 2.0).abs() < 0.1, "{name}: not first order, ratio {r}");
        }
    }
}

/// dE/dt along the ODE: E is quadratic, so (E(x + εẋ) − E(x − εẋ)) / 2ε is dE/dt up to
/// round-off. Undamped it is 0 (relative to the sum of the power terms' magnitudes, ~1e-12 of
/// round-off); damped it is minus the dissipation Σ c v² + Σ R q² of stacks, seals, isolators
/// and line branches. Controller off (it feeds power in), in contact, no cavity.
#[test]
fn energy_balance_of_the_ode() {
    for damped in [false, true] {
        let mut p = BearingParams {
            control_on: false,
            ..BearingParams::default()
        };
        p.line.cavitation = false;
        if !damped {
            remove_damping(&mut p);
        }
        let b = run(&p, bearing_force(3e3), 40, 25);
        assert_eq!(b.regimes(), [Default::default(); 2]);
        let x = ode_state(&b);
        let dx = derivatives(&b, &BearingInput::default());
        let energy_at = |eps: f64| {
            let mut c = b.clone();
            let y: Vec<f64> = (0..x.len()).map(|i| x[i] + eps * dx[i]).collect();
            c.set_ode_state(&y, &c.cavities_open()).unwrap();
            c.energy()
        };
        let eps = 1e-7;
        let de = (energy_at(eps) - energy_at(-eps)) / (2.0 * eps);
        let m = b.model();
        let l = &m.layout;
        let n = l.n;
        let mut dissipation = 0.0;
        for axis in 0..2 {
            let xa = &x[axis * n..(axis + 1) * n];
            let pw = |c: f64, v: f64| c * v * v;
            for (va, ls, vp) in [(1, l.line_l, l.xpl + 1), (l.xar + 1, l.line_r, l.xpr + 1)] {
                dissipation += pw(p.piezo.damping, xa[va]) + pw(p.seal.damping, xa[vp]);
                for j in 0..l.nb {
                    dissipation += pw(m.line.br_r[j], xa[ls + l.nn + j]);
                }
            }
            dissipation += pw(2.0 * p.isolator.damping, xa[l.xb + 1]);
        }
        // The power exchanged between the stores, Σ |s_i² x_i ẋ_i| (s_i² the diagonal of the
        // energy's quadratic form): the scale of dE/dt's terms.
        let magnitude: f64 = (0..x.len())
            .map(|i| (m.scale[i % n].powi(2) * x[i] * dx[i]).abs())
            .sum();
        let total = magnitude + dissipation;
        println!("damped {damped}: dE/dt {de:.6e} W, dissipation {dissipation:.6e} W");
        // The central difference of a quadratic is exact; what is left is the round-off of
        // E (~1e-16 E) over 2ε and of the sums, well below 1e-6 of the power terms.
        println!(
            "  power terms {total:.3e} W, residual {:.3e}",
            (de + dissipation).abs() / total
        );
        assert!(
            (de + dissipation).abs() < 1e-6 * total,
            "{de} vs {dissipation}"
        );
        if damped {
            assert!(dissipation > 0.0);
        }
    }
}

/// Along engine runs through every mode, the sign of each indicator is the engine's regime and
/// cavity state: N < 0 ⇔ lifted, u_lin ∓ U beyond 0 ⇔ saturated, x_b ∓ s_h ⇔ the end stop,
/// y − (p_v − p_0) < 0 ⇔ a cavity volume; and the disabled modes' indicators are 1.
#[test]
fn indicators_change_sign_where_the_regimes_switch() {
    let mut low = BearingParams::default();
    low.seal.preload = 200.0;
    let mut stop = BearingParams::default();
    stop.end_stop.travel = 20e-6;
    let runs = [
        (saturating(), bearing_force(3e3), 300),
        (low, bearing_force(1e4), 10),
        (BearingParams::default(), pull(-2e4), 2000),
        (stop, bearing_force(2e4), 300),
    ];
    let mut seen = [0usize; 5];
    for (p, input, on) in runs {
        let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
        let nn = b.model().layout.nn;
        let per_axis = AXIS_INDICATORS + 2 * nn + aab_bearing::ode::PLAY_INDICATORS;
        let mut z = vec![0.0; b.ode_indicator_len()];
        assert_eq!(z.len(), 2 * per_axis);
        for k in 0..3000 {
            let i = if k < on {
                input
            } else {
                BearingInput::default()
            };
            b.step(&i, 1e-6).unwrap();
            let cav = b.cavities_open();
            b.ode_indicators(&cav, &Play::default(), &i, &mut z)
                .unwrap();
            for axis in 0..2 {
                let r = b.regimes()[axis];
                let zi = &z[axis * per_axis..];
                assert_eq!(r.lift_l, zi[0] < 0.0, "step {k}");
                assert_eq!(r.lift_r, zi[1] < 0.0, "step {k}");
                if p.control_on {
                    assert_eq!(r.sat == 1, zi[2] > 0.0, "step {k}");
                    assert_eq!(r.sat == -1, zi[3] < 0.0, "step {k}");
                } else {
                    assert_eq!((r.sat, zi[2], zi[3]), (0, 1.0, 1.0), "step {k}");
                }
                assert_eq!(r.stop == 1, zi[4] > 0.0, "step {k}");
                assert_eq!(r.stop == -1, zi[5] < 0.0, "step {k}");
                for j in 0..2 * nn {
                    assert_eq!(cav.open[axis][j], zi[AXIS_INDICATORS + j] < 0.0, "step {k}");
                }
                seen[0] += (r.lift_l || r.lift_r) as usize;
                seen[1] += (r.sat != 0) as usize;
                seen[2] += (r.stop != 0) as usize;
                seen[3] += cav.open[axis].iter().any(|&o| o) as usize;
                seen[4] += 1;
            }
        }
    }
    println!(
        "steps in lift-off, saturation, end stop, cavitation of {}: {seen:?}",
        seen[4]
    );
    assert!(
        seen[..4].iter().all(|&s| s > 0),
        "a mode never occurred: {seen:?}"
    );

    let mut off = BearingParams {
        control_on: false,
        ..BearingParams::default()
    };
    off.end_stop.stiffness = 0.0;
    off.line.cavitation = false;
    let b = run(&off, pull(-2e4), 500, 0);
    let mut z = vec![0.0; b.ode_indicator_len()];
    b.ode_indicators(&b.cavities_open(), &Play::default(), &pull(-2e4), &mut z)
        .unwrap();
    let per_axis = z.len() / 2;
    for axis in 0..2 {
        let zi = &z[axis * per_axis..(axis + 1) * per_axis];
        // Saturation, end stop, cavities and the play operators.
        assert!(zi[2..].iter().all(|&v| v == 1.0), "{zi:?}");
    }
}

/// Engine → ODE state → engine, with cavities open: the same (state, cavity) to round-off
/// (the cavity volume C (p_v − p_0 − y) re-derived from y: a few ulp of C p_0), the same
/// outputs and energy, and the flags of the volumes. A flag set where the volume would be
/// negative (between a root and its event) keeps the engine's state one that stepping reaches.
#[test]
fn conversion_round_trip_with_cavities_open() {
    let b = run(&BearingParams::default(), pull(-2e4), 150, 0);
    let open = b.cavities_open();
    assert!(open.open[0].iter().any(|&o| o));
    let x = ode_state(&b);
    let mut c = ActiveAuxiliaryBearing::new(b.params()).unwrap();
    c.set_ode_state(&x, &open).unwrap();
    assert_eq!(c.cavities_open(), open);
    let p0 = b.model().static_pressure();
    let vol = b.model().line.total_compliance() * p0;
    assert!((c.cavity_volume() - b.cavity_volume()).abs() < 1e-14 * vol);
    for axis in 0..2 {
        let (s, t) = (b.axis_state(axis).unwrap(), c.axis_state(axis).unwrap());
        for i in 0..s.len() {
            assert!(
                (s[i] - t[i]).abs()
                    <= 1e-14 * s[i].abs().max(1e-300) + 1e-14 * p0 * b.model().scale[i],
                "{i}"
            );
        }
    }
    let y = ode_state(&c);
    for i in 0..x.len() {
        assert!(
            (x[i] - y[i]).abs() <= 4.0 * f64::EPSILON * (x[i].abs() + p0),
            "{i}: {} {}",
            x[i],
            y[i]
        );
    }
    c.check_cavities(&open).unwrap();
    // All flags open: liquid nodes (y above p_v − p_0) get no volume.
    let all = Cavities {
        open: [
            vec![true; open.open[0].len()],
            vec![true; open.open[1].len()],
        ],
    };
    c.set_ode_state(&x, &all).unwrap();
    assert_eq!(c.cavities_open(), open);
    c.validate_state().unwrap();
    // A liquid flag where the engine holds a volume is not a representation.
    let none = Cavities {
        open: [
            vec![false; open.open[0].len()],
            vec![false; open.open[1].len()],
        ],
    };
    assert!(b.check_cavities(&none).is_err());
    let short = Cavities {
        open: [vec![false; 1], vec![false; 1]],
    };
    assert!(c.set_ode_state(&x, &short).is_err());
    assert!(c.set_ode_state(&x[1..], &open).is_err());
    let mut bad = x.clone();
    bad[3] = f64::NAN;
    let before = ode_state(&c);
    assert!(c.set_ode_state(&bad, &open).is_err());
    assert_eq!(ode_state(&c), before);
}

/// The event update switches the regimes and flags the state calls for, leaves the ODE state
/// as it was, and is a fixed point: a second update changes nothing.
#[test]
fn event_update_is_a_fixed_point_and_keeps_the_state() {
    let b = run(&BearingParams::default(), pull(-2e4), 150, 0);
    let x = ode_state(&b);
    // The engine's modes as a solver would hold them before the event: all contact, linear,
    // no cavity; the state is past those switches.
    let mut c = ActiveAuxiliaryBearing::new(b.params()).unwrap();
    let nodes = c.cavities_open().open[0].len();
    let mut flags = Cavities {
        open: [vec![false; nodes], vec![false; nodes]],
    };
    c.set_ode_state(&x, &flags).unwrap();
    let mut play = Play::default();
    let none = BearingInput::default();
    assert!(
        c.ode_update(&mut flags, &mut play, &none).unwrap(),
        "nothing switched"
    );
    assert_eq!(flags, b.cavities_open());
    assert_eq!(c.regimes(), b.regimes());
    let y = ode_state(&c);
    let p0 = b.model().static_pressure();
    for i in 0..x.len() {
        assert!(
            (x[i] - y[i]).abs() <= 4.0 * f64::EPSILON * (x[i].abs() + p0),
            "{i}"
        );
    }
    assert!(
        !c.ode_update(&mut flags, &mut play, &none).unwrap(),
        "not a fixed point"
    );
}

/// The play operator's modes: along an engine run with the play on, the mode an event update
/// derives is the way the output moves (dragged up while v_in rises at the band's upper
/// edge, ...), its indicators say so (a dragged stack's rate indicator has the drag's sign, a
/// holding one is inside its band), a second update changes nothing, and corrupted modes are
/// refused.
#[test]
fn the_play_operator_modes_follow_the_voltage() {
    let p = hysteretic();
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    let per_axis = b.ode_indicator_len() / 2;
    let first = per_axis - 4;
    let mut seen = [0usize; 3];
    for k in 0..600 {
        let input = if k < 100 {
            bearing_force(3e3)
        } else {
            BearingInput::default()
        };
        b.step(&input, 1e-6).unwrap();
        let mut c = b.clone();
        let mut open = c.cavities_open();
        let mut play = Play::default();
        c.ode_update(&mut open, &mut play, &input).unwrap();
        let mut z = vec![0.0; c.ode_indicator_len()];
        c.ode_indicators(&open, &play, &input, &mut z).unwrap();
        for axis in 0..2 {
            for side in 0..2 {
                let d = play.drag[axis][side];
                let pair = &z[axis * per_axis + first + 2 * side..][..2];
                match d {
                    1 => assert!(pair[0] > 0.0 && pair[1] == 1.0, "{k}: {pair:?}"),
                    -1 => assert!(pair[0] == 1.0 && pair[1] < 0.0, "{k}: {pair:?}"),
                    // Within the band, to the rounding of v − (v − r) − r where y was put on
                    // its edge (1e-12 V against volts).
                    _ => assert!(pair[0] <= 1e-12 && pair[1] >= -1e-12, "{k}: {pair:?}"),
                }
                seen[(d + 1) as usize] += 1;
            }
        }
        let again = play;
        assert!(!c.ode_update(&mut open, &mut play, &input).unwrap(), "{k}");
        assert_eq!(play, again);
        c.check_play(&play).unwrap();
    }
    println!("stack steps dragged down, holding, dragged up: {seen:?}");
    assert!(seen.iter().all(|&s| s > 0), "{seen:?}");
    let bad = Play {
        drag: [[2, 0], [0, 0]],
    };
    assert!(b.check_play(&bad).is_err());
    let off = ActiveAuxiliaryBearing::new(&BearingParams::default()).unwrap();
    let dragged = Play {
        drag: [[1, 0], [0, 0]],
    };
    assert!(off.check_play(&dragged).is_err());
}

/// An indicator that is exactly zero at the event (a root located exactly, which CVode leaves
/// out of its root finding at the restart) switches by the sign of its rate: a node at
/// exactly the vapour pressure opens its cavity while its pressure falls and stays liquid
/// while it rises.
#[test]
fn an_indicator_exactly_at_zero_switches_by_its_rate() {
    let mut outcomes = Vec::new();
    for (steps, input) in [(60, pull(-2e4)), (60, pull(2e4))] {
        let b = run(&BearingParams::default(), input, steps, 0);
        assert_eq!(b.cavity_volume(), 0.0);
        let mut x = ode_state(&b);
        let held = -b.model().static_pressure();
        let i = b.model().layout.line_l;
        x[i] = held;
        let mut c = b.clone();
        let mut flags = c.cavities_open();
        c.set_ode_state(&x, &flags).unwrap();
        let mut z = vec![0.0; c.ode_indicator_len()];
        let mut play = Play::default();
        c.ode_indicators(&flags, &play, &input, &mut z).unwrap();
        assert_eq!(z[AXIS_INDICATORS], 0.0);
        let mut dx = vec![0.0; c.ode_len()];
        c.ode_derivatives(&flags, &play, &input, &mut dx).unwrap();
        assert!(dx[i] != 0.0);
        c.ode_update(&mut flags, &mut play, &input).unwrap();
        assert_eq!(flags.open[0][0], dx[i] < 0.0, "rate {}", dx[i]);
        outcomes.push(flags.open[0][0]);
    }
    assert_eq!(
        outcomes,
        [true, false],
        "a pull lowers the pressure, a push raises it"
    );
}
