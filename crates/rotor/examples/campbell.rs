//! Campbell diagram and natural-frequency table of the rotor on its AMBs:
//! `cargo run --release -p aab-rotor --example campbell [OUT.png]` (default
//! `docs/img/rotor-campbell.png`). Needs a TrueType font, by default DejaVu Sans
//! (override with the environment variable `CAMPBELL_FONT`).
use aab_rotor::analysis::{
    campbell, closed_loop_modes, zero_speed_frequencies, AmbStiffness, CampbellPoint,
};
use aab_rotor::RotorParams;
use plotters::prelude::*;

const PAPER: [f64; 4] = [1049.0, 1252.0, 2329.0, 4599.0];

fn panel(
    area: &DrawingArea<BitMapBackend, plotters::coord::Shift>,
    title: &str,
    data: &[CampbellPoint],
    wmax: f64,
    fmax: f64,
    paper: bool,
) -> Result<(), Box<dyn std::error::Error>> {
    let mut chart = ChartBuilder::on(area)
        .caption(title, ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(45)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..wmax, 0.0..fmax)?;
    chart
        .configure_mesh()
        .x_desc("spin speed Ω [rad/s]")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .y_desc("whirl frequency [rad/s]")
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()?;
    let nmodes = data
        .iter()
        .map(|p| p.forward.len().min(p.backward.len()))
        .min()
        .unwrap_or(0);
    let colors = [RED, BLUE, GREEN, MAGENTA, CYAN, BLACK];
    for i in 0..nmodes {
        let c = colors[i % colors.len()];
        let fw: Vec<(f64, f64)> = data.iter().map(|p| (p.speed, p.forward[i])).collect();
        let bw: Vec<(f64, f64)> = data.iter().map(|p| (p.speed, p.backward[i])).collect();
        let s = chart.draw_series(LineSeries::new(fw.clone(), c.stroke_width(2)))?;
        if i == 0 {
            s.label("forward whirl (solid, filled)")
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2))
                });
        }
        chart.draw_series(
            fw.iter()
                .step_by(4)
                .map(|&(x, y)| Circle::new((x, y), 3, c.filled())),
        )?;
        let s = chart.draw_series(DashedLineSeries::new(bw.clone(), 6, 4, c.stroke_width(1)))?;
        if i == 0 {
            s.label("backward whirl (dashed, open)")
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(1))
                });
        }
        chart.draw_series(
            bw.iter()
                .step_by(4)
                .map(|&(x, y)| Circle::new((x, y), 3, c.stroke_width(1))),
        )?;
    }
    chart
        .draw_series(LineSeries::new(
            vec![(0.0, 0.0), (wmax.min(fmax), wmax.min(fmax))],
            BLACK.stroke_width(1),
        ))?
        .label("1× (synchronous)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
    if paper {
        chart
            .draw_series(
                PAPER
                    .iter()
                    .map(|&f| TriangleMarker::new((0.0, f), 8, BLACK.filled())),
            )?
            .label("paper, zero speed")
            .legend(|(x, y)| TriangleMarker::new((x + 10, y), 6, BLACK.filled()));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/img/rotor-campbell.png".into());
    let font_path = std::env::var("CAMPBELL_FONT")
        .unwrap_or_else(|_| "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf".into());
    let font: &'static [u8] = Box::leak(std::fs::read(&font_path)?.into_boxed_slice());
    plotters::style::register_font("sans-serif", FontStyle::Normal, font)
        .map_err(|_| "bad font")?;

    let p = RotorParams::default();
    let wmax = 6000.0;
    let speeds: Vec<f64> = (0..=60).map(|i| wmax * i as f64 / 60.0).collect();
    let net = campbell(&p, &speeds, AmbStiffness::Net, 4)?;
    let kp = campbell(&p, &speeds, AmbStiffness::ProportionalOnly, 4)?;

    let root = BitMapBackend::new(&out, (1400, 620)).into_drawing_area();
    root.fill(&WHITE)?;
    let (l, r) = root.split_horizontally(700);
    panel(
        &l,
        "Net AMB stiffness kp - ks (physical, the model)",
        &net,
        wmax,
        7000.0,
        false,
    )?;
    panel(
        &r,
        "AMB stiffness kp alone (paper's convention)",
        &kp,
        wmax,
        7000.0,
        true,
    )?;
    root.present()?;
    println!("wrote {out}");

    // Zero-speed table.
    let fk = zero_speed_frequencies(&p, AmbStiffness::ProportionalOnly)?;
    let fn_ = zero_speed_frequencies(&p, AmbStiffness::Net)?;
    let ff = zero_speed_frequencies(&p, AmbStiffness::None)?;
    println!("| mode | paper [rad/s] | ours, kp alone [rad/s] | difference | ours, kp - ks [rad/s] | free-free [rad/s] |");
    println!("| --- | --- | --- | --- | --- | --- |");
    let free: Vec<f64> = ff.iter().cloned().filter(|&w| w > 1.0).collect();
    for i in 0..4 {
        println!(
            "| {} | {:.0} | {:.0} | {:+.1} % | {:.0} | {} |",
            i + 1,
            PAPER[i],
            fk[i],
            100.0 * (fk[i] - PAPER[i]) / PAPER[i],
            fn_[i],
            if i >= 2 {
                format!("{:.0}", free[i - 2])
            } else {
                "0 (rigid)".into()
            }
        );
    }
    println!(
        "closed loop (PID, roll-off, negative stiffness) at the default speed {} rad/s:",
        p.speed
    );
    for m in closed_loop_modes(&p)?.iter().take(10) {
        println!(
            "  ω_d = {:8.1} rad/s  ζ = {:7.4}  {}",
            m.frequency,
            m.damping_ratio,
            if m.forward { "forward" } else { "backward" }
        );
    }
    let p0 = RotorParams {
        speed: 0.0,
        ..p.clone()
    };
    println!("closed loop at zero speed:");
    for m in closed_loop_modes(&p0)?.iter().take(10) {
        println!(
            "  ω_d = {:8.1} rad/s  ζ = {:7.4}",
            m.frequency, m.damping_ratio
        );
    }
    for s in [0.0, 1000.0, 3000.0, 6000.0] {
        let c = &campbell(&p, &[s], AmbStiffness::Net, 4)?[0];
        println!(
            "Ω = {s}: forward {:?} backward {:?}",
            c.forward.iter().map(|x| x.round()).collect::<Vec<_>>(),
            c.backward.iter().map(|x| x.round()).collect::<Vec<_>>()
        );
    }
    Ok(())
}
