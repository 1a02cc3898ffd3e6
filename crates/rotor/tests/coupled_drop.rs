//! The coupled drop at the 10 µs step of the real-time benchmark (`tests/support/coupled_drop.rs`):
//! the first contact and the peak contact force of the rotor are those of the dense form of the
//! substep update (docs/rotor.md, "The substep update") with the ladder's exponential summed as
//! a series (docs/rotor.md, "The discretisation's exponential").

mod support {
    #[path = "coupled_drop.rs"]
    pub mod coupled_drop;
}
use support::coupled_drop::{run, H};

/// Peak contact force of the dense form of the update [N].
const PEAK: f64 = 7.903_702_937_457_76e2;
/// Larger normal force (A's) after the first contact step, dense form of the update [N].
const ONSET: f64 = 7.930_238_314_585_529e1;

#[test]
fn peak_and_first_contact_of_the_drop() {
    let d = run(5000, &[]);
    let first = d
        .outputs
        .iter()
        .position(|o| o.normal_force.iter().any(|f| *f != 0.0))
        .expect("the rotor lands");
    let peak = d
        .outputs
        .iter()
        .flat_map(|o| o.contact_force.iter().map(|f| f[0].hypot(f[1])))
        .fold(0.0, f64::max);
    let t_first = (first + 1) as f64 * H;
    let onset = d.outputs[first].normal_force;
    println!(
        "first contact at the end of step {first} (t = {t_first:e} s), normal force then {:.17e} N / {:.17e} N; peak {peak:.17e} N",
        onset[0], onset[1]
    );
    // PEAK and ONSET are the values of the dense form of the same update, `Φ s + Γ0 u0 + Γ1 Δu`
    // with the 2nm modal loads (docs/benchmarks.md: 790.4 N at 10 µs with the contact substep =
    // step). The engine's form (docs/rotor.md, "The substep update") differs only in the order
    // of the roundings of the forcing terms (relative 1e-16 per substep). The force at the onset is a Hertz law of a
    // penetration of ~1e-6 m read off displacements of ~5e-4 m, which amplifies that to 7.2e-12
    // (5.2e-11 at B), the peak to 2.2e-13; 1e-9 is the bound for the same physics.
    // Both values moved once, with the exponential of the ladder's finest rung: a Padé of the
    // unbalanced augmented matrix (error ~1e-10 in Γ0 of the flexible modes) gave a peak
    // 4.9e-8 and an onset force 4.2e-6 higher; the series (Γ0 within 6e-16 of the closed
    // form, `model.rs` tests) and a Padé of the balanced matrix agree within 1.9e-10 (peak)
    // and 1.4e-8 (onset), so the old values carried the old exponential's error.
    assert_eq!(first, 2010, "first contact at t = {t_first} s");
    let rel = |x: f64, want: f64| (x - want).abs() / want;
    assert!(rel(peak, PEAK) <= 1e-9, "peak {peak} N against {PEAK} N");
    let force = onset[0].max(onset[1]);
    assert!(
        rel(force, ONSET) <= 1e-9,
        "onset {force} N against {ONSET} N"
    );
}
