//! The packers of the FMUs: `<fmu>-pack` writes an FMU's `.fmu` archive around its built
//! library, with libraries built on other machines for other platforms added
//! (`--add-binary`), and its generated `modelDescription.xml`.
//!
//! Each FMU has its own binary because an executable cannot link two FMU crates: both export
//! the same `fmi2*`/`fmi3*` symbols.

pub mod platform;

use std::path::{Path, PathBuf};

pub use aab_fmi_export::package::FmiVersion;
use aab_fmi_export::package::{model_description, write_fmu};
use aab_fmi_export::Model;

/// A library built elsewhere, for `folder` (`--add-binary FOLDER=PATH`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExtraBinary {
    pub folder: String,
    pub path: PathBuf,
}

impl std::str::FromStr for ExtraBinary {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.split_once('=') {
            Some((folder, path)) if !folder.is_empty() && !path.is_empty() => Ok(ExtraBinary {
                folder: folder.to_owned(),
                path: PathBuf::from(path),
            }),
            _ => Err(format!("--add-binary takes PLATFORM=PATH, not `{s}`")),
        }
    }
}

/// `binaries/<folder>/<modelIdentifier>.<extension>`.
fn library_path(p: &platform::Platform, model_identifier: &str) -> String {
    format!("binaries/{}/{model_identifier}.{}", p.folder, p.extension)
}

/// Reads `path` and checks it as the library of `p` for `description`.
fn checked_library(
    version: FmiVersion,
    description: &str,
    p: &platform::Platform,
    path: &Path,
) -> Result<Vec<u8>, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let required = platform::required_functions(version, description)?;
    platform::check_library(&bytes, p, &required)
        .map_err(|e| format!("{} filed under {}: {e}", path.display(), p.folder))?;
    Ok(bytes)
}

/// Writes the `.fmu` archive of `version` around `library` (built for this machine, filed
/// under [`aab_fmi_export::package::binary_path`]) and each of `extra` under its platform's folder. Every library is
/// read and checked before anything is written: one that is not of its platform's format and
/// architecture, or lacks a function of an interface the model description declares, is
/// refused. Without `extra` the archive is that of this build alone, byte for byte.
pub fn pack<M: Model>(
    version: FmiVersion,
    library: &Path,
    extra: &[ExtraBinary],
    out: &Path,
) -> Result<(), String> {
    let id = M::info().model_identifier;
    let description = model_description::<M>(version);
    let host = platform::host_platform(version)?;
    let mut libraries = vec![(
        library_path(&host, id),
        checked_library(version, &description, &host, library)?,
    )];
    for e in extra {
        let p = platform::platform(version, &e.folder)?;
        let name = library_path(&p, id);
        if libraries.iter().any(|(n, _)| *n == name) {
            return Err(format!(
                "{} is given twice (this build's own library goes to {})",
                p.folder, host.folder
            ));
        }
        libraries.push((name, checked_library(version, &description, &p, &e.path)?));
    }
    write_fmu::<M>(version, &libraries, out)
}

const USAGE: &str =
    "usage: --model-description[-fmi2] PATH | --check-model-description[-fmi2] PATH | \
     --pack[-fmi2] LIBRARY OUT.fmu [--add-binary PLATFORM=PATH]...";

/// The command line of an FMU's packer (`src/bin/<fmu>-pack.rs`, one line):
///
/// - `--model-description PATH` / `--model-description-fmi2 PATH` writes the generated
///   FMI 3.0 / FMI 2.0 `modelDescription.xml`;
/// - `--check-model-description PATH` (and `-fmi2`) fails if the file differs from it;
/// - `--pack LIBRARY OUT.fmu` / `--pack-fmi2 LIBRARY OUT.fmu` writes the archive around the
///   built shared library;
/// - each `--add-binary PLATFORM=PATH` after them adds a library built elsewhere under
///   `binaries/PLATFORM/` (FMI 3.0 tuples such as `x86_64-windows`, `aarch64-darwin`; FMI 2.0
///   folders such as `win64`, `darwin64`), checked by [`pack`].
pub fn cli<M: Model>() -> std::process::ExitCode {
    use std::process::ExitCode;
    let args: Vec<String> = std::env::args().skip(1).collect();
    let name = M::info().model_identifier;
    if let Err(e) = aab_fmi_export::check_table(M::variables()) {
        eprintln!("{name}: inconsistent variable table: {e}");
        return ExitCode::FAILURE;
    }
    if let Err(e) = aab_fmi_export::me::check_model_exchange::<M>() {
        eprintln!("{name}: inconsistent Model Exchange declaration: {e}");
        return ExitCode::FAILURE;
    }
    let check = |version, path: &str| match std::fs::read_to_string(path) {
        Ok(text) if text == model_description::<M>(version) => Ok(()),
        Ok(_) => Err(format!(
            "{path} differs from the variable table; regenerate it with --model-description"
        )),
        Err(e) => Err(format!("{path}: {e}")),
    };
    let write = |version, path: &str| {
        std::fs::write(path, model_description::<M>(version)).map_err(|e| format!("{path}: {e}"))
    };
    let pack_args = |version, rest: &[&str]| -> Result<(), String> {
        let [library, out, options @ ..] = rest else {
            return Err(USAGE.to_owned());
        };
        let mut extra = Vec::new();
        let mut options = options.iter();
        while let Some(option) = options.next() {
            match (*option, options.next()) {
                ("--add-binary", Some(spec)) => extra.push(spec.parse()?),
                _ => return Err(USAGE.to_owned()),
            }
        }
        pack::<M>(version, Path::new(library), &extra, Path::new(out))
    };
    let result = match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["--model-description", path] => write(FmiVersion::V3, path),
        ["--model-description-fmi2", path] => write(FmiVersion::V2, path),
        ["--check-model-description", path] => check(FmiVersion::V3, path),
        ["--check-model-description-fmi2", path] => check(FmiVersion::V2, path),
        ["--pack", ref rest @ ..] => pack_args(FmiVersion::V3, rest),
        ["--pack-fmi2", ref rest @ ..] => pack_args(FmiVersion::V2, rest),
        _ => Err(USAGE.to_owned()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("{name}: {e}");
            ExitCode::FAILURE
        }
    }
}
