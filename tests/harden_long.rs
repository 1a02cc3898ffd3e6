//! Long runs of the bearing. `AAB_HARDEN_LONG_STEPS` sets the number of steps: 10^5 in the
//! test command, 10^7 in `scripts/harden.sh`.
//!
//! - Through the packed FMU's C ABI, with the PID on and a slowly varying contact force: the
//!   FMU accepts every communication point t_k = k h that the importer computes (no drift
//!   between its clock and the importer's), reports lastSuccessfulTime = t_k + h, and every
//!   output stays finite.
//! - The undamped check case (all dampings and the line viscosity 0, controller off) on the
//!   engine directly: after a force pulse the energy of the free vibration stays constant to
//!   the integrator's bound. The update of each step is the exact matrix exponential, so the
//!   energy changes only by round-off, about 1e-15 relative per step; the bound allows that
//!   to add up linearly over every step (n · 1e-15, at least 1e-9).

mod fmu_common;
mod harden_common;

use aab_bearing::{ActiveAuxiliaryBearing, BearingInput, BearingParams};
use fmu_common::*;
use harden_common::*;

fn steps() -> usize {
    std::env::var("AAB_HARDEN_LONG_STEPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

#[test]
fn long_run_through_the_fmu_keeps_time_and_stays_finite() {
    let n = steps();
    let h = 1e-5;
    let fmu = Fmu::load("ActiveAuxiliaryBearing");
    let vars = variables(&fmu.xml);
    let outputs: Vec<u32> = float_vars(&vars, "output").iter().map(|v| v.vr).collect();
    let fx = fmu.vr("contactForce.x");
    let fy = fmu.vr("contactForce.y");
    let inst = fmu.instantiate("long");
    assert_eq!(inst.enter_init(0.0), OK);
    assert_eq!(inst.set_bool(fmu.vr("pid.enabled"), true), OK);
    assert_eq!(inst.exit_init(), OK, "{:?}", inst.messages());
    let mut y = vec![0.0; outputs.len()];
    let mut peak: f64 = 0.0;
    for k in 0..n {
        let t = k as f64 * h;
        // 0.5 Hz: one period per 2e5 steps, so a long run sees many, the cheap one half.
        let w = 2.0 * std::f64::consts::PI * 0.5;
        let u = [200.0 * (w * t).sin(), -20.0 + 50.0 * (0.3 * w * t).cos()];
        assert_eq!(inst.set(&[fx, fy], &u), OK);
        let (mut a, mut b, mut c, mut last) = (false, false, false, f64::NAN);
        let s = unsafe {
            fmu.lib
                .fmi3DoStep(inst.ptr, t, h, true, &mut a, &mut b, &mut c, &mut last)
        };
        assert_eq!(s, OK, "step {k} at t = {t}: {:?}", inst.messages());
        assert_eq!(
            last.to_bits(),
            (t + h).to_bits(),
            "lastSuccessfulTime at {k}"
        );
        let s = unsafe {
            fmu.lib.fmi3GetFloat64(
                inst.ptr,
                outputs.as_ptr(),
                outputs.len(),
                y.as_mut_ptr(),
                y.len(),
            )
        };
        assert_eq!(s, OK);
        assert!(
            y.iter().all(|v| v.is_finite()),
            "non-finite output at step {k}: {y:?}"
        );
        peak = peak.max(y[0].abs());
    }
    // The drive moved the bearing (so the outputs checked were not trivially zero).
    assert!(peak > 0.0);
    // The importer's next point n h is the FMU's time to the last bit or within its
    // tolerance: one more step there is accepted.
    let t_end = n as f64 * h;
    assert_eq!(inst.step(t_end, h), OK, "{:?}", inst.messages());
    eprintln!("{n} steps of {h} s through the FMU: time kept, outputs finite, peak |x| {peak:e} m");
}

#[test]
fn undamped_energy_stays_within_the_integrator_bound() {
    let n = steps();
    let mut p = BearingParams::default();
    p.seal.damping = 0.0;
    p.isolator.damping = 0.0;
    p.piezo.damping = 0.0;
    p.fluid.viscosity = 0.0;
    p.control_on = false;
    let mut b = ActiveAuxiliaryBearing::new(&p).unwrap();
    let pulse = BearingInput {
        contact_force: [1e4, -5e3],
        actuator_disturbance: [0.0; 4],
    };
    let h = 1e-6;
    for _ in 0..10 {
        b.step(&pulse, h).unwrap();
    }
    let e0 = b.energy();
    assert!(e0 > 0.0);
    let free = BearingInput::default();
    let mut worst: f64 = 0.0;
    for k in 0..n {
        b.step(&free, h).unwrap();
        if k % 16 == 0 || k == n - 1 {
            let e = b.energy();
            assert!(e.is_finite(), "energy {e} at step {k}");
            worst = worst.max((e / e0 - 1.0).abs());
        }
        let o = b.output();
        if k % 1024 == 0 {
            assert!(o.displacement.iter().all(|v| v.is_finite()));
        }
    }
    let bound = (n as f64 * 1e-15).max(1e-9);
    eprintln!("undamped, {n} steps of {h} s: max |E/E0 - 1| = {worst:.3e} (bound {bound:.1e})");
    assert!(worst < bound, "energy drift {worst:e} beyond {bound:e}");
}
