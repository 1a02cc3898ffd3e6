//! The master's FMU archive reader (`Unpacked::open_private`: the unpacking of `Unpacked::open`
//! into the sandbox rather than the kept trees of `src/fmu/unpack_cache.rs`; unzip with its
//! zip-bomb cap, then the model description) on arbitrary bytes as an `.fmu`: an error or an
//! FMU, never a panic; nothing written outside the unpack folder, no symlink unpacked, no more
//! than the cap.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    static SANDBOX: OnceLock<aab_fuzz::Sandbox> = OnceLock::new();
    let sb = SANDBOX.get_or_init(|| aab_fuzz::Sandbox::new("fmu"));
    std::fs::write(&sb.archive, data).unwrap();
    if let Ok(fmu) = aab_master::Unpacked::open_private(&sb.archive) {
        aab_fuzz::Sandbox::check_unpacked(&fmu.root);
        assert!(fmu.root.starts_with(&sb.deep));
    }
    sb.check_nothing_escaped();
    // The same bytes through the low-level unpacker, into a folder kept for the checks.
    let out = sb.deep.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let _ = aab_master::unzip_into(&sb.archive, &out);
    aab_fuzz::Sandbox::check_unpacked(&out);
    std::fs::remove_dir_all(&out).unwrap();
    sb.check_nothing_escaped();
});
