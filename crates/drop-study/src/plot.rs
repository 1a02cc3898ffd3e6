//! PNG plots with plotters (bitmap backend, text with an embedded DejaVu Sans through ab_glyph:
//! no system fonts or fontconfig needed).

use std::path::Path;
use std::sync::Once;

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::coord::Shift;
use plotters::prelude::*;

use aab_master::{Error, Result};

/// A chart (axes, labels, curves) and one of its curves: the bearing studies' figures and the
/// master's own plots are the same data.
pub(crate) use aab_bearing_studies::figures::{Figure, Series};

const COLORS: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(255, 127, 14),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(23, 190, 207),
    RGBColor(127, 127, 127),
];

fn register_fonts() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        for family in ["sans-serif", "serif", "monospace"] {
            let _ =
                plotters::style::register_font(family, FontStyle::Normal, dejavu::sans::regular());
            let _ = plotters::style::register_font(family, FontStyle::Bold, dejavu::sans::bold());
        }
    });
}

/// Keep at most about `max` points, keeping each bucket's minimum and maximum so that peaks
/// (contact force spikes) survive.
pub(crate) fn decimate(x: &[f64], y: &[f64], max: usize) -> Vec<(f64, f64)> {
    let n = x.len().min(y.len());
    if n <= max || max < 4 {
        return x.iter().zip(y).map(|(&a, &b)| (a, b)).collect();
    }
    let buckets = max / 2;
    let per = n.div_ceil(buckets);
    let mut out = Vec::with_capacity(buckets * 2 + 1);
    let mut i = 0;
    while i < n {
        let end = (i + per).min(n);
        let (mut lo, mut hi) = (i, i);
        for j in i..end {
            if y[j] < y[lo] {
                lo = j;
            }
            if y[j] > y[hi] {
                hi = j;
            }
        }
        let (a, b) = if lo <= hi { (lo, hi) } else { (hi, lo) };
        out.push((x[a], y[a]));
        if b != a {
            out.push((x[b], y[b]));
        }
        i = end;
    }
    out
}

fn bounds(fig: &Figure, log: bool, pick: impl Fn(&Series) -> &Vec<f64>) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for s in &fig.series {
        for &v in pick(s) {
            if v.is_finite() && (!log || v > 0.0) {
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    if !lo.is_finite() {
        return if log { (1.0, 10.0) } else { (0.0, 1.0) };
    }
    if log {
        if hi <= lo {
            return (lo / 2.0, hi * 2.0);
        }
        let f = (hi / lo).powf(0.03);
        return (lo / f, hi * f);
    }
    if hi <= lo {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - d, hi + d);
    }
    let pad = (hi - lo) * 0.04;
    (lo - pad, hi + pad)
}

/// Axis tick text: at most four significant digits, exponent form for very small or large.
pub(crate) fn tick(v: &f64) -> String {
    let v = *v;
    if v == 0.0 {
        return "0".into();
    }
    let a = v.abs();
    if (1e-3..1e5).contains(&a) {
        let s = format!(
            "{:.*}",
            (3 - a.log10().floor() as i32).clamp(0, 6) as usize,
            v
        );
        let s = if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_string()
        } else {
            s
        };
        return s;
    }
    let s = format!("{v:.3e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let m = if m.contains('.') {
        m.trim_end_matches('0').trim_end_matches('.')
    } else {
        m
    };
    format!("{m}e{e}")
}

fn plot_err(e: impl std::fmt::Display) -> Error {
    Error::Plot(format!("plotting failed: {e}"))
}

fn draw_chart<XS, YS>(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    fig: &Figure,
    xs: XS,
    ys: YS,
) -> Result<()>
where
    XS: AsRangedCoord<Value = f64>,
    YS: AsRangedCoord<Value = f64>,
    XS::CoordDescType: ValueFormatter<f64>,
    YS::CoordDescType: ValueFormatter<f64>,
{
    let mut chart = ChartBuilder::on(area)
        .caption(&fig.title, ("sans-serif", 20))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(80)
        .build_cartesian_2d(xs, ys)
        .map_err(plot_err)?;
    chart
        .configure_mesh()
        .x_desc(fig.x_label.as_str())
        .y_desc(fig.y_label.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .x_labels(7)
        .y_labels(7)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .draw()
        .map_err(plot_err)?;
    let mut labelled = false;
    // A series along a linear x (a time series) keeps each pixel column's lowest and highest
    // point, all that a trace 2 px wide can show; each segment is a polygon to fill, so more
    // points only cost. An orbit (equal axes) is a path, not a function of x: about 6000 points.
    let max_points = if fig.equal_axes || fig.log_x {
        6000
    } else {
        2 * chart.plotting_area().dim_in_pixel().0 as usize
    };
    for (i, s) in fig.series.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        let pts: Vec<(f64, f64)> = decimate(&s.x, &s.y, max_points)
            .into_iter()
            .filter(|(a, b)| {
                a.is_finite()
                    && b.is_finite()
                    && (!fig.log_x || *a > 0.0)
                    && (!fig.log_y || *b > 0.0)
            })
            .collect();
        let series = chart
            .draw_series(segments(&pts, color.stroke_width(2)))
            .map_err(plot_err)?;
        if !s.label.is_empty() {
            labelled = true;
            series.label(s.label.clone()).legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2))
            });
        }
    }
    if labelled {
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(plot_err)?;
    }
    Ok(())
}

/// A polyline as separate segments. A wide polyline drawn in one piece joins its segments with
/// miters, and at the acute turns of a dense spiky trace (a contact force bouncing between 0
/// and its peak several times per pixel) a miter reaches far past both segments: below zero and
/// off the chart. Segments drawn apart have no joins.
fn segments(
    pts: &[(f64, f64)],
    style: ShapeStyle,
) -> impl Iterator<Item = PathElement<(f64, f64)>> + '_ {
    pts.windows(2)
        .map(move |w| PathElement::new(vec![w[0], w[1]], style))
}

fn draw_figure(area: &DrawingArea<BitMapBackend<'_>, Shift>, fig: &Figure) -> Result<()> {
    let (mut x0, mut x1) = bounds(fig, fig.log_x, |s| &s.x);
    let (mut y0, mut y1) = bounds(fig, fig.log_y, |s| &s.y);
    if fig.equal_axes && !fig.log_x && !fig.log_y {
        let (w, h) = area.dim_in_pixel();
        let (pw, ph) = ((w as f64 - 100.0).max(1.0), (h as f64 - 90.0).max(1.0));
        let scale = ((x1 - x0) / pw).max((y1 - y0) / ph);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        x0 = cx - scale * pw / 2.0;
        x1 = cx + scale * pw / 2.0;
        y0 = cy - scale * ph / 2.0;
        y1 = cy + scale * ph / 2.0;
    }
    match (fig.log_x, fig.log_y) {
        (false, false) => draw_chart(area, fig, x0..x1, y0..y1),
        (true, false) => draw_chart(area, fig, (x0..x1).log_scale(), y0..y1),
        (false, true) => draw_chart(area, fig, x0..x1, (y0..y1).log_scale()),
        (true, true) => draw_chart(area, fig, (x0..x1).log_scale(), (y0..y1).log_scale()),
    }
}

/// One figure as a PNG.
pub fn render_png(fig: &Figure, path: &Path) -> Result<()> {
    render_grid(std::slice::from_ref(fig), 1, (900, 600), path)
}

/// Several figures side by side (`cols` per row), each panel `panel` pixels.
pub(crate) fn render_grid(
    figs: &[Figure],
    cols: usize,
    panel: (u32, u32),
    path: &Path,
) -> Result<()> {
    register_fonts();
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| Error::write(parent, e))?;
    }
    let cols = cols.max(1);
    let rows = figs.len().div_ceil(cols).max(1);
    let size = (panel.0 * cols as u32, panel.1 * rows as u32);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    let areas = root.split_evenly((rows, cols));
    for (fig, area) in figs.iter().zip(areas.iter()) {
        draw_figure(area, fig)?;
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

/// One bar of a [`BarChart`]: its label, its value and its colour (an index into the palette,
/// so that one case keeps one colour across charts).
#[derive(Debug, Clone)]
pub(crate) struct Bar {
    pub label: String,
    pub value: f64,
    /// Text written above the bar (the value with its unit).
    pub text: String,
    pub color: usize,
}

/// A bar chart: one value per bar, bars side by side.
#[derive(Debug, Clone, Default)]
pub(crate) struct BarChart {
    pub title: String,
    pub y_label: String,
    /// Values spanning decades (a rigid bearing in whirl against a controlled one).
    pub log_y: bool,
    pub bars: Vec<Bar>,
}

fn bar_range(chart: &BarChart) -> (f64, f64) {
    let vals = chart.bars.iter().map(|b| b.value).filter(|v| v.is_finite());
    if chart.log_y {
        let pos: Vec<f64> = vals.filter(|&v| v > 0.0).collect();
        let lo = pos.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = pos.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        if !lo.is_finite() {
            return (1.0, 10.0);
        }
        // Room below the smallest bar (so that it shows) and above the largest (its labels).
        (lo / 3.0, hi * 8.0)
    } else {
        let hi = vals.fold(0.0, f64::max);
        (0.0, if hi > 0.0 { hi * 1.3 } else { 1.0 })
    }
}

fn draw_bars<YS>(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    chart: &BarChart,
    ys: YS,
    base: f64,
) -> Result<()>
where
    YS: AsRangedCoord<Value = f64>,
    YS::CoordDescType: ValueFormatter<f64>,
{
    let n = chart.bars.len().max(1) as f64;
    let mut c = ChartBuilder::on(area)
        .caption(&chart.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(10)
        .y_label_area_size(80)
        .build_cartesian_2d(-0.5..n - 0.5, ys)
        .map_err(plot_err)?;
    c.configure_mesh()
        .disable_x_mesh()
        .x_labels(0)
        .y_desc(chart.y_label.as_str())
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .y_labels(6)
        .y_label_formatter(&tick)
        .draw()
        .map_err(plot_err)?;
    let font = ("sans-serif", 14).into_font();
    for (i, b) in chart.bars.iter().enumerate() {
        let x = i as f64;
        let color = COLORS[b.color % COLORS.len()];
        let top = if b.value.is_finite() {
            b.value.max(base)
        } else {
            base
        };
        c.draw_series(std::iter::once(Rectangle::new(
            [(x - 0.35, base), (x + 0.35, top)],
            color.filled(),
        )))
        .map_err(plot_err)?;
        let label = |s: &str, dy: i32| {
            EmptyElement::at((x, top))
                + Text::new(
                    s.to_string(),
                    (-(s.chars().count() as i32) * 7 / 2, dy),
                    font.clone(),
                )
        };
        c.draw_series([label(&b.text, -18), label(&b.label, -36)])
            .map_err(plot_err)?;
    }
    Ok(())
}

/// Bar charts side by side (`cols` per row), each panel `panel` pixels.
pub(crate) fn render_bar_grid(
    charts: &[BarChart],
    cols: usize,
    panel: (u32, u32),
    path: &Path,
) -> Result<()> {
    register_fonts();
    if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| Error::write(parent, e))?;
    }
    let cols = cols.max(1);
    let rows = charts.len().div_ceil(cols).max(1);
    let size = (panel.0 * cols as u32, panel.1 * rows as u32);
    let root = BitMapBackend::new(path, size).into_drawing_area();
    root.fill(&WHITE).map_err(plot_err)?;
    for (chart, area) in charts.iter().zip(root.split_evenly((rows, cols)).iter()) {
        let (lo, hi) = bar_range(chart);
        if chart.log_y {
            draw_bars(area, chart, (lo..hi).log_scale(), lo)?;
        } else {
            draw_bars(area, chart, lo..hi, lo)?;
        }
    }
    root.present().map_err(plot_err)?;
    Ok(())
}

/// A figure's data as CSV: `series,x,y` rows.
pub fn write_figure_csv(fig: &Figure, path: &Path) -> Result<()> {
    use std::io::Write;
    let f = std::fs::File::create(path).map_err(|e| Error::write(path, e))?;
    let mut out = std::io::BufWriter::new(f);
    let q = |s: &str| aab_master::Value::Str(s.to_string()).to_string();
    writeln!(out, "series,{},{}", q(&fig.x_label), q(&fig.y_label))
        .map_err(|e| Error::write(path, e))?;
    for s in &fig.series {
        for (x, y) in s.x.iter().zip(&s.y) {
            writeln!(out, "{},{x:?},{y:?}", q(&s.label)).map_err(|e| Error::write(path, e))?;
        }
    }
    out.flush().map_err(|e| Error::write(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(&9.999999999e-5), "1e-4");
        assert_eq!(tick(&10.0), "10");
        assert_eq!(tick(&0.0125), "0.0125");
        assert_eq!(tick(&-2.5e-6), "-2.5e-6");
        assert_eq!(tick(&1234.5678), "1235");
    }

    /// A dense non-negative spike train, drawn wide, stays inside its chart: nothing of the
    /// trace's colour in the margin and the x-label area under the plotting area.
    #[test]
    fn spikes_stay_on_the_chart() {
        register_fonts();
        let n = 20_000;
        let fig = Figure {
            title: "spikes".into(),
            series: vec![Series {
                label: String::new(),
                x: (0..n).map(|i| i as f64 * 1e-5).collect(),
                y: (0..n)
                    .map(|i| {
                        if (i / 3) % 2 == 0 {
                            0.0
                        } else {
                            700.0 + (i % 7) as f64 * 40.0
                        }
                    })
                    .collect(),
            }],
            ..Default::default()
        };
        let (w, h) = (1400u32, 380u32);
        let mut buf = vec![0u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
            root.fill(&WHITE).unwrap();
            draw_figure(&root, &fig).unwrap();
            root.present().unwrap();
        }
        // The bottom margin (12 px) and x-label area (45 px) hold tick labels and the axis
        // description, in black and grey, never the series colour.
        let c = COLORS[0];
        let below = (h - 57)..h;
        let stray = below
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .filter(|&(x, y)| {
                let i = ((y * w + x) * 3) as usize;
                (buf[i], buf[i + 1], buf[i + 2]) == (c.0, c.1, c.2)
            })
            .count();
        assert_eq!(stray, 0, "trace pixels under the chart");
    }

    #[test]
    fn decimation_keeps_peaks() {
        let x: Vec<f64> = (0..100_000).map(|i| i as f64).collect();
        let mut y = vec![0.0; 100_000];
        y[54_321] = 7.0;
        let d = decimate(&x, &y, 1000);
        assert!(d.len() <= 1002);
        assert!(d.iter().any(|p| p.1 == 7.0));
    }

    #[test]
    fn renders_linear_and_log_pngs() {
        let dir = aab_master::TempDir::new("aab-plot-test").unwrap();
        let fig = Figure {
            id: "t".into(),
            title: "Test µm".into(),
            x_label: "f [Hz]".into(),
            y_label: "|G|".into(),
            log_x: true,
            log_y: true,
            series: vec![Series {
                label: "a".into(),
                x: (1..100).map(|i| i as f64).collect(),
                y: (1..100).map(|i| 1.0 / i as f64).collect(),
            }],
            equal_axes: false,
        };
        let p = dir.path().join("t.png");
        render_png(&fig, &p).unwrap();
        let bytes = std::fs::read(&p).unwrap();
        assert_eq!(&bytes[1..4], b"PNG");
        let mut lin = fig.clone();
        lin.log_x = false;
        lin.log_y = false;
        lin.equal_axes = true;
        render_grid(&[fig, lin], 2, (400, 300), &dir.path().join("g.png")).unwrap();
        assert!(dir.path().join("g.png").is_file());
    }
}
