//! `hoist test`: scenario files with `expect:` are tests; one line per test, then
//! `N passed, M failed`; exit 0 / 1 / 2. The shipped scenarios run through it too.

use crate::support::hoist;

#[test]
fn passing_tests_print_one_line_each_and_the_count() {
    let (code, out, err) = hoist(&["test", "tests/fixtures/scenarios/pass", "--jobs", "2"]);
    assert_eq!(code, 0, "{out}{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 3, "{out}");
    assert!(
        lines.iter().any(|l| l.starts_with("PASS basic-pull (")),
        "{out}"
    );
    assert!(
        lines
            .iter()
            .any(|l| l.starts_with("PASS pull-substituted (")),
        "{out}"
    );
    assert_eq!(lines[2], "2 passed, 0 failed");
}

#[test]
fn a_failing_test_names_every_missed_expectation() {
    // The fixture tree includes trees/, outside its own directory.
    let (code, out, _) = hoist(&["test", "tests/fixtures/scenarios", "--allow-path", "trees"]);
    assert_eq!(code, 1, "{out}");
    let fail = out
        .lines()
        .find(|l| l.starts_with("FAIL released: "))
        .unwrap_or_else(|| panic!("{out}"));
    assert!(
        fail.contains("summary.rope_drops is 1, expected 0"),
        "{fail}"
    );
    assert!(fail.contains("plate.final_tilt_deg is "), "{fail}");
    assert!(fail.contains("below the minimum 4.5"), "{fail}");
    // status: success is met (the tree succeeded), so it is not listed.
    assert!(!fail.contains("status"), "{fail}");
    assert_eq!(out.lines().last(), Some("2 passed, 1 failed"));
}

#[test]
fn bad_input_exits_2() {
    // A scenario that is no test (no `expect:`), named explicitly.
    let plain = tempfile::tempdir().expect("tmp");
    let world = plain.path().join("world.yaml");
    std::fs::write(
        &world,
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4, mu_table: 0.6, mu_finger: 0.3}\n",
    )
    .expect("write");
    let (code, _, err) = hoist(&["test", &world.to_string_lossy()]);
    assert_eq!(code, 2);
    assert!(err.contains("world.yaml: not a test"), "{err}");
    let (code, _, err) = hoist(&["test", "no/such/folder"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("no/such/folder: no such file or folder"),
        "{err}"
    );
    let dir = tempfile::tempdir().expect("tmp");
    let bad = dir.path().join("bad.yaml");
    std::fs::write(
        &bad,
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4, mu_table: 0.6, mu_finger: 0.3}\nexpect: {staus: success}\n",
    )
    .expect("write");
    let (code, _, err) = hoist(&["test", &bad.to_string_lossy()]);
    assert_eq!(code, 2);
    assert!(err.contains("expect.staus"), "{err}");
    // A test whose tree does not load is an error, counted as failed.
    let no_tree = dir.path().join("no_tree.yaml");
    std::fs::write(
        &no_tree,
        "name: lost\ntree: nowhere.xml\nplate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4, mu_table: 0.6, mu_finger: 0.3}\nexpect: {status: success}\n",
    )
    .expect("write");
    let (code, out, _) = hoist(&["test", &no_tree.to_string_lossy()]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("ERROR lost: "), "{out}");
    assert!(out.contains("nowhere.xml"), "{out}");
    assert_eq!(out.lines().last(), Some("0 passed, 1 failed"));
}

/// The full flip (lift, push over, lower flat) of the three shipped plates, checked by their
/// `expect:` sections: flipped as the simulator measures it, no rope drop, push and hand forces
/// within 30 N; the stainless box's push pays out more rope than one grasp can follow, so it
/// goes in stretches and still ends past its tipping tilt.
#[test]
fn shipped_scenarios_pass() {
    let (code, out, err) = hoist(&["test", "scenarios", "--jobs", "2"]);
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(out.lines().last(), Some("3 passed, 0 failed"), "{out}");
    for name in ["plywood", "acrylic", "stainless"] {
        assert!(
            out.lines()
                .any(|l| l.starts_with(&format!("PASS {name} ("))),
            "{out}"
        );
    }
}

/// Paper §V-B.3 in the simulator: a slippery fingertip (μ1 = 0.05) on the three plates, and the
/// acrylic board with its com at the quarter point or hooked at its other corner, flip; the
/// plywood board (quarter com, other corner) and the stainless box (other corner) fail before
/// the push, saying why — past its balance the rope pulls the plate forward too and it topples —
/// with the rope still held.
#[test]
fn the_paper_tumbling_variants_flip_or_explain() {
    let (code, out, err) = hoist(&["test", "tests/fixtures/variants", "--jobs", "2"]);
    assert_eq!(code, 0, "{out}{err}");
    assert_eq!(out.lines().last(), Some("8 passed, 0 failed"), "{out}");
}
