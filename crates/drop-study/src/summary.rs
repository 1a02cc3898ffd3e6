//! The drop's section of the run summary (`aab simulate --summary-json FILE`): for a rotor
//! drop, what the drop did ([`crate::metrics`]), next to what the master did
//! ([`aab_master::RunSummary`]).

use serde::Serialize;

use aab_master::{Recording, SummaryExtension, System, VarRef};

use crate::metrics::{self, DropMetrics};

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
        let mut signals = metrics::drop_signals(&bearings);
        if !signals.iter().all(|s| sys.resolve(s).is_ok()) {
            return None;
        }
        // A rotor of another make may lack the in-step peaks and the validity flags; its peak
        // is then the recorded one, unmarked.
        signals.extend(
            metrics::peak_signals()
                .into_iter()
                .chain(metrics::validity_signals())
                .filter(|s| sys.resolve(s).is_ok()),
        );
        Some(DropSetup {
            signals,
            event_time,
            spin,
        })
    }
}

/// The drop's summary extension: the drop metrics when the system is a rotor drop
/// ([`DropSetup::of`]), else `null`.
#[derive(Debug, Clone)]
pub struct DropSummary(pub Option<DropSetup>);

/// The drop's section of the summary.
#[derive(Debug, Clone, Serialize)]
pub struct DropSection {
    /// The drop metrics, when the system is a rotor drop.
    pub drop: Option<DropMetrics>,
    /// The largest contact force over the contact law's transition force f_t, eq. (3), when
    /// the rotor reports it: above 1 the peak is beyond the law's range.
    pub contact_law_range: Option<f64>,
    /// The largest angle of the contact arc of eq. (4) at the collar's axis [rad], when the
    /// rotor reports it: from 1 rad on the arc is comparable to the collar's circumference.
    pub contact_arc: Option<f64>,
    /// The largest Hertz peak pressure over the onset of yield, when the rotor reports it: at
    /// 1 and above the contact is past its elastic limit.
    pub elastic_limit: Option<f64>,
}

impl DropSummary {
    pub fn of(sys: &System) -> DropSummary {
        DropSummary(DropSetup::of(sys))
    }
}

impl SummaryExtension for DropSummary {
    type Section = DropSection;
    fn signals(&self) -> &[VarRef] {
        self.0.as_ref().map_or(&[], |d| &d.signals)
    }
    fn section(&self, rec: &Recording) -> DropSection {
        DropSection {
            drop: self
                .0
                .as_ref()
                .map(|d| metrics::drop_metrics(rec, d.event_time, d.spin)),
            contact_law_range: self
                .0
                .as_ref()
                .and_then(|_| metrics::contact_law_range(rec)),
            contact_arc: self
                .0
                .as_ref()
                .and_then(|_| metrics::validity_flag(rec, "contactArc")),
            elastic_limit: self
                .0
                .as_ref()
                .and_then(|_| metrics::validity_flag(rec, "elasticLimit")),
        }
    }
}
