//! The release pipeline (`.github/workflows/ci.yml`) cannot run here; what can be checked here
//! is that it is well-formed and calls only what exists: the YAML parses (PyYAML of the venv),
//! its jobs depend on jobs it defines, and every script it runs is in `scripts/`.

mod fmu_common;
use fmu_common::repo;

use std::process::Command;

const WORKFLOW: &str = ".github/workflows/ci.yml";

/// The workflow's jobs and what each `needs`, as `job:need,need` lines, from PyYAML.
fn jobs() -> Vec<(String, Vec<String>)> {
    let script = "import sys, yaml\n\
        d = yaml.safe_load(open(sys.argv[1]))\n\
        for name, job in d['jobs'].items():\n\
        \x20   needs = job.get('needs', [])\n\
        \x20   needs = [needs] if isinstance(needs, str) else needs\n\
        \x20   assert job.get('steps'), name\n\
        \x20   print(name + ':' + ','.join(needs))";
    let out = Command::new(repo().join(".venv/bin/python"))
        .args(["-c", script])
        .arg(repo().join(WORKFLOW))
        .output()
        .expect(".venv/bin/python: run `bash scripts/setup-venv.sh`");
    assert!(
        out.status.success(),
        "{WORKFLOW} is not valid YAML of jobs with steps: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| {
            let (name, needs) = l.split_once(':').unwrap();
            let needs = needs
                .split(',')
                .filter(|n| !n.is_empty())
                .map(str::to_owned)
                .collect();
            (name.to_owned(), needs)
        })
        .collect()
}

#[test]
fn the_pipeline_parses_and_its_jobs_depend_on_defined_jobs() {
    let jobs = jobs();
    let names: Vec<&str> = jobs.iter().map(|(n, _)| n.as_str()).collect();
    for (job, needs) in &jobs {
        for n in needs {
            assert!(
                names.contains(&n.as_str()),
                "{job} needs {n}, which is no job"
            );
        }
    }
    for expected in ["test", "build", "merge", "check", "release"] {
        assert!(names.contains(&expected), "no {expected} job in {names:?}");
    }
}

#[test]
fn every_script_the_pipeline_runs_exists() {
    let text = std::fs::read_to_string(repo().join(WORKFLOW)).unwrap();
    let mut seen = 0;
    for word in text.split_whitespace() {
        if let Some(script) = word.strip_prefix("scripts/") {
            let script = script.trim_end_matches(|c: char| !c.is_alphanumeric());
            if script.ends_with("sh") || script.ends_with("py") {
                assert!(
                    repo().join("scripts").join(script).is_file(),
                    "{WORKFLOW} runs scripts/{script}, which does not exist"
                );
                seen += 1;
            }
        }
    }
    assert!(seen >= 4, "only {seen} script calls found in {WORKFLOW}");
    // The push job runs the README's test command.
    let readme = std::fs::read_to_string(repo().join("README.md")).unwrap();
    assert!(readme.contains("bash scripts/test.sh"));
    assert!(text.contains("run: bash scripts/test.sh"));
}
