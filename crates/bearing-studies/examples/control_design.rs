//! Design search behind the defaults of `ControlParams` (docs/control.md): grids of gains,
//! each evaluated on the ±30 % plant set (exact line), margins required GM ≥ 6 dB and
//! PM ≥ 45° on every plant. `cargo run -p aab-bearing-studies --release --example control_design`.
use aab_bearing::*;
use aab_bearing_studies::control::*;
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

fn band(grid: &[f64], v: &[C64], lo_hz: f64, hi_hz: f64) -> Vec<(f64, C64)> {
    grid.iter()
        .zip(v)
        .filter(|(w, _)| **w >= 2.0 * PI * lo_hz && **w <= 2.0 * PI * hi_hz)
        .map(|(w, c)| (*w, *c))
        .collect()
}

fn ok(r: &RobustMargins) -> bool {
    r.worst_gain.0 >= 2.0 && r.worst_phase.0 >= 45.0
}

fn main() {
    let p = BearingParams::default();
    let which = std::env::args().nth(1).unwrap_or_else(|| "all".into());
    let corners: usize = std::env::args()
        .nth(2)
        .map(|s| s.parse().unwrap())
        .unwrap_or(60);
    let set = plant_frf_set(&p, corners).expect("the plant set has a frequency response");
    let nom = &set[0].1;
    let passive = nom.gf.clone();
    let pk_pass = band(&nom.grid, &passive, 0.1, 5000.0)
        .iter()
        .map(|(_, c)| c.norm())
        .fold(0.0, f64::max);
    println!(
        "passive: static {:.4e} m/N, peak {:.4e} m/N",
        passive[0].norm(),
        pk_pass
    );
    let paper = LinearLaw::pid(p.pid.kp, p.pid.ki, p.pid.kd, p.pid.cutoff);
    println!("paper PID: {:?}", robust_margins(&paper, &set));
    if which == "all" || which == "pid" {
        let mut best: Vec<(f64, [f64; 4], RobustMargins)> = Vec::new();
        for kp in [0.0, 2e6, 5e6, 1e7, 2e7, 4e7] {
            for ki in [0.0, 1e9, 3e9, 1e10, 3e10, 1e11] {
                for kd in [0.0, 200.0, 500.0, 1000.0, 2000.0, 5000.0] {
                    for fc in [300.0, 600.0, 1000.0, 1500.0, 3000.0] {
                        let law = LinearLaw::pid(kp, ki, kd, 2.0 * PI * fc);
                        let r = robust_margins(&law, &set);
                        if !ok(&r) {
                            continue;
                        }
                        let c = nom.compliance(&law);
                        let pk = band(&nom.grid, &c, 0.1, 5000.0)
                            .iter()
                            .map(|(_, c)| c.norm())
                            .fold(0.0, f64::max);
                        best.push((pk, [kp, ki, kd, fc], r));
                    }
                }
            }
        }
        best.sort_by(|a, b| a.0.partial_cmp(&b.0).unwrap());
        for (pk, g, r) in best.iter().take(8) {
            println!(
                "PID {g:?}: peak compliance {:.4e} ({:.3} of passive) GM {:.2} PM {:.1} MM {:.3}",
                pk,
                pk / pk_pass,
                r.worst_gain.0,
                r.worst_phase.0,
                r.worst_modulus.0
            );
        }
    }
    if which == "all" || which == "force" {
        let mut best: Vec<(f64, f64, [f64; 4], RobustMargins)> = Vec::new();
        for ks in [0.0, 2e7, 4e7, 6e7, 8e7, 1e8] {
            for y in [0.0, 0.5, 1.0, 2.0, 4.0] {
                for c in [0.0, 1e3, 3e3, 1e4, 3e4] {
                    for fc in [150.0, 300.0, 600.0, 1000.0, 2000.0] {
                        let law = LinearLaw::force_law(&ForceLawParams {
                            softening: ks,
                            yield_gain: y,
                            damping: c,
                            cutoff: 2.0 * PI * fc,
                        });
                        let r = robust_margins(&law, &set);
                        if !ok(&r) {
                            continue;
                        }
                        let cl = nom.compliance(&law);
                        // softness gain at low frequency (up to 300 Hz) and worst amplification above
                        let lo = band(&nom.grid, &cl, 0.1, 300.0)
                            .iter()
                            .zip(band(&nom.grid, &passive, 0.1, 300.0))
                            .map(|((_, a), (_, b))| a.norm() / b.norm())
                            .fold(f64::INFINITY, f64::min);
                        let hi = band(&nom.grid, &cl, 0.1, 5000.0)
                            .iter()
                            .map(|(_, a)| a.norm())
                            .fold(0.0, f64::max)
                            / pk_pass;
                        // dissipation ratio in the whirl band 50-1000 Hz
                        let dis = band(&nom.grid, &cl, 50.0, 1000.0)
                            .iter()
                            .zip(band(&nom.grid, &passive, 50.0, 1000.0))
                            .map(|((_, a), (_, b))| a.im / b.im)
                            .fold(f64::INFINITY, f64::min);
                        if hi > 1.2 {
                            continue;
                        }
                        best.push((lo, dis, [ks, y, c, fc], r));
                    }
                }
            }
        }
        best.sort_by(|a, b| b.0.partial_cmp(&a.0).unwrap());
        println!("-- by low-frequency softness");
        for (lo, dis, g, r) in best.iter().take(8) {
            println!(
                "force {g:?}: softness x{lo:.3} dissipation x{dis:.3} GM {:.2} PM {:.1} MM {:.3}",
                r.worst_gain.0, r.worst_phase.0, r.worst_modulus.0
            );
        }
        best.sort_by(|a, b| b.1.partial_cmp(&a.1).unwrap());
        println!("-- by whirl-band dissipation");
        for (lo, dis, g, r) in best.iter().take(8) {
            println!(
                "force {g:?}: softness x{lo:.3} dissipation x{dis:.3} GM {:.2} PM {:.1} MM {:.3}",
                r.worst_gain.0, r.worst_phase.0, r.worst_modulus.0
            );
        }
    }
}
