//! The coupled drop at the 10 µs step of the real-time benchmark (`tests/support/coupled_drop.rs`):
//! the peak contact force and the first contact of the rotor are those of the dense update
//! (the engine's step form is exact; see docs/rotor.md, "The substep update").

mod support {
    #[path = "coupled_drop.rs"]
    pub mod coupled_drop;
}
use support::coupled_drop::{run, H};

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
    // Every bit of the connected and the main recorded outputs of every step (FNV-1a).
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |x: f64| {
        for b in x.to_bits().to_le_bytes() {
            hash = (hash ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    for o in &d.outputs {
        for b in 0..2 {
            for j in 0..2 {
                eat(o.contact_force[b][j]);
                eat(o.mean_contact_force[b][j]);
                eat(o.rotor_displacement[b][j]);
                eat(o.rotor_velocity[b][j]);
                eat(o.amb_force[b][j]);
            }
            eat(o.peak_normal_force[b]);
        }
        eat(o.spin_speed);
    }
    println!("first contact at the end of step {first} (t = {t_first:e} s), peak {peak:.17e} N, hash {hash:#018x}");
    // The values of the dense [Φ Γ] update (docs/benchmarks.md: 790.4 N at 10 µs with the
    // contact substep = step). The update's arithmetic is the same operation for operation
    // (docs/rotor.md, "The substep update"), so they are pinned to the bit.
    assert_eq!(first, 2010, "first contact at t = {t_first} s");
    assert_eq!(
        peak.to_bits(),
        7.903_703_323_662_908e2_f64.to_bits(),
        "peak {peak} N"
    );
    assert_eq!(
        hash, 0xa926_efc2_5fa6_9b99,
        "outputs differ from the dense update's"
    );
}
