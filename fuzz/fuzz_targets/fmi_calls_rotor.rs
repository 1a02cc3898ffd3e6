//! Random FMI call sequences with random arguments against RotorAMB.fmu's exported C ABI
//! (linked from the FMU crate's rlib, instrumented). Needs `--features rotor`.
#![no_main]

extern crate rotor_amb;

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    static TABLE: OnceLock<aab_fuzz::Table> = OnceLock::new();
    let table = TABLE.get_or_init(aab_fuzz::Table::of::<rotor_amb::Rotor>);
    aab_fuzz::run_calls(table, data);
});
