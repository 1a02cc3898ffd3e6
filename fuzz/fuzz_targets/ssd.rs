//! The master's SSP reader on arbitrary bytes, as an `.ssd` file or (when they are a zip) an
//! `.ssp` archive: an error or a system, never a panic or a hang; nothing unpacked outside
//! its folder.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    static SANDBOX: OnceLock<aab_fuzz::Sandbox> = OnceLock::new();
    let sb = SANDBOX.get_or_init(|| aab_fuzz::Sandbox::new("ssd"));
    std::fs::write(&sb.archive, data).unwrap();
    if let Ok(sys) = aab_master::load_ssp(&sb.archive) {
        for (name, _) in &sys.spec.components {
            assert!(!name.is_empty() && !name.contains('.'), "{name:?}");
        }
    }
    sb.check_nothing_escaped();
});
