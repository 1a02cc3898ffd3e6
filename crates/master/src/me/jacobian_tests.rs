//! The assembled Jacobian of the coupled drop (RotorAMB and two ActiveAuxiliaryBearing, all
//! Model Exchange) against central differences of the whole right-hand side, in contact: the
//! bearings' exact blocks, the rotor's differenced ones and the chain rule through the
//! connections together.

use std::cell::RefCell;
use std::path::PathBuf;

use super::integrator::{integrate, Hybrid, PointEnd, SolverChoice, Tolerances};
use super::system::Plant;
use crate::fmu::Interface;
use crate::system::{System, SystemSpec, VarRef};

fn project_fmu(name: &str) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../target/fmu")
        .join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `scripts/build-fmus.sh` first",
        p.display()
    );
    p
}

fn drop_system() -> System {
    let mut spec = SystemSpec::default();
    spec.add_component("rotor", &project_fmu("RotorAMB"))
        .unwrap();
    let set = |spec: &mut SystemSpec, s: &str| {
        spec.parameters.push(VarRef::parse_assignment(s).unwrap());
    };
    set(&mut spec, "rotor.amb.failureTime=0.01");
    for b in ["A", "B"] {
        spec.add_component(b, &project_fmu("ActiveAuxiliaryBearing"))
            .unwrap();
        set(&mut spec, &format!("{b}.pid.enabled=true"));
        for ax in ["x", "y"] {
            for (from, to) in [
                (
                    format!("rotor.auxBearing{b}.contactForce.{ax}"),
                    format!("{b}.contactForce.{ax}"),
                ),
                (
                    format!("{b}.displacement.{ax}"),
                    format!("rotor.auxBearing{b}.displacement.{ax}"),
                ),
                (
                    format!("{b}.velocity.{ax}"),
                    format!("rotor.auxBearing{b}.velocity.{ax}"),
                ),
            ] {
                spec.connections
                    .push((VarRef::parse(&from).unwrap(), VarRef::parse(&to).unwrap()));
            }
        }
    }
    for c in ["rotor", "A", "B"] {
        spec.interfaces
            .push((c.to_string(), Interface::ModelExchange));
    }
    System::build(&spec, false).unwrap()
}

#[test]
fn assembled_jacobian_of_the_coupled_drop_matches_central_differences() {
    let mut sys = drop_system();
    let record: Vec<VarRef> = ["A", "B"]
        .iter()
        .flat_map(|b| {
            ["x", "y"]
                .map(|ax| VarRef::parse(&format!("rotor.auxBearing{b}.contactForce.{ax}")).unwrap())
        })
        .collect();
    let mut plant = Plant::new(&mut sys, &record).unwrap();
    let (x0, nominals, first) = plant.initialize(0.0, 0.025).unwrap();
    let rtol = 1e-6;
    let tol = Tolerances {
        rtol,
        atol: nominals.iter().map(|n| rtol * n).collect(),
    };
    let cell = RefCell::new(plant);
    let mut checked = false;
    integrate(
        &cell,
        0.0,
        &x0,
        0.025,
        1e-6,
        &tol,
        SolverChoice::default(),
        first,
        false,
        &mut |m, t, x| {
            let mut p = m.borrow_mut();
            p.communication_point(t, x).unwrap();
            let f = p.recorded();
            let force = |i: usize| match f[i] {
                crate::fmu::Value::Float(v) => v,
                _ => 0.0,
            };
            let in_contact = force(0).hypot(force(1)) > 100.0 || force(2).hypot(force(3)) > 100.0;
            if !in_contact {
                return Ok(PointEnd::default());
            }
            compare(&mut p, t, x, &nominals);
            checked = true;
            Ok(PointEnd {
                inputs_changed: false,
                stop: true,
            })
        },
    )
    .unwrap();
    assert!(checked, "the drop never reached a contact force of 100 N");
}

/// J (assembled) against central differences at (t, x), both scaled by the states' nominals
/// (J_ij nom_j / nom_i: the Newton matrix in the units of the error control).
fn compare(p: &mut Plant<'_>, t: f64, x: &[f64], nom: &[f64]) {
    let n = x.len();
    p.eval_jacobian(t, x).unwrap();
    let mut ja = vec![vec![0.0; n]; n];
    let mut e = vec![0.0; n];
    for j in 0..n {
        e.fill(0.0);
        e[j] = 1.0;
        let mut col = vec![0.0; n];
        p.jacobian_times(&e, &mut col);
        for i in 0..n {
            ja[i][j] = col[i];
        }
    }
    let mut jd = vec![vec![0.0; n]; n];
    let (mut fp, mut fm) = (vec![0.0; n], vec![0.0; n]);
    for j in 0..n {
        // Central differences: truncation ∝ h², round-off ∝ ε/h, balanced at h ∝ ε^(1/3).
        let h = f64::EPSILON.cbrt() * x[j].abs().max(nom[j]);
        let mut xp = x.to_vec();
        xp[j] += h;
        p.derivatives(t, &xp, &mut fp).unwrap();
        let mut xm = x.to_vec();
        xm[j] -= h;
        p.derivatives(t, &xm, &mut fm).unwrap();
        let hh = xp[j] - xm[j];
        for i in 0..n {
            jd[i][j] = (fp[i] - fm[i]) / hh;
        }
    }
    let mut f0 = vec![0.0; n];
    p.derivatives(t, x, &mut f0).unwrap();
    let mut worst = (0.0_f64, 0, 0);
    for i in 0..n {
        let scale = |j: usize| nom[j] / nom[i];
        let row_max = (0..n)
            .map(|j| (jd[i][j] * scale(j)).abs())
            .fold(0.0, f64::max);
        for j in 0..n {
            let d = ((ja[i][j] - jd[i][j]) * scale(j)).abs() / row_max.max(f64::MIN_POSITIVE);
            if d > worst.0 {
                worst = (d, i, j);
            }
        }
    }
    eprintln!(
        "t={t}: worst scaled deviation {:.3e} at ({}, {}): assembled {:e}, differenced {:e}",
        worst.0, worst.1, worst.2, ja[worst.1][worst.2], jd[worst.1][worst.2]
    );
    // The bearings' blocks are exact and the chain rule adds only round-off; the rotor's are
    // forward differences (step sqrt(ε) times the state's scale), whose truncation error is
    // relative to the contact law's curvature over that step: measured 8.6e-6 (a bearing row
    // on a rotor state, through the contact force), the reference's own error ε^(2/3) far
    // below. A coupling term left out or of the wrong sign is off by 1 or 2 on this measure.
    assert!(worst.0 <= 1e-4, "worst {worst:?}");
}
