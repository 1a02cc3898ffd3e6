//! Shared helpers of the master's integration tests: the `aab` binary, a from-scratch C FMU
//! (a mass-spring-damper oscillator), zip building, and the project's real FMUs.
#![allow(dead_code)]

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

pub const OSC_TOKEN: &str = "{aab-test-oscillator-1}";
pub const OSC_C: &str = include_str!("osc.c");
pub const OSC2_C: &str = include_str!("osc2.c");

/// The repository root (the root package's manifest directory).
pub fn repo() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh scratch directory for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("master-tests")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

pub fn aab() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_aab"));
    c.current_dir(repo());
    c
}

pub fn run(args: &[&str]) -> Output {
    aab().args(args).output().expect("run aab")
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The model description of the oscillator, with knobs for broken variants.
pub fn osc_md(token: &str, fmi_version: &str, interface: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="{fmi_version}" modelName="Oscillator" instantiationToken="{token}"
  description="mass-spring-damper test model" generationTool="aab tests">
  <{interface} modelIdentifier="Osc" canGetAndSetFMUState="true" canSerializeFMUState="false"
    canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="mm"><BaseUnit m="1" factor="0.001"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="m" valueReference="1" causality="parameter" variability="fixed" start="1" unit="kg" min="1e-9"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="100" unit="N/m"/>
    <Float64 name="c" valueReference="3" causality="parameter" variability="fixed" start="0" unit="N.s/m"/>
    <Float64 name="x0" valueReference="4" causality="parameter" variability="fixed" start="0" unit="m"/>
    <Float64 name="v0" valueReference="5" causality="parameter" variability="fixed" start="0" unit="m/s"/>
    <Float64 name="maxStep" valueReference="6" causality="parameter" variability="fixed" start="0" unit="s"/>
    <Float64 name="discardAfter" valueReference="14" causality="parameter" variability="fixed" start="0" unit="s"/>
    <Float64 name="F" valueReference="7" causality="input" start="0" unit="N"/>
    <Float64 name="x" valueReference="8" causality="output" unit="m"/>
    <Float64 name="v" valueReference="9" causality="output" unit="m/s"/>
    <Float64 name="springForce" valueReference="13" causality="output" unit="N"/>
    <Int32 name="steps" valueReference="10" causality="output" variability="discrete"/>
    <Boolean name="flag" valueReference="11" causality="parameter" variability="fixed" start="false"/>
    <String name="label" valueReference="12" causality="parameter" variability="fixed"><Start value="osc"/></String>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8"/><Output valueReference="9"/><Output valueReference="10"/><Output valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
"#
    )
}

/// The FMI 2.0 model description of the oscillator of `osc2.c`: the variables of `osc_md`
/// as ScalarVariables (same names, value references, units).
pub fn osc2_md(guid: &str) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{guid}"
  description="mass-spring-damper test model" generationTool="aab tests">
  <CoSimulation modelIdentifier="Osc" canGetAndSetFMUstate="true" canSerializeFMUstate="false"
    canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
  </UnitDefinitions>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" causality="independent" variability="continuous"><Real unit="s"/></ScalarVariable>
    <ScalarVariable name="m" valueReference="1" causality="parameter" variability="fixed"><Real start="1" unit="kg" min="1e-9"/></ScalarVariable>
    <ScalarVariable name="k" valueReference="2" causality="parameter" variability="fixed"><Real start="100" unit="N/m"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="3" causality="parameter" variability="fixed"><Real start="0" unit="N.s/m"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="4" causality="parameter" variability="fixed"><Real start="0" unit="m"/></ScalarVariable>
    <ScalarVariable name="v0" valueReference="5" causality="parameter" variability="fixed"><Real start="0" unit="m/s"/></ScalarVariable>
    <ScalarVariable name="maxStep" valueReference="6" causality="parameter" variability="fixed"><Real start="0" unit="s"/></ScalarVariable>
    <ScalarVariable name="discardAfter" valueReference="14" causality="parameter" variability="fixed"><Real start="0" unit="s"/></ScalarVariable>
    <ScalarVariable name="F" valueReference="7" causality="input"><Real start="0" unit="N"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="8" causality="output"><Real unit="m"/></ScalarVariable>
    <ScalarVariable name="v" valueReference="9" causality="output"><Real unit="m/s"/></ScalarVariable>
    <ScalarVariable name="springForce" valueReference="13" causality="output"><Real unit="N"/></ScalarVariable>
    <ScalarVariable name="steps" valueReference="10" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="flag" valueReference="11" causality="parameter" variability="fixed"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="label" valueReference="12" causality="parameter" variability="fixed"><String start="osc"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="10"/><Unknown index="11"/><Unknown index="12"/><Unknown index="13"/></Outputs>
  </ModelStructure>
</fmiModelDescription>
"#
    )
}

/// Compile the FMI 2.0 oscillator (`osc2.c`) with extra C flags.
pub fn build_osc2_so(dir: &Path, flags: &[&str]) -> Vec<u8> {
    build_c_so(dir, "osc2", OSC2_C, flags)
}

/// The working FMI 2.0 oscillator FMU `name` in `dir` (binary in `binaries/linux64`).
pub fn osc2_fmu(dir: &Path, name: &str) -> PathBuf {
    let so = build_osc2_so(dir, &[]);
    let p = dir.join(name);
    let md = osc2_md(OSC_TOKEN);
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/linux64/Osc.so", &so),
        ],
    );
    p
}

/// Compile the oscillator into a shared object with extra C flags.
pub fn build_osc_so(dir: &Path, flags: &[&str]) -> Vec<u8> {
    build_c_so(dir, "osc", OSC_C, flags)
}

fn build_c_so(dir: &Path, stem: &str, code: &str, flags: &[&str]) -> Vec<u8> {
    let src = dir.join(format!("{stem}.c"));
    std::fs::write(&src, code).unwrap();
    let so = dir.join(format!(
        "{stem}{}.so",
        flags.join("").replace(['-', '='], "_")
    ));
    let out = Command::new("cc")
        .args(["-shared", "-fPIC", "-O1", "-o"])
        .arg(&so)
        .arg(&src)
        .args(flags)
        .arg("-lm")
        .output()
        .expect("a C compiler `cc` is needed to build the test FMU");
    assert!(
        out.status.success(),
        "cc failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(so).unwrap()
}

/// Write a zip archive with these entries.
pub fn zip_entries(path: &Path, entries: &[(&str, &[u8])]) {
    let f = std::fs::File::create(path).unwrap();
    let mut z = zip::ZipWriter::new(f);
    let opts: zip::write::SimpleFileOptions = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, data) in entries {
        z.start_file(*name, opts).unwrap();
        z.write_all(data).unwrap();
    }
    z.finish().unwrap();
}

/// The working oscillator FMU in `dir`.
pub fn osc_fmu(dir: &Path) -> PathBuf {
    let so = build_osc_so(dir, &[]);
    let p = dir.join("Oscillator.fmu");
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    p
}

/// One of the project's FMUs; tells how to build them when absent.
pub fn project_fmu(name: &str) -> PathBuf {
    let p = repo().join("target/fmu").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `scripts/build-fmus.sh` first (it builds target/fmu/*.fmu)",
        p.display()
    );
    p
}

/// Build the pythonfmu3 (FMI 3.0) rotor of `pyrotor.py` into `dir`.
pub fn pythonfmu3_rotor(dir: &Path) -> PathBuf {
    std::fs::copy(
        repo().join("tests/master_support/pyrotor.py"),
        dir.join("pyrotor.py"),
    )
    .unwrap();
    let o = Command::new(venv_python())
        .current_dir(dir)
        .args(["-m", "pythonfmu3", "build", "-f", "pyrotor.py", "-d"])
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "pythonfmu3 build failed (is pythonfmu3 in .venv? scripts/setup-venv.sh): {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let p = dir.join("PyRotor.fmu");
    assert!(p.is_file());
    p
}

/// Build the pythonfmu (FMI 2.0) rotor of `pyrotor2.py` into `dir` (with FMU state, as
/// pythonfmu's `--handle-state` declares it).
pub fn pythonfmu_rotor(dir: &Path) -> PathBuf {
    std::fs::copy(
        repo().join("tests/master_support/pyrotor2.py"),
        dir.join("pyrotor2.py"),
    )
    .unwrap();
    let o = Command::new(venv_python())
        .current_dir(dir)
        .args([
            "-m",
            "pythonfmu",
            "build",
            "-f",
            "pyrotor2.py",
            "--handle-state",
            "-d",
        ])
        .arg(dir)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "pythonfmu build failed (is pythonfmu in .venv? scripts/setup-venv.sh): {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let p = dir.join("PyRotor2.fmu");
    assert!(p.is_file());
    p
}

/// One of the project's FMI 2.0 twins (`target/fmu/fmi2/`); tells how to build them.
pub fn project_fmu2(name: &str) -> PathBuf {
    let p = repo().join("target/fmu/fmi2").join(format!("{name}.fmu"));
    assert!(
        p.is_file(),
        "{} is missing: run `scripts/build-fmus.sh` first (it builds target/fmu/fmi2/*.fmu)",
        p.display()
    );
    p
}

/// The project's Python (with fmpy, pythonfmu3); tells how to make it when absent.
pub fn venv_python() -> PathBuf {
    let p = repo().join(".venv/bin/python");
    assert!(
        p.exists(),
        "{} is missing: run `scripts/setup-venv.sh` and `scripts/master-setup.sh` first",
        p.display()
    );
    p
}

/// Read a CSV written by aab: header and rows of numbers.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .filter(|l| !l.is_empty())
        .map(|l| l.split(',').map(|c| c.parse::<f64>().unwrap()).collect())
        .collect();
    (header, rows)
}

pub fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i]).collect()
}

/// What [`compare_with_fmpy`] compared.
#[allow(dead_code)]
pub struct FmpyComparison {
    /// Values compared.
    pub compared: usize,
    /// fmpy's columns aab does not record (connected inputs, bound parameters).
    pub others: usize,
    /// The largest difference relative to its signal's largest magnitude.
    pub worst: f64,
}

/// Every column of fmpy's SSP run (`hb`, `rb`: row k the step from t = k h, reported at its
/// end) that aab records (`ha`, `ra`: row k at t = k h) equals aab's over `steps` steps to
/// `rtol` of the signal's largest magnitude; the callers argue the tolerance.
#[allow(dead_code)]
pub fn compare_with_fmpy(
    (ha, ra): (&[String], &[Vec<f64>]),
    (hb, rb): (&[String], &[Vec<f64>]),
    steps: usize,
    rtol: f64,
) -> FmpyComparison {
    let mut c = FmpyComparison {
        compared: 0,
        others: 0,
        worst: 0.0,
    };
    for (j, name) in hb.iter().enumerate().skip(1) {
        if !ha.contains(name) {
            c.others += 1;
            continue;
        }
        let a = column(ha, ra, name);
        let b: Vec<f64> = rb.iter().map(|r| r[j]).collect();
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for k in 0..steps {
            let (x, y) = (a[k + 1], b[k]);
            if scale > 0.0 {
                c.worst = c.worst.max((x - y).abs() / scale);
            }
            assert!(
                (x - y).abs() <= rtol * scale,
                "{name} at t = {:e}: aab {x:e}, fmpy {y:e} (scale {scale:e})",
                rb[k][0] + (rb[1][0] - rb[0][0])
            );
            c.compared += 1;
        }
    }
    c
}
