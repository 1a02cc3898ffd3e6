//! The FMUs this workspace builds, by model identifier, with their generated files.

use std::path::Path;

use aab_fmi_export::{package, xml, Model};

/// One FMU: its identifier, the cdylib cargo builds for it, and its generators.
pub struct FmuSpec {
    pub model_identifier: &'static str,
    /// File name of the cdylib in `target/<profile>/`.
    pub library: &'static str,
    pub model_description: fn() -> String,
    pub documentation: fn() -> String,
    pub write_fmu: fn(&Path, &Path) -> std::io::Result<()>,
}

fn spec<M: Model>(library: &'static str) -> FmuSpec {
    FmuSpec {
        model_identifier: M::info().model_identifier,
        library,
        model_description: xml::model_description::<M>,
        documentation: package::documentation_html::<M>,
        write_fmu: package::write_fmu::<M>,
    }
}

pub fn all() -> Vec<FmuSpec> {
    vec![
        spec::<active_auxiliary_bearing::Bearing>("libactive_auxiliary_bearing.so"),
        spec::<rotor_amb::Rotor>("librotor_amb.so"),
    ]
}
