//! `drop.ssp`, the demo's system as an SSP 1.0 archive: `aab simulate DIR/drop.ssp` repeats the
//! demo's `pid` case bit for bit (and its `passive` case with two `--set`s), the SSD and SSVs
//! validate against the SSP 1.0 schemas fmpy ships, and `examples/drop/` is what the code
//! writes for the default demo.

mod master_support;

use clap::Parser;
use master_support::*;
use std::path::Path;

/// The columns of a demo CSV, as `--record` flags.
fn record_flags(csv: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(csv).unwrap();
    let header = text.lines().next().unwrap();
    header
        .split(',')
        .skip(1)
        .flat_map(|c| ["--record".to_string(), c.to_string()])
        .collect()
}

#[test]
fn drop_ssp_repeats_the_demo_bit_for_bit() {
    drop_ssp_repeats_the_demo("drop_ssp", &[]);
}

/// The demo writes its default coupling, the interface-Jacobian one, into drop.ssp: the step
/// predictions connected, the rotor's mean contact force (not its end value) into the
/// bearings, and no contact substep to remember (the rotor takes it from the prediction's
/// horizon); `aab simulate drop.ssp` repeats it bit for bit. `--coupling contract` writes the
/// contract's connections alone.
#[test]
fn drop_ssp_carries_the_interface_jacobian_coupling_by_default() {
    let d = drop_ssp_repeats_the_demo("drop_ssp_ij", &["--step", "1e-5"]);
    let ssd = zip_entry(&d.join("drop.ssp"), "SystemStructure.ssd");
    let rotor_ssv = zip_entry(&d.join("drop.ssp"), "resources/rotor.ssv");
    assert!(!rotor_ssv.contains("contactStep"), "{rotor_ssv}");
    for b in ["A", "B"] {
        for c in [
            format!("startElement=\"{b}\" startConnector=\"stepPrediction.compliance.y\""),
            format!("startElement=\"rotor\" startConnector=\"auxBearing{b}.meanContactForce.x\""),
        ] {
            assert!(ssd.contains(&c), "{c} missing from the SSD");
        }
        assert!(
            !ssd.contains(&format!("startConnector=\"auxBearing{b}.contactForce.x\"")),
            "the end-of-step force is not connected with this coupling"
        );
    }
    let c = scratch("drop_ssp_contract");
    let o = aab()
        .args(["demo", "--out", c.to_str().unwrap()])
        .args(["--scenario", "gentle", "--coupling", "contract"])
        .args(["--stop-time", "0.001", "--no-step-check", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssd = zip_entry(&c.join("drop.ssp"), "SystemStructure.ssd");
    assert!(ssd.contains("startConnector=\"auxBearingA.contactForce.x\""));
    assert!(!ssd.contains("startConnector=\"stepPrediction.horizon\""));
    // A coupling that needs a fixed-step Gauss-Seidel pass is refused with another algorithm.
    let o = aab()
        .args(["demo", "--out", d.join("adaptive").to_str().unwrap()])
        .args(["--scenario", "gentle", "--coupling", "interface-jacobian"])
        .args(["--algorithm", "adaptive", "--quiet"])
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(
        stderr(&o).contains("needs --algorithm gauss-seidel"),
        "{}",
        stderr(&o)
    );
}

/// Runs the demo's gentle drop (failure at 2 ms, to 20 ms) with `extra` arguments, then
/// `aab simulate drop.ssp` for its pid and passive cases, each equal to the demo's CSV.
fn drop_ssp_repeats_the_demo(name: &str, extra: &[&str]) -> std::path::PathBuf {
    let d = scratch(name);
    let o = aab()
        .args(["demo", "--out", d.to_str().unwrap()])
        .args([
            "--scenario",
            "gentle",
            "--failure-time",
            "0.002",
            "--stop-time",
            "0.02",
        ])
        .args(extra)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssp = d.join("drop.ssp");
    assert!(ssp.is_file(), "aab demo writes drop.ssp: {}", stderr(&o));
    for (case, sets) in [
        ("pid", &[][..]),
        (
            "passive",
            &[
                "--set",
                "A.pid.enabled=false",
                "--set",
                "B.pid.enabled=false",
            ][..],
        ),
    ] {
        let demo_csv = d.join(format!("gentle-{case}.csv"));
        let out = d.join(format!("ssp-{case}.csv"));
        // No --stop-time, --step or --output-interval: the SSD's default experiment has them.
        let o = aab()
            .arg("simulate")
            .arg(&ssp)
            .args(sets)
            .args(record_flags(&demo_csv))
            .args(["--quiet", "--output", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{case}: {}", stderr(&o));
        let ours = std::fs::read_to_string(&out).unwrap();
        let demo = std::fs::read_to_string(&demo_csv).unwrap();
        assert_eq!(
            ours.lines().count(),
            2002,
            "{case}: 0 ... 0.02 s every 1e-5 s"
        );
        assert!(
            ours == demo,
            "{case}: aab simulate drop.ssp differs from the demo"
        );
        // Not vacuous: the rotor reached the bearings and pushed them.
        let (h, rows) = read_csv(&out);
        let f = column(&h, &rows, "rotor.auxBearingA.contactForce.y");
        assert!(f.iter().any(|&v| v != 0.0), "{case}: no contact in 0.02 s");
        let y = column(&h, &rows, "A.displacement.y");
        assert!(y.iter().any(|&v| v != 0.0), "{case}: bearing A never moved");
    }
    // The two cases differ, so the --set reached the SSV's parameters.
    assert_ne!(
        std::fs::read_to_string(d.join("gentle-pid.csv")).unwrap(),
        std::fs::read_to_string(d.join("gentle-passive.csv")).unwrap()
    );
    d
}

const VALIDATE: &str = r#"
import sys, zipfile
from fmpy.ssp.ssd import read_ssd, read_ssv
ssp = sys.argv[1]
ssd = read_ssd(ssp, validate=True)
names = sorted(n for n in zipfile.ZipFile(ssp).namelist() if n.endswith('.ssv'))
for n in names:
    read_ssv(ssp, resource=n, validate=True)
print(ssd.name, len(ssd.system.elements), len(ssd.system.connections), len(names))
"#;

fn validate(ssp: &Path) -> std::process::Output {
    std::process::Command::new(venv_python())
        .arg("-c")
        .arg(VALIDATE)
        .arg(ssp)
        .output()
        .unwrap()
}

/// A copy of `ssp` with one entry's text changed.
fn tampered(ssp: &Path, out: &Path, entry: &str, from: &str, to: &str) {
    let mut z = zip::ZipArchive::new(std::fs::File::open(ssp).unwrap()).unwrap();
    let mut entries: Vec<(String, Vec<u8>)> = Vec::new();
    for i in 0..z.len() {
        let mut f = z.by_index(i).unwrap();
        let mut b = Vec::new();
        std::io::Read::read_to_end(&mut f, &mut b).unwrap();
        if f.name() == entry {
            let t = String::from_utf8(b).unwrap();
            assert!(t.contains(from), "{entry} has no `{from}`");
            b = t.replacen(from, to, 1).into_bytes();
        }
        entries.push((f.name().to_string(), b));
    }
    let refs: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    zip_entries(out, &refs);
}

#[test]
fn drop_ssd_and_ssv_validate_against_the_ssp_schemas() {
    let d = scratch("drop_ssp_schema");
    let o = aab()
        .args(["demo", "--out", d.to_str().unwrap()])
        .args(["--scenario", "gentle", "--stop-time", "0.001", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssp = d.join("drop.ssp");
    let v = validate(&ssp);
    assert!(
        v.status.success(),
        "fmpy refuses drop.ssp: {}",
        String::from_utf8_lossy(&v.stderr)
    );
    // 3 components; 30 connections: per bearing the contract's 6 (force, displacement,
    // velocity; x and y) and the step prediction's 9 (horizon, 4 per axis); 3 parameter sets.
    assert_eq!(String::from_utf8_lossy(&v.stdout).trim(), "drop 3 30 3");
    // The validation is real: an element the schema does not allow, or a Boolean that is no
    // xs:boolean, is refused.
    let bad = d.join("bad-ssd.ssp");
    tampered(
        &ssp,
        &bad,
        "SystemStructure.ssd",
        "<ssd:Elements>",
        "<ssd:Elements><ssd:Bogus/>",
    );
    assert!(!validate(&bad).status.success());
    let bad = d.join("bad-ssv.ssp");
    tampered(
        &ssp,
        &bad,
        "resources/A.ssv",
        "value=\"true\"",
        "value=\"yes\"",
    );
    let v = validate(&bad);
    assert!(!v.status.success());
    assert!(
        String::from_utf8_lossy(&v.stderr).contains("boolean"),
        "{}",
        String::from_utf8_lossy(&v.stderr)
    );
}

/// drop.ssp of the FMI 2.0 twins, with an enumeration parameter: the SSV names the item, the
/// archive validates, and the run repeats the demo's.
#[test]
fn drop_ssp_of_the_fmi2_twins_with_an_enumeration() {
    let d = scratch("drop_ssp_fmi2");
    project_fmu2("RotorAMB");
    let o = aab()
        .args(["demo", "--out", d.to_str().unwrap()])
        .args([
            "--fmu-dir",
            repo().join("target/fmu/fmi2").to_str().unwrap(),
        ])
        .args([
            "--scenario",
            "gentle",
            "--failure-time",
            "0.002",
            "--stop-time",
            "0.02",
        ])
        .arg("--quiet")
        .args([
            "--set",
            "A.controller=admittance",
            "--set",
            "B.controller=3",
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssp = d.join("drop.ssp");
    let mut z = zip::ZipArchive::new(std::fs::File::open(&ssp).unwrap()).unwrap();
    for b in ["A", "B"] {
        let mut text = String::new();
        std::io::Read::read_to_string(
            &mut z.by_name(&format!("resources/{b}.ssv")).unwrap(),
            &mut text,
        )
        .unwrap();
        assert!(
            text.contains(
                r#"<ssv:Parameter name="controller"><ssv:Enumeration value="admittance"/>"#
            ),
            "{b}: {text}"
        );
    }
    let mut fmu = Vec::new();
    std::io::Read::read_to_end(
        &mut z.by_name("resources/ActiveAuxiliaryBearing.fmu").unwrap(),
        &mut fmu,
    )
    .unwrap();
    let mut inner = zip::ZipArchive::new(std::io::Cursor::new(fmu)).unwrap();
    let mut md = String::new();
    std::io::Read::read_to_string(&mut inner.by_name("modelDescription.xml").unwrap(), &mut md)
        .unwrap();
    assert!(
        md.contains(r#"fmiVersion="2.0""#),
        "the archive packs the FMI 2.0 twin"
    );
    let v = validate(&ssp);
    assert!(v.status.success(), "{}", String::from_utf8_lossy(&v.stderr));
    let out = d.join("ssp-pid.csv");
    let o = aab()
        .arg("simulate")
        .arg(&ssp)
        .args(record_flags(&d.join("gentle-pid.csv")))
        .args(["--quiet", "--output", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        std::fs::read_to_string(&out).unwrap()
            == std::fs::read_to_string(d.join("gentle-pid.csv")).unwrap(),
        "simulate drop.ssp (FMI 2.0) differs from the demo"
    );
}

#[test]
fn examples_drop_is_what_the_demo_writes() {
    let cli = aab::cli::Cli::try_parse_from(["aab", "demo"]).unwrap();
    let aab::cli::Command::Demo(args) = cli.command else {
        panic!("not the demo command")
    };
    let files = aab_drop::demo_ssp_files(
        &args,
        &project_fmu("RotorAMB"),
        &project_fmu("ActiveAuxiliaryBearing"),
    )
    .unwrap();
    let ex = repo().join("examples/drop");
    let regen = "regenerate: aab demo, then `unzip -o out/demo/drop.ssp SystemStructure.ssd \
                 'resources/*.ssv' -d examples/drop`";
    assert_eq!(
        std::fs::read_to_string(ex.join("SystemStructure.ssd")).unwrap(),
        files.ssd,
        "examples/drop/SystemStructure.ssd is stale; {regen}"
    );
    assert_eq!(files.ssvs.len(), 3);
    for (entry, text) in &files.ssvs {
        assert_eq!(
            &std::fs::read_to_string(ex.join(entry)).unwrap(),
            text,
            "examples/drop/{entry} is stale; {regen}"
        );
    }
    let names: Vec<&str> = files.fmus.iter().map(|(e, _)| e.as_str()).collect();
    assert_eq!(
        names,
        [
            "resources/RotorAMB.fmu",
            "resources/ActiveAuxiliaryBearing.fmu"
        ]
    );
}

/// Another SSP tool runs drop.ssp: fmpy's SSP simulator (FMI 2.0 only, so the archive of the FMI
/// 2.0 twins; Jacobi steps, like `--algorithm jacobi`) reads the SSD, instantiates both FMUs
/// from `resources/`, applies the SSVs and follows the connections, and every connector it
/// reports agrees with aab's run of the same archive.
#[test]
fn fmpy_ssp_simulator_runs_drop_ssp_like_aab() {
    let d = scratch("drop_ssp_fmpy");
    project_fmu2("RotorAMB");
    // A failure time between grid points: fmpy's clock is t += h, aab's t0 + k h; both must
    // see the failure in the same step.
    let o = aab()
        .args(["demo", "--out", d.to_str().unwrap()])
        .args([
            "--fmu-dir",
            repo().join("target/fmu/fmi2").to_str().unwrap(),
        ])
        .args([
            "--scenario",
            "gentle",
            "--failure-time",
            "0.002005",
            "--stop-time",
            "0.02",
        ])
        .args(["--step", "1e-5", "--output-interval", "1e-5", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssp = d.join("drop.ssp");
    let ours = d.join("aab.csv");
    let o = aab()
        .arg("simulate")
        .arg(&ssp)
        .args(["--algorithm", "jacobi", "--quiet", "--output"])
        .arg(&ours)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let theirs = d.join("fmpy.csv");
    let o = std::process::Command::new(venv_python())
        .arg(repo().join("tests/master_support/fmpy_ssp.py"))
        .arg(&ssp)
        .arg(&theirs)
        .args(["0.02", "1e-5"])
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "fmpy: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let (ha, ra) = read_csv(&ours);
    let (hb, rb) = read_csv(&theirs);
    // aab's row k is t = k h; fmpy's row k is the step from t = k h, reported at its end.
    // fmpy's loop `while time < stop` may add one step for the round-off of t += h.
    assert!(
        rb.len() >= 2000 && ra.len() == 2001,
        "{} {}",
        ra.len(),
        rb.len()
    );
    // Both run the same FMUs on the same inputs; only the communication points differ, by the
    // round-off of fmpy's t += h (up to ~3e-16 s at 10 ms), which reaches the models through
    // their time-dependent terms: 1e-11 of a signal's largest magnitude before contact, 2.3e-8
    // after the landing (the stiff contact amplifies it; the contact force and penetration),
    // asserted at 1e-6. A wrong parameter, connection or step order differs at order one. fmpy
    // reports the connected inputs (copies of outputs aab records) and the bound parameters too.
    let FmpyComparison {
        compared,
        others: inputs,
        worst,
    } = compare_with_fmpy((&ha, &ra), (&hb, &rb), 2000, 1e-6);
    assert_eq!(inputs, 30 + 3, "30 connected inputs, 3 bound parameters");
    assert!(hb.len() > 50, "{} connectors", hb.len());
    // Not vacuous: the rotor landed on bearing A within the run.
    let f = column(&ha, &ra, "rotor.auxBearingA.contactForce.y");
    assert!(f.iter().any(|&v| v < 0.0), "no contact");
    eprintln!(
        "compared {compared} values of {} connectors with fmpy: largest difference {worst:e} \
         of the signal's scale",
        hb.len() - 1 - inputs
    );
}

/// OMSimulator imports an SSD only when its own vendor annotation names the master of the
/// system ("[NewSystem] internal error" otherwise, with drop.ssp unchanged by any other tool);
/// the annotation carries the communication step. OMSimulator itself (built from its sources,
/// docs/master.md) ran the drop from this archive without an error.
#[test]
fn omsimulator_refused_drop_ssp_without_its_master_annotation() {
    let cli = aab::cli::Cli::try_parse_from(["aab", "demo"]).unwrap();
    let aab::cli::Command::Demo(args) = cli.command else {
        panic!("not the demo command")
    };
    let files = aab_drop::demo_ssp_files(
        &args,
        &project_fmu("RotorAMB"),
        &project_fmu("ActiveAuxiliaryBearing"),
    )
    .unwrap();
    let system = &files.ssd
        [files.ssd.find("<ssd:System ").unwrap()..files.ssd.find("</ssd:System>").unwrap()];
    let ann = system
        .find(r#"<ssc:Annotation type="org.openmodelica">"#)
        .expect("OMSimulator's annotation on the system");
    let master = &system[ann..];
    assert!(master.contains("<oms:FixedStepMaster"), "{master}");
    assert!(
        master.contains(&format!(
            r#"stepSize="{:?}""#,
            aab_drop::Settings::of(&aab_drop::SCENARIOS[0], &args).step
        )),
        "{master}"
    );
}

/// The text of one entry of a zip archive.
fn zip_entry(archive: &Path, entry: &str) -> String {
    let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    let mut text = String::new();
    std::io::Read::read_to_string(&mut z.by_name(entry).unwrap(), &mut text).unwrap();
    text
}
