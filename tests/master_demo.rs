//! The main job on the project's FMUs: the rotor drop on two active auxiliary bearings (RotorAMB
//! with two ActiveAuxiliaryBearing instances), its outputs, the convergence of the coupled drop
//! as the communication step shrinks from 1e-5 to 1e-7 s, and the adaptive master reaching the
//! fine-step answer with far fewer steps.

mod master_support;

use master_support::*;
use std::path::Path;

fn wiring() -> Vec<String> {
    let mut v = Vec::new();
    for b in ["A", "B"] {
        for ax in ["x", "y"] {
            v.push("--connect".into());
            v.push(format!(
                "rotor.auxBearing{b}.contactForce.{ax}={b}.contactForce.{ax}"
            ));
            v.push("--connect".into());
            v.push(format!(
                "{b}.displacement.{ax}=rotor.auxBearing{b}.displacement.{ax}"
            ));
            v.push("--connect".into());
            v.push(format!(
                "{b}.velocity.{ax}=rotor.auxBearing{b}.velocity.{ax}"
            ));
        }
    }
    v
}

const STOP: &str = "0.016";
const PROBES: [&str; 3] = ["rotor.rotorA.y", "A.displacement.y", "rotor.rotorB.x"];

/// The coupled drop (AMBs fail at t = 0, passive bearings); returns the probes at the stop
/// time and the number of accepted steps.
fn drop_run(dir: &Path, name: &str, extra: &[&str]) -> (Vec<f64>, u64) {
    let rotor = project_fmu("RotorAMB");
    let bearing = project_fmu("ActiveAuxiliaryBearing");
    let out = dir.join(format!("{name}.csv"));
    let mut args: Vec<String> = vec![
        "simulate".into(),
        "--fmu".into(),
        format!("rotor={}", rotor.display()),
        "--fmu".into(),
        format!("A={}", bearing.display()),
        "--fmu".into(),
        format!("B={}", bearing.display()),
        "--set".into(),
        "rotor.amb.failureTime=0".into(),
        "--stop-time".into(),
        STOP.into(),
        "--output-interval".into(),
        "1e-4".into(),
        "--quiet".into(),
        "--output".into(),
        out.to_string_lossy().into_owned(),
        "--summary-json".into(),
        out.with_extension("json").to_string_lossy().into_owned(),
    ];
    for p in PROBES {
        args.push("--record".into());
        args.push(p.into());
    }
    args.extend(wiring());
    args.extend(extra.iter().map(|s| s.to_string()));
    let o = aab().args(&args).output().unwrap();
    let err = stderr(&o);
    assert!(o.status.success(), "{name}: {err}");
    let (h, rows) = read_csv(&out);
    let last = rows.last().unwrap();
    let probes = PROBES
        .iter()
        .map(|p| last[h.iter().position(|x| x == p).unwrap()])
        .collect();
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.with_extension("json")).unwrap())
            .unwrap();
    let steps = summary["steps"]
        .as_u64()
        .unwrap_or_else(|| panic!("{summary}"));
    (probes, steps)
}

fn dist(a: &[f64], b: &[f64], scale: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .zip(scale)
        .map(|((x, y), s)| (x - y).abs() / s)
        .fold(0.0, f64::max)
}

#[test]
fn coupled_drop_converges_and_adaptive_needs_fewer_steps() {
    let d = scratch("demo_convergence");
    let gs = ["--algorithm", "gauss-seidel"];
    let (q5, n5) = drop_run(&d, "h1e-5", &[&gs[..], &["--step", "1e-5"]].concat());
    let (q6, n6) = drop_run(&d, "h1e-6", &[&gs[..], &["--step", "1e-6"]].concat());
    let (q7, n7) = drop_run(&d, "h1e-7", &[&gs[..], &["--step", "1e-7"]].concat());
    let scale: Vec<f64> = q7.iter().map(|v| v.abs().max(1e-7)).collect();
    let e5 = dist(&q5, &q6, &scale);
    let e6 = dist(&q6, &q7, &scale);
    let order = (e5 / e6).log10();
    eprintln!(
        "rotor drop: probes {PROBES:?}\n h=1e-5: {q5:?} ({n5} steps)\n h=1e-6: {q6:?} ({n6} steps)\n \
         h=1e-7: {q7:?} ({n7} steps)\n |q(1e-5)-q(1e-6)| = {e5:e}, |q(1e-6)-q(1e-7)| = {e6:e}, \
         observed order {order:.2}"
    );
    assert!(e6 < e5, "the answer settles as the step shrinks");
    assert!(order > 0.5, "observed order {order}");

    let (qa, na) = drop_run(
        &d,
        "adaptive",
        &[
            "--algorithm",
            "adaptive",
            "--step",
            "1e-4",
            "--min-step",
            "1e-8",
            "--tolerance",
            "3e-3",
        ],
    );
    let ea = dist(&qa, &q7, &scale);
    let e6_ref = dist(&q6, &q7, &scale);
    eprintln!("adaptive: {qa:?} ({na} steps), distance to h=1e-7: {ea:e} (h=1e-6: {e6_ref:e})");
    assert!(
        ea <= e6_ref.max(1e-3),
        "adaptive as close to the fine answer as h=1e-6"
    );
    // Measured: tolerance 3e-3 lands at half the h = 1e-6 error in 7093 steps against 16000.
    // A fixed step of that accuracy, at the observed order (~0.66), would be ~3e-7 s, i.e.
    // ~50000 steps, so the adaptive master needs ~7x fewer steps at equal accuracy; asserted
    // conservatively against the coarser h = 1e-6 run.
    let equal_accuracy_steps = n6 as f64 * (e6_ref / ea.max(1e-12)).powf(1.0 / order.max(0.3));
    eprintln!("fixed-step count of equal accuracy ~ {equal_accuracy_steps:.0}");
    assert!(
        na * 2 < n6,
        "fewer steps than h = 1e-6 at better accuracy: {na} vs {n6}"
    );
}

/// The whole demo with its defaults, run once for the tests below (about 15 s).
fn demo_out() -> &'static Path {
    static OUT: std::sync::OnceLock<std::path::PathBuf> = std::sync::OnceLock::new();
    OUT.get_or_init(|| {
        let d = scratch("demo_run");
        let o = aab()
            .args(["demo", "--out", d.to_str().unwrap(), "--quiet"])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", stderr(&o));
        assert!(
            stderr(&o).contains("[11/11] whirl: whirlBreaking:"),
            "progress per case: {}",
            stderr(&o)
        );
        d
    })
}

/// summary.csv by (scenario, case): the columns by name.
fn summary_rows(d: &Path) -> Vec<std::collections::HashMap<String, String>> {
    let text = std::fs::read_to_string(d.join("summary.csv")).unwrap();
    let mut lines = text.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    lines
        .map(|l| {
            head.iter()
                .map(|h| h.to_string())
                .zip(l.split(',').map(str::to_string))
                .collect()
        })
        .collect()
}

#[test]
fn demo_writes_every_case_table_figure_and_the_page() {
    let d = demo_out();
    let rows = summary_rows(d);
    let cases: Vec<String> = rows
        .iter()
        .map(|r| format!("{}-{}", r["scenario"], r["case"]))
        .collect();
    assert_eq!(
        cases,
        [
            "gentle-rigid",
            "gentle-passive",
            "gentle-pid",
            "rub-rigid",
            "rub-passive",
            "rub-pid",
            "rub-admittance",
            "whirl-rigid",
            "whirl-passive",
            "whirl-pid",
            "whirl-whirlBreaking"
        ]
    );
    let mut files: Vec<String> = cases.iter().map(|c| format!("{c}.csv")).collect();
    for s in ["gentle", "rub", "whirl"] {
        for f in ["orbits", "contact_forces", "bearing_displacements"] {
            files.push(format!("{s}-{f}.png"));
        }
    }
    files.extend(["comparison.png", "summary.md", "summary.csv", "index.html"].map(String::from));
    for f in &files {
        assert!(d.join(f).is_file(), "{f} missing");
    }
    let html = std::fs::read_to_string(d.join("index.html")).unwrap();
    for f in files.iter().filter(|f| f.ends_with(".png")) {
        assert!(
            html.contains(&format!("src=\"{f}\"")),
            "index.html shows {f}"
        );
    }
}

/// The claims each scenario's lesson makes (crates/drop-study/src/cases.rs, `SCENARIOS`), on the demo's numbers.
#[test]
fn demo_numbers_tell_the_scenarios_story() {
    let rows = summary_rows(demo_out());
    let get = |scenario: &str, case: &str, col: &str| -> String {
        rows.iter()
            .find(|r| r["scenario"] == scenario && r["case"] == case)
            .unwrap_or_else(|| panic!("no row {scenario}-{case}"))[col]
            .clone()
    };
    let force = |s: &str, c: &str| get(s, c, "peak_contact_force_N").parse::<f64>().unwrap();
    let travel = |s: &str, c: &str| {
        get(s, c, "peak_bearing_displacement_m")
            .parse::<f64>()
            .unwrap()
    };
    let whirl = |s: &str, c: &str| get(s, c, "backward_whirl") == "true";
    // gentle: the line halves the landing spike; the paper's PID gives the passive value (to
    // 0.1 %: the spike is over before any sensed signal reaches the actuator).
    assert!(force("gentle", "passive") < 0.6 * force("gentle", "rigid"));
    assert!((force("gentle", "pid") / force("gentle", "passive") - 1.0).abs() < 1e-3);
    // rub: the admittance law lowers the peak by about a fifth (docs/control.md: -23 %); the
    // paper's PID stays within 5 % of passive.
    let rub = force("rub", "admittance") / force("rub", "passive");
    assert!((0.7..0.85).contains(&rub), "admittance/passive {rub}");
    assert!((force("rub", "pid") / force("rub", "passive") - 1.0).abs() < 0.05);
    // whirl: rigid, passive and the paper's PID whirl backward, the passive bearing beyond its
    // 100 µm stroke; the whirl-breaking law does not, at a few kN, within the stroke.
    for c in ["rigid", "passive", "pid"] {
        assert!(whirl("whirl", c), "{c} whirls");
        assert!(force("whirl", c) > 1e4, "{c}: tens of kN and more");
    }
    assert!(travel("whirl", "passive") > 100e-6);
    assert!(!whirl("whirl", "whirlBreaking"));
    assert!(force("whirl", "whirlBreaking") < 5e3);
    assert!(travel("whirl", "whirlBreaking") < 100e-6);
}

/// The README's table is the demo's at-a-glance table, line for line.
#[test]
fn readme_shows_the_demo_table() {
    let md = std::fs::read_to_string(demo_out().join("summary.md")).unwrap();
    let table: Vec<&str> = md
        .split("## At a glance")
        .nth(1)
        .unwrap()
        .lines()
        .skip_while(|l| !l.starts_with('|'))
        .take_while(|l| l.starts_with('|'))
        .collect();
    assert!(table.len() > 2);
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    let at = readme
        .find(table[0])
        .unwrap_or_else(|| panic!("README lacks the table header {}", table[0]));
    let shown: Vec<&str> = readme[at..].lines().take(table.len()).collect();
    assert_eq!(
        shown, table,
        "README.md's table differs from out/demo/summary.md: copy it over"
    );
}

/// Width, height and RGBA pixels of a PNG screenshot.
fn read_png(p: &Path) -> (u32, u32, Vec<u8>) {
    let decoder = png::Decoder::new(std::fs::File::open(p).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    buf.truncate(info.buffer_size());
    let rgba = match info.color_type {
        png::ColorType::Rgba => buf,
        png::ColorType::Rgb => buf
            .chunks(3)
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect(),
        t => panic!("screenshot colour type {t:?}"),
    };
    (info.width, info.height, rgba)
}

/// index.html in a real headless Chromium (Debian's, installed by scripts/ensure-chromium.sh
/// when missing): every image loads, and the screenshot shows the page with its figures.
#[test]
fn index_html_renders_in_headless_chromium() {
    let d = demo_out();
    let o = std::process::Command::new("bash")
        .arg(repo().join("scripts/ensure-chromium.sh"))
        .output()
        .unwrap();
    assert!(o.status.success(), "no chromium: {}", stderr(&o));
    let chromium = String::from_utf8(o.stdout).unwrap().trim().to_string();
    let page = format!("file://{}", d.join("index.html").display());
    let run = |extra: &[String]| {
        let profile = scratch(&format!("chromium-profile-{}", extra.len()));
        let mut c = std::process::Command::new(&chromium);
        c.args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--no-first-run",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(extra)
        .arg(&page);
        let o = c.output().unwrap();
        assert!(o.status.success(), "chromium failed: {}", stderr(&o));
        String::from_utf8_lossy(&o.stdout).into_owned()
    };
    // The page's own check (a load handler that counts the images that decoded).
    let dom = run(&["--dump-dom".to_string()]);
    let n = std::fs::read_to_string(d.join("index.html"))
        .unwrap()
        .matches("<img ")
        .count();
    assert!(n >= 10, "{n} images");
    assert!(
        dom.contains(&format!("data-images-loaded=\"{n}/{n}\"")),
        "not every image loaded: {}",
        dom.lines()
            .find(|l| l.contains("<body"))
            .unwrap_or("no <body>")
    );
    // The screenshot: the page's own colours are greys; saturated pixels come from the
    // figures (the palette's blue, orange, green...), so many of them mean the figures render.
    let shot = d.join("screenshot.png");
    let _ = std::fs::remove_file(&shot);
    run(&[
        format!("--screenshot={}", shot.display()),
        "--window-size=1400,2000".to_string(),
        "--hide-scrollbars".to_string(),
    ]);
    let (w, h, px) = read_png(&shot);
    assert_eq!((w, h), (1400, 2000));
    let saturated = px
        .chunks(4)
        .filter(|p| {
            let (mx, mn) = (p[0].max(p[1]).max(p[2]), p[0].min(p[1]).min(p[2]));
            mx as i32 - mn as i32 > 80
        })
        .count();
    let dark = px
        .chunks(4)
        .filter(|p| p[0] < 80 && p[1] < 80 && p[2] < 80)
        .count();
    eprintln!("screenshot {w}x{h}: {saturated} saturated pixels, {dark} dark (text)");
    assert!(dark > 2000, "text rendered");
    assert!(
        saturated > 20_000,
        "the figures rendered: {saturated} saturated pixels"
    );
}
