//! Rotor drop figure: `cargo run --release -p aab-rotor --example drop_plot [OUT.png]`
//! (default `docs/img/rotor-drop.png`). AMBs fail at 10 ms, 500 rad/s, fixed auxiliary bearings.
use aab_rotor::{RotorAmb, RotorInput, RotorParams};
use plotters::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "docs/img/rotor-drop.png".into());
    let font_path = std::env::var("CAMPBELL_FONT")
        .unwrap_or_else(|_| "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf".into());
    let font: &'static [u8] = Box::leak(std::fs::read(&font_path)?.into_boxed_slice());
    plotters::style::register_font("sans-serif", FontStyle::Normal, font)
        .map_err(|_| "bad font")?;

    let p = RotorParams {
        amb_failure_time: 0.01,
        ..Default::default()
    };
    let mut r = RotorAmb::new(&p)?;
    let inp = RotorInput::default();
    let h = 10e-6;
    let n = 30_000; // 0.3 s
    let (mut orbit, mut fa, mut fb, mut spin) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for i in 0..n {
        r.step(&inp, i as f64 * h, h)?;
        let o = r.output();
        let t = (i + 1) as f64 * h;
        orbit.push((
            o.rotor_displacement[0][0] * 1e3,
            o.rotor_displacement[0][1] * 1e3,
        ));
        fa.push((t * 1e3, o.peak_normal_force[0]));
        fb.push((t * 1e3, o.peak_normal_force[1]));
        spin.push((t * 1e3, o.spin_speed));
    }
    let fmax = fa.iter().chain(fb.iter()).map(|p| p.1).fold(0.0, f64::max);
    println!(
        "peak normal force {fmax:.0} N, final spin {:.2} rad/s",
        spin.last().unwrap().1
    );

    let root = BitMapBackend::new(&out, (1400, 600)).into_drawing_area();
    root.fill(&WHITE)?;
    let (l, rt) = root.split_horizontally(600);
    let c = p.clearance * 1e3;
    let mut ch = ChartBuilder::on(&l)
        .caption("Orbit at auxiliary bearing A [mm]", ("sans-serif", 22))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(-0.6..0.6, -0.6..0.6)?;
    ch.configure_mesh()
        .x_desc("x [mm]")
        .y_desc("y [mm]")
        .label_style(("sans-serif", 14))
        .draw()?;
    let circle: Vec<(f64, f64)> = (0..=360)
        .map(|k| {
            let a = k as f64 * std::f64::consts::PI / 180.0;
            (c * a.cos(), c * a.sin())
        })
        .collect();
    ch.draw_series(LineSeries::new(circle, BLACK.stroke_width(2)))?
        .label("clearance 0.5 mm")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK.stroke_width(2)));
    ch.draw_series(LineSeries::new(orbit, BLUE.stroke_width(1)))?
        .label("rotor centre (0..0.3 s)")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;

    let mut ch = ChartBuilder::on(&rt)
        .caption(
            format!(
                "Normal contact force (peak per 10 µs step); AMBs fail at 10 ms, Ω0 = {} rad/s",
                p.speed
            ),
            ("sans-serif", 20),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..300.0, 0.0..(fmax * 1.05))?;
    ch.configure_mesh()
        .x_desc("time [ms]")
        .y_desc("normal force [N]")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .label_style(("sans-serif", 14))
        .draw()?;
    ch.draw_series(LineSeries::new(fa, RED))?
        .label("bearing A")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], RED));
    ch.draw_series(LineSeries::new(fb, GREEN))?
        .label("bearing B")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], GREEN));
    ch.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font(("sans-serif", 14))
        .draw()?;
    root.present()?;
    println!("wrote {out}");
    Ok(())
}
