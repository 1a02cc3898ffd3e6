//! Errors of the master, each with the context a user needs to act on it.

use std::path::PathBuf;

use crate::version::FmiVersion;

/// Everything that can go wrong while importing an FMU or running a system.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error("{path}: cannot read: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{path}: not an FMU: not a zip archive ({reason})")]
    NotAZip { path: PathBuf, reason: String },
    #[error("{path}: unsafe archive entry `{entry}` (absolute path, `..`, or a link) refused")]
    UnsafeEntry { path: PathBuf, entry: String },
    #[error("{path}: archive unpacks to more than {limit} bytes (zip bomb?); raise AAB_MAX_UNPACKED_BYTES if it is genuine")]
    TooLarge { path: PathBuf, limit: u64 },
    #[error("{path}: not an FMU: no modelDescription.xml at the archive root")]
    NoModelDescription { path: PathBuf },
    #[error("{path}: malformed modelDescription.xml: {reason}")]
    MalformedXml { path: PathBuf, reason: String },
    #[error(
        "{path}: FMI version {version} is not supported; this master imports FMI 2.0 and FMI 3.0 FMUs"
    )]
    UnsupportedVersion { path: PathBuf, version: String },
    #[error("{path}: the FMU has neither a Co-Simulation nor a Model Exchange interface (no <CoSimulation>, no <ModelExchange> element)")]
    NoInterface { path: PathBuf },
    #[error("{path}: no binary for this platform: expected {expected}")]
    NoBinary { path: PathBuf, expected: String },
    #[error("{path}: cannot load the FMU binary: {reason}")]
    LoadFailed { path: PathBuf, reason: String },
    #[error("{path}: the FMU binary lacks required {version} functions: {}", missing.join(", "))]
    MissingSymbols {
        path: PathBuf,
        version: FmiVersion,
        missing: Vec<String>,
    },
    #[error("{instance}: {} failed (the FMU rejected {} `{token}` or could not start){}",
        .function, .version.instantiation_token_attribute(), fmu_said(.log))]
    InstantiationFailed {
        instance: String,
        /// `fmi2Instantiate`, `fmi3InstantiateCoSimulation`, `fmi3InstantiateModelExchange`.
        function: &'static str,
        version: FmiVersion,
        token: String,
        log: Option<String>,
    },
    #[error("{instance}: {function} returned {status}{}", fmu_said(.log))]
    FmiCall {
        instance: String,
        function: &'static str,
        status: &'static str,
        log: Option<String>,
    },
    #[error("{0}")]
    System(String),
    #[error("{path}: malformed system description: {reason}")]
    Ssp { path: PathBuf, reason: String },
    #[error("{path}: cannot write: {source}")]
    Write {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("{0}")]
    Plot(String),
}

fn fmu_said(log: &Option<String>) -> String {
    match log {
        Some(m) => format!("; the FMU said: {m}"),
        None => String::new(),
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
    pub fn write(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Write {
            path: path.into(),
            source,
        }
    }
    pub fn system(msg: impl Into<String>) -> Self {
        Error::System(msg.into())
    }
}
