//! The Python interpreter the master takes libpython from, for FMUs whose binary embeds Python
//! (pythonfmu3), and the site-packages of its virtual environment.
//!
//! The embedded interpreter starts inside the FMU and finds its packages (pythonfmu3 itself)
//! through `PYTHONPATH` only: it does not know the virtual environment it came from. The
//! environment of a process may only be changed while no other thread runs (another thread's
//! `getenv` races with `setenv`), so the library never changes it: the `aab` binary puts
//! [`pythonpath_with_site`] into `PYTHONPATH` first thing in `main`, and a program that uses the
//! library does the same before it starts threads (or sets `PYTHONPATH` itself).

use std::ffi::OsString;
use std::path::{Path, PathBuf};

/// A virtual environment's interpreter, relative to the environment (PEP 405: `bin/` on Unix,
/// `Scripts\` on Windows).
const VENV_PYTHON: &str = if cfg!(windows) {
    ".venv\\Scripts\\python.exe"
} else {
    ".venv/bin/python"
};

/// The interpreters asked for libpython, in order: `AAB_PYTHON`, `./.venv/bin/python` (when it
/// exists; `.venv\Scripts\python.exe` on Windows), `python3` from `PATH`.
pub(crate) fn interpreters() -> Vec<String> {
    std::env::var("AAB_PYTHON")
        .ok()
        .into_iter()
        .chain(
            Path::new(VENV_PYTHON)
                .exists()
                .then(|| VENV_PYTHON.to_string()),
        )
        .chain(std::iter::once("python3".to_string()))
        .collect()
}

/// `name` as a path: itself when it names a file, else its first match on `PATH` (with the
/// `.exe` that Windows adds to a program's name).
fn find_program(name: &str) -> Option<PathBuf> {
    if name.contains('/') || (cfg!(windows) && name.contains('\\')) {
        return Some(PathBuf::from(name));
    }
    let file = if cfg!(windows) && !name.ends_with(".exe") {
        format!("{name}.exe")
    } else {
        name.to_owned()
    };
    std::env::split_paths(&std::env::var_os("PATH")?)
        .map(|d| d.join(&file))
        .find(|p| p.is_file())
}

/// The site-packages of the virtual environment (PEP 405) that `interpreter` lives in: the
/// directory above `bin/` (`Scripts\` on Windows) holds `pyvenv.cfg`, whose `version` (or `version_info`) gives
/// `lib/pythonX.Y/site-packages`. `None` for an interpreter outside a virtual environment.
/// The interpreter's path is taken as written: a venv's `python` is a link to the base
/// interpreter, and resolving it would leave the environment.
pub fn site_packages_of(interpreter: &Path) -> Option<PathBuf> {
    let venv = interpreter.parent()?.parent()?;
    let cfg = std::fs::read_to_string(venv.join("pyvenv.cfg")).ok()?;
    let version = cfg.lines().find_map(|l| {
        let (k, v) = l.split_once('=')?;
        matches!(k.trim(), "version" | "version_info").then(|| v.trim().to_string())
    })?;
    let mut parts = version.split('.');
    let (major, minor) = (parts.next()?, parts.next()?);
    // Windows venvs have no version in the path: `Lib\site-packages`.
    let site = if cfg!(windows) {
        venv.join("Lib").join("site-packages")
    } else {
        venv.join("lib")
            .join(format!("python{major}.{minor}"))
            .join("site-packages")
    };
    site.is_dir().then_some(site)
}

/// The site-packages of the first of [`interpreters`] that exists, when it is in a virtual
/// environment.
pub(crate) fn site_packages() -> Option<PathBuf> {
    let first = interpreters().into_iter().find_map(|i| find_program(&i))?;
    site_packages_of(&first)
}

/// `PYTHONPATH` with [`site_packages`] in front, or `None` when there is nothing to add (no
/// virtual environment, or its site-packages already on the path).
pub fn pythonpath_with_site() -> Option<OsString> {
    let site = site_packages()?;
    let site = std::fs::canonicalize(&site).unwrap_or(site);
    let old = std::env::var_os("PYTHONPATH").unwrap_or_default();
    let present = std::env::split_paths(&old)
        .any(|p| std::fs::canonicalize(&p).map_or(p == site, |c| c == site));
    if present {
        return None;
    }
    let paths = std::iter::once(site)
        .chain(std::env::split_paths(&old).filter(|p| !p.as_os_str().is_empty()));
    std::env::join_paths(paths).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn venv(root: &Path, cfg: &str, lib: &str) -> PathBuf {
        let _ = std::fs::remove_dir_all(root);
        std::fs::create_dir_all(root.join("bin")).unwrap();
        std::fs::create_dir_all(root.join(lib)).unwrap();
        std::fs::write(root.join("pyvenv.cfg"), cfg).unwrap();
        std::fs::write(root.join("bin/python"), "").unwrap();
        root.join("bin/python")
    }

    #[test]
    fn the_site_packages_of_a_virtual_environment() {
        let root = std::env::temp_dir().join(format!("aab-venv-test-{}", std::process::id()));
        let py = venv(
            &root.join("a"),
            "home = /usr/bin\nversion = 3.11.7\n",
            "lib/python3.11/site-packages",
        );
        assert_eq!(
            site_packages_of(&py),
            Some(root.join("a/lib/python3.11/site-packages"))
        );
        // uv writes `version_info`.
        let py = venv(
            &root.join("b"),
            "version_info = 3.12.1.final.0\n",
            "lib/python3.12/site-packages",
        );
        assert_eq!(
            site_packages_of(&py),
            Some(root.join("b/lib/python3.12/site-packages"))
        );
        // A configuration that names another version than the one installed: nothing.
        let py = venv(
            &root.join("c"),
            "version = 3.10.0\n",
            "lib/python3.11/site-packages",
        );
        assert_eq!(site_packages_of(&py), None);
        // Not a virtual environment.
        assert_eq!(site_packages_of(Path::new("/usr/bin/python3")), None);
        let _ = std::fs::remove_dir_all(&root);
    }
}
