//! Every number of the paper-vs-ours table in docs/physics.md, with its tolerance.
#![allow(clippy::needless_range_loop)]
use aab_bearing::line::sections;
use aab_bearing::*;
use aab_bearing_studies::analysis::*;
use nalgebra::DMatrix;
use std::f64::consts::PI;

fn close(ours: f64, expect: f64, rel: f64, what: &str) {
    println!("{what}: {ours}");
    assert!(
        (ours / expect - 1.0).abs() < rel,
        "{what}: {ours} vs documented {expect}"
    );
}

#[test]
fn line_frequencies_below_3khz() {
    let p = BearingParams::default();
    let f = line_frequencies_chained(&p, 3000.0);
    // Documented: 662.3 and 2033.1 Hz; golden-section peak location is converged to 1e-9,
    // the table rounds to 0.1 Hz: 1e-4 relative.
    assert_eq!(f.len(), 2, "{f:?}");
    close(f[0], 662.26, 1e-4, "line f1 [Hz]");
    close(f[1], 2033.07, 1e-4, "line f2 [Hz]");
}

#[test]
fn paper_5926_17709_are_quarter_wave_of_external_pipe() {
    let p = BearingParams::default();
    let w = line_frequencies_product(&p, 3000.0);
    let ext = sections(&p)[2];
    let wq = 2.0 * PI * ext.c0() / (4.0 * ext.length);
    // The product reading's poles are exactly (2n-1)·c0/(4l) of the external pipe (the
    // laminar loss shifts them by < 1e-4).
    close(2.0 * PI * w[0], wq, 1e-4, "product reading w1 [rad/s]");
    close(
        2.0 * PI * w[1],
        3.0 * wq,
        1e-4,
        "product reading w2 [rad/s]",
    );
    // ... and within 1.3 % of the paper's 5926 / 17709 rad/s.
    assert!((2.0 * PI * w[0] / 5926.0 - 1.0).abs() < 0.013);
    assert!((2.0 * PI * w[1] / 17709.0 - 1.0).abs() < 0.013);
}

/// The reading that gives the paper's count of 4: Fig. 3(b) as the product of the four
/// sections' N = 10 series transfers (the product reading that reproduces 5926/17709 rad/s).
/// Its first 4 peaks are the exact product's (the external pipe's 1st, 2nd and 3rd quarter
/// waves and the internal pipe's 1st) before the series makes its first artefact.
#[test]
fn paper_4_natural_frequencies_are_the_series_product_before_its_first_artefact() {
    let p = BearingParams::default();
    let exact = line_frequencies_product(&p, 12000.0);
    let series = line_frequencies_product_series(&p, 12000.0, 10);
    // Peak search converged to 1e-9; rounding in docs/physics.md 1e-4.
    for (k, f) in [951.6, 2854.7, 4696.5].iter().enumerate() {
        close(series[k], *f, 1e-4, &format!("series product f{}", k + 1));
        close(exact[k], *f, 1e-4, &format!("exact product f{}", k + 1));
    }
    // The 4th is the external pipe's third quarter wave, 0.6 % high in the series (Γl = 7.9
    // is near the edge of what 11 Taylor terms resolve): tolerance 1 % on the exact value.
    close(series[3], exact[3], 0.01, "series product f4 against exact");
    // The 5th series peak is an artefact: 5.5 kHz, where the exact product has none (its next
    // is the 4th quarter wave at 6.66 kHz).
    close(series[4], 5506.0, 1e-3, "first artefact [Hz]");
    assert!(exact.iter().all(|f| (f / series[4] - 1.0).abs() > 0.1));
    // In rad/s, as the paper quotes 5926/17709: the 4 lie below 3.1e4 rad/s.
    assert!(2.0 * PI * series[3] < 3.1e4);
}

#[test]
fn system_natural_frequencies_and_flatness() {
    let p = BearingParams::default();
    let w = system_frequencies(&p, 2.0e4).unwrap();
    close(w[0], 3637.1, 1e-4, "system w1 [rad/s]");
    close(w[1], 10211.8, 1e-4, "system w2 [rad/s]");
    let (mx, at1k) = flatness(&p, 1000.0).unwrap();
    // 2000-point scan of a resonance with ζ ≈ 0.1: the sampled maximum is within 0.5 %.
    close(mx, 6.41, 5e-3, "max |H|/|H(0)| up to 1 kHz");
    close(at1k, 1.2525, 1e-3, "|H(1 kHz)|/|H(0)|");
}

#[test]
fn reynolds_numbers() {
    let p = BearingParams::default();
    close(reynolds_paper_reading(&p), 1986.0, 1e-3, "Re paper reading");
    let (vp, vpipe, re, wo, red) = reynolds_physical(&p, 100e-6, 1000.0);
    close(vp, 0.6283, 1e-3, "piston velocity [m/s]");
    close(vpipe, 13.68, 1e-3, "pipe velocity [m/s]");
    close(re, 11768.0, 1e-3, "pipe Re");
    close(wo, 63.66, 1e-3, "Womersley");
    close(red, 130.7, 1e-3, "Stokes-layer Re");
    // Stokes-layer transition in oscillatory pipe flow starts near Re_δ ≈ 500 (Hino et al.).
    assert!(red < 500.0);
}

/// Time-domain numbers at the default resolution (4 segments), 10 kN for 10 µs, h = 1 µs.
/// Tolerance 1e-3: the run is deterministic; 1e-3 covers the rounding in the table.
#[test]
fn impulse_numbers() {
    let p = BearingParams::default();
    let b = impulse(
        &p,
        ImpulseAt::Bearing,
        PULSE_FORCE,
        PULSE_DURATION,
        1e-6,
        10e-3,
        1,
    )
    .unwrap();
    close(
        Trace::max(&b.xb) * 1e6,
        20.35,
        1e-3,
        "Fig 6 bearing peak [µm]",
    );
    close(
        -Trace::min(&b.xb) / Trace::max(&b.xb),
        0.7107,
        1e-3,
        "Fig 6 overshoot ratio",
    );
    close(
        Trace::max_abs(&b.xl) * 1e6,
        5.655,
        1e-3,
        "Fig 6 actuator [µm]",
    );
    close(b.min_contact, 2964.0, 1e-3, "Fig 6 min contact force [N]");
    assert!(b.min_pressure > 0.0);
    let a = impulse(
        &p,
        ImpulseAt::Piezo,
        PULSE_FORCE,
        PULSE_DURATION,
        1e-6,
        10e-3,
        1,
    )
    .unwrap();
    close(
        Trace::max_abs(&a.xb) * 1e6,
        5.655,
        1e-3,
        "Fig 7 bearing [µm]",
    );
    close(
        Trace::max_abs(&a.xl) * 1e6,
        16.38,
        1e-3,
        "Fig 7 disturbed actuator [µm]",
    );
    close(
        Trace::max_abs(&a.xr) * 1e6,
        5.777,
        1e-3,
        "Fig 7 undisturbed actuator [µm]",
    );
    // Maxwell-Betti reciprocity: x_b due to a force at the stack equals x_l due to the same
    // force at the bearing (symmetric mass/stiffness/damping network): round-off only.
    for (u, v) in a.xb.iter().zip(&b.xl) {
        assert!((u - v).abs() < 1e-9 * 5.7e-6);
    }
}

#[test]
fn pid_effect_and_loop_gain() {
    let p = BearingParams::default();
    let (g, lp, ld) = loop_gains(&p).unwrap();
    close(g, 7.539e-9, 1e-3, "static x_b/u_c [m/N]");
    close(lp, 7.539e-5, 1e-3, "proportional loop gain");
    close(ld, 0.137, 5e-3, "derivative loop gain at w1");
    let mut c = p.clone();
    c.control_on = true;
    let open = impulse(
        &p,
        ImpulseAt::Piezo,
        PULSE_FORCE,
        PULSE_DURATION,
        1e-6,
        10e-3,
        1,
    )
    .unwrap();
    let cl = impulse(
        &c,
        ImpulseAt::Piezo,
        PULSE_FORCE,
        PULSE_DURATION,
        1e-6,
        10e-3,
        1,
    )
    .unwrap();
    let rms =
        |v: &[f64]| (v[2000..].iter().map(|x| x * x).sum::<f64>() / (v.len() - 2000) as f64).sqrt();
    let peak_ratio = Trace::max_abs(&cl.xb) / Trace::max_abs(&open.xb);
    let rms_ratio = rms(&cl.xb) / rms(&open.xb);
    println!("PID: peak ratio {peak_ratio}, rms ratio after 2 ms {rms_ratio}");
    // With the paper's gains the PID changes the peak by < 0.1 % and the residual
    // oscillation by a few % (it does not reduce it): documented 1.000 and 1.038.
    assert!((peak_ratio - 1.0).abs() < 1e-3);
    close(rms_ratio, 1.038, 5e-3, "PID rms ratio");
}

#[test]
fn pulse_duration_dependence() {
    let p = BearingParams::default();
    // Short pulses: the peak is proportional to the impulse F·τ (τ ≪ 2π/ω1 ≈ 1.7 ms).
    let a = impulse(&p, ImpulseAt::Bearing, PULSE_FORCE, 1e-6, 1e-6, 3e-3, 1).unwrap();
    let b = impulse(&p, ImpulseAt::Bearing, PULSE_FORCE, 3e-6, 1e-6, 3e-3, 1).unwrap();
    let r = Trace::max(&b.xb) / Trace::max(&a.xb);
    // Linear in τ up to the pulse's own dynamics (ωτ ≈ 0.05 at the highest excited modes): 1 %.
    assert!((r / 3.0 - 1.0).abs() < 0.01, "{r}");
    // The pulse that would give the paper's 58 µm (inference, not a tuning).
    close(
        pulse_for_peak(&p, 58e-6).unwrap() * 1e6,
        28.92,
        2e-3,
        "τ for 58 µm [µs]",
    );
    // Lift-off with the 5 kN preload begins between 30 and 100 µs pulse length.
    let l = impulse(&p, ImpulseAt::Bearing, PULSE_FORCE, 100e-6, 1e-6, 3e-3, 1).unwrap();
    assert!(l.min_contact < 0.0);
}

/// Poles of the N = 10 series (14) for a lossless section: the denominator is even in Γl, so
/// any root y = (Γl)² off the negative real axis gives a right-half-plane pole: unusable in
/// the time domain.
#[test]
fn series_n10_has_unstable_poles() {
    // Σ_{n=0}^{10} y^n/(2n)!: companion matrix of the monic polynomial in y.
    let mut c = [0.0f64; 11];
    let mut fact = 1.0;
    for n in 0..=10 {
        if n > 0 {
            fact *= (2 * n - 1) as f64 * (2 * n) as f64;
        }
        c[n] = 1.0 / fact;
    }
    let deg = 10;
    let mut m = DMatrix::<f64>::zeros(deg, deg);
    for i in 1..deg {
        m[(i, i - 1)] = 1.0;
    }
    for i in 0..deg {
        m[(i, deg - 1)] = -c[i] / c[deg];
    }
    let roots = m.complex_eigenvalues();
    let mut unstable = 0;
    for y in roots.iter() {
        let s = y.sqrt(); // Γl = ±sqrt(y); the pair ±s always includes Re ≥ 0
        if s.re.abs() > 1e-6 * s.norm() {
            unstable += 1;
        }
    }
    // The first roots approximate -( (2k-1)π/2 )² accurately:
    let mut neg: Vec<f64> = roots
        .iter()
        .filter(|y| y.im.abs() < 1e-9 * y.norm())
        .map(|y| y.re)
        .collect();
    neg.sort_by(|a, b| b.partial_cmp(a).unwrap());
    assert!((neg[0] / -(PI / 2.0).powi(2) - 1.0).abs() < 1e-9);
    println!("N=10 series: {unstable} of {deg} root pairs give right-half-plane poles");
    assert!(unstable >= 2);
}

#[test]
fn figures_complete() {
    let figs = aab_bearing_studies::figures::all_figures().unwrap();
    let ids: Vec<&str> = figs.iter().map(|f| f.id.as_str()).collect();
    for id in [
        "fig3a", "fig3b", "fig5", "fig6a", "fig6b", "fig6c", "fig7a", "fig7b", "fig7c", "fig8a",
        "fig8b", "fig8c", "fig8d",
    ] {
        assert!(ids.contains(&id), "missing {id}");
    }
    for f in &figs {
        for s in &f.series {
            assert_eq!(s.x.len(), s.y.len());
            assert!(s.y.iter().all(|v| v.is_finite()), "{} {}", f.id, s.label);
        }
    }
}

/// Fig. 7 against Fig. 6: no pulse length reproduces both. The paper's bearing peak from a
/// piezo impulse (≈ 70 µm) exceeds the one from an impulse at the bearing (58 µm), a ratio of
/// 1.21; in the model the ratio is at most 0.28 over τ = 1 µs … 2 ms (the line and the stack
/// take most of the piezo's impulse). 70 µm from the piezo alone needs τ ≈ 150 µs, at which an
/// impulse at the bearing gives 250 µm.
#[test]
fn fig7_over_fig6_stays_below_the_papers_ratio_for_every_pulse_length() {
    let mut p = BearingParams {
        control_on: false,
        ..BearingParams::default()
    };
    // The paper's model has no housing end stop; the long pulses here push the bearing
    // past our 200 µm one, which would cap the direct peak and hide the comparison.
    p.end_stop.stiffness = 0.0;
    let mut worst: f64 = 0.0;
    for tau in [1e-6, 1e-5, 2.9e-5, 1e-4, 1.5e-4, 2e-4, 4e-4, 1e-3, 2e-3] {
        let peak = |at| {
            let tr = impulse(&p, at, PULSE_FORCE, tau, 1e-6, 10e-3 + tau, 1).unwrap();
            Trace::max_abs(&tr.xb)
        };
        let (direct, via_piezo) = (peak(ImpulseAt::Bearing), peak(ImpulseAt::Piezo));
        println!(
            "tau {tau:.1e} s: bearing {:.2} µm from a bearing impulse, {:.2} µm from a piezo impulse",
            direct * 1e6,
            via_piezo * 1e6
        );
        if tau == 1.5e-4 {
            // documented: ≈ 70 µm via the piezo, ≈ 250 µm direct (10 % band: "≈" in the text)
            assert!((via_piezo * 1e6 / 70.0 - 1.0).abs() < 0.1, "{via_piezo}");
            assert!((direct * 1e6 / 250.0 - 1.0).abs() < 0.1, "{direct}");
        }
        worst = worst.max(via_piezo / direct);
    }
    println!("largest ratio piezo/bearing: {worst:.3} (paper 70/58 = 1.207)");
    // Documented 0.28; the margin to the paper's 1.21 is a factor of 4, far beyond any
    // resolution effect of the 4-segment line (7 % on the peak).
    assert!(worst < 0.3, "{worst}");
}
