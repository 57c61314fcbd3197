//! Issue 16's remaining cases through the `hoist` binary, each once a wrong answer: `hoist
//! test` on a folder without tests exited 0 with "0 passed, 0 failed"; `hoist ik` at a
//! translation of 1e155 printed 8 solutions of null joints; integer ports took `0x3`, ` 3` and
//! `+3`; includes followed `../` and absolute paths (now only with `--allow-path DIR`); a
//! scenario's `substitutions:` file could be /dev/zero (read without end) and a duplicate key
//! in it came out as serde's "expected value at line 1 column 1"; five mistakes in a scenario
//! must give five located lines.

use std::io::Write;
use std::process::{Command, Stdio};

use crate::support::{hoist, repo};

fn dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

#[test]
fn hoist_test_without_tests_is_bad_input() {
    let d = dir();
    let empty = d.path().to_str().unwrap();
    let (code, out, err) = hoist(&["test", empty]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("no tests (a test is a scenario file with an expect: section)"),
        "{err}"
    );
    assert!(!out.contains("0 passed"), "{out}");
    // Worlds without expect: are not tests either.
    std::fs::write(
        d.path().join("w.yaml"),
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\n",
    )
    .unwrap();
    let (code, _, err) = hoist(&["test", empty]);
    assert_eq!(code, 2, "{err}");
}

#[test]
fn ik_past_the_arms_reach_has_no_solutions() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hoist"))
        .args(["ik", "--frame", "base"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("start hoist ik");
    let lines = [
        "{\"pose\": [1,0,0,1e155, 0,1,0,0, 0,0,1,0, 0,0,0,1]}",
        "{\"pose\": [1,0,0,1e308, 0,1,0,1e308, 0,0,1,0, 0,0,0,1]}",
        "{\"pose\": [1,0,0,0.8, 0,1,0,0, 0,0,1,0.2, 0,0,0,1]}",
    ];
    child
        .stdin
        .take()
        .unwrap()
        .write_all(lines.join("\n").as_bytes())
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert_eq!(text.lines().collect::<Vec<_>>(), ["{\"solutions\":[]}"; 3]);
}

#[test]
fn integer_ports_refuse_hex_signs_and_spaces() {
    let d = dir();
    for (value, want) in [
        ("0x3", "is not an integer"),
        (" 3", "is not an integer"),
        ("+3", "is not an integer"),
        ("18446744073709551615", "is out of range"),
    ] {
        let p = d.path().join("t.xml");
        std::fs::write(
            &p,
            format!(
                "<root BTCPP_format=\"4\"><BehaviorTree ID=\"M\"><Repeat num_cycles=\"{value}\"><AlwaysSuccess/></Repeat></BehaviorTree></root>\n"
            ),
        )
        .unwrap();
        let (code, out, err) = hoist(&["validate", p.to_str().unwrap()]);
        assert_eq!(code, 2, "{value:?} accepted: {out}{err}");
        assert!(
            err.contains(":1:65: port \"num_cycles\" of Repeat") && err.contains(want),
            "{err}"
        );
    }
}

#[test]
fn includes_outside_the_tree_need_allow_path() {
    let d = dir();
    let inner = d.path().join("trees");
    std::fs::create_dir_all(&inner).unwrap();
    let lib = d.path().join("lib.xml");
    std::fs::write(
        &lib,
        "<root BTCPP_format=\"4\"><BehaviorTree ID=\"Leaf\"><AlwaysSuccess/></BehaviorTree></root>\n",
    )
    .unwrap();
    let top = inner.join("top.xml");
    std::fs::write(
        &top,
        "<root BTCPP_format=\"4\" main_tree_to_execute=\"M\"><include path=\"../lib.xml\"/><BehaviorTree ID=\"M\"><SubTree ID=\"Leaf\"/></BehaviorTree></root>\n",
    )
    .unwrap();
    let top = top.to_str().unwrap();
    for cmd in ["validate", "tick"] {
        let (code, out, err) = hoist(&[cmd, top]);
        assert_eq!(code, 2, "{cmd}: {out}{err}");
        assert!(
            err.contains("top.xml:1:49: include \"../lib.xml\": ")
                && err.contains("outside the tree's directory"),
            "{err}"
        );
        let allow = d.path().to_str().unwrap();
        let (code, out, err) = hoist(&[cmd, top, "--allow-path", allow]);
        assert_eq!(code, 0, "{cmd} --allow-path: {out}{err}");
    }
}

#[test]
fn a_substitution_file_is_read_like_a_tree_file() {
    let d = dir();
    let plywood = std::fs::read_to_string(repo().join("scenarios/plywood.yaml")).unwrap();
    let world: String = plywood
        .lines()
        .filter(|l| !l.starts_with("tree:"))
        .map(|l| format!("{l}\n"))
        .collect();
    let run = |subs: &str| {
        let s = d.path().join("s.yaml");
        std::fs::write(&s, format!("{world}substitutions: {subs}\n")).unwrap();
        hoist(&[
            "run",
            "trees/basic_pull.xml",
            "--scenario",
            s.to_str().unwrap(),
            "--quiet",
        ])
    };
    let began = std::time::Instant::now();
    let (code, out, err) = run("/dev/zero");
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("/dev/zero:1:1: cannot read the file: not a regular file"),
        "{err}"
    );
    assert!(began.elapsed().as_secs() < 60);
    std::fs::write(
        d.path().join("dup.yaml"),
        "TestNodeConfigs: {}\nTestNodeConfigs: {}\n",
    )
    .unwrap();
    let (code, out, err) = run("dup.yaml");
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("dup.yaml:2:1: malformed substitution rules: TestNodeConfigs: duplicate key (first at line 1)"),
        "{err}"
    );
}

#[test]
fn five_mistakes_in_a_scenario_give_five_located_lines() {
    let d = dir();
    let s = d.path().join("five.yaml");
    // A missing key (h_mm), a wrong type, a NaN, a misspelt key and a value out of range.
    std::fs::write(
        &s,
        "plate:\n  l_mm: tall\n  w_mm: .nan\n  mass_kg: 6.4\n  mu_tabel: 0.6\nplanner:\n  goal_samples: 1000000000\n",
    )
    .unwrap();
    let f = s.to_str().unwrap();
    let (code, out, err) = hoist(&["scenario", "show", f]);
    assert_eq!(code, 2, "{out}{err}");
    let lines: Vec<&str> = err.lines().collect();
    assert_eq!(
        lines,
        [
            format!("{f}:2:3: plate.h_mm: missing (a number is needed)").as_str(),
            &format!("{f}:2:9: plate.l_mm: expected a number, got `tall`"),
            &format!("{f}:3:9: plate.w_mm: is NaN (not a number): a finite number is needed"),
            &format!("{f}:5:3: plate.mu_tabel: unknown key; did you mean `mu_table`?"),
            &format!("{f}:7:17: planner.goal_samples: must be from 1 to 100000, got 1000000000"),
            "5 problems",
        ]
    );
    // A run reports the same five, and writes its report.
    let r = d.path().join("r.json");
    let (code, _, err) = hoist(&[
        "run",
        "trees/basic_pull.xml",
        "--scenario",
        f,
        "--report",
        r.to_str().unwrap(),
        "--quiet",
    ]);
    assert_eq!(code, 2);
    assert_eq!(err.lines().filter(|l| l.starts_with(f)).count(), 5, "{err}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&r).unwrap()).unwrap();
    assert_eq!(report["status"], "failure");
}

#[test]
fn the_fake_controller_refuses_an_object_no_gripper_holds() {
    let (code, out, err) = hoist(&[
        "ur3e",
        "fake-controller",
        "--port-offset",
        "1999",
        "--object-mm",
        "90",
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("--object-mm 90: '90' is not a width in mm within 0..85"),
        "{err}"
    );
}
