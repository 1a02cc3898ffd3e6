//! The machine-readable summary of a run (`aab simulate --summary-json FILE`): what the master
//! did (steps, rejections, discards, events, wall time) and, for a rotor drop, what the drop did
//! ([`crate::metrics`]). Sweeps and tests read it instead of the human-readable lines.

use std::path::Path;

use serde::Serialize;

use crate::error::{Error, Result};
use crate::master::Stats;
use crate::metrics::{self, DropMetrics};
use crate::system::{System, VarRef};

/// Version of the summary's layout; a reader checks it.
pub const FORMAT: u32 = 1;

/// One run.
#[derive(Debug, Clone, Serialize)]
pub struct RunSummary {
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
    /// The drop metrics, when the system is a rotor drop ([`DropSetup::of`]).
    pub drop: Option<DropMetrics>,
}

impl RunSummary {
    pub fn write(&self, path: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self)
            .map_err(|e| Error::system(format!("run summary: {e}")))?;
        std::fs::write(path, text + "\n").map_err(|e| Error::write(path, e))
    }
}

/// What the drop metrics of a system need: the signals to record and the two numbers of the
/// rotor that shape them.
#[derive(Debug, Clone)]
pub struct DropSetup {
    pub signals: Vec<VarRef>,
    /// When the event starts [s]: `rotor.amb.failureTime`, or `rotor.shock.start` when a shock
    /// acts (non-zero `shock.acceleration` and `shock.duration`) and starts earlier; a shock
    /// with the AMBs on is the event of its own run.
    pub event_time: f64,
    /// `rotor.speed` [rad/s]; only its sign matters (the sense of the spin).
    pub spin: f64,
}

impl DropSetup {
    /// The drop setup of `sys`, or `None` when it is not a rotor drop: no component `rotor`
    /// with the RotorAMB ports and parameters [`metrics::drop_signals`] reads.
    pub fn of(sys: &System) -> Option<DropSetup> {
        let var = |v: &str| VarRef {
            component: metrics::ROTOR.into(),
            variable: v.into(),
        };
        let failure_time = sys.initial_f64(&var("amb.failureTime"))?;
        let spin = sys.initial_f64(&var("speed"))?;
        let value = |v: &str| sys.initial_f64(&var(v)).unwrap_or(0.0);
        let shock = value("shock.acceleration") != 0.0 && value("shock.duration") > 0.0;
        let event_time = if shock {
            failure_time.min(value("shock.start"))
        } else {
            failure_time
        };
        let bearings: Vec<&str> = metrics::BEARINGS
            .into_iter()
            .filter(|b| sys.component_index(b).is_some())
            .collect();
        let signals = metrics::drop_signals(&bearings);
        signals
            .iter()
            .all(|s| sys.resolve(s).is_ok())
            .then_some(DropSetup {
                signals,
                event_time,
                spin,
            })
    }
}
