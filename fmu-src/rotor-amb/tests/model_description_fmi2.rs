//! The checked-in `modelDescription/fmi2/RotorAMB.xml` is what the variable table generates for
//! FMI 2.0, as `modelDescription/RotorAMB.xml` is for FMI 3.0. Regenerate with
//! `cargo run --release -p aab-fmu-pack --bin rotor-amb-pack -- --model-description-fmi2 modelDescription/fmi2/RotorAMB.xml`.

#[test]
fn checked_in_fmi2_model_description_matches_the_table() {
    let on_disk = include_str!("../../../modelDescription/fmi2/RotorAMB.xml");
    assert!(
        on_disk == aab_fmi_export::xml::model_description_fmi2::<rotor_amb::Rotor>(),
        "modelDescription/fmi2/RotorAMB.xml differs from the variable table; regenerate it with \
         `cargo run --release -p aab-fmu-pack --bin rotor-amb-pack -- --model-description-fmi2 modelDescription/fmi2/RotorAMB.xml`"
    );
}
