//! What the Co-Simulation coupler ([`crate::exchange`]) and the Model Exchange plant
//! ([`crate::me`]) do alike with the components' variables: group the Get and Set calls by
//! type, move a group's values between the master's slots and a component, and initialize the
//! system (parameters, Initialization Mode with the connections propagated until they settle).
//! Each keeps its own plan of which calls to make when; the calls are made here.

use crate::error::Result;
use crate::fmu::{Instance, Value, VarType};
use crate::system::System;

/// `(key, value reference, payload)` items grouped by key, one group per key in order of first
/// appearance, each with its value references and payloads in item order: one Get or Set call
/// per group. The key is the type (a component's calls) or the component and type (calls
/// across components). An item whose value reference its group already has is dropped when
/// `distinct` (a Get reads a variable once however many connections read it).
fn group_by<K: PartialEq, T>(
    items: impl IntoIterator<Item = (K, u32, T)>,
    distinct: bool,
) -> Vec<(K, Vec<u32>, Vec<T>)> {
    let mut out: Vec<(K, Vec<u32>, Vec<T>)> = Vec::new();
    for (key, vr, t) in items {
        match out.iter_mut().find(|g| g.0 == key) {
            Some(g) => {
                if !(distinct && g.1.contains(&vr)) {
                    g.1.push(vr);
                    g.2.push(t);
                }
            }
            None => out.push((key, vec![vr], vec![t])),
        }
    }
    out
}

/// The Get calls of `(key, value reference, slot)` items: one per key, each variable once.
pub(crate) fn group_gets<K: PartialEq>(
    items: impl IntoIterator<Item = (K, u32, usize)>,
) -> Vec<(K, Vec<u32>, Vec<usize>)> {
    group_by(items, true)
}

/// The Set calls of `(key, value reference, source slot)` items: one per key.
pub(crate) fn group_sets<K: PartialEq>(
    items: impl IntoIterator<Item = (K, u32, usize)>,
) -> Vec<(K, Vec<u32>, Vec<usize>)> {
    group_by(items, false)
}

/// One Get call: the values of `vrs` (of type `ty`) into `values[slots[k]]`, through `buf`.
pub(crate) fn get_into(
    instance: &mut Instance,
    ty: VarType,
    vrs: &[u32],
    slots: &[usize],
    values: &mut [Value],
    buf: &mut Vec<Value>,
) -> Result<()> {
    instance.get(ty, vrs, buf)?;
    for (k, &s) in slots.iter().enumerate() {
        values[s] = std::mem::replace(&mut buf[k], Value::Bool(false));
    }
    Ok(())
}

/// One Set call: `values[sources[k]]` into `vrs` (of type `ty`), through `buf`.
pub(crate) fn set_from(
    instance: &mut Instance,
    ty: VarType,
    vrs: &[u32],
    sources: &[usize],
    values: &[Value],
    buf: &mut Vec<Value>,
) -> Result<()> {
    buf.clear();
    buf.extend(sources.iter().map(|&s| values[s].clone()));
    instance.set(ty, vrs, buf)
}

/// What [`initialize`] needs of a run's exchange: its system, its slot values, and one pass
/// over the connections that initialization propagates.
pub(crate) trait Exchange {
    /// The master's value of every slot, compared before and after a pass.
    type Values: Clone + PartialEq;
    fn system(&mut self) -> &mut System;
    fn values(&self) -> &Self::Values;
    /// Read the outputs the connections read, then set the inputs they feed.
    fn pass(&mut self) -> Result<()>;
}

/// Initialize every component of `x`'s system: set the parameters (in Instantiated), enter
/// Initialization Mode, propagate outputs to inputs until they settle (algebraic loops
/// through initialization: a chain of n components settles in n passes, one more confirms),
/// exit Initialization Mode.
pub(crate) fn initialize(x: &mut impl Exchange, start: f64, stop: f64) -> Result<()> {
    let sys = x.system();
    let params = std::mem::take(&mut sys.parameters);
    for (ci, vr, ty, v) in &params {
        let set = sys.components[*ci]
            .instance
            .set(*ty, &[*vr], std::slice::from_ref(v));
        if let Err(e) = set {
            sys.parameters = params;
            return Err(e);
        }
    }
    sys.parameters = params;
    for c in &mut sys.components {
        c.instance.enter_initialization_mode(start, Some(stop))?;
    }
    let n = sys.components.len();
    for _ in 0..=n {
        let before = x.values().clone();
        x.pass()?;
        if before == *x.values() {
            break;
        }
    }
    for c in &mut x.system().components {
        c.instance.exit_initialization_mode()?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_keep_the_order_of_first_appearance() {
        let items = [(2, 10, 0), (1, 11, 1), (2, 12, 2), (2, 10, 3), (1, 13, 4)];
        assert_eq!(
            group_sets(items),
            vec![
                (2, vec![10, 12, 10], vec![0, 2, 3]),
                (1, vec![11, 13], vec![1, 4])
            ]
        );
        // A Get reads the variable of value reference 10 once.
        assert_eq!(
            group_gets(items),
            vec![(2, vec![10, 12], vec![0, 2]), (1, vec![11, 13], vec![1, 4])]
        );
    }
}
