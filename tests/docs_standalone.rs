//! The FMUs' own documentation (`documentation/index.html`, from `fmu-src/*/documentation.html`)
//! stands alone: a user who received only the `.fmu` finds the paper by its title and learns
//! which project built the FMU, with no path into a checkout they do not have.

const DOCS: [(&str, &str); 2] = [
    (
        "ActiveAuxiliaryBearing",
        include_str!("../fmu-src/active-auxiliary-bearing/documentation.html"),
    ),
    (
        "RotorAMB",
        include_str!("../fmu-src/rotor-amb/documentation.html"),
    ),
];

const PAPER: &str =
    "On the design of an active auxiliary bearing for rotor/magnetic bearing systems";

/// The text with tags removed and white space collapsed (the title may wrap in the source).
fn text(html: &str) -> String {
    let mut out = String::new();
    let mut in_tag = false;
    for c in html.chars() {
        match c {
            '<' => in_tag = true,
            '>' => in_tag = false,
            c if !in_tag => out.push(c),
            _ => {}
        }
    }
    out.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn each_fmu_cites_the_paper_by_title_and_names_its_project() {
    for (name, html) in DOCS {
        let t = text(html);
        assert!(t.contains(PAPER), "{name}: the paper's title");
        assert!(t.contains("Reference"), "{name}: a Reference section");
        assert!(
            t.contains("built by the aab project"),
            "{name}: where the FMU comes from"
        );
        assert!(
            !html.contains("shared/paper"),
            "{name}: a path only a checkout has"
        );
    }
}
