//! The sweeps (python/aab_sweep) read the names the Rust side defines from
//! `python/aab_sweep/rust_names.json` instead of repeating them: this keeps that file equal to
//! the Rust lists, so that a new algorithm, coupling or step prediction reaches the study files'
//! validation by itself.

use std::path::Path;

use aab_drop::Coupling;
use aab_drop::STEP_PREDICTIONS;
use aab_master::Algorithm;

#[test]
fn the_sweeps_names_file_lists_what_the_rust_side_defines() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("python/aab_sweep/rust_names.json");
    let text = std::fs::read_to_string(&path).expect("python/aab_sweep/rust_names.json");
    let file: serde_json::Value = serde_json::from_str(&text).expect("valid JSON");
    let expected = serde_json::json!({
        "algorithms": Algorithm::ALL.iter().map(|a| a.name()).collect::<Vec<_>>(),
        "couplings": Coupling::ALL.iter().map(|c| c.name()).collect::<Vec<_>>(),
        "step_predictions": STEP_PREDICTIONS,
    });
    for (key, want) in expected.as_object().expect("an object") {
        assert_eq!(
            file.get(key),
            Some(want),
            "python/aab_sweep/rust_names.json is stale: its \"{key}\" should be {want}"
        );
    }
}
