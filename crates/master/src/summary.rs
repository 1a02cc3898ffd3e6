//! The machine-readable summary of a run (`aab simulate --summary-json FILE`): what the master
//! did (steps, rejections, discards, events, wall time), and the sections a study adds
//! ([`SummaryExtension`]; the CLI composes them). Sweeps and tests read it instead of the
//! human-readable lines.

use std::path::Path;

use serde::Serialize;

use crate::algorithm::Stats;
use crate::error::{Error, Result};
use crate::sink::Recording;
use crate::system::VarRef;

/// Version of the summary's layout; a reader checks it.
pub const FORMAT: u32 = 1;

/// One run; `S` is the studies' sections, written after the master's fields.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary<S> {
    pub format: u32,
    /// `aab --version` of the master that ran.
    pub aab_version: &'static str,
    /// Component names in execution order.
    pub components: Vec<String>,
    pub connections: usize,
    pub algorithm: String,
    pub start_time: f64,
    pub stop_time: f64,
    #[serde(flatten)]
    pub stats: Stats,
    /// Wall time of the run from initialization to the last step [s].
    pub wall_time_s: f64,
    /// The Warning messages of each FMU that logged any (the models' validity flags, say).
    pub warnings: Vec<FmuWarnings>,
    /// What the studies add ([`SummaryExtension::section`]).
    #[serde(flatten)]
    pub sections: S,
}

/// The Warning messages one component's FMU logged in the run.
#[derive(Debug, Clone, Serialize)]
pub struct FmuWarnings {
    pub component: String,
    /// How many there were.
    pub count: usize,
    /// The first hundred of them.
    pub messages: Vec<String>,
}

impl FmuWarnings {
    /// Those of every component of `sys` that logged any, in execution order.
    pub fn of(sys: &crate::system::System) -> Vec<FmuWarnings> {
        sys.components
            .iter()
            .filter_map(|c| {
                let (messages, count) = c.instance.warnings();
                (count > 0).then(|| FmuWarnings {
                    component: c.name.clone(),
                    count,
                    messages,
                })
            })
            .collect()
    }
}

impl<S: Serialize> RunSummary<S> {
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| Error::system(format!("run summary: {e}")))?;
        std::fs::write(path, text + "\n").map_err(|e| Error::write(path, e))
    }
}

/// A study's part of the run summary: the signals it reads, which the run records next to the
/// user's (and keeps out of the result file), and what it makes of their recording.
pub trait SummaryExtension {
    /// The fields it adds to the summary.
    type Section: Serialize;
    /// The signals [`Self::section`] reads, in the order of the recording's columns.
    fn signals(&self) -> &[VarRef];
    /// Its section, from the recording of [`Self::signals`].
    fn section(&self, rec: &Recording) -> Self::Section;
}
