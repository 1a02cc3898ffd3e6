//! The command line's build-time job: record which commit it was built from, so that
//! `aab --version` (and every result a user reports) names the exact sources (outside a git
//! checkout, a source tarball, the version says so). The FMI 2.0 logger shim is the master
//! crate's (crates/master/build.rs).

use std::path::PathBuf;
use std::process::Command;

/// `git <args>` in the package directory, its trimmed output if it succeeded.
fn git(args: &[&str]) -> Option<String> {
    Command::new("git")
        .args(args)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8(o.stdout).ok())
        .map(|s| s.trim().to_owned())
        .filter(|s| !s.is_empty())
}

fn main() {
    let commit = git(&["describe", "--always", "--abbrev=12"]);
    println!(
        "cargo:rustc-env=AAB_VERSION={} ({})",
        std::env::var("CARGO_PKG_VERSION").unwrap_or_default(),
        commit.as_deref().unwrap_or("unknown commit")
    );
    println!("cargo:rerun-if-changed=build.rs");
    // Rebuild when HEAD moves (a commit or a checkout), not on every file change. Only paths
    // that exist are watched: cargo takes a missing one for changed and would rerun this on
    // every build (outside a checkout; in a worktree, where `.git` is a file; for a packed
    // ref). git names the paths, so worktrees and packed refs are found where they are. A
    // tree that becomes a checkout after its first build keeps "unknown commit" until
    // build.rs changes.
    if commit.is_none() {
        return;
    }
    let path = |p: &str| git(&["rev-parse", "--git-path", p]).map(PathBuf::from);
    let mut watch = vec![path("HEAD")];
    if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"]) {
        match path(&r) {
            Some(loose) if loose.exists() => watch.push(Some(loose)),
            // A packed branch: the next commit writes its loose file into the directory.
            loose => {
                watch.push(path("packed-refs"));
                watch.push(loose.and_then(|l| l.parent().map(PathBuf::from)));
            }
        }
    }
    for p in watch.into_iter().flatten() {
        if p.exists() {
            println!("cargo:rerun-if-changed={}", p.display());
        }
    }
}
