//! GetDirectionalDerivative (FMI 3.0 §2.2.11, FMI 2.0.5 §2.1.9), both interfaces: the
//! sensitivity Σ_j ∂unknown_i/∂known_j · seed_j of state derivatives and outputs to continuous
//! states (Model Exchange) and continuous inputs, at the instance's state and inputs, its
//! modes frozen. The core sorts the references into the model's seeds and results and checks
//! them; the model differentiates (`Model::directional_derivatives`).

use crate::instance::{FmiError, Instance};
use crate::me::MeVariable;
use crate::mode::Mode;
use crate::variables::{find, Causality, Kind, Variability, Variable};
use crate::{Model, ModelError};
use std::borrow::Cow;

/// Where the standard allows the call: Initialization Mode on (the model evaluated as in
/// GetDerivatives there), Failed excluded.
const MODES: [Mode; 5] = [
    Mode::InitializationMode,
    Mode::EventMode,
    Mode::ContinuousTimeMode,
    Mode::StepMode,
    Mode::Terminated,
];

/// A directional-derivative request of the model: what to seed and what to report.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Seeds {
    /// Seed of each continuous state (all zero under Co-Simulation, where the states are no
    /// knowns).
    pub states: Vec<f64>,
    /// (value reference, seed) of each seeded input.
    pub inputs: Vec<(u32, f64)>,
    /// The outputs whose sensitivity is asked for.
    pub outputs: Vec<u32>,
}

impl Seeds {
    /// The direction in the `len` states: the state seeds, or zeros where there are none
    /// (Co-Simulation, where the states are no knowns); seeds of another length are refused.
    pub fn state_direction(&self, len: usize) -> Result<Cow<'_, [f64]>, ModelError> {
        if self.states.is_empty() {
            Ok(Cow::Owned(vec![0.0; len]))
        } else {
            check_len("state seeds", self.states.len(), len)?;
            Ok(Cow::Borrowed(&self.states))
        }
    }

    /// Write each seeded input into `model` through its setter in `table` (the core admits
    /// only continuous Float64 inputs as knowns).
    pub fn set_inputs<M>(&self, table: &[Variable<M>], model: &mut M) {
        for &(vr, s) in &self.inputs {
            if let Some(Kind::Float64 { set: Some(set), .. }) = find(table, vr).map(|v| &v.kind) {
                set(model, s);
            }
        }
    }

    /// Read each asked output of `model` into `d_out` through its getter in `table`: the
    /// sensitivities, where `model` is a copy whose outputs hold them.
    pub fn get_outputs<M>(&self, table: &[Variable<M>], model: &M, d_out: &mut [f64]) {
        for (o, &vr) in d_out.iter_mut().zip(&self.outputs) {
            *o = match find(table, vr).map(|v| &v.kind) {
                Some(Kind::Float64 { get, .. }) => get(model),
                _ => 0.0,
            };
        }
    }
}

/// Refuses `len` values of `what` where the model has `expected`: the one wording of both
/// models' refusals of a slice of the wrong length.
pub fn check_len(what: &str, len: usize, expected: usize) -> Result<(), ModelError> {
    if len == expected {
        Ok(())
    } else {
        Err(ModelError::Fatal(format!(
            "{what}: {len} values, the model has {expected}"
        )))
    }
}

/// Where each unknown's sensitivity is found.
enum Unknown {
    Derivative(usize),
    /// Index into `Seeds::outputs`.
    Output(usize),
}

impl<M: Model> Instance<M> {
    /// GetDirectionalDerivative: `sensitivity[i]` = Σ_j ∂unknowns[i]/∂knowns[j] · seed[j].
    /// Unknowns are state derivatives (Model Exchange) and outputs, knowns continuous states
    /// (Model Exchange) and continuous Float64 inputs; each known at most once.
    pub fn get_directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        sensitivity: &mut [f64],
    ) -> Result<(), FmiError> {
        const F: &str = "GetDirectionalDerivative";
        if !M::PROVIDES_DIRECTIONAL_DERIVATIVES {
            return Err(FmiError::Unsupported {
                function: F,
                reason: "providesDirectionalDerivatives is false",
            });
        }
        self.require(F, &MODES)?;
        if seed.len() != knowns.len() || sensitivity.len() != unknowns.len() {
            return Err(FmiError::BadArgument(format!(
                "{} knowns with {} seeds, {} unknowns with {} sensitivities",
                knowns.len(),
                seed.len(),
                unknowns.len(),
                sensitivity.len()
            )));
        }
        if let Some(s) = seed.iter().find(|s| !s.is_finite()) {
            return Err(FmiError::BadArgument(format!("seed {s} is not finite")));
        }
        let me = self.me_calls().map(|calls| calls.declaration());
        let table = M::variables();
        let mut seeds = Seeds {
            states: vec![0.0; me.map_or(0, |m| m.n_states())],
            ..Seeds::default()
        };
        for (k, (&vr, &s)) in knowns.iter().zip(seed).enumerate() {
            if knowns[..k].contains(&vr) {
                return Err(FmiError::BadArgument(format!("known {vr} appears twice")));
            }
            match (me.and_then(|m| m.lookup(vr)), find(table, vr)) {
                (Some(MeVariable::State(i)), _) => seeds.states[i] = s,
                (_, Some(v))
                    if v.causality == Causality::Input
                        && v.variability == Variability::Continuous
                        && matches!(v.kind, Kind::Float64 { .. }) =>
                {
                    seeds.inputs.push((vr, s))
                }
                _ => {
                    return Err(FmiError::BadArgument(format!(
                        "{vr} is not a known of this interface (a continuous input{})",
                        if me.is_some() {
                            " or a continuous state"
                        } else {
                            ""
                        }
                    )))
                }
            }
        }
        let mut targets = Vec::with_capacity(unknowns.len());
        for &vr in unknowns {
            let t = match (me.and_then(|m| m.lookup(vr)), find(table, vr)) {
                (Some(MeVariable::Derivative(i)), _) => Unknown::Derivative(i),
                (_, Some(v))
                    if v.causality == Causality::Output
                        && matches!(v.kind, Kind::Float64 { .. }) =>
                {
                    seeds.outputs.push(vr);
                    Unknown::Output(seeds.outputs.len() - 1)
                }
                _ => {
                    return Err(FmiError::BadArgument(format!(
                        "{vr} is not an unknown of this interface (a Float64 output{})",
                        if me.is_some() {
                            " or a state derivative"
                        } else {
                            ""
                        }
                    )))
                }
            };
            targets.push(t);
        }
        let model = self.evaluated_model(F)?;
        let mut d_dx = vec![0.0; seeds.states.len()];
        let mut d_out = vec![0.0; seeds.outputs.len()];
        model.directional_derivatives(self.time, &seeds, &mut d_dx, &mut d_out)?;
        for (o, t) in sensitivity.iter_mut().zip(&targets) {
            *o = match *t {
                Unknown::Derivative(i) => d_dx[i],
                Unknown::Output(j) => d_out[j],
            };
        }
        if let Some(v) = sensitivity.iter().find(|v| !v.is_finite()) {
            return Err(FmiError::Model(crate::ModelError::Discard(format!(
                "a sensitivity is {v}"
            ))));
        }
        Ok(())
    }
}
