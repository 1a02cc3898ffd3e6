//! A third-party master on the interface-Jacobian drop (docs/coupling.md, "Third-party
//! masters"): fmpy's SSP simulator (FMI 2.0 only, so the archive of the FMI 2.0 twins; it steps
//! every component, then applies the connections: Jacobi) gives, connector by connector, what
//! `aab simulate --algorithm jacobi` gives on the same archive, step predictions and mean
//! contact forces included; and that is not what aab's Gauss-Seidel pass gives, so the
//! comparison tells the two algorithms apart.

mod master_support;

use master_support::*;

#[test]
fn fmpy_ssp_jacobi_of_the_interface_jacobian_drop_equals_aab_jacobi() {
    let d = scratch("third_party_ij_fmpy");
    project_fmu2("RotorAMB");
    // A failure time between grid points: fmpy's clock is t += h, aab's t0 + k h; both must
    // see the failure in the same step. The first impact comes ~10 ms later, inside 20 ms.
    let o = aab()
        .args(["demo", "--out", d.to_str().unwrap()])
        .args([
            "--fmu-dir",
            repo().join("target/fmu/fmi2").to_str().unwrap(),
        ])
        .args(["--scenario", "gentle", "--coupling", "interface-jacobian"])
        .args(["--failure-time", "0.002005", "--stop-time", "0.02"])
        .args(["--step", "1e-5", "--output-interval", "1e-5", "--quiet"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let ssp = d.join("drop.ssp");
    let run_aab = |algorithm: &str| {
        let out = d.join(format!("aab-{algorithm}.csv"));
        let o = aab()
            .arg("simulate")
            .arg(&ssp)
            .args(["--algorithm", algorithm, "--quiet", "--output"])
            .arg(&out)
            .output()
            .unwrap();
        assert!(o.status.success(), "{algorithm}: {}", stderr(&o));
        read_csv(&out)
    };
    let (ha, ra) = run_aab("jacobi");
    let (hg, rg) = run_aab("gauss-seidel");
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
    let (hb, rb) = read_csv(&theirs);
    // aab's row k is t = k h; fmpy's row k is the step from t = k h, reported at its end.
    // fmpy's loop `while time < stop` may add one step for the round-off of t += h.
    assert!(
        rb.len() >= 2000 && ra.len() == 2001,
        "{} {}",
        ra.len(),
        rb.len()
    );
    // The prediction is live in fmpy's run: from the second step on, each bearing predicts
    // the step it repeats (horizon = h), which the rotor then uses.
    for b in ["A", "B"] {
        let horizon = column(&hb, &rb, &format!("{b}.stepPrediction.horizon"));
        assert!(
            horizon[1..2000].iter().all(|&h| h == 1e-5),
            "{b}: horizon {:?}",
            &horizon[..3]
        );
    }
    // Same FMUs, same inputs, same order of calls within a step; only the communication
    // points differ, by the round-off of fmpy's t += h (up to ~3e-16 s at 10 ms against aab's
    // k h), which reaches the models through their time-dependent terms and is amplified by the
    // stiff contact: at most 3.1e-8 of a signal's largest magnitude in this run, after the
    // landing. Asserted at 1e-6 (30 times that); a wrong parameter, connection or step order
    // differs at order one (the Gauss-Seidel check below: 74 % of the peak). fmpy also reports
    // the connected inputs and the bound parameters; aab records outputs.
    let FmpyComparison {
        compared, worst, ..
    } = compare_with_fmpy((&ha, &ra), (&hb, &rb), 2000, 1e-6);
    assert!(compared > 50 * 2000, "{compared} values compared");
    // Not vacuous: the rotor landed on bearing A, and a Gauss-Seidel master (rotor first)
    // gets another contact force from the landing on, far beyond the tolerance above.
    let f = column(&ha, &ra, "rotor.auxBearingA.contactForce.y");
    assert!(f.iter().any(|&v| v < 0.0), "no contact");
    let fg = column(&hg, &rg, "rotor.auxBearingA.contactForce.y");
    let scale = f.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let apart = f
        .iter()
        .zip(&fg)
        .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
    assert!(
        apart > 1e-2 * scale,
        "Gauss-Seidel and Jacobi agree to {apart:e} N of {scale:e} N: the comparison cannot tell \
         the algorithms apart"
    );
    eprintln!(
        "compared {compared} values with fmpy: largest difference {worst:e} of the signal's \
         scale; Gauss-Seidel {apart:e} N away of {scale:e} N"
    );
}
