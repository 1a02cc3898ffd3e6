//! The master's modelDescription.xml reader on arbitrary text: an error or a description,
//! never a panic; an accepted modelIdentifier cannot name a path outside the FMU.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(xml) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(md) = aab_master::ModelDescription::parse(xml, Path::new("fuzz.fmu")) {
        let id = &md.co_simulation.model_identifier;
        assert!(
            !id.is_empty() && !id.contains('/') && !id.contains(".."),
            "{id:?}"
        );
        for v in &md.variables {
            let _ = md.effective_unit(v);
            let _ = md.effective_nominal(v);
            let _ = md.enumeration_items(v);
        }
    }
});
