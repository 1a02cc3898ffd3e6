//! Random FMI call sequences with random arguments against ActiveAuxiliaryBearing.fmu's
//! exported C ABI (linked from the FMU crate's rlib, instrumented).
#![no_main]

extern crate active_auxiliary_bearing;

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    static TABLE: OnceLock<aab_fuzz::Table> = OnceLock::new();
    let table = TABLE.get_or_init(aab_fuzz::Table::of::<active_auxiliary_bearing::Bearing>);
    aab_fuzz::run_calls(table, data);
});
