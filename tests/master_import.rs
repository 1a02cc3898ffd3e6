//! The importer on FMUs the tests build from scratch: a working one, and one broken in each way
//! the master must report with a clear one-line message and a non-zero exit.

mod master_support;

use master_support::*;
use std::path::Path;

/// Run `aab info` and `aab simulate` on `fmu`; both must fail with a message containing `want`.
fn expect_refused(fmu: &Path, want: &str) {
    let fmu_s = fmu.to_str().unwrap();
    let spec = format!("X={fmu_s}");
    for args in [
        vec![
            "simulate",
            "--fmu",
            &spec,
            "--stop-time",
            "0.01",
            "--step",
            "0.001",
        ],
        vec!["info", fmu_s],
    ] {
        // `info` reads only the model description: binary problems show in `simulate`
        if args[0] == "info"
            && (want.contains("binary") || want.contains("lacks") || want.contains("Token"))
        {
            continue;
        }
        let o = run(&args);
        let err = stderr(&o);
        assert!(!o.status.success(), "{args:?} succeeded on a broken FMU");
        assert!(
            err.contains(want),
            "{args:?}: expected a message containing `{want}`, got: {err}"
        );
        let error_lines: Vec<&str> = err
            .lines()
            .filter(|l| l.starts_with("aab: error:"))
            .collect();
        assert_eq!(error_lines.len(), 1, "one error line expected, got: {err}");
        assert!(
            err.contains(fmu_s) || err.contains("X:"),
            "message names the FMU: {err}"
        );
    }
}

#[test]
fn not_a_zip() {
    let d = scratch("not_a_zip");
    let p = d.join("junk.fmu");
    std::fs::write(&p, b"this is not a zip archive at all").unwrap();
    expect_refused(&p, "not a zip archive");
}

#[test]
fn no_model_description() {
    let d = scratch("no_md");
    let so = build_osc_so(&d, &[]);
    let p = d.join("nomd.fmu");
    zip_entries(&p, &[("binaries/x86_64-linux/Osc.so", &so)]);
    expect_refused(&p, "no modelDescription.xml");
}

#[test]
fn malformed_xml() {
    let d = scratch("malformed");
    let so = build_osc_so(&d, &[]);
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    let cut = &md[..md.find("</ModelVariables>").unwrap()];
    let p = d.join("bad.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", cut.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    expect_refused(&p, "malformed modelDescription.xml");
    // not even XML
    let p2 = d.join("bad2.fmu");
    zip_entries(
        &p2,
        &[(
            "modelDescription.xml",
            b"<fmiModelDescription fmiVersion=\"3.0\" <<<",
        )],
    );
    expect_refused(&p2, "malformed modelDescription.xml");
}

#[test]
fn other_versions() {
    let d = scratch("versions");
    let so = build_osc_so(&d, &[]);
    for (v, file) in [
        ("1.0", "fmi1.fmu"),
        ("2.1", "fmi21.fmu"),
        ("4.0", "fmi4.fmu"),
    ] {
        let md = osc_md(OSC_TOKEN, v, "CoSimulation");
        let p = d.join(file);
        zip_entries(
            &p,
            &[
                ("modelDescription.xml", md.as_bytes()),
                ("binaries/x86_64-linux/Osc.so", &so),
            ],
        );
        expect_refused(&p, &format!("FMI version {v} is not supported"));
    }
    // fmiVersion="2.0" is read as FMI 2.0: an FMI 3.0 description relabelled lacks the guid.
    let md = osc_md(OSC_TOKEN, "2.0", "CoSimulation");
    let p = d.join("relabelled.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/linux64/Osc.so", &so),
        ],
    );
    expect_refused(&p, "fmiModelDescription has no guid");
}

#[test]
fn no_cosimulation_interface() {
    let d = scratch("no_cs");
    let so = build_osc_so(&d, &[]);
    let md = osc_md(OSC_TOKEN, "3.0", "ModelExchange");
    let p = d.join("me.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    // A Model Exchange-only description is read (`info`) and refused for Co-Simulation.
    let o = run(&["info", p.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(String::from_utf8_lossy(&o.stdout).contains("interfaces:            ModelExchange"));
    let spec = format!("X={}", p.display());
    let sim = |extra: &[&str]| {
        let mut a = vec![
            "simulate",
            "--fmu",
            &spec,
            "--stop-time",
            "0.01",
            "--step",
            "0.001",
        ];
        a.extend_from_slice(extra);
        let o = run(&a);
        assert!(!o.status.success(), "{a:?} succeeded");
        stderr(&o)
    };
    let e = sim(&[]);
    assert!(e.contains("does not offer Co-Simulation"), "{e}");
    // The test binary exports every FMI 3.0 function, fmi3InstantiateModelExchange as a
    // stub that returns NULL: the refusal names that function.
    let e = sim(&["--interface", "X=me"]);
    assert!(e.contains("fmi3InstantiateModelExchange failed"), "{e}");
    // An FMI 2.0 binary with Co-Simulation functions only, described as offering both: it
    // co-simulates, and as Model Exchange the symbol check lists what it lacks.
    let so2 = build_osc2_so(&d, &[]);
    let md2 = osc2_md(OSC_TOKEN).replace(
        "<CoSimulation",
        "<ModelExchange modelIdentifier=\"Osc\"/>\n  <CoSimulation",
    );
    let p3 = d.join("both2.fmu");
    zip_entries(
        &p3,
        &[
            ("modelDescription.xml", md2.as_bytes()),
            ("binaries/linux64/Osc.so", &so2),
        ],
    );
    let spec3 = format!("X={}", p3.display());
    let base = [
        "simulate",
        "--fmu",
        &spec3,
        "--stop-time",
        "0.01",
        "--step",
        "0.001",
    ];
    let o = run(&base);
    assert!(o.status.success(), "{}", stderr(&o));
    let mut me = base.to_vec();
    me.extend_from_slice(&["--interface", "X=me"]);
    let o = run(&me);
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(
        e.contains("lacks required FMI 2.0 functions") && e.contains("fmi2GetDerivatives"),
        "{e}"
    );
    let neither = md.replace("<ModelExchange", "<ScheduledExecution");
    let p2 = d.join("neither.fmu");
    zip_entries(
        &p2,
        &[
            ("modelDescription.xml", neither.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    expect_refused(
        &p2,
        "neither a Co-Simulation nor a Model Exchange interface",
    );
}

#[test]
fn no_binary_for_this_platform() {
    let d = scratch("no_bin");
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    let p = d.join("win.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-windows/Osc.dll", b"MZ not really"),
        ],
    );
    expect_refused(
        &p,
        "no binary for this platform: expected binaries/x86_64-linux/Osc.so",
    );
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("X={}", p.display()),
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    assert!(
        stderr(&o).contains("x86_64-windows"),
        "lists the platforms it has: {}",
        stderr(&o)
    );
}

#[test]
fn binary_that_is_not_a_library() {
    let d = scratch("bad_so");
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    let p = d.join("badso.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", b"\x7fELF garbage"),
        ],
    );
    expect_refused(&p, "cannot load the FMU binary");
}

#[test]
fn missing_symbols() {
    let d = scratch("missing_sym");
    let so = build_osc_so(&d, &["-DOMIT_DOSTEP"]);
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    let p = d.join("nostep.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    expect_refused(&p, "lacks required FMI 3.0 functions: fmi3DoStep");
}

#[test]
fn token_mismatch() {
    let d = scratch("token");
    let so = build_osc_so(&d, &[]);
    let md = osc_md("{some-other-model}", "3.0", "CoSimulation");
    let p = d.join("token.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("binaries/x86_64-linux/Osc.so", &so),
        ],
    );
    expect_refused(&p, "rejected instantiationToken `{some-other-model}`");
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("X={}", p.display()),
        "--stop-time",
        "1",
        "--step",
        "0.1",
    ]);
    // the FMU's own log message is routed to the master with the instance name
    assert!(stderr(&o).contains("[X]"), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("instantiationToken mismatch"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn path_traversal_and_absolute_entries() {
    let d = scratch("traversal");
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    for (i, evil) in [
        "../escaped.txt",
        "resources/../../escaped.txt",
        "/tmp/aab-escaped.txt",
    ]
    .iter()
    .enumerate()
    {
        let p = d.join(format!("evil{i}.fmu"));
        zip_entries(
            &p,
            &[("modelDescription.xml", md.as_bytes()), (evil, b"gotcha")],
        );
        expect_refused(&p, "unsafe archive entry");
    }
    assert!(!d.parent().unwrap().join("escaped.txt").exists());
}

#[test]
fn zip_bomb_is_capped() {
    let d = scratch("bomb");
    let md = osc_md(OSC_TOKEN, "3.0", "CoSimulation");
    let big = vec![0u8; 8 << 20];
    let p = d.join("bomb.fmu");
    zip_entries(
        &p,
        &[
            ("modelDescription.xml", md.as_bytes()),
            ("resources/zeros", &big),
        ],
    );
    assert!(
        std::fs::metadata(&p).unwrap().len() < 1 << 20,
        "compresses well"
    );
    let o = aab()
        .args(["info", p.to_str().unwrap()])
        .env("AAB_MAX_UNPACKED_BYTES", "1000000")
        .output()
        .unwrap();
    assert!(!o.status.success());
    assert!(stderr(&o).contains("zip bomb"), "{}", stderr(&o));
}

#[test]
fn info_lists_interface_flags_and_variables() {
    let d = scratch("info");
    let p = osc_fmu(&d);
    let o = run(&["info", p.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    for want in [
        "model name:            Oscillator",
        "canGetAndSetFMUState:                   yes",
        "canSerializeFMUState:                   no",
        "canHandleVariableCommunicationStepSize: yes",
        "binaries/x86_64-linux/Osc.so (present)",
        "springForce",
        "Int32",
        "Boolean",
        "String",
    ] {
        assert!(out.contains(want), "info lacks `{want}`:\n{out}");
    }
    let line = out
        .lines()
        .find(|l| l.trim_start().starts_with("F "))
        .unwrap();
    assert!(line.contains("input") && line.contains(" N "), "{line}");
}

#[test]
fn missing_file_is_an_error_not_a_crash() {
    let o = run(&["info", "/nonexistent/model.fmu"]);
    assert!(!o.status.success());
    assert!(stderr(&o).contains("cannot read"), "{}", stderr(&o));
}
