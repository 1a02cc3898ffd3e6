//! The platforms an archive carries binaries for, and the check that a library is of the
//! platform it is filed under and exports every function its model description promises.
//!
//! An archive built on one machine may carry libraries built on others (`pack --add-binary`):
//! the packer cannot run those, so it reads them. The `object` crate reads the headers and the
//! export tables of ELF, PE and Mach-O (thin and universal) files.

use object::{Architecture, BinaryFormat, Object};

use aab_fmi_export::package::FmiVersion;

/// A folder below `binaries/` and what a library filed there must be.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Platform {
    /// The folder name: an FMI 3.0 platform tuple (§2.5.1.1: `x86_64-windows`,
    /// `aarch64-darwin`, ...) or an FMI 2.0 platform (§2.5: `win64`, `linux64`, `darwin64`, ...).
    pub folder: String,
    /// The file format of the platform's shared libraries.
    pub format: BinaryFormat,
    /// The processor the library must be built for.
    pub architecture: Architecture,
    /// The shared library's file extension (without the dot).
    pub extension: &'static str,
}

/// FMI 3.0's architectures (those of the tuples this packer knows) with `object`'s names.
const ARCHITECTURES_3: [(&str, Architecture); 3] = [
    ("x86_64", Architecture::X86_64),
    ("aarch64", Architecture::Aarch64),
    ("x86", Architecture::I386),
];

/// FMI 3.0's operating systems with their library formats and extensions.
const SYSTEMS_3: [(&str, BinaryFormat, &str); 3] = [
    ("linux", BinaryFormat::Elf, "so"),
    ("windows", BinaryFormat::Pe, "dll"),
    ("darwin", BinaryFormat::MachO, "dylib"),
];

/// FMI 2.0 names its platforms by folder, every one of them (§2.5); it has no ARM platform.
const PLATFORMS_2: [(&str, BinaryFormat, Architecture, &str); 6] = [
    ("win32", BinaryFormat::Pe, Architecture::I386, "dll"),
    ("win64", BinaryFormat::Pe, Architecture::X86_64, "dll"),
    ("linux32", BinaryFormat::Elf, Architecture::I386, "so"),
    ("linux64", BinaryFormat::Elf, Architecture::X86_64, "so"),
    ("darwin32", BinaryFormat::MachO, Architecture::I386, "dylib"),
    (
        "darwin64",
        BinaryFormat::MachO,
        Architecture::X86_64,
        "dylib",
    ),
];

fn version_name(version: FmiVersion) -> &'static str {
    match version {
        FmiVersion::V2 => "2.0",
        FmiVersion::V3 => "3.0",
    }
}

/// The platform named `folder` in an archive of `version`, or why there is none.
pub fn platform(version: FmiVersion, folder: &str) -> Result<Platform, String> {
    let found = match version {
        FmiVersion::V3 => folder.split_once('-').and_then(|(arch, os)| {
            let (_, architecture) = ARCHITECTURES_3.iter().find(|(a, _)| *a == arch)?;
            let (_, format, extension) = SYSTEMS_3.iter().find(|(o, ..)| *o == os)?;
            Some((*format, *architecture, *extension))
        }),
        FmiVersion::V2 => PLATFORMS_2
            .iter()
            .find(|(f, ..)| *f == folder)
            .map(|(_, format, architecture, extension)| (*format, *architecture, *extension)),
    };
    let known = || match version {
        FmiVersion::V3 => ARCHITECTURES_3
            .iter()
            .flat_map(|(a, _)| SYSTEMS_3.iter().map(move |(o, ..)| format!("{a}-{o}")))
            .collect::<Vec<_>>(),
        FmiVersion::V2 => PLATFORMS_2.iter().map(|(f, ..)| f.to_string()).collect(),
    };
    let (format, architecture, extension) = found.ok_or_else(|| {
        format!(
            "`{folder}` is not an FMI {} platform this packer knows ({})",
            version_name(version),
            known().join(", ")
        )
    })?;
    Ok(Platform {
        folder: folder.to_owned(),
        format,
        architecture,
        extension,
    })
}

/// The platform of this build, or why this target has no folder in FMI `version`: the folder
/// of [`aab_fmi_export::package::binary_path`], which names it from the packer's own target
/// (the FMU's library comes from the same `cargo build`).
pub fn host_platform(version: FmiVersion) -> Result<Platform, String> {
    let path = aab_fmi_export::package::binary_path(version, "M")?;
    let folder = path
        .strip_prefix("binaries/")
        .and_then(|rest| rest.split_once('/'))
        .map(|(folder, _)| folder)
        .ok_or_else(|| format!("{path} is not below binaries/<platform>/"))?;
    let p = platform(version, folder)?;
    if path != format!("binaries/{folder}/M.{}", p.extension) {
        return Err(format!(
            "{path}: this build's library is not a .{} file, the format of {folder}",
            p.extension
        ));
    }
    Ok(p)
}

/// FMI 3.0 functions every FMU exports whatever its interfaces (`fmi3FunctionTypes.h`,
/// "common functions"): the standard asks for all of them, a capability flag only says
/// whether a call may succeed.
const COMMON_3: &[&str] = &[
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
];

/// FMI 3.0 Model Exchange functions.
const MODEL_EXCHANGE_3: &[&str] = &[
    "fmi3InstantiateModelExchange",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

/// FMI 3.0 Co-Simulation functions.
const CO_SIMULATION_3: &[&str] = &[
    "fmi3InstantiateCoSimulation",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
];

/// FMI 3.0 Scheduled Execution functions.
const SCHEDULED_EXECUTION_3: &[&str] = &[
    "fmi3InstantiateScheduledExecution",
    "fmi3ActivateModelPartition",
];

/// FMI 2.0 functions of both interfaces (`fmi2FunctionTypes.h`, "common functions").
const COMMON_2: &[&str] = &[
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
];

/// FMI 2.0 Model Exchange functions.
const MODEL_EXCHANGE_2: &[&str] = &[
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// FMI 2.0 Co-Simulation functions.
const CO_SIMULATION_2: &[&str] = &[
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// The interface elements directly below the root of `model_description`.
fn declared_interfaces(model_description: &str) -> Result<Vec<String>, String> {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(model_description);
    let mut depth = 0usize;
    let mut found = Vec::new();
    loop {
        let event = reader
            .read_event()
            .map_err(|e| format!("the model description is not XML: {e}"))?;
        let name = |e: &quick_xml::events::BytesStart| {
            String::from_utf8_lossy(e.name().as_ref()).into_owned()
        };
        match event {
            Event::Start(e) => {
                if depth == 1 {
                    found.push(name(&e));
                }
                depth += 1;
            }
            Event::Empty(e) if depth == 1 => found.push(name(&e)),
            Event::End(_) => depth = depth.saturating_sub(1),
            Event::Eof => break,
            _ => {}
        }
    }
    Ok(found
        .into_iter()
        .filter(|n| {
            matches!(
                n.as_str(),
                "CoSimulation" | "ModelExchange" | "ScheduledExecution"
            )
        })
        .collect())
}

/// The functions a library must export for `model_description` (of `version`): the common ones
/// and those of each interface it declares.
pub fn required_functions(
    version: FmiVersion,
    model_description: &str,
) -> Result<Vec<&'static str>, String> {
    let interfaces = declared_interfaces(model_description)?;
    if interfaces.is_empty() {
        return Err("the model description declares no interface".into());
    }
    let mut names: Vec<&'static str> = match version {
        FmiVersion::V3 => COMMON_3,
        FmiVersion::V2 => COMMON_2,
    }
    .to_vec();
    for interface in &interfaces {
        names.extend_from_slice(match (version, interface.as_str()) {
            (FmiVersion::V3, "CoSimulation") => CO_SIMULATION_3,
            (FmiVersion::V3, "ModelExchange") => MODEL_EXCHANGE_3,
            (FmiVersion::V3, _) => SCHEDULED_EXECUTION_3,
            (FmiVersion::V2, "CoSimulation") => CO_SIMULATION_2,
            (FmiVersion::V2, "ModelExchange") => MODEL_EXCHANGE_2,
            (FmiVersion::V2, other) => {
                return Err(format!("FMI 2.0 has no {other} interface"));
            }
        });
    }
    Ok(names)
}

/// The format's name with its article, for messages.
fn a_format(format: BinaryFormat) -> &'static str {
    match format {
        BinaryFormat::Elf => "an ELF",
        BinaryFormat::Pe => "a PE",
        BinaryFormat::MachO => "a Mach-O",
        BinaryFormat::Coff => "a COFF",
        BinaryFormat::Wasm => "a Wasm",
        BinaryFormat::Xcoff => "an XCOFF",
        _ => "another",
    }
}

/// Checks that `bytes` is a shared library of `platform` that exports every name of
/// `required`. A universal (fat) Mach-O file passes for a darwin platform when one of its
/// members is of the platform's architecture and every member exports the functions (an
/// importer loads whichever member its process runs).
pub fn check_library(bytes: &[u8], platform: &Platform, required: &[&str]) -> Result<(), String> {
    use object::read::macho::{FatArch, MachOFatFile32, MachOFatFile64};
    let kind = object::FileKind::parse(bytes).map_err(|e| format!("not a shared library: {e}"))?;
    let members: Vec<&[u8]> = match kind {
        object::FileKind::MachOFat32 => {
            let fat = MachOFatFile32::parse(bytes).map_err(|e| e.to_string())?;
            fat.arches()
                .iter()
                .map(|a| a.data(bytes))
                .collect::<Result<_, _>>()
                .map_err(|e| e.to_string())?
        }
        object::FileKind::MachOFat64 => {
            let fat = MachOFatFile64::parse(bytes).map_err(|e| e.to_string())?;
            fat.arches()
                .iter()
                .map(|a| a.data(bytes))
                .collect::<Result<_, _>>()
                .map_err(|e| e.to_string())?
        }
        _ => vec![bytes],
    };
    let mut architectures = Vec::new();
    for member in members {
        let file = object::File::parse(member).map_err(|e| format!("not a shared library: {e}"))?;
        if file.format() != platform.format {
            return Err(format!(
                "{} file, but {} takes {} library",
                a_format(file.format()),
                platform.folder,
                a_format(platform.format)
            ));
        }
        if file.kind() != object::ObjectKind::Dynamic {
            return Err(format!(
                "{} file of kind {:?}, not a shared library",
                a_format(file.format()),
                file.kind()
            ));
        }
        architectures.push(file.architecture());
        check_exports(&file, required)?;
    }
    if !architectures.contains(&platform.architecture) {
        return Err(format!(
            "built for {:?}, but {} runs {:?}",
            architectures, platform.folder, platform.architecture
        ));
    }
    Ok(())
}

/// The names the library `bytes` exports (a thin one: ELF, PE or one architecture's Mach-O).
pub fn exports_of(bytes: &[u8]) -> Result<Vec<String>, String> {
    let file = object::File::parse(bytes).map_err(|e| format!("not a shared library: {e}"))?;
    exported_names(&file)
}

/// The names a library exports, as C writes them (Mach-O's leading underscore removed).
fn exported_names(file: &object::File) -> Result<Vec<String>, String> {
    // Mach-O prefixes C symbol names with an underscore; ELF and PE export them as written.
    let prefix: &[u8] = if file.format() == BinaryFormat::MachO {
        b"_"
    } else {
        b""
    };
    let mut names = Vec::new();
    for export in file
        .exports()
        .map_err(|e| format!("unreadable export table: {e}"))?
    {
        let export = export.map_err(|e| format!("unreadable export table: {e}"))?;
        if let object::read::NameOrOrdinal::Name(name) = export.name() {
            if let Some(name) = name.strip_prefix(prefix) {
                names.push(String::from_utf8_lossy(name).into_owned());
            }
        }
    }
    Ok(names)
}

/// Refuses a library that lacks one of `required`.
fn check_exports(file: &object::File, required: &[&str]) -> Result<(), String> {
    let exported: std::collections::HashSet<String> = exported_names(file)?.into_iter().collect();
    let missing: Vec<&str> = required
        .iter()
        .filter(|n| !exported.contains(**n))
        .copied()
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "does not export {} that the model description promises: {}",
            if missing.len() == 1 {
                "a function"
            } else {
                "functions"
            },
            missing.join(", ")
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn folders_name_their_format_and_architecture() {
        let w = platform(FmiVersion::V3, "x86_64-windows").unwrap();
        assert_eq!(
            (w.format, w.architecture, w.extension),
            (BinaryFormat::Pe, Architecture::X86_64, "dll")
        );
        let m = platform(FmiVersion::V3, "aarch64-darwin").unwrap();
        assert_eq!(
            (m.format, m.architecture, m.extension),
            (BinaryFormat::MachO, Architecture::Aarch64, "dylib")
        );
        let d = platform(FmiVersion::V2, "darwin64").unwrap();
        assert_eq!(
            (d.format, d.architecture),
            (BinaryFormat::MachO, Architecture::X86_64)
        );
        // Each version's names only.
        assert!(platform(FmiVersion::V2, "x86_64-windows").is_err());
        assert!(platform(FmiVersion::V3, "win64").is_err());
        assert!(platform(FmiVersion::V3, "x86_64-plan9").is_err());
    }

    #[test]
    fn the_interfaces_declared_decide_the_functions() {
        let cs = "<fmiModelDescription><CoSimulation modelIdentifier=\"M\"/></fmiModelDescription>";
        let both = "<fmiModelDescription><ModelExchange modelIdentifier=\"M\"/>\
                    <CoSimulation modelIdentifier=\"M\"></CoSimulation>\
                    <ModelVariables><CoSimulation/></ModelVariables></fmiModelDescription>";
        let f = required_functions(FmiVersion::V3, cs).unwrap();
        assert!(f.contains(&"fmi3DoStep") && !f.contains(&"fmi3SetTime"));
        let f = required_functions(FmiVersion::V3, both).unwrap();
        assert!(f.contains(&"fmi3DoStep") && f.contains(&"fmi3SetTime"));
        let f = required_functions(FmiVersion::V2, both).unwrap();
        assert!(f.contains(&"fmi2DoStep") && f.contains(&"fmi2GetDerivatives"));
        assert!(required_functions(FmiVersion::V3, "<fmiModelDescription/>").is_err());
    }

    #[test]
    fn refuses_what_is_not_a_library() {
        let p = platform(FmiVersion::V3, "x86_64-linux").unwrap();
        assert!(check_library(b"MZ not really", &p, &[]).is_err());
        assert!(check_library(b"", &p, &[]).is_err());
    }
}
