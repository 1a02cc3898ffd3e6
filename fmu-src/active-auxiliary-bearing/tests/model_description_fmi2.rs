//! The checked-in `modelDescription/fmi2/ActiveAuxiliaryBearing.xml` is what the variable table generates for
//! FMI 2.0, as `modelDescription/ActiveAuxiliaryBearing.xml` is for FMI 3.0. Regenerate with
//! `cargo run --release -p aab-fmu-pack --bin active-auxiliary-bearing-pack -- --model-description-fmi2 modelDescription/fmi2/ActiveAuxiliaryBearing.xml`.

#[test]
fn checked_in_fmi2_model_description_matches_the_table() {
    let on_disk = include_str!("../../../modelDescription/fmi2/ActiveAuxiliaryBearing.xml");
    assert!(
        on_disk == aab_fmi_export::xml::model_description_fmi2::<active_auxiliary_bearing::Bearing>(),
        "modelDescription/fmi2/ActiveAuxiliaryBearing.xml differs from the variable table; regenerate it with \
         `cargo run --release -p aab-fmu-pack --bin active-auxiliary-bearing-pack -- --model-description-fmi2 modelDescription/fmi2/ActiveAuxiliaryBearing.xml`"
    );
}
