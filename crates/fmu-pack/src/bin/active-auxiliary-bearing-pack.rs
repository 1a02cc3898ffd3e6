//! Packs ActiveAuxiliaryBearing.fmu and writes its modelDescription.xml (see
//! `aab_fmu_pack::cli`).
fn main() -> std::process::ExitCode {
    aab_fmu_pack::cli::<active_auxiliary_bearing::Bearing>()
}
