//! The contract's build outputs: each `.fmu` holds `modelDescription.xml`,
//! `binaries/x86_64-linux/<modelIdentifier>.so` (stripped) and `documentation/index.html`
//! describing the model, its variables, units and the paper; and its modelDescription.xml is
//! the checked-in one.

mod fmu_common;
use fmu_common::*;

use std::io::Read;

fn entry(archive: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut f = archive
        .by_name(name)
        .unwrap_or_else(|_| panic!("{name} missing"));
    let mut bytes = Vec::new();
    f.read_to_end(&mut bytes).unwrap();
    bytes
}

#[test]
fn each_fmu_has_the_contract_layout() {
    for name in ["ActiveAuxiliaryBearing", "RotorAMB"] {
        let file = std::fs::File::open(fmu_path(name)).unwrap();
        let mut a = zip::ZipArchive::new(file).unwrap();
        let xml = String::from_utf8(entry(&mut a, "modelDescription.xml")).unwrap();
        let checked_in =
            std::fs::read_to_string(repo().join(format!("modelDescription/{name}.xml"))).unwrap();
        assert_eq!(
            xml, checked_in,
            "{name}: packed XML is not the checked-in one"
        );
        assert!(xml.contains(&format!("modelIdentifier=\"{name}\"")));

        let so = entry(&mut a, &format!("binaries/x86_64-linux/{name}.so"));
        assert_eq!(&so[..4], b"\x7fELF", "{name}: not an ELF shared library");
        // Stripped: no static symbol table section name left in the section string table.
        assert!(
            !so.windows(8).any(|w| w == b".symtab\0"),
            "{name}: binary is not stripped"
        );

        let html = String::from_utf8(entry(&mut a, "documentation/index.html")).unwrap();
        for needle in [
            "<h1>",
            "active auxiliary bearing",
            "Frame and signs",
            "<th>unit</th>",
        ] {
            assert!(
                html.to_lowercase().contains(&needle.to_lowercase()),
                "{name}: index.html lacks {needle:?}"
            );
        }
        // Every variable of the description appears in the documentation.
        for line in xml
            .lines()
            .filter(|l| l.contains("valueReference=") && l.contains("name=\""))
        {
            let var = line
                .split("name=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            if var != "time" {
                assert!(
                    html.contains(&format!("<code>{var}</code>")),
                    "{name}: {var} undocumented"
                );
            }
        }
    }
}
