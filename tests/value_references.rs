//! Released value references never move: each FMU's checked-in table
//! `fmu-src/<fmu>/value-references.csv` (name, value reference, type, causality) against the
//! checked-in model descriptions, FMI 3.0 and FMI 2.0. The FMU crates' own tests keep those
//! equal to the variable tables, so a value reference that moves or disappears in the code
//! fails here once the descriptions are regenerated. A new variable must be appended to the
//! table with the next free value reference (an unlisted variable fails too).

use quick_xml::events::Event;
use std::collections::BTreeMap;

/// (value reference, type, causality) by name.
type Table = BTreeMap<String, (u32, String, String)>;

fn released(csv: &str) -> Table {
    let mut t = Table::new();
    for line in csv.lines().filter(|l| !l.starts_with('#')).skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 4, "malformed row {line:?}");
        let vr = f[1]
            .parse()
            .unwrap_or_else(|_| panic!("value reference in {line:?}"));
        let old = t.insert(f[0].to_owned(), (vr, f[2].to_owned(), f[3].to_owned()));
        assert!(old.is_none(), "{} listed twice", f[0]);
    }
    t
}

/// The FMI 3.0 name of an FMI 2.0 type element.
fn fmi3_type(fmi2: &str) -> &str {
    match fmi2 {
        "Real" => "Float64",
        "Integer" => "Int32",
        other => other,
    }
}

/// The variables of a model description, `time` (the export layer's, value reference 0)
/// left out.
fn described(xml: &str) -> Table {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut t = Table::new();
    let mut inside = false;
    let mut pending: Option<(String, u32, String)> = None;
    loop {
        match reader.read_event().expect("well-formed XML") {
            Event::Start(e) | Event::Empty(e) => {
                let tag = String::from_utf8(e.name().as_ref().to_vec()).unwrap();
                if tag == "ModelVariables" {
                    inside = true;
                    continue;
                }
                if !inside {
                    continue;
                }
                let attr = |k: &str| {
                    e.attributes()
                        .flatten()
                        .find(|a| a.key.as_ref() == k.as_bytes())
                        .map(|a| String::from_utf8(a.value.to_vec()).unwrap())
                };
                if let (Some(name), Some(vr)) = (attr("name"), attr("valueReference")) {
                    let vr: u32 = vr.parse().unwrap();
                    let causality = attr("causality").unwrap_or_else(|| "local".into());
                    if tag == "ScalarVariable" {
                        pending = Some((name, vr, causality));
                    } else if vr != 0 {
                        t.insert(name, (vr, tag, causality));
                    }
                } else if let Some((name, vr, causality)) = pending.take() {
                    // FMI 2.0: the type is the ScalarVariable's first child.
                    if vr != 0 {
                        t.insert(name, (vr, fmi3_type(&tag).to_owned(), causality));
                    }
                }
            }
            Event::End(e) if e.name().as_ref() == b"ModelVariables" => break,
            Event::Eof => break,
            _ => {}
        }
    }
    t
}

fn check(csv: &str, xml: &str, what: &str) {
    let pinned = released(csv);
    let now = described(xml);
    assert!(
        pinned.len() > 60,
        "{what}: the table must list the FMU's variables"
    );
    for (name, row) in &pinned {
        assert_eq!(
            now.get(name),
            Some(row),
            "{what}: released variable {name} moved or disappeared"
        );
    }
    for name in now.keys() {
        assert!(
            pinned.contains_key(name),
            "{what}: {name} is not in the released table: append it with the next free value reference"
        );
    }
}

#[test]
fn bearing_value_references_are_pinned() {
    let csv = include_str!("../fmu-src/active-auxiliary-bearing/value-references.csv");
    check(
        csv,
        include_str!("../modelDescription/ActiveAuxiliaryBearing.xml"),
        "ActiveAuxiliaryBearing (FMI 3.0)",
    );
    check(
        csv,
        include_str!("../modelDescription/fmi2/ActiveAuxiliaryBearing.xml"),
        "ActiveAuxiliaryBearing (FMI 2.0)",
    );
}

#[test]
fn rotor_value_references_are_pinned() {
    let csv = include_str!("../fmu-src/rotor-amb/value-references.csv");
    check(
        csv,
        include_str!("../modelDescription/RotorAMB.xml"),
        "RotorAMB (FMI 3.0)",
    );
    check(
        csv,
        include_str!("../modelDescription/fmi2/RotorAMB.xml"),
        "RotorAMB (FMI 2.0)",
    );
}

/// The check itself can fail: a moved and a missing value reference are caught.
#[test]
fn a_moved_or_missing_value_reference_is_caught() {
    let csv = include_str!("../fmu-src/rotor-amb/value-references.csv");
    let xml = include_str!("../modelDescription/RotorAMB.xml");
    let moved = xml.replacen(
        "name=\"speed\" valueReference=\"",
        "name=\"speed\" valueReference=\"9",
        1,
    );
    assert_ne!(moved, xml);
    assert!(std::panic::catch_unwind(|| check(csv, &moved, "moved")).is_err());
    let renamed = xml.replacen("name=\"speed\"", "name=\"spinSpeed\"", 1);
    assert!(std::panic::catch_unwind(|| check(csv, &renamed, "renamed")).is_err());
}
