//! Packs RotorAMB.fmu and writes its modelDescription.xml (see `aab_fmi_export::package::cli`).
fn main() -> std::process::ExitCode {
    aab_fmi_export::package::cli::<rotor_amb::Rotor>()
}
