//! Issue 16's run-level cases, through the `hoist` binary: output paths checked before a run
//! starts (a bad `--report` once surfaced after the whole flip and turned a success into exit 2;
//! `--report` could overwrite the tree or the trace); a trace that cannot be written once threw
//! the run's report away (a `?` on the trace writer's finish); a scenario's `plugins:` list once
//! loaded any library, running its code; a limit refused with no report (out of memory at
//! `goal_samples=1e9`).

use std::path::Path;

use crate::support::{hoist, repo};

const TREE: &str = "tests/fixtures/run/planner_keys.xml";

fn report(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).expect("the report is written"))
        .expect("the report is JSON")
}

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

#[test]
fn a_report_over_an_input_or_the_trace_is_refused_before_the_run() {
    let before = std::fs::read(repo().join(TREE)).unwrap();
    let (code, out, err) = hoist(&["run", TREE, "--report", TREE, "--quiet"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        (out.clone() + &err).contains("is the tree, an input of this run"),
        "{out}{err}"
    );
    assert_eq!(
        std::fs::read(repo().join(TREE)).unwrap(),
        before,
        "the tree is untouched"
    );
    let d = dir();
    let r = d.path().join("r.json");
    let r = r.to_str().unwrap();
    let (code, out, err) = hoist(&["run", TREE, "--report", r, "--trace", r, "--quiet"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!((out + &err).contains("the same file as --report"));
    let (code, out, err) = hoist(&[
        "run",
        TREE,
        "--scenario",
        "scenarios/plywood.yaml",
        "--report",
        "scenarios/../scenarios/plywood.yaml",
        "--quiet",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!((out + &err).contains("is the scenario"));
}

#[test]
fn an_unwritable_report_is_found_before_the_run() {
    let (code, out, err) = hoist(&[
        "run",
        TREE,
        "--report",
        "/nonexistent-dir/r.json",
        "--quiet",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        (out.clone() + &err).contains("--report /nonexistent-dir/r.json: cannot write"),
        "{out}{err}"
    );
    // Refused before the tree ran: no success line.
    assert!(!out.contains("success"), "{out}");
}

#[test]
fn a_trace_that_cannot_be_written_is_a_warning_in_a_full_report() {
    if !Path::new("/dev/full").exists() {
        return;
    }
    let d = dir();
    let report_path = d.path().join("r.json");
    let (code, out, err) = hoist(&[
        "run",
        TREE,
        "--set",
        "planner.threshold_deg=55",
        "--set",
        "planner.weights=[1, 0, 0]",
        "--seed",
        "7",
        "--trace",
        "/dev/full",
        "--report",
        report_path.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let r = report(&report_path);
    assert_eq!(r["status"], "success");
    assert!(r["run"]["ticks"].as_u64().unwrap() > 0);
    let warnings = r["warnings"].to_string();
    assert!(warnings.contains("trace /dev/full"), "{warnings}");
}

#[test]
fn a_scenario_loads_only_the_plugins_the_command_line_allows() {
    let d = dir();
    let scenario = d.path().join("s.yaml");
    std::fs::write(
        &scenario,
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\nplugins: [libnothere.so]\n",
    )
    .unwrap();
    let s = scenario.to_str().unwrap();
    let (code, out, err) = hoist(&["run", TREE, "--scenario", s, "--quiet"]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        (out.clone() + &err).contains("loads only if the command line allows it"),
        "{out}{err}"
    );
    // Allowed, the library is looked for (and is not there).
    let (code, out, err) = hoist(&[
        "run",
        TREE,
        "--scenario",
        s,
        "--allow-plugin",
        d.path().to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!((out + &err).contains("libnothere.so: no such file"));
}

#[test]
fn a_run_refused_for_a_limit_still_writes_its_report() {
    let d = dir();
    let report_path = d.path().join("r.json");
    let (code, out, err) = hoist(&[
        "run",
        TREE,
        "--set",
        "planner.goal_samples=1000000000",
        "--report",
        report_path.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    let r = report(&report_path);
    assert_eq!(r["status"], "failure");
    let reason = r["failure"]["reason"].as_str().unwrap();
    assert!(
        reason.contains("planner.goal_samples: must be from 1 to 100000"),
        "{reason}"
    );
}

#[test]
fn scenario_show_prints_defaults_or_every_problem() {
    let (code, out, err) = hoist(&["scenario", "show", "scenarios/acrylic.yaml"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        out.contains("goal_samples: 300") && out.contains("falls: 4"),
        "{out}"
    );
    let d = dir();
    let bad = d.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "plate:\n  h_mm: 500\n  l_mm: tall\n  w_mm: .nan\n  mass_kg: -2\nplanner:\n  treshold_deg: 50\n  goal_samples: 1000000000\n",
    )
    .unwrap();
    let (code, _, err) = hoist(&["scenario", "show", bad.to_str().unwrap()]);
    assert_eq!(code, 2);
    assert_eq!(err.lines().count(), 6, "{err}");
    assert!(err.ends_with("5 problems\n"), "{err}");
}
