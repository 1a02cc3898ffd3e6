//! The checked-in `modelDescription/*.xml` are what the code generates: the variable table
//! and the published description cannot drift apart. Regenerate with
//! `cargo run -p fmu-package -- --write-model-descriptions modelDescription`.

use std::path::Path;

#[test]
fn checked_in_model_descriptions_match_the_code() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../modelDescription");
    for f in fmu_package::all() {
        let path = dir.join(format!("{}.xml", f.model_identifier));
        let on_disk =
            std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(
            on_disk == (f.model_description)(),
            "{} differs from the code; regenerate with \
             `cargo run -p fmu-package -- --write-model-descriptions modelDescription`",
            path.display()
        );
    }
}

#[test]
fn variable_tables_are_consistent() {
    aab_fmi_export::check_table(
        <active_auxiliary_bearing::Bearing as aab_fmi_export::Model>::variables(),
    )
    .unwrap();
}
