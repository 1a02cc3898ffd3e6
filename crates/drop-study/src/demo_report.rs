//! The demo's tables and page: `summary.md`, `summary.csv` and `index.html` (static: the page
//! loads its figures from files next to it, no server).

use std::fmt::Write as _;

use crate::cases::{Case, CaseRun, Coupling, ScenarioRun};
use crate::demo_figures::{format_force, scenario_pngs};
use crate::metrics::{BACKWARD_WHIRL_RATE, SUSTAINED_RUB_SHARE, TAIL_SHARE};
use aab_master::Algorithm;

/// The comparison figure's file name.
pub(crate) const COMPARISON_PNG: &str = "comparison.png";

/// The heading of the table that the README shows.
pub(crate) const GLANCE_HEADING: &str = "## At a glance";

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

fn algorithm(a: Algorithm) -> &'static str {
    match a {
        Algorithm::Jacobi => "Jacobi",
        Algorithm::GaussSeidel => "Gauss-Seidel",
        Algorithm::Adaptive => "adaptive (largest)",
    }
}

/// The peak contact force against the passive bearing's in the same drop: "−23 %".
fn versus_passive(sr: &ScenarioRun, run: &CaseRun) -> String {
    match sr.case(Case::Passive) {
        Some(p) if run.case != Case::Passive && p.metrics.peak_contact_force > 0.0 => {
            let d = (run.metrics.peak_contact_force / p.metrics.peak_contact_force - 1.0) * 100.0;
            // U+2212 for the minus: the sign reads as one in a table of numbers.
            if d < 0.0 {
                format!("\u{2212}{:.0} %", -d)
            } else {
                format!("+{d:.0} %")
            }
        }
        _ => "—".into(),
    }
}

/// The peak of the step check and the case's change against it: "783.1 N at 5 µs (+0.9 %)",
/// or "—" without a check.
fn check_cells(run: &CaseRun) -> [String; 2] {
    match &run.check {
        Some(c) => {
            let d = c.change(run.metrics.peak_contact_force) * 100.0;
            let sign = if d < 0.0 { "\u{2212}" } else { "+" };
            [format!("{:.1}", c.peak), format!("{sign}{:.1} %", d.abs())]
        }
        None => ["—".into(), "—".into()],
    }
}

/// The peak contact force, marked where the rotor's validity flags of the contact say it lies
/// beyond the range of its law (`crate::metrics::VALIDITY_FLAGS` at 1 and above): "482.6 kN,
/// beyond the contact law's range (2.0 f_t), contact arc 2.1 rad".
fn peak_cell(run: &CaseRun) -> String {
    let mut cell = format_force(run.metrics.peak_contact_force);
    let flag = |name| crate::metrics::validity_flag(&run.recording, name).filter(|v| *v >= 1.0);
    if let Some(r) = flag("contactLawRange").filter(|r| *r > 1.0) {
        let _ = write!(cell, ", beyond the contact law's range ({r:.1} f_t)");
    }
    if let Some(a) = flag("contactArc") {
        let _ = write!(cell, ", contact arc {a:.1} rad");
    }
    if let Some(e) = flag("elasticLimit") {
        let _ = write!(
            cell,
            ", past the elastic limit ({e:.2} of the onset of yield)"
        );
    }
    cell
}

/// The number of Warning messages of a case and the first few, for its line under the
/// scenario's table: "none", or "3: bearingA: at t = ...".
const WARNINGS_SHOWN: usize = 5;

fn warning_lines(run: &CaseRun) -> Vec<String> {
    let mut lines: Vec<String> = run.warnings.iter().take(WARNINGS_SHOWN).cloned().collect();
    if run.warning_count > lines.len() {
        lines.push(format!("… and {} more", run.warning_count - lines.len()));
    }
    lines
}

/// Whether a bearing FMU warned of a piezo stack beyond its stroke (its warning names the
/// output `validity.stroke.<stack>`): the FMU checks every step, the recording only its rows.
fn stack_beyond_stroke(run: &CaseRun) -> bool {
    run.warnings.iter().any(|w| w.contains("validity.stroke."))
}

/// What the step check says of the scenario, for its settings line.
fn check_line(sr: &ScenarioRun) -> String {
    let Some(c) = sr.runs.iter().find_map(|r| r.check) else {
        return String::new();
    };
    let worst = sr
        .runs
        .iter()
        .filter_map(|r| {
            r.check
                .map(|c| c.change(r.metrics.peak_contact_force).abs())
        })
        .fold(0.0, f64::max);
    format!(
        " Step check: each case again at half the step ({:?} s), to {:.0} ms past its peak \
         (where the rotor's contact substep does not follow the step, against the rigid \
         bearings or with the contract wiring, at half its contact substep bound too); the \
         largest change of a peak is {:.1} %.",
        c.step,
        crate::cases::CHECK_TAIL * 1e3,
        worst * 100.0
    )
}

/// The peak bearing travel, marked where a bearing reached its housing end stop along an axis
/// (|x_b| at or beyond `endStop.travel`, the default's: the demo sets no other): "309 µm, on
/// the end stop".
fn travel_um(run: &CaseRun) -> String {
    let travel = aab_bearing::BearingParams::default().end_stop.travel;
    let on_stop = crate::metrics::BEARINGS.iter().any(|b| {
        ["x", "y"].iter().any(|ax| {
            run.recording
                .column(&format!("{b}.displacement.{ax}"))
                .is_some_and(|c| c.iter().any(|v| v.abs() >= travel))
        })
    });
    let mut um = format!("{:.0} µm", run.metrics.peak_bearing_displacement * 1e6);
    if on_stop {
        um.push_str(", on the end stop");
    }
    if stack_beyond_stroke(run) {
        um.push_str(", a piezo stack beyond its stroke");
    }
    um
}

/// The rows of the at-a-glance table: drop, case, peak contact force, against passive, peak
/// bearing travel, backward whirl. No wall times: the table is the same on every machine.
fn glance_rows(results: &[ScenarioRun]) -> Vec<[String; 6]> {
    let mut rows = Vec::new();
    for sr in results {
        for run in &sr.runs {
            rows.push([
                sr.scenario.id.to_string(),
                run.case.title().to_string(),
                peak_cell(run),
                versus_passive(sr, run),
                travel_um(run),
                yes(run.metrics.backward_whirl).to_string(),
            ]);
        }
    }
    rows
}

const GLANCE_HEADER: [&str; 6] = [
    "drop",
    "case",
    "peak contact force",
    "vs passive",
    "peak bearing travel",
    "backward whirl",
];

fn settings_line(sr: &ScenarioRun) -> String {
    let s = &sr.settings;
    let coupling = match s.coupling {
        Coupling::Contract => "",
        Coupling::InterfaceJacobian => {
            " The bearings are coupled through their step predictions (interface-Jacobian \
             coupling, docs/coupling.md)."
        }
    };
    format!(
        "AMB failure at t = {:?} s, simulated to {:?} s, {} communication step {:?} s, recorded every {:?} s.{coupling}{}",
        s.failure_time,
        s.stop_time,
        algorithm(s.algorithm),
        s.step,
        s.output_interval,
        check_line(sr)
    )
}

fn definitions() -> String {
    format!(
        "Contact time fraction: share of the time after the failure with a non-zero contact force \
         at either bearing. Sustained rub: contact at one bearing during at least {:.0} % of the \
         last {:.0} % of the time after the failure. Backward whirl: a sustained rub whose orbit \
         about the bearing turns against the spin (whirl rate below {} rad/s). Rigid: bearing \
         displacement inputs held at 0. Peak bearing travel: the largest |x_b| of A and B (the \
         paper's design stroke is 100 µm; the housing end stop is at {:.0} µm along each axis, \
         endStop.travel).",
        SUSTAINED_RUB_SHARE * 100.0,
        TAIL_SHARE * 100.0,
        BACKWARD_WHIRL_RATE,
        aab_bearing::BearingParams::default().end_stop.travel * 1e6
    )
}

const INTRO: &str = "The AMBs fail and the rotor drops onto auxiliary bearings A and B: rigid \
    ones, or the piezo-hydraulic active bearing with its controller off (passive), with the \
    paper's PID, or with a law designed in docs/control.md. Each drop is a co-simulation of \
    RotorAMB.fmu and two ActiveAuxiliaryBearing.fmu by the aab master.";

/// `summary.md`.
pub(crate) fn markdown(results: &[ScenarioRun]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "# Rotor drops on two active auxiliary bearings\n");
    let _ = writeln!(md, "{INTRO}\n");
    let _ = writeln!(md, "{GLANCE_HEADING}\n");
    md.push_str(&glance_table(results));
    let _ = writeln!(md, "\n![comparison]({COMPARISON_PNG})\n");
    for sr in results {
        let _ = writeln!(md, "## {}: {}\n", sr.scenario.id, sr.scenario.title);
        let _ = writeln!(md, "{}\n", sr.scenario.lesson);
        let _ = writeln!(md, "{}\n", settings_line(sr));
        let _ = writeln!(
            md,
            "| case | peak contact force [N] | at half the step [N] | change | contact time fraction | peak bearing travel [µm] | sustained rub | backward whirl | whirl rate [rad/s] | steps | wall time [s] |"
        );
        let _ = writeln!(
            md,
            "| --- | ---: | ---: | ---: | ---: | ---: | --- | --- | ---: | ---: | ---: |"
        );
        for run in &sr.runs {
            let m = &run.metrics;
            let [half, change] = check_cells(run);
            let _ = writeln!(
                md,
                "| {} | {:.1} | {half} | {change} | {:.3} | {:.2} | {} | {} | {:.0} | {} | {:.1} |",
                run.case.name(),
                m.peak_contact_force,
                m.contact_fraction,
                m.peak_bearing_displacement * 1e6,
                yes(m.sustained_rub),
                yes(m.backward_whirl),
                m.whirl_rate,
                run.stats.accepted_steps,
                run.seconds
            );
        }
        let _ = writeln!(
            md,
            "\nWarnings of the FMUs (validity flags, once per episode):\n"
        );
        for run in &sr.runs {
            let lines = warning_lines(run);
            if lines.is_empty() {
                let _ = writeln!(md, "- {}: none", run.case.name());
            } else {
                let _ = writeln!(md, "- {}: {}", run.case.name(), run.warning_count);
                for l in lines {
                    let _ = writeln!(md, "  - {l}");
                }
            }
        }
        let pngs = scenario_pngs(sr.scenario.id);
        let _ = writeln!(
            md,
            "\nFigures: {}.\n",
            pngs.iter()
                .map(|p| format!("`{p}`"))
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(md, "{}", definitions());
    md
}

/// The at-a-glance table in Markdown (the README carries it).
pub(crate) fn glance_table(results: &[ScenarioRun]) -> String {
    let mut md = String::new();
    let _ = writeln!(md, "| {} |", GLANCE_HEADER.join(" | "));
    let _ = writeln!(md, "| --- | --- | ---: | ---: | ---: | --- |");
    for row in glance_rows(results) {
        let _ = writeln!(md, "| {} |", row.join(" | "));
    }
    md
}

/// `summary.csv`: one row per case, full precision; the metric columns are the names of
/// [`crate::metrics::DropMetrics`].
pub(crate) fn csv(results: &[ScenarioRun]) -> String {
    let mut s = String::from(
        "scenario,case,peak_contact_force_N,contact_time_fraction,peak_bearing_displacement_m,sustained_rub,backward_whirl,whirl_rate_rad_s,steps,rejected_steps,wall_time_s,step_s,check_step_s,check_peak_contact_force_N\n",
    );
    for sr in results {
        for run in &sr.runs {
            let m = &run.metrics;
            let _ = writeln!(
                s,
                "{},{},{:?},{:?},{:?},{},{},{:?},{},{},{:?},{:?},{},{}",
                sr.scenario.id,
                run.case.name(),
                m.peak_contact_force,
                m.contact_fraction,
                m.peak_bearing_displacement,
                m.sustained_rub,
                m.backward_whirl,
                m.whirl_rate,
                run.stats.accepted_steps,
                run.stats.rejected_steps,
                run.seconds,
                sr.settings.step,
                run.check.map_or(String::new(), |c| format!("{:?}", c.step)),
                run.check.map_or(String::new(), |c| format!("{:?}", c.peak)),
            );
        }
    }
    s
}

/// Text for HTML: `&`, `<`, `>` and `"` escaped.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

fn html_table(header: &[&str], rows: &[Vec<String>], numeric: &[bool]) -> String {
    let mut h = String::from("<table>\n<thead><tr>");
    for c in header {
        let _ = write!(h, "<th>{}</th>", esc(c));
    }
    h.push_str("</tr></thead>\n<tbody>\n");
    for row in rows {
        h.push_str("<tr>");
        for (i, c) in row.iter().enumerate() {
            let class = if numeric.get(i) == Some(&true) {
                " class=\"num\""
            } else {
                ""
            };
            let _ = write!(h, "<td{class}>{}</td>", esc(c));
        }
        h.push_str("</tr>\n");
    }
    h.push_str("</tbody>\n</table>\n");
    h
}

/// Tells a test, through `data-images-loaded="LOADED/ALL"` on the body, whether every figure
/// loaded; a reader never sees it.
const IMAGE_CHECK: &str = "<script>\naddEventListener(\"load\", () => {\n  const all = \
    [...document.images];\n  const ok = all.filter(i => i.complete && i.naturalWidth > 0).length;\n  \
    document.body.dataset.imagesLoaded = ok + \"/\" + all.length;\n});\n</script>\n";

const STYLE: &str = "<style>\nbody { font-family: sans-serif; max-width: 1500px; margin: 2em auto; \
    padding: 0 1em; color: #222; line-height: 1.4; }\ntable { border-collapse: collapse; margin: 1em 0; }\n\
    th, td { border: 1px solid #bbb; padding: 0.25em 0.6em; }\nth { background: #eee; }\n\
    td.num { text-align: right; }\nimg { max-width: 100%; display: block; margin: 0.5em 0 1.5em; \
    border: 1px solid #ddd; }\n.lesson { font-size: 1.1em; }\n</style>\n";

/// `index.html`.
pub(crate) fn html(results: &[ScenarioRun]) -> String {
    let mut h = String::from(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <title>aab: rotor drops on active auxiliary bearings</title>\n",
    );
    h.push_str(STYLE);
    h.push_str("</head>\n<body>\n<h1>Rotor drops on two active auxiliary bearings</h1>\n");
    let _ = writeln!(h, "<p>{}</p>", esc(INTRO));
    let _ = writeln!(h, "<h2>At a glance</h2>");
    let rows: Vec<Vec<String>> = glance_rows(results)
        .into_iter()
        .map(|r| r.to_vec())
        .collect();
    h.push_str(&html_table(
        &GLANCE_HEADER,
        &rows,
        &[false, false, true, true, true, false],
    ));
    let _ = writeln!(
        h,
        "<img src=\"{COMPARISON_PNG}\" alt=\"peak contact force and peak bearing travel of every case\">"
    );
    for sr in results {
        let _ = writeln!(
            h,
            "<h2 id=\"{}\">{}</h2>",
            esc(sr.scenario.id),
            esc(sr.scenario.title)
        );
        let _ = writeln!(h, "<p class=\"lesson\">{}</p>", esc(sr.scenario.lesson));
        let _ = writeln!(h, "<p>{}</p>", esc(&settings_line(sr)));
        let rows: Vec<Vec<String>> = sr
            .runs
            .iter()
            .map(|run| {
                let m = &run.metrics;
                let [half, change] = check_cells(run);
                vec![
                    run.case.title().to_string(),
                    format!("{:.1}", m.peak_contact_force),
                    half,
                    change,
                    versus_passive(sr, run),
                    format!("{:.3}", m.contact_fraction),
                    format!("{:.2}", m.peak_bearing_displacement * 1e6),
                    yes(m.sustained_rub).to_string(),
                    yes(m.backward_whirl).to_string(),
                    format!("{:.0}", m.whirl_rate),
                ]
            })
            .collect();
        h.push_str(&html_table(
            &[
                "case",
                "peak contact force [N]",
                "at half the step [N]",
                "change",
                "vs passive",
                "contact time fraction",
                "peak bearing travel [µm]",
                "sustained rub",
                "backward whirl",
                "whirl rate [rad/s]",
            ],
            &rows,
            &[
                false, true, true, true, true, true, true, false, false, true,
            ],
        ));
        let _ = writeln!(
            h,
            "<p>Warnings of the FMUs (validity flags, once per episode):</p>\n<ul>"
        );
        for run in &sr.runs {
            let lines = warning_lines(run);
            if lines.is_empty() {
                let _ = writeln!(h, "<li>{}: none</li>", esc(run.case.title()));
            } else {
                let _ = write!(
                    h,
                    "<li>{}: {}<ul>",
                    esc(run.case.title()),
                    run.warning_count
                );
                for l in lines {
                    let _ = write!(h, "<li>{}</li>", esc(&l));
                }
                let _ = writeln!(h, "</ul></li>");
            }
        }
        let _ = writeln!(h, "</ul>");
        let [orbits, forces, travel] = scenario_pngs(sr.scenario.id);
        for (src, alt) in [
            (orbits, "rotor orbits at A and B with the clearance circle"),
            (forces, "contact force magnitude at A and B against time"),
            (travel, "bearing travel at A and B against time"),
        ] {
            let _ = writeln!(h, "<img src=\"{}\" alt=\"{alt}\">", esc(&src));
        }
    }
    let _ = writeln!(h, "<p>{}</p>", esc(&definitions()));
    h.push_str(IMAGE_CHECK);
    h.push_str("</body>\n</html>\n");
    h
}

#[cfg(test)]
mod tests {
    use super::*;
    use aab_master::Recording;

    /// A case whose recording holds `flags` (name, value at A) and whose FMUs said `warnings`.
    fn run(flags: &[(&str, f64)], warnings: &[&str]) -> CaseRun {
        let mut recording = Recording {
            time: vec![0.0, 1e-3],
            ..Default::default()
        };
        for (name, v) in flags {
            recording.names.push(format!("rotor.auxBearingA.{name}"));
            recording.columns.push(vec![0.0, *v]);
        }
        CaseRun {
            case: Case::Pid,
            recording,
            stats: Default::default(),
            metrics: crate::metrics::DropMetrics {
                peak_contact_force: 482.6e3,
                peak_bearing_displacement: 309e-6,
                ..Default::default()
            },
            clearance: None,
            seconds: 0.0,
            check: None,
            warnings: warnings.iter().map(|w| w.to_string()).collect(),
            warning_count: warnings.len(),
        }
    }

    /// The peak is marked by each of the rotor's validity flags at 1 or above, and only then;
    /// a bearing's warning of a stack beyond its stroke marks the travel.
    #[test]
    fn peaks_and_travels_are_marked_by_the_validity_flags() {
        let plain = run(
            &[
                ("contactLawRange", 0.9),
                ("contactArc", 0.99),
                ("elasticLimit", 0.5),
            ],
            &[],
        );
        assert_eq!(peak_cell(&plain), "482.6 kN");
        assert_eq!(travel_um(&plain), "309 µm");
        assert!(warning_lines(&plain).is_empty());
        let marked = run(
            &[
                ("contactLawRange", 1.96),
                ("contactArc", 2.09),
                ("elasticLimit", 1.2),
            ],
            &["bearingA: at t = 0.1: piezo stack xPos ... (output validity.stroke.xPos)"],
        );
        assert_eq!(
            peak_cell(&marked),
            "482.6 kN, beyond the contact law's range (2.0 f_t), contact arc 2.1 rad, past the \
             elastic limit (1.20 of the onset of yield)"
        );
        assert_eq!(
            travel_um(&marked),
            "309 µm, a piezo stack beyond its stroke"
        );
        assert_eq!(warning_lines(&marked).len(), 1);
    }

    /// At most [`WARNINGS_SHOWN`] warnings are listed, then how many more there were.
    #[test]
    fn many_warnings_are_counted() {
        let mut r = run(&[], &["a"; 7]);
        r.warning_count = 250;
        let lines = warning_lines(&r);
        assert_eq!(lines.len(), WARNINGS_SHOWN + 1);
        assert_eq!(lines.last().unwrap(), "… and 245 more");
    }
}
