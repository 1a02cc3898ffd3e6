//! The FMI version of an FMU, a leaf that both the importer (`fmu`) and the errors (`error`)
//! name, so that neither depends on the other's module to say which standard an FMU follows.

use std::fmt;

/// The major FMI version of an FMU: the ABI the importer drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum FmiVersion {
    V2,
    V3,
}

impl FmiVersion {
    /// From the `fmiVersion` attribute; `None` for a version this master does not import.
    pub(crate) fn from_attribute(s: &str) -> Option<Self> {
        let s = s.trim();
        if s.starts_with("3.") {
            Some(FmiVersion::V3)
        } else if s == "2.0" || s.starts_with("2.0.") {
            Some(FmiVersion::V2)
        } else {
            None
        }
    }
    /// The prefix of the C functions of this version: `fmi2`, `fmi3`.
    pub fn prefix(self) -> &'static str {
        match self {
            FmiVersion::V2 => "fmi2",
            FmiVersion::V3 => "fmi3",
        }
    }
    /// The attribute of `<fmiModelDescription>` that holds the token instantiation passes:
    /// FMI 2.0's `guid`, FMI 3.0's `instantiationToken`.
    pub(crate) fn instantiation_token_attribute(self) -> &'static str {
        match self {
            FmiVersion::V2 => "guid",
            FmiVersion::V3 => "instantiationToken",
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            FmiVersion::V2 => "FMI 2.0",
            FmiVersion::V3 => "FMI 3.0",
        }
    }
}

impl fmt::Display for FmiVersion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
