//! The master's build-time jobs: record which commit it was built from, so that
//! `aab --version` (and every result a user reports) names the exact sources (outside a git
//! checkout, a source tarball, the version says so); and compile the FMI 2.0 logger shim
//! (`src/fmu/fmi2_logger.c`), since FMI 2.0's logger callback is C-variadic.

use std::process::Command;

fn main() {
    cc::Build::new()
        .file("src/fmu/fmi2_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("aab_fmi2_logger");
    println!("cargo:rerun-if-changed=src/fmu/fmi2_logger.c");
    let commit = Command::new("git")
        .args(["describe", "--always", "--abbrev=12"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_owned())
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| "unknown commit".to_owned());
    println!(
        "cargo:rustc-env=AAB_VERSION={} ({commit})",
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default()
    );
    // Rebuild when HEAD moves (a commit or a checkout), not on every file change.
    println!("cargo:rerun-if-changed=.git/HEAD");
    if let Ok(head) = std::fs::read_to_string(".git/HEAD") {
        if let Some(r) = head.strip_prefix("ref: ") {
            println!("cargo:rerun-if-changed=.git/{}", r.trim());
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
}
