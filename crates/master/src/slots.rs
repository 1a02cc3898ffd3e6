//! The master's value slots: one per distinct variable (component, value reference, type) that a
//! connection reads, that is recorded or watched, shared by the Co-Simulation coupler
//! ([`crate::exchange`]) and the Model Exchange plant ([`crate::me`]).

use std::collections::HashMap;

use crate::error::Result;
use crate::fmu::{Value, VarType};
use crate::system::{System, VarRef};

/// A variable that has a slot: (component, value reference, type).
pub(crate) type SlotKey = (usize, u32, VarType);

/// The slots, numbered in the order the variables were first asked for.
#[derive(Default)]
pub(crate) struct Slots {
    index: HashMap<SlotKey, usize>,
    keys: Vec<SlotKey>,
}

impl Slots {
    /// The slots of every connection's source (in connection order) and of every recorded
    /// variable (in record order): the table and the two slot lists.
    pub(crate) fn of(sys: &System, record: &[VarRef]) -> Result<(Slots, Vec<usize>, Vec<usize>)> {
        let mut slots = Slots::default();
        let sources = sys
            .connections
            .iter()
            .map(|c| slots.slot((c.from_comp, c.from_vr, c.ty)))
            .collect();
        let mut recorded = Vec::with_capacity(record.len());
        for r in record {
            recorded.push(slots.slot(sys.resolve(r)?));
        }
        Ok((slots, sources, recorded))
    }

    /// The slot of `key`, made on first use.
    pub(crate) fn slot(&mut self, key: SlotKey) -> usize {
        let keys = &mut self.keys;
        *self.index.entry(key).or_insert_with(|| {
            keys.push(key);
            keys.len() - 1
        })
    }

    /// The variable of each slot, by slot number.
    pub(crate) fn keys(&self) -> &[SlotKey] {
        &self.keys
    }

    /// A zero value of the right type for every slot.
    pub(crate) fn zero_values(&self) -> Vec<Value> {
        self.keys.iter().map(|k| Value::zero(k.2)).collect()
    }
}
