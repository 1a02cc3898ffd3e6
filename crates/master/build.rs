//! Compiles the FMI 2.0 logger shim (`src/fmu/fmi2_logger.c`): FMI 2.0's logger callback is
//! C-variadic, which stable Rust cannot define.

fn main() {
    cc::Build::new()
        .file("src/fmu/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("aab_fmi2_logger");
    println!("cargo:rerun-if-changed=src/fmu/fmi2_logger.c");
    println!("cargo:rerun-if-changed=build.rs");
}
