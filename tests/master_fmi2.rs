//! FMI 2.0 import on the from-scratch FMI 2.0 oscillator (`master_support/osc2.c`, the model of
//! `osc.c` behind the FMI 2.0 ABI): it gives the FMI 3.0 oscillator's numbers bit for bit, alone,
//! mixed with FMI 3.0 instances in one system and through a discarded-and-retried step; its
//! printf-style log messages arrive formatted and routed to their instance; a wrong guid, a
//! missing function and a binary in the FMI 3.0 platform folder are refused with a message.

mod master_support;

use master_support::*;
use std::path::{Path, PathBuf};

fn s(v: &[&str]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

/// Two coupled oscillators A and B (A's spring force drives B), A from `fa`, B from `fb`.
fn pair(fa: &Path, fb: &Path, out: &Path, extra: &[&str]) -> (std::process::Output, String) {
    let mut a = s(&[
        "simulate",
        "--fmu",
        &format!("A={}", fa.display()),
        "--fmu",
        &format!("B={}", fb.display()),
        "--connect",
        "A.springForce=B.F",
        "--set",
        "A.x0=0.01",
        "--set",
        "B.k=400",
        "--set",
        "B.c=0.5",
        "--quiet",
        "--output",
        out.to_str().unwrap(),
    ]);
    a.extend(s(extra));
    let o = aab().args(&a).output().unwrap();
    let e = stderr(&o);
    (o, e)
}

fn fmus(name: &str) -> (PathBuf, PathBuf, PathBuf) {
    let d = scratch(name);
    let v3 = osc_fmu(&d);
    let v2 = osc2_fmu(&d, "Oscillator2.fmu");
    (d, v2, v3)
}

/// The closing line's count before `label` ("12 discarded").
fn stat(err: &str, label: &str) -> u64 {
    let line = err.lines().find(|l| l.contains(label)).unwrap();
    let before = &line[..line.find(label).unwrap()];
    before
        .split(|c: char| !c.is_ascii_digit())
        .rfind(|w| !w.is_empty())
        .unwrap()
        .parse()
        .unwrap()
}

#[test]
fn fmi2_oscillator_gives_the_fmi3_numbers_alone_and_mixed() {
    let (d, v2, v3) = fmus("fmi2_bitwise");
    let run = |fa: &Path, fb: &Path, tag: &str, alg: &str| {
        let out = d.join(format!("{tag}-{alg}.csv"));
        let (o, e) = pair(
            fa,
            fb,
            &out,
            &["--stop-time", "0.5", "--step", "0.004", "--algorithm", alg],
        );
        assert!(o.status.success(), "{tag} {alg}: {e}");
        std::fs::read_to_string(&out).unwrap()
    };
    for alg in ["jacobi", "gauss-seidel", "adaptive"] {
        let all3 = run(&v3, &v3, "33", alg);
        // Same model, same arithmetic: every row equal as text (shortest round-trip floats),
        // i.e. bit for bit, whichever ABI each component has.
        assert_eq!(run(&v2, &v2, "22", alg), all3, "{alg}: FMI 2.0 alone");
        assert_eq!(
            run(&v2, &v3, "23", alg),
            all3,
            "{alg}: FMI 2.0 drives FMI 3.0"
        );
        assert_eq!(
            run(&v3, &v2, "32", alg),
            all3,
            "{alg}: FMI 3.0 drives FMI 2.0"
        );
        let rows = all3.lines().count();
        assert!(rows > 100, "{alg}: {rows} rows");
        // The Integer output crossed fmi2GetInteger: 125 fixed steps of 4 ms.
        if alg != "adaptive" {
            let last = all3.lines().last().unwrap();
            let header: Vec<&str> = all3.lines().next().unwrap().split(',').collect();
            let i = header.iter().position(|h| *h == "B.steps").unwrap();
            assert_eq!(last.split(',').nth(i), Some("125"), "{last}");
        }
    }
}

#[test]
fn fmi2_discard_is_retried_like_fmi3_and_its_message_is_formatted() {
    let (d, v2, v3) = fmus("fmi2_discard");
    let run = |fb: &Path, tag: &str| {
        let out = d.join(format!("{tag}.csv"));
        let (o, e) = pair(
            &v3,
            fb,
            &out,
            &[
                "--stop-time",
                "0.2",
                "--step",
                "0.01",
                "--set",
                "B.maxStep=0.003",
                "--algorithm",
                "jacobi",
                "--log",
            ],
        );
        assert!(o.status.success(), "{tag}: {e}");
        (std::fs::read_to_string(&out).unwrap(), e)
    };
    let (csv3, e3) = run(&v3, "fmi3");
    let (csv2, e2) = run(&v2, "fmi2");
    assert!(stat(&e2, "discarded") > 0, "{e2}");
    assert_eq!(stat(&e2, "discarded"), stat(&e3, "discarded"));
    assert_eq!(
        csv2, csv3,
        "the retried FMI 2.0 run is the FMI 3.0 run, bit for bit"
    );
    // osc2.c logs "step of %.3g s at t = %.3g s is longer than maxStep = %.3g s" through the
    // variadic logger: the master prints it formatted, under the instance's name.
    assert!(
        e2.contains(
            "[B] fmi2Discard logStatusDiscard: step of 0.01 s at t = 0 s is longer than \
             maxStep = 0.003 s: discarded"
        ),
        "{e2}"
    );
    // --log passes loggingOn: the FMU's OK messages arrive too, for each instance.
    assert!(
        e2.contains("[B] fmi2OK logEvents: instantiated as B"),
        "{e2}"
    );
    assert!(!e2.contains("[A] fmi2"), "A is an FMI 3.0 instance: {e2}");
}

#[test]
fn fmi2_misuse_is_refused_with_a_message() {
    let d = scratch("fmi2_misuse");
    let so = build_osc2_so(&d, &[]);
    let refused = |fmu: &Path, want: &[&str]| {
        let o = run(&[
            "simulate",
            "--fmu",
            &format!("X={}", fmu.display()),
            "--stop-time",
            "0.01",
            "--step",
            "0.001",
        ]);
        let e = stderr(&o);
        assert!(!o.status.success(), "{} ran", fmu.display());
        for w in want {
            assert!(e.contains(w), "expected `{w}` in: {e}");
        }
        assert_eq!(
            e.lines().filter(|l| l.starts_with("aab: error:")).count(),
            1,
            "{e}"
        );
    };
    let pack = |name: &str, md: &str, bin: &str, so: &[u8]| {
        let p = d.join(name);
        zip_entries(&p, &[("modelDescription.xml", md.as_bytes()), (bin, so)]);
        p
    };

    // A guid that is not the binary's: fmi2Instantiate returns NULL, with the FMU's formatted
    // reason routed as [X].
    let p = pack(
        "guid.fmu",
        &osc2_md("{some-other-model}"),
        "binaries/linux64/Osc.so",
        &so,
    );
    refused(
        &p,
        &[
            "fmi2Instantiate failed (the FMU rejected guid `{some-other-model}`",
            "[X] fmi2Error logStatusError: guid mismatch: got {some-other-model}, this binary is \
             {aab-test-oscillator-1}",
        ],
    );

    // A binary without fmi2DoStep.
    let nostep = build_osc2_so(&d, &["-DOMIT_DOSTEP"]);
    let p = pack(
        "nostep.fmu",
        &osc2_md(OSC_TOKEN),
        "binaries/linux64/Osc.so",
        &nostep,
    );
    refused(&p, &["lacks required FMI 2.0 functions: fmi2DoStep"]);

    // An FMI 3.0 binary behind an FMI 2.0 description: every FMI 2.0 function is missing.
    let so3 = build_osc_so(&d, &[]);
    let p = pack(
        "abi3.fmu",
        &osc2_md(OSC_TOKEN),
        "binaries/linux64/Osc.so",
        &so3,
    );
    refused(
        &p,
        &["lacks required FMI 2.0 functions: fmi2GetVersion, fmi2GetTypesPlatform, fmi2Instantiate"],
    );

    // FMI 2.0 binaries live in binaries/linux64, not in FMI 3.0's x86_64-linux.
    let p = pack(
        "platform.fmu",
        &osc2_md(OSC_TOKEN),
        "binaries/x86_64-linux/Osc.so",
        &so,
    );
    refused(
        &p,
        &["expected binaries/linux64/Osc.so (the FMU has binaries for: x86_64-linux)"],
    );
}

#[test]
fn info_shows_the_fmi2_version_guid_and_types() {
    let d = scratch("fmi2_info");
    let p = osc2_fmu(&d, "Oscillator2.fmu");
    let o = run(&["info", p.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = String::from_utf8_lossy(&o.stdout);
    for want in [
        "FMI version:           2.0",
        "guid:                  {aab-test-oscillator-1}",
        "binary:                binaries/linux64/Osc.so (present)",
        "canGetAndSetFMUState:                   yes",
    ] {
        assert!(text.contains(want), "`{want}` in:\n{text}");
    }
    let line = |name: &str| {
        text.lines()
            .find(|l| l.trim_start().starts_with(&format!("{name} ")))
            .unwrap_or_else(|| panic!("{name} in:\n{text}"))
            .split_whitespace()
            .collect::<Vec<_>>()
    };
    assert_eq!(line("steps")[1..3], ["Integer", "output"]);
    assert_eq!(line("F")[1..3], ["Real", "input"]);
    assert_eq!(line("flag")[1], "Boolean");
    assert_eq!(line("label")[1], "String");
}

/// A message longer than the shim's stack buffer (1024 bytes) is formatted on the heap and
/// arrives whole: osc2.c logs "instantiated as NAME" with a 3000-character instance name.
#[test]
fn long_fmi2_log_messages_arrive_whole() {
    let d = scratch("fmi2_long_log");
    let p = osc2_fmu(&d, "Oscillator2.fmu");
    let name = "N".repeat(3000);
    let o = run(&[
        "simulate",
        "--fmu",
        &format!("{name}={}", p.display()),
        "--stop-time",
        "0.01",
        "--step",
        "0.001",
        "--log",
        "--quiet",
    ]);
    let e = stderr(&o);
    assert!(o.status.success(), "{e}");
    let want = format!("[{name}] fmi2OK logEvents: instantiated as {name}\n");
    assert!(e.contains(&want), "{} bytes of stderr", e.len());
}
