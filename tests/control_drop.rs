//! Co-simulated rotor drop (docs/control.md, section 4): RotorAMB.fmu with two
//! ActiveAuxiliaryBearing.fmu instances through `aab simulate`. With the shipped defaults the
//! contact-force reducing law (`controller = admittance`) gives a lower peak contact force than
//! the passive bearing, keeps its voltages in [0, v_max] and its travel within the 100 µm stroke.
//!
//! The case is the drop in which the peak contact force is set by the rub after landing, where a
//! controller can act: clearance 0.4 mm, 2000 rad/s, friction 0.3, AMBs failing at 10 ms, 40 ms
//! at a 10 µs step (about a second each). At lower speeds the peak is the first landing spike,
//! 20 µs after first contact and before any sensed signal reaches the bearing through the
//! hydraulic line; no bearing-side law can change it (docs/control.md).
//!
//! Needs `target/fmu/*.fmu` (`bash scripts/build-fmus.sh`).
use std::path::{Path, PathBuf};
use std::process::Command;

fn fmu(name: &str) -> PathBuf {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/fmu")
        .join(name);
    assert!(
        p.is_file(),
        "{} is missing: build the FMUs first with `bash scripts/build-fmus.sh`",
        p.display()
    );
    p
}

struct Run {
    peak_force: f64,
    peak_travel: f64,
    v_min: f64,
    v_max: f64,
}

/// One drop; `controller` None = passive bearing (pid.enabled = false).
fn drop(controller: Option<&str>) -> Run {
    let rotor = fmu("RotorAMB.fmu");
    let bearing = fmu("ActiveAuxiliaryBearing.fmu");
    let dir = std::env::temp_dir().join(format!(
        "aab-control-drop-{}-{}",
        std::process::id(),
        controller.unwrap_or("passive")
    ));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("o.csv");
    let mut c = Command::new(env!("CARGO_BIN_EXE_aab"));
    c.arg("simulate")
        .arg("--fmu")
        .arg(format!("rotor={}", rotor.display()));
    for b in ["A", "B"] {
        c.arg("--fmu").arg(format!("{b}={}", bearing.display()));
        for ax in ["x", "y"] {
            c.arg("--connect").arg(format!(
                "rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}"
            ));
            c.arg("--connect").arg(format!(
                "{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"
            ));
            c.arg("--connect").arg(format!(
                "{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"
            ));
            c.arg("--record")
                .arg(format!("rotor.auxBearing{b}.contactForce.{ax}"));
            c.arg("--record").arg(format!("{b}.displacement.{ax}"));
        }
        for a in ["xNeg", "xPos", "yNeg", "yPos"] {
            c.arg("--record").arg(format!("{b}.actuator.{a}.voltage"));
        }
        match controller {
            None => {
                c.arg("--set").arg(format!("{b}.pid.enabled=false"));
            }
            Some(k) => {
                c.arg("--set").arg(format!("{b}.pid.enabled=true"));
                c.arg("--set").arg(format!("{b}.controller={k}"));
            }
        }
    }
    for s in [
        "rotor.amb.failureTime=0.01",
        "rotor.clearance=0.0004",
        "rotor.speed=2000.0",
        "rotor.friction=0.3",
    ] {
        c.arg("--set").arg(s);
    }
    c.args(["--stop-time", "0.04", "--step", "1e-5", "--output"])
        .arg(&out);
    let o = c.output().expect("run aab");
    assert!(
        o.status.success(),
        "aab simulate failed: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let text = std::fs::read_to_string(&out).unwrap();
    let _ = std::fs::remove_dir_all(&dir);
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |n: &str| {
        head.iter()
            .position(|h| *h == n)
            .unwrap_or_else(|| panic!("no column {n}"))
    };
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let mut r = Run {
        peak_force: 0.0,
        peak_travel: 0.0,
        v_min: f64::INFINITY,
        v_max: f64::NEG_INFINITY,
    };
    for b in ["A", "B"] {
        let (fx, fy) = (
            col(&format!("rotor.auxBearing{b}.contactForce.x")),
            col(&format!("rotor.auxBearing{b}.contactForce.y")),
        );
        let (dx, dy) = (
            col(&format!("{b}.displacement.x")),
            col(&format!("{b}.displacement.y")),
        );
        let vs: Vec<usize> = ["xNeg", "xPos", "yNeg", "yPos"]
            .iter()
            .map(|a| col(&format!("{b}.actuator.{a}.voltage")))
            .collect();
        for row in &rows {
            r.peak_force = r.peak_force.max(row[fx].hypot(row[fy]));
            r.peak_travel = r.peak_travel.max(row[dx].hypot(row[dy]));
            for &v in &vs {
                r.v_min = r.v_min.min(row[v]);
                r.v_max = r.v_max.max(row[v]);
            }
        }
    }
    r
}

#[test]
fn contact_force_law_lowers_the_peak_contact_force_of_a_drop() {
    let passive = drop(None);
    let adm = drop(Some("admittance"));
    println!(
        "peak contact force: passive {:.1} N, admittance {:.1} N; travel {:.1} µm vs {:.1} µm; \
         voltages [{}, {}] V",
        passive.peak_force,
        adm.peak_force,
        adm.peak_travel * 1e6,
        passive.peak_travel * 1e6,
        adm.v_min,
        adm.v_max
    );
    // The drop reaches a rub of some hundred newtons at least (the case is meaningful).
    assert!(passive.peak_force > 1000.0, "{}", passive.peak_force);
    // The law lowers this peak by 23 % (1308 -> 1002 N, docs/control.md). The rub after
    // landing is sensitive: controllers that do nothing measurable (the paper's PID) move its
    // peak by up to 5 % either way; requiring 10 % keeps the test about the law.
    assert!(
        adm.peak_force < 0.9 * passive.peak_force,
        "admittance peak {} N not below the passive {} N",
        adm.peak_force,
        passive.peak_force
    );
    assert!(adm.peak_travel <= 100e-6, "travel {}", adm.peak_travel);
    // v_max of the default stack: 1000 V.
    assert!(
        adm.v_min >= 0.0 && adm.v_max <= 1000.0,
        "{} {}",
        adm.v_min,
        adm.v_max
    );
    // The controller really acted (the voltages left v_max/2).
    assert!(adm.v_min < 500.0 || adm.v_max > 500.0);
}
