//! The Model Exchange life cycle of an [`Instance`]: Event Mode, Continuous-Time Mode, and the
//! calls of each (FMI 3.0 3.2, FMI 2.0 3.2.3), for both versions.
//!
//! Every call checks that the instance is a Model Exchange one, that it is in a mode where the
//! standard allows the call, and that a buffer has the size the model description declares (the
//! FMU reads or writes that many values): a misuse is an error of the master, never a call.

use super::abi_me::EventInfo;
use super::instance::{Abi, Instance, Interface, Phase};
use crate::error::{Error, Result};

/// Run `$e` with `$a` bound to the version's ABI (the Model Exchange methods have the same
/// names and signatures on both).
macro_rules! abi {
    ($inst:expr, $a:ident => $e:expr) => {
        match &$inst.fmu.abi {
            Abi::V2($a) => $e,
            Abi::V3($a) => $e,
        }
    };
}

/// A mode of the life cycle, by the standard's name, for messages.
fn mode_name(p: Phase) -> &'static str {
    match p {
        Phase::Instantiated => "Instantiated",
        Phase::Initialization => "Initialization Mode",
        Phase::Step => "Step Mode",
        Phase::Event => "Event Mode",
        Phase::ContinuousTime => "Continuous-Time Mode",
        Phase::Terminated => "Terminated",
        Phase::Failed => "a failed state",
        Phase::Broken => "a fatal state",
    }
}

impl Instance {
    /// Number of continuous states, from the model description.
    pub fn n_continuous_states(&self) -> usize {
        self.md().n_continuous_states()
    }

    /// Number of event indicators, from the model description.
    pub fn n_event_indicators(&self) -> usize {
        self.md().event_indicator_count
    }

    fn require(&self, function: &str, allowed: &[Phase]) -> Result<()> {
        if self.interface != Interface::ModelExchange {
            return Err(Error::system(format!(
                "{}: {function} needs a Model Exchange instance",
                self.name
            )));
        }
        if !allowed.contains(&self.phase) {
            let modes: Vec<&str> = allowed.iter().map(|&p| mode_name(p)).collect();
            return Err(Error::system(format!(
                "{}: {function} is not allowed in {} (only in {})",
                self.name,
                mode_name(self.phase),
                modes.join(", ")
            )));
        }
        Ok(())
    }

    fn require_len(&self, function: &str, what: &str, have: usize, want: usize) -> Result<()> {
        if have != want {
            return Err(Error::system(format!(
                "{}: {function} with {have} {what} where the model description declares {want}",
                self.name
            )));
        }
        Ok(())
    }

    /// Continuous-Time Mode -> Event Mode.
    pub fn enter_event_mode(&mut self) -> Result<()> {
        self.require("EnterEventMode", &[Phase::ContinuousTime])?;
        // SAFETY: a live ME instance (checked above).
        let call = abi!(self, a => unsafe { a.enter_event_mode(self.ptr) });
        self.check(call)?;
        self.phase = Phase::Event;
        Ok(())
    }

    /// One event update (`fmi3UpdateDiscreteStates`, `fmi2NewDiscreteStates`) in Event Mode.
    pub fn update_discrete_states(&mut self) -> Result<EventInfo> {
        self.require("UpdateDiscreteStates", &[Phase::Event])?;
        // SAFETY: a live ME instance in Event Mode.
        let (call, info) = abi!(self, a => unsafe { a.update_discrete_states(self.ptr) });
        self.check(call)?;
        Ok(info)
    }

    /// Event Mode -> Continuous-Time Mode.
    pub fn enter_continuous_time_mode(&mut self) -> Result<()> {
        self.require("EnterContinuousTimeMode", &[Phase::Event])?;
        // SAFETY: a live ME instance in Event Mode.
        let call = abi!(self, a => unsafe { a.enter_continuous_time_mode(self.ptr) });
        self.check(call)?;
        self.phase = Phase::ContinuousTime;
        Ok(())
    }

    /// `CompletedIntegratorStep`: (enter Event Mode now, terminate the simulation).
    pub fn completed_integrator_step(&mut self, no_set_prior: bool) -> Result<(bool, bool)> {
        self.require("CompletedIntegratorStep", &[Phase::ContinuousTime])?;
        // SAFETY: a live ME instance in Continuous-Time Mode.
        let (call, enter, term) =
            abi!(self, a => unsafe { a.completed_integrator_step(self.ptr, no_set_prior) });
        self.check(call)?;
        Ok((enter, term))
    }

    pub fn set_time(&mut self, t: f64) -> Result<()> {
        self.require("SetTime", &[Phase::Event, Phase::ContinuousTime])?;
        // SAFETY: a live ME instance.
        let call = abi!(self, a => unsafe { a.set_time(self.ptr, t) });
        self.check(call)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<()> {
        let f = "SetContinuousStates";
        self.require(f, &[Phase::ContinuousTime])?;
        self.require_len(f, "states", x.len(), self.n_continuous_states())?;
        if x.is_empty() {
            return Ok(());
        }
        // SAFETY: a live ME instance; x has the declared number of states.
        let call = abi!(self, a => unsafe { a.set_continuous_states(self.ptr, x) });
        self.check(call)
    }

    pub fn get_continuous_states(&mut self, x: &mut [f64]) -> Result<()> {
        let f = "GetContinuousStates";
        self.require(f, &[Phase::Event, Phase::ContinuousTime])?;
        self.require_len(f, "states", x.len(), self.n_continuous_states())?;
        if x.is_empty() {
            return Ok(());
        }
        // SAFETY: a live ME instance; x has the declared number of states.
        let call = abi!(self, a => unsafe { a.get_continuous_states(self.ptr, x) });
        self.check(call)
    }

    pub fn get_derivatives(&mut self, dx: &mut [f64]) -> Result<()> {
        let f = "GetContinuousStateDerivatives";
        self.require(f, &[Phase::Event, Phase::ContinuousTime])?;
        self.require_len(f, "derivatives", dx.len(), self.n_continuous_states())?;
        if dx.is_empty() {
            return Ok(());
        }
        // SAFETY: a live ME instance; dx has the declared number of states.
        let call = abi!(self, a => unsafe { a.get_derivatives(self.ptr, dx) });
        self.check(call)
    }

    pub fn get_event_indicators(&mut self, z: &mut [f64]) -> Result<()> {
        let f = "GetEventIndicators";
        self.require(f, &[Phase::Event, Phase::ContinuousTime])?;
        self.require_len(f, "event indicators", z.len(), self.n_event_indicators())?;
        if z.is_empty() {
            return Ok(());
        }
        // SAFETY: a live ME instance; z has the declared number of indicators.
        let call = abi!(self, a => unsafe { a.get_event_indicators(self.ptr, z) });
        self.check(call)
    }

    pub fn get_nominals(&mut self, n: &mut [f64]) -> Result<()> {
        let f = "GetNominalsOfContinuousStates";
        self.require(f, &[Phase::Event, Phase::ContinuousTime])?;
        self.require_len(f, "nominals", n.len(), self.n_continuous_states())?;
        if n.is_empty() {
            return Ok(());
        }
        // SAFETY: a live ME instance; n has the declared number of states.
        let call = abi!(self, a => unsafe { a.get_nominals(self.ptr, n) });
        self.check(call)
    }

    /// Whether this instance can give exact directional derivatives: the model description
    /// says `providesDirectionalDerivatives` for the instance's interface and the binary
    /// exports the function.
    pub(crate) fn provides_directional_derivatives(&self) -> bool {
        let md = self.md();
        let declared = match self.interface {
            Interface::ModelExchange => md
                .model_exchange
                .as_ref()
                .is_some_and(|m| m.provides_directional_derivatives),
            Interface::CoSimulation => md.co_simulation.provides_directional_derivatives,
        };
        declared && abi!(self, a => a.has_directional_derivative())
    }

    /// `GetDirectionalDerivative` (FMI 3.0 2.2.11, FMI 2.0 2.1.9) at the instance's current
    /// values: `sensitivity[i]` = Σ_j ∂unknowns[i]/∂knowns[j] seed[j], the unknowns and knowns
    /// by value reference (knowns: continuous states and inputs under Model Exchange).
    pub(crate) fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<()> {
        let f = "GetDirectionalDerivative";
        self.require(f, &[Phase::Event, Phase::ContinuousTime])?;
        if !self.provides_directional_derivatives() {
            return Err(Error::system(format!(
                "{}: {f} called on an FMU that does not provide directional derivatives",
                self.name
            )));
        }
        if seed.len() != knowns.len() || sensitivity.len() != unknowns.len() {
            return Err(Error::system(format!(
                "{}: {f} with {} knowns and {} seeds, {} unknowns and {} sensitivities",
                self.name,
                knowns.len(),
                seed.len(),
                unknowns.len(),
                sensitivity.len()
            )));
        }
        if unknowns.is_empty() || knowns.is_empty() {
            sensitivity.fill(0.0);
            return Ok(());
        }
        // SAFETY: a live instance whose binary exports the function (checked above); the
        // seed and sensitivity lengths match the knowns and unknowns.
        let call = abi!(self, a => unsafe {
            a.get_directional_derivative(self.ptr, unknowns, knowns, seed, sensitivity)
        });
        self.check(call)
    }
}
