//! Log categories declared in `modelDescription.xml` and the sink that log messages go to.

/// Log categories declared in `modelDescription.xml` (both FMI versions).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LogCategory {
    Events,
    Warning,
    Discard,
    Error,
}

impl LogCategory {
    pub const ALL: [LogCategory; 4] = [
        LogCategory::Events,
        LogCategory::Warning,
        LogCategory::Discard,
        LogCategory::Error,
    ];

    pub fn name(self) -> &'static str {
        match self {
            LogCategory::Events => "logEvents",
            LogCategory::Warning => "logStatusWarning",
            LogCategory::Discard => "logStatusDiscard",
            LogCategory::Error => "logStatusError",
        }
    }

    pub fn description(self) -> &'static str {
        match self {
            LogCategory::Events => "Calls and events: mode changes, steps refused or retried",
            LogCategory::Warning => "Messages of calls that return Warning",
            LogCategory::Discard => "Messages of calls that return Discard",
            LogCategory::Error => "Messages of calls that return Error",
        }
    }

    pub(crate) fn index(self) -> usize {
        self as usize
    }
}

/// Where log messages go: in the C ABIs, the importer's logger callback.
pub type LogSink = Box<dyn FnMut(LogCategory, &str) + Send>;
