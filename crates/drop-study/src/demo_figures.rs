//! The demo's figures: per scenario the rotor orbits, the contact forces and the bearing
//! travel of every case; across scenarios one comparison of peak contact force and peak travel.

use std::path::Path;

use crate::cases::{Case, ScenarioRun};
use crate::metrics::{self, BEARINGS};
use crate::plot::{render_bar_grid, render_grid, Bar, BarChart, Figure, Series};
use aab_master::{Recording, Result};

const UM: f64 = 1e6;

/// The file names of a scenario's figures, in the order [`scenario_plots`] writes them.
pub(crate) fn scenario_pngs(id: &str) -> [String; 3] {
    [
        format!("{id}-orbits.png"),
        format!("{id}-contact_forces.png"),
        format!("{id}-bearing_displacements.png"),
    ]
}

/// One colour per case across every figure (indices into the plot palette).
pub(crate) fn color(case: Case) -> usize {
    match case {
        Case::Rigid => 7,
        Case::Passive => 0,
        Case::Pid => 3,
        Case::Admittance => 2,
        Case::WhirlBreaking => 4,
    }
}

fn column(rec: &Recording, name: &str, scale: f64) -> Vec<f64> {
    rec.column(name)
        .map(|c| c.iter().map(|v| v * scale).collect())
        .unwrap_or_default()
}

fn magnitude(rec: &Recording, x: &str, y: &str) -> Vec<f64> {
    metrics::magnitude(rec.column(x).unwrap_or(&[]), rec.column(y).unwrap_or(&[]))
}

fn circle(radius: f64) -> Series {
    let n = 361;
    let angle = |i: usize| i as f64 / (n - 1) as f64 * std::f64::consts::TAU;
    Series {
        label: "clearance".into(),
        x: (0..n).map(|i| radius * angle(i).cos()).collect(),
        y: (0..n).map(|i| radius * angle(i).sin()).collect(),
    }
}

/// The orbit, contact-force and bearing-travel figures of one scenario.
pub(crate) fn scenario_plots(out: &Path, sr: &ScenarioRun) -> Result<()> {
    let id = sr.scenario.id;
    let mut orbits = Vec::new();
    let mut forces = Vec::new();
    let mut travels = Vec::new();
    for run in &sr.runs {
        let (case, rec) = (run.case, &run.recording);
        let mut s: Vec<Series> = BEARINGS
            .iter()
            .map(|b| Series {
                label: format!("rotor at {b}"),
                x: column(rec, &format!("rotor.rotor{b}.x"), UM),
                y: column(rec, &format!("rotor.rotor{b}.y"), UM),
            })
            .collect();
        if let Some(c) = run.clearance {
            s.push(circle(c * UM));
        }
        orbits.push(Figure {
            id: format!("{id}_orbit_{}", case.name()),
            title: format!("Rotor orbits, {}", case.label()),
            x_label: "x [µm]".into(),
            y_label: "y [µm]".into(),
            series: s,
            equal_axes: true,
            ..Default::default()
        });
        forces.push(Figure {
            id: format!("{id}_contact_{}", case.name()),
            title: format!("Contact force, {}", case.title()),
            x_label: "t [s]".into(),
            y_label: "contact force |F| [N]".into(),
            series: BEARINGS
                .iter()
                .map(|b| Series {
                    label: format!("|F| at {b}"),
                    x: rec.time.clone(),
                    y: magnitude(
                        rec,
                        &format!("rotor.auxBearing{b}.contactForce.x"),
                        &format!("rotor.auxBearing{b}.contactForce.y"),
                    ),
                })
                .collect(),
            ..Default::default()
        });
        if case != Case::Rigid {
            travels.push(Figure {
                id: format!("{id}_bearing_{}", case.name()),
                title: format!("Bearing travel, {}", case.title()),
                x_label: "t [s]".into(),
                y_label: "|x_b| [µm]".into(),
                series: BEARINGS
                    .iter()
                    .map(|b| Series {
                        label: format!("|x_b| at {b}"),
                        x: rec.time.clone(),
                        y: magnitude(
                            rec,
                            &format!("{b}.displacement.x"),
                            &format!("{b}.displacement.y"),
                        )
                        .iter()
                        .map(|v| v * UM)
                        .collect(),
                    })
                    .collect(),
                ..Default::default()
            });
        }
    }
    let [orbit_png, force_png, travel_png] = scenario_pngs(id).map(|n| out.join(n));
    render_grid(&orbits, orbits.len(), (480, 480), &orbit_png)?;
    render_grid(&forces, 1, (1400, 300), &force_png)?;
    render_grid(&travels, 1, (1400, 300), &travel_png)?;
    Ok(())
}

/// Peak contact force (log scale: a rigid bearing in whirl reaches hundreds of kN, a controlled
/// one a few) and peak bearing travel of every case, one panel per scenario and quantity.
pub(crate) fn comparison(path: &Path, results: &[ScenarioRun]) -> Result<()> {
    let mut force = Vec::new();
    let mut travel = Vec::new();
    for sr in results {
        let bars = |value: &dyn Fn(&crate::cases::CaseRun) -> (f64, String)| -> Vec<Bar> {
            sr.runs
                .iter()
                .map(|run| {
                    let (v, text) = value(run);
                    Bar {
                        label: run.case.label().into(),
                        value: v,
                        text,
                        color: color(run.case),
                    }
                })
                .collect()
        };
        force.push(BarChart {
            title: format!("{}: peak contact force", sr.scenario.id),
            y_label: "peak contact force [N]".into(),
            log_y: true,
            bars: bars(&|run| {
                let f = run.metrics.peak_contact_force;
                (f, format_force(f))
            }),
        });
        travel.push(BarChart {
            title: format!("{}: peak bearing travel", sr.scenario.id),
            y_label: "peak bearing travel [µm]".into(),
            log_y: false,
            bars: bars(&|run| {
                let d = run.metrics.peak_bearing_displacement * UM;
                (d, format!("{d:.0} µm"))
            }),
        });
    }
    let cols = force.len();
    force.extend(travel);
    render_bar_grid(&force, cols, (620, 400), path)
}

/// A force for a label: N below 10 kN, else kN, three significant digits.
pub(crate) fn format_force(f: f64) -> String {
    if f.abs() < 1e4 {
        format!("{f:.0} N")
    } else {
        format!("{:.1} kN", f / 1e3)
    }
}
