//! Data of the paper's figures 3, 5, 6, 7 and 8 as plain series; the master renders CSV + PNG.
//! [`Figure`] and [`Series`] are also what the master's plot module draws (one pair for every
//! chart).

use crate::analysis::{impulse, ImpulseAt, Trace, PULSE_DURATION, PULSE_FORCE};
use aab_bearing::frf::frf;
use aab_bearing::line::{line_chain_exact, line_chain_series, sections};
use aab_bearing::BearingError;
use aab_bearing::BearingParams;
use num_complex::Complex64 as C64;
use std::f64::consts::PI;

/// One curve.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// Abscissa values.
    pub x: Vec<f64>,
    /// Ordinate values.
    pub y: Vec<f64>,
}

/// One figure panel: axes, labels, curves.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Figure {
    /// Identifier, e.g. "fig3a" (the file name of its CSV and PNG).
    pub id: String,
    /// Title.
    pub title: String,
    /// Abscissa label with unit.
    pub x_label: String,
    /// Ordinate label with unit.
    pub y_label: String,
    /// Logarithmic abscissa.
    pub log_x: bool,
    /// Logarithmic ordinate.
    pub log_y: bool,
    /// Curves.
    pub series: Vec<Series>,
    /// Same scale on both axes (orbits).
    pub equal_axes: bool,
}

fn freqs(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 10.0 * 1000f64.powf(i as f64 / (n - 1) as f64))
        .collect()
}

fn s_of(f: f64) -> C64 {
    C64::new(0.0, 2.0 * PI * f)
}

/// Fig. 3: pressure transfer P2/P1 (blocked far end, eq. 12 with Q2 = 0), (a) per section,
/// exact (11) and N = 10 series (14); (b) the whole line chained, plus the product reading.
pub fn fig3(p: &BearingParams) -> Vec<Figure> {
    let f = freqs(1500);
    let mut a = Vec::new();
    for sec in sections(p) {
        a.push(Series {
            label: format!("{} exact", sec.name),
            x: f.clone(),
            y: f.iter()
                .map(|&fi| sec.chain_exact(s_of(fi)).pressure_ratio(None).norm())
                .collect(),
        });
        a.push(Series {
            label: format!("{} series N=10", sec.name),
            x: f.clone(),
            y: f.iter()
                .map(|&fi| sec.chain_series(s_of(fi), 10).pressure_ratio(None).norm())
                .collect(),
        });
    }
    let b = vec![
        Series {
            label: "chained exact".into(),
            x: f.clone(),
            y: f.iter()
                .map(|&fi| line_chain_exact(p, s_of(fi)).pressure_ratio(None).norm())
                .collect(),
        },
        Series {
            label: "chained series N=10".into(),
            x: f.clone(),
            y: f.iter()
                .map(|&fi| {
                    line_chain_series(p, s_of(fi), 10)
                        .pressure_ratio(None)
                        .norm()
                })
                .collect(),
        },
        Series {
            label: "product of section transfers (paper reading)".into(),
            x: f.clone(),
            y: f.iter()
                .map(|&fi| {
                    sections(p)
                        .iter()
                        .map(|s| s.chain_exact(s_of(fi)).pressure_ratio(None))
                        .fold(C64::new(1.0, 0.0), |x, y| x * y)
                        .norm()
                })
                .collect(),
        },
    ];
    let mk = |id: &str, title: &str, series| Figure {
        id: id.into(),
        title: title.into(),
        x_label: "frequency [Hz]".into(),
        y_label: "|P2/P1| [-]".into(),
        log_x: true,
        log_y: true,
        series,
        equal_axes: false,
    };
    vec![
        mk("fig3a", "Transmission line sections, blocked end", a),
        mk("fig3b", "Full transmission line, blocked bearing end", b),
    ]
}

/// Fig. 5: system frequency response, eq. (15), |X/F| [m/N].
pub fn fig5(p: &BearingParams) -> Result<Figure, BearingError> {
    let mut q = p.clone();
    q.control_on = false;
    let f = freqs(1500);
    let h = f
        .iter()
        .map(|&fi| frf(&q, 2.0 * PI * fi, None))
        .collect::<Result<Vec<_>, _>>()?;
    let hs = f
        .iter()
        .map(|&fi| frf(&q, 2.0 * PI * fi, Some(10)))
        .collect::<Result<Vec<_>, _>>()?;
    let pick = |label: &str, o: usize, i: usize, src: &Vec<[[C64; 3]; 3]>| Series {
        label: label.into(),
        x: f.clone(),
        y: src.iter().map(|m| m[o][i].norm()).collect(),
    };
    Ok(Figure {
        id: "fig5".into(),
        title: "Active auxiliary bearing frequency response (exact line)".into(),
        x_label: "frequency [Hz]".into(),
        y_label: "|X/F| [m/N]".into(),
        log_x: true,
        log_y: true,
        series: vec![
            pick("T_vl,xl", 0, 0, &h),
            pick("T_vl,xb", 1, 0, &h),
            pick("T_vl,xr", 2, 0, &h),
            pick("T_dc,xb", 1, 1, &h),
            pick("T_vl,xb series N=10", 1, 0, &hs),
        ],
        equal_axes: false,
    })
}

fn time_figs(ids: [&'static str; 3], what: &str, traces: &[(&str, &Trace)]) -> Vec<Figure> {
    let names = [
        "left (xNeg) piezo displacement",
        "bearing displacement",
        "right (xPos) piezo displacement",
    ];
    (0..3)
        .map(|k| Figure {
            id: ids[k].into(),
            title: format!("{what}: {}", names[k]),
            x_label: "time [ms]".into(),
            y_label: "displacement [µm]".into(),
            log_x: false,
            log_y: false,
            series: traces
                .iter()
                .map(|(label, t)| Series {
                    label: (*label).into(),
                    x: t.t.iter().map(|v| v * 1e3).collect(),
                    y: [&t.xl, &t.xb, &t.xr][k].iter().map(|v| v * 1e6).collect(),
                })
                .collect(),
            equal_axes: false,
        })
        .collect()
}

/// All figures (3a, 3b, 5, 6a-c, 7a-c, 8a-d) with the default parameters.
pub fn all_figures() -> Result<Vec<Figure>, BearingError> {
    let p = BearingParams::default();
    let mut v = fig3(&p);
    v.push(fig5(&p)?);
    // The paper's pulse, 10 ms at 1 µs steps, every 10th step kept.
    let pulse =
        |p: &BearingParams, at| impulse(p, at, PULSE_FORCE, PULSE_DURATION, 1e-6, 10e-3, 10);
    let mut q = p.clone();
    q.control_on = false;
    let label = format!("10 kN for {} µs", PULSE_DURATION * 1e6);
    let tb = pulse(&q, ImpulseAt::Bearing)?;
    v.extend(time_figs(
        ["fig6a", "fig6b", "fig6c"],
        "Impulse at the bearing",
        &[(&label, &tb)],
    ));
    let tp = pulse(&q, ImpulseAt::Piezo)?;
    v.extend(time_figs(
        ["fig7a", "fig7b", "fig7c"],
        "Impulse at the left piezo",
        &[(&label, &tp)],
    ));
    let mut c = p.clone();
    c.control_on = true;
    let tc = pulse(&c, ImpulseAt::Piezo)?;
    {
        v.extend(time_figs(
            ["fig8a", "fig8b", "fig8c"],
            "PID closed loop, impulse at the left piezo",
            &[("PID (paper gains)", &tc), ("uncontrolled", &tp)],
        ));
        v.push(Figure {
            id: "fig8d".into(),
            title: "PID control signal u_c".into(),
            x_label: "time [ms]".into(),
            y_label: "u_c [N]".into(),
            log_x: false,
            log_y: false,
            series: vec![Series {
                label: "u_c".into(),
                x: tc.t.iter().map(|v| v * 1e3).collect(),
                y: tc.uc.clone(),
            }],
            equal_axes: false,
        });
    }
    Ok(v)
}
