//! `aab figures`: every figure of the bearing study (`aab_bearing_studies::figures::all_figures`) as
//! `<id>.csv` (series,x,y rows) and `<id>.png`.

use std::path::Path;

use aab_drop::{render_png, write_figure_csv};
use aab_master::{Error, Result};

/// Writes every figure, telling `progress` a line per figure and one at the end (the CLI prints
/// them; the library does not).
pub(crate) fn run(out: &Path, progress: &mut dyn FnMut(String)) -> Result<()> {
    std::fs::create_dir_all(out).map_err(|e| Error::write(out, e))?;
    let figs = aab_bearing_studies::figures::all_figures()
        .map_err(|e| Error::system(format!("the bearing figures: {e}")))?;
    if figs.is_empty() {
        return Err(Error::system("the bearing crate provides no figures"));
    }
    for fig in figs {
        write_figure_csv(&fig, &out.join(format!("{}.csv", fig.id)))?;
        render_png(&fig, &out.join(format!("{}.png", fig.id)))?;
        progress(format!("aab figures: {} ({})", fig.id, fig.title));
    }
    progress(format!("aab figures: wrote {}", out.display()));
    Ok(())
}
