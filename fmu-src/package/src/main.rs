//! `fmu-package --lib-dir target/release --out target/fmu`: packs every FMU;
//! `fmu-package --write-model-descriptions modelDescription`: regenerates the checked-in XML.

use std::path::PathBuf;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let value = |flag: &str| {
        args.iter()
            .position(|a| a == flag)
            .and_then(|i| args.get(i + 1))
            .map(PathBuf::from)
    };
    if let Some(dir) = value("--write-model-descriptions") {
        for f in fmu_package::all() {
            let path = dir.join(format!("{}.xml", f.model_identifier));
            if let Err(e) = std::fs::write(&path, (f.model_description)()) {
                eprintln!("fmu-package: cannot write {}: {e}", path.display());
                return ExitCode::FAILURE;
            }
            println!("{}", path.display());
        }
        return ExitCode::SUCCESS;
    }
    let (Some(lib_dir), Some(out)) = (value("--lib-dir"), value("--out")) else {
        eprintln!("usage: fmu-package --lib-dir DIR --out DIR | --write-model-descriptions DIR");
        return ExitCode::FAILURE;
    };
    for f in fmu_package::all() {
        let lib = lib_dir.join(f.library);
        let fmu = out.join(format!("{}.fmu", f.model_identifier));
        if let Err(e) = (f.write_fmu)(&lib, &fmu) {
            eprintln!("fmu-package: {}: {e}", fmu.display());
            return ExitCode::FAILURE;
        }
        println!("{}", fmu.display());
    }
    ExitCode::SUCCESS
}
