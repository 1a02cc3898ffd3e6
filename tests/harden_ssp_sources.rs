//! Regression (found by fuzzing the SSP reader, docs/hardening.md): an `.ssd` whose
//! ParameterBinding `source` named `/dev/zero` made `aab_master::load_ssp` read until memory ran
//! out. Sources and the SSD itself must be regular files of bounded size; anything else is
//! refused at once with a message naming the file.

use std::path::Path;

fn ssd_with_source(dir: &Path, source: &str) -> std::path::PathBuf {
    let p = dir.join("s.ssd");
    std::fs::write(
        &p,
        format!(
            r#"<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="s">
  <ssd:System name="s">
    <ssd:ParameterBindings><ssd:ParameterBinding source="{source}"/></ssd:ParameterBindings>
  </ssd:System>
</ssd:SystemStructureDescription>"#
        ),
    )
    .unwrap();
    p
}

#[test]
fn ssv_source_dev_zero_is_refused() {
    let dir = std::env::temp_dir().join(format!("aab-harden-ssv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for source in ["/dev/zero", "file:/dev/zero", "."] {
        let ssd = ssd_with_source(&dir, source);
        // Refused before any read: the message says why (a read of /dev/zero would not end
        // before memory did, so no clock is needed to tell).
        let err = match aab_master::load_ssp(&ssd) {
            Ok(_) => panic!("{source}: accepted"),
            Err(e) => e.to_string(),
        };
        assert!(err.contains("not a regular file"), "{source}: {err}");
    }
    // The SSD path itself.
    let err = aab_master::load_ssp(Path::new("/dev/zero"))
        .err()
        .expect("accepted /dev/zero");
    assert!(err.to_string().contains("not a regular file"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}
