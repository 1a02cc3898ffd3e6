//! What an instance's log callback knows, and the status codes both FMI versions share.

use std::sync::Mutex;

use super::model_description::FmiVersion;

/// A status returned by an FMI function (or passed to the logger), the same five codes in both
/// versions (FMI 2.0 adds Pending, for asynchronous steps this master never requests).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
    Pending,
    /// A code outside the standard's enumeration.
    Unknown,
}

impl Status {
    /// From the C enumeration value, equal in FMI 2.0 and 3.0 (0 = OK ... 4 = Fatal).
    pub(crate) fn from_code(code: u32) -> Status {
        match code {
            0 => Status::Ok,
            1 => Status::Warning,
            2 => Status::Discard,
            3 => Status::Error,
            4 => Status::Fatal,
            5 => Status::Pending,
            _ => Status::Unknown,
        }
    }
    pub(super) fn is_ok(self) -> bool {
        matches!(self, Status::Ok | Status::Warning)
    }
    /// The standard's name of the code, `fmi2Discard`, `fmi3Error`, ...
    pub(super) fn name(self, version: FmiVersion) -> &'static str {
        use FmiVersion::{V2, V3};
        match (version, self) {
            (V2, Status::Ok) => "fmi2OK",
            (V2, Status::Warning) => "fmi2Warning",
            (V2, Status::Discard) => "fmi2Discard",
            (V2, Status::Error) => "fmi2Error",
            (V2, Status::Fatal) => "fmi2Fatal",
            (V2, Status::Pending) => "fmi2Pending",
            (V3, Status::Ok) => "fmi3OK",
            (V3, Status::Warning) => "fmi3Warning",
            (V3, Status::Discard) => "fmi3Discard",
            (V3, Status::Error) => "fmi3Error",
            (V3, Status::Fatal) => "fmi3Fatal",
            (V3, Status::Pending) => "a status FMI 3.0 does not define",
            (_, Status::Unknown) => "an unknown status",
        }
    }
}

/// The per-instance context of the logger callback: it routes each message to its instance's
/// name and keeps the last error text for the error message of the failing call. Boxed by the
/// instance, so that its address stays valid until after the instance is freed.
pub(crate) struct LogEnv {
    pub name: String,
    pub(crate) verbose: bool,
    pub version: FmiVersion,
    last_error: Mutex<Option<String>>,
    /// The Warning messages so far: the first [`WARNINGS_KEPT`], and how many there were.
    warnings: Mutex<(Vec<String>, usize)>,
}

/// How many Warning messages an instance keeps for its report (the rest are counted): the
/// models say each condition once per episode, so a run's warnings are few unless an episode
/// repeats for ever.
pub(super) const WARNINGS_KEPT: usize = 100;

impl LogEnv {
    pub(super) fn new(name: &str, verbose: bool, version: FmiVersion) -> Self {
        LogEnv {
            name: name.to_string(),
            verbose,
            version,
            last_error: Mutex::new(None),
            warnings: Mutex::new((Vec::new(), 0)),
        }
    }

    /// One message from the FMU: kept when Discard or worse, printed when Warning or worse
    /// (everything with `--log`).
    pub(super) fn record(&self, status: Status, category: &str, message: &str) {
        if status >= Status::Discard {
            if let Ok(mut last) = self.last_error.lock() {
                *last = Some(message.to_string());
            }
        }
        if status == Status::Warning {
            if let Ok(mut w) = self.warnings.lock() {
                if w.0.len() < WARNINGS_KEPT {
                    w.0.push(message.to_string());
                }
                w.1 += 1;
            }
        }
        if self.verbose || status >= Status::Warning {
            eprintln!(
                "[{}] {} {}: {}",
                self.name,
                status.name(self.version),
                category,
                message
            );
        }
    }

    /// The Warning messages the FMU logged so far (the first [`WARNINGS_KEPT`]) and their
    /// number.
    pub(super) fn warnings(&self) -> (Vec<String>, usize) {
        self.warnings.lock().map(|w| w.clone()).unwrap_or_default()
    }

    /// The text of the last error the FMU logged, if any (consumed).
    pub(crate) fn take_last(&self) -> Option<String> {
        self.last_error.lock().ok().and_then(|mut l| l.take())
    }
}
