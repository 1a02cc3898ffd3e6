//! RotorAMB.fmu from an importer's side: fmpy validates and simulates it and its outputs match
//! the Rust engine driven directly; the misuse guarantees of the export layer hold for it too;
//! FMU-state round trips are bit-identical.

mod fmu_common;
use fmu_common::*;

use aab_rotor::{RotorAmb, RotorInput, RotorParams};
use std::process::Command;

const NAME: &str = "RotorAMB";

#[test]
fn fmpy_validate_finds_no_problem() {
    let out = Command::new(repo().join(".venv/bin/fmpy"))
        .arg("validate")
        .arg(fmu_path(NAME))
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("No problems found"), "{text}");
}

/// Auxiliary bearing A moves up by 300 µm over the first 3 ms and then holds, so that with the
/// AMBs failed from t = 0 the falling rotor meets it after ~6.4 ms (a 0.2 mm fall): the run
/// covers contact.
fn bearing_a_y(t: f64) -> (f64, f64) {
    if t < 3e-3 {
        (1e-1 * t, 1e-1)
    } else {
        (3e-4, 0.0)
    }
}

#[test]
fn fmpy_simulation_matches_the_rust_engine_at_three_steps() {
    let stop: f64 = 10e-3;
    for h in [1e-6f64, 1e-5, 1e-4] {
        let n = (stop / h).round() as usize;
        let names = ["rotorA.y", "auxBearingA.contactForce.y", "rotorB.y"];
        let rows = fmpy_simulate(
            NAME,
            h,
            stop,
            &["auxBearingA.displacement.y", "auxBearingA.velocity.y"],
            |t| {
                let (y, v) = bearing_a_y(t);
                vec![y, v]
            },
            &names,
            "amb.failureTime=0",
        );

        let params = RotorParams {
            amb_failure_time: 0.0,
            ..RotorParams::default()
        };
        let mut engine = RotorAmb::new(&params).unwrap();
        let mut worst = [0.0f64; 3];
        let mut scale = [0.0f64; 3];
        for (k, row) in rows.iter().enumerate() {
            let out = engine.output();
            let ours = [
                out.rotor_displacement[0][1],
                out.contact_force[0][1],
                out.rotor_displacement[1][1],
            ];
            for j in 0..3 {
                worst[j] = worst[j].max((row[1 + j] - ours[j]).abs());
                scale[j] = scale[j].max(ours[j].abs());
            }
            if k < n {
                let t = k as f64 * h;
                let (y, v) = bearing_a_y(t);
                let mut input = RotorInput::default();
                input.aux[0].displacement[1] = y;
                input.aux[0].velocity[1] = v;
                engine.step(&input, t, h).unwrap();
            }
        }
        println!("h = {h:e}: max |fmpy - rust| = {worst:?} (peaks {scale:?})");
        assert!(scale[1] > 10.0, "the run must include contact");
        for j in 0..3 {
            // Same arithmetic on both sides, the input table interpolated by fmpy at its own
            // time grid (1 ulp of t): see tests/fmu_bearing_fmpy.rs for the bound.
            assert!(
                worst[j] <= 1e-10 * scale[j],
                "h = {h:e}, output {j}: {worst:?} vs {scale:?}"
            );
        }
    }
}

#[test]
fn misuse_is_refused_and_the_instance_goes_on() {
    let fmu = Fmu::load(NAME);
    let i = fmu.instantiate("rotor");
    let y = fmu.vr("rotorA.y");
    let by = fmu.vr("auxBearingA.displacement.y");
    assert_eq!(i.step(0.0, 1e-5), ERROR);
    assert_eq!(i.get(&[y]).0, ERROR);
    // Out of the contract's range at set: clearance 0.4 to 0.75 mm.
    let c = fmu.vr("clearance");
    assert_eq!(i.set(&[c], &[0.3e-3]), ERROR);
    assert!(
        i.last_message().contains("clearance"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.set(&[c], &[f64::NAN]), ERROR);
    // Within its own bounds but not smaller than the AMB clearance: refused at exit.
    let amb_c = fmu.vr("amb.clearance");
    assert_eq!(i.set(&[amb_c], &[0.5e-3]), OK);
    assert_eq!(i.set(&[c], &[0.6e-3]), OK);
    assert_eq!(i.enter_init(0.0), OK);
    assert_eq!(i.exit_init(), ERROR);
    assert!(
        i.last_message().contains("clearance"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.set(&[amb_c], &[0.8e-3]), OK);
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.set(&[9999], &[0.0]), ERROR);
    assert_eq!(i.set(&[by], &[f64::INFINITY]), ERROR);
    let two = [0.0, 0.0];
    assert_eq!(
        unsafe { fmu.lib.fmi3SetFloat64(i.ptr, &by, 1, two.as_ptr(), 2) },
        ERROR
    );
    assert_eq!(i.step(0.0, -1.0), ERROR);
    assert_eq!(i.step(1.0, 1e-5), ERROR);
    for k in 0..100 {
        assert_eq!(i.step(k as f64 * 1e-5, 1e-5), OK, "{:?}", i.messages());
    }
    let (s, v) = i.get(&[y]);
    assert_eq!(s, OK);
    assert!(v[0].is_finite());
}

#[test]
fn fmu_state_round_trip_through_contact_is_bit_identical() {
    let fmu = Fmu::load(NAME);
    let fail = fmu.vr("amb.failureTime");
    let y = fmu.vr("rotorA.y");
    let f = fmu.vr("auxBearingA.contactForce.y");
    let i = fmu.instantiate("rotor");
    assert_eq!(i.set(&[fail], &[0.0]), OK);
    i.init();
    // The rotor falls ~0.5 mm in ~10 ms; save before contact, replay through it.
    for k in 0..800 {
        assert_eq!(i.step(k as f64 * 1e-5, 1e-5), OK);
    }
    let s = i.get_state();
    let run = |inst: &Inst| {
        (800..1600)
            .map(|k| {
                assert_eq!(inst.step(k as f64 * 1e-5, 1e-5), OK);
                let (_, v) = inst.get(&[y, f]);
                (v[0].to_bits(), v[1].to_bits())
            })
            .collect::<Vec<_>>()
    };
    let first = run(&i);
    assert!(
        first.iter().any(|(_, f)| f64::from_bits(*f) != 0.0),
        "the replay must include contact"
    );
    assert_eq!(i.set_state(s), OK);
    assert_eq!(run(&i), first);
    let bytes = i.serialize(s);
    let j = fmu.instantiate("fresh");
    let (st, s2) = j.deserialize(&bytes);
    assert_eq!(st, OK, "{:?}", j.messages());
    assert_eq!(j.set_state(s2), OK);
    assert_eq!(run(&j), first);
}
