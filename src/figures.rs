//! `aab figures`: every figure of the bearing study (`aab_bearing::figures::all_figures`) as
//! `<id>.csv` (series,x,y rows) and `<id>.png`.

use std::path::Path;

use crate::error::{Error, Result};
use crate::plot::{render_png, write_figure_csv, Figure, Series};

/// The plot module's figure for one of the bearing crate's figures.
pub fn convert(f: aab_bearing::figures::Figure) -> Figure {
    Figure {
        id: f.id.to_string(),
        title: f.title,
        x_label: f.x_label,
        y_label: f.y_label,
        log_x: f.log_x,
        log_y: f.log_y,
        series: f
            .series
            .into_iter()
            .map(|s| Series {
                label: s.label,
                x: s.x,
                y: s.y,
            })
            .collect(),
        equal_axes: false,
    }
}

pub fn run(out: &Path) -> Result<()> {
    std::fs::create_dir_all(out).map_err(|e| Error::write(out, e))?;
    let figs = aab_bearing::figures::all_figures()
        .map_err(|e| Error::system(format!("the bearing figures: {e}")))?;
    if figs.is_empty() {
        return Err(Error::system("the bearing crate provides no figures"));
    }
    for f in figs {
        let fig = convert(f);
        write_figure_csv(&fig, &out.join(format!("{}.csv", fig.id)))?;
        render_png(&fig, &out.join(format!("{}.png", fig.id)))?;
        eprintln!("aab figures: {} ({})", fig.id, fig.title);
    }
    eprintln!("aab figures: wrote {}", out.display());
    Ok(())
}
