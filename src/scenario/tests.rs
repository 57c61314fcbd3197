//! Every kind of scenario error, the `--set` overrides, `expect:` and the shipped files.

use std::path::Path;

use super::*;

const MINIMAL: &str =
    "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4, mu_table: 0.6, mu_finger: 0.3}\n";

fn load(src: &str) -> Result<Scenario, ScenarioError> {
    load_str(src, Path::new("t.yaml"), Path::new("dir"), &[])
}

fn load_set(src: &str, sets: &[&str]) -> Result<Scenario, ScenarioError> {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    load_str(src, Path::new("t.yaml"), Path::new("dir"), &sets)
}

/// The one problem of a file with one mistake.
fn syntax(r: Result<Scenario, ScenarioError>) -> Problem {
    let p = invalid(r);
    assert_eq!(p.len(), 1, "{p:?}");
    p[0].clone()
}

fn invalid(r: Result<Scenario, ScenarioError>) -> Vec<Problem> {
    match r {
        Err(ScenarioError::Invalid(p)) => p.0,
        other => panic!("expected problems, got {other:?}"),
    }
}

fn lines(r: Result<Scenario, ScenarioError>) -> Vec<String> {
    invalid(r).iter().map(ToString::to_string).collect()
}

#[test]
fn minimal_scenario_gets_documented_defaults() {
    let s = load(MINIMAL).unwrap();
    assert_eq!(s.sim.plate.h, 0.5);
    assert_eq!(s.sim.plate.com, hoist_sim::Com::Center);
    assert_eq!(s.planner.weights, [1.0, 1.0, 1.0]);
    assert_eq!(s.planner.threshold_deg, 50.0);
    assert_eq!(s.sim.layout.falls, 4);
    assert!(s.expect.is_none());
}

#[test]
fn yaml_syntax_error_has_line_and_column() {
    let p = syntax(load("plate: {h_mm: 500\nplanner: [1,\n"));
    let (line, col) = p.at.line_col.expect("position");
    assert!(line >= 1 && col >= 1, "{p}");
    assert!(p.to_string().starts_with("t.yaml:"), "{p}");
}

#[test]
fn unknown_key_is_refused_with_its_path() {
    let src = format!("{MINIMAL}planner:\n  threshold_deg: 50\n  treshold: 3\n");
    let p = syntax(load(&src));
    assert_eq!(p.at.line_col.map(|l| l.0), Some(4), "{p}");
    assert_eq!(p.key, "planner.treshold", "{p}");
    assert_eq!(
        p.message, "unknown key; did you mean `threshold_deg`?",
        "{p}"
    );
    let top = syntax(load(&format!("{MINIMAL}plates: 1\n")));
    assert_eq!(top.key, "plates", "{top}");
}

#[test]
fn missing_plate_and_missing_plate_keys_are_named() {
    let p = syntax(load("planner: {threshold_deg: 50}\n"));
    assert_eq!(
        p.to_string(),
        "t.yaml:1:1: plate: missing (a mapping is needed)"
    );
    let p = syntax(load(
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mu_table: 0.6, mu_finger: 0.3}\n",
    ));
    assert_eq!(
        p.to_string(),
        "t.yaml:1:8: plate.mass_kg: missing (a number is needed)"
    );
}

#[test]
fn wrong_type_points_at_the_value() {
    let p = syntax(load(
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: heavy, mu_table: 0.6, mu_finger: 0.3}\n",
    ));
    assert_eq!(p.at.line_col.map(|l| l.0), Some(1), "{p}");
    assert_eq!(p.key, "plate.mass_kg", "{p}");
    let p = syntax(load(&format!("{MINIMAL}planner: {{weights: [1, 1]}}\n")));
    assert!(p.key.starts_with("planner.weights"), "{p}");
    assert_eq!(p.message, "expected a list of 3, got 2 items");
}

#[test]
fn range_errors_are_all_reported_with_positions() {
    let src = "plate:\n  h_mm: -5\n  l_mm: 400\n  w_mm: 44\n  mass_kg: 0\n  mu_table: 2.5\n  mu_finger: 0.3\nplanner:\n  weights: [0, 0, 0]\n  threshold_deg: 90\n";
    let problems = invalid(load(src));
    let keys: Vec<&str> = problems.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(
        keys,
        [
            "plate.h_mm",
            "plate.mass_kg",
            "plate.mu_table",
            "planner.weights",
            "planner.threshold_deg"
        ]
    );
    let lines: Vec<usize> = problems.iter().map(|p| p.at.line_col.unwrap().0).collect();
    assert_eq!(lines, [2, 5, 6, 9, 10]);
    assert!(
        problems[0].to_string().starts_with("t.yaml:2:"),
        "{}",
        problems[0]
    );
    assert!(problems[3].message.contains("all be zero"));
    let neg = invalid(load(&format!(
        "{MINIMAL}planner: {{weights: [1, -1, 0], threshold_deg: 0}}\n"
    )));
    assert_eq!(neg.len(), 2);
    assert!(neg[0].message.contains("from 0 to"), "{}", neg[0]);
}

#[test]
fn impossible_plates_are_refused() {
    let off = invalid(load(
        &MINIMAL.replace("mu_finger: 0.3}", "mu_finger: 0.3, center_mm: [2000, 0]}"),
    ));
    assert_eq!(off[0].key, "plate.center_mm");
    assert!(off[0].message.contains("table"), "{}", off[0]);
    let com = invalid(load(
        &MINIMAL.replace("mu_finger: 0.3}", "mu_finger: 0.3, com: [100, 60]}"),
    ));
    assert_eq!(com[0].key, "plate.com");
    let bridle = invalid(load(&format!("{MINIMAL}pulley: {{bridle_mm: 150}}\n")));
    assert_eq!(bridle[0].key, "pulley.bridle_mm");
}

#[test]
fn com_and_hook_forms() {
    let s = load(&MINIMAL.replace(
        "mu_finger: 0.3}",
        "mu_finger: 0.3, com: quarter, hook: top_right}",
    ))
    .unwrap();
    assert_eq!(s.sim.plate.com, hoist_sim::Com::Quarter);
    assert_eq!(s.sim.plate.hook, hoist_sim::HookCorner::TopRight);
    let s = load(&MINIMAL.replace("mu_finger: 0.3}", "mu_finger: 0.3, com: [100, 22]}")).unwrap();
    assert_eq!(s.sim.plate.com, hoist_sim::Com::At { u: 0.1, v: 0.022 });
    let p = syntax(load(
        &MINIMAL.replace("mu_finger: 0.3}", "mu_finger: 0.3, com: middle}"),
    ));
    assert!(p.key.starts_with("plate.com"), "{p}");
}

#[test]
fn faults_parse_and_check() {
    let src = format!(
        "{MINIMAL}faults:\n  - grasp_slip: {{arm: right, grasp: 2, after_s: 1.5}}\n  - motion_fail: {{arm: left}}\n  - camera_outliers: {{fraction: 0.05}}\n  - rope_lost: {{at_s: 30}}\n"
    );
    let s = load(&src).unwrap();
    assert_eq!(s.sim.faults.len(), 4);
    assert_eq!(
        s.sim.faults[0],
        hoist_sim::Fault::GraspSlip {
            arm: hoist_robot::ArmId::Right,
            grasp: 2,
            after_s: 1.5,
            hold_n: 0.0
        }
    );
    let p = syntax(load(&format!(
        "{MINIMAL}faults:\n  - gremlins: {{at_s: 1}}\n"
    )));
    assert!(p.message.contains("gremlins"), "{p}");
    let bad = invalid(load(&format!(
        "{MINIMAL}faults:\n  - camera_outliers: {{fraction: 1.5}}\n"
    )));
    assert_eq!(bad[0].key, "faults[0].camera_outliers.fraction");
    assert_eq!(bad[0].at.line_col.map(|l| l.0), Some(3));
}

#[test]
fn set_overrides_apply_before_validation() {
    let s = load_set(
        MINIMAL,
        &[
            "planner.threshold_deg=55",
            "plate.com=quarter",
            "planner.weights=[1, 0, 0]",
        ],
    )
    .unwrap();
    assert_eq!(s.planner.threshold_deg, 55.0);
    assert_eq!(s.sim.plate.com, hoist_sim::Com::Quarter);
    assert_eq!(s.planner.weights, [1.0, 0.0, 0.0]);
    let bad = lines(load_set(MINIMAL, &["planner.threshold_deg=120"]));
    assert_eq!(
        bad,
        [
            "--set planner.threshold_deg=120: planner.threshold_deg: must be above 0 and below 90°, got 120"
        ]
    );
    let bad = lines(load_set(
        MINIMAL,
        &["planner.treshold_deg=5", "plate.mass_kg=heavy"],
    ));
    assert_eq!(
        bad,
        [
            "--set planner.treshold_deg=5: planner.treshold_deg: unknown key; did you mean `threshold_deg`?",
            "--set plate.mass_kg=heavy: plate.mass_kg: expected a number, got `heavy`",
        ]
    );
    for (set, needle) in [
        ("plate.mass_kg.value=3", "not a mapping"),
        ("nonsense", "KEY=VALUE"),
        ("obstacles.3.size_mm=[1,1,1]", "no item 3"),
    ] {
        match load_set(MINIMAL, &[set]) {
            Err(ScenarioError::Override {
                assignment,
                message,
            }) => {
                assert_eq!(assignment, set);
                assert!(message.contains(needle), "--set {set}: {message}");
            }
            other => panic!("--set {set}: expected an override error, got {other:?}"),
        }
    }
}

#[test]
fn expect_section_is_interpreted_and_checked() {
    let src = format!(
        "{MINIMAL}expect:\n  status: success\n  flipped: true\n  summary.max_hand_force_n: {{max: 30}}\n  summary.rope_drops: 0\n  nodes: {{Pull: success}}\n"
    );
    let e = load(&src).unwrap().expect.unwrap();
    assert_eq!(e.status.as_deref(), Some("success"));
    assert_eq!(e.fields.len(), 2);
    let report = serde_json::json!({
        "status": "success", "plate": {"flipped": true},
        "summary": {"max_hand_force_n": 31.5, "rope_drops": 0}
    });
    let fails = e.failures(&report, &|n| (n == "Pull").then(|| "SUCCESS".to_owned()));
    assert_eq!(fails.len(), 1, "{fails:?}");
    assert!(
        fails[0].contains("max_hand_force_n") && fails[0].contains("above the maximum 30"),
        "{fails:?}"
    );
    let bad = invalid(load(&format!(
        "{MINIMAL}expect:\n  speed: fast\n  summary.x: {{around: 3}}\n  status: maybe\n"
    )));
    let keys: Vec<&str> = bad.iter().map(|p| p.key.as_str()).collect();
    assert_eq!(keys, ["expect.speed", "expect.summary.x", "expect.status"]);
    assert_eq!(bad[0].at.line_col.map(|l| l.0), Some(3));
}

#[test]
fn substitutions_path_or_inline() {
    let s = load(&format!(
        "{MINIMAL}substitutions: rules.json\nplugins: [libx.so]\n"
    ))
    .unwrap();
    assert_eq!(
        s.substitutions,
        Some(Substitutions::File(Path::new("dir/rules.json").to_owned()))
    );
    assert_eq!(s.plugins, [Path::new("dir/libx.so")]);
    let inline = "substitutions:\n  TestNodeConfigs: {T: {return_status: SUCCESS}}\n  SubstitutionRules: {\"Pull*\": T}\n";
    assert!(matches!(
        load(&format!("{MINIMAL}{inline}")).unwrap().substitutions,
        Some(Substitutions::Inline(_))
    ));
    let bad = invalid(load(&format!("{MINIMAL}substitutions: {{Rules: {{}}}}\n")));
    assert!(
        bad.iter().any(|p| p.key == "substitutions.Rules"),
        "{bad:?}"
    );
}

#[test]
fn shipped_scenarios_hold_the_papers_table_one() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let cases = [
        ("acrylic", [0.3, 0.3, 0.04], 4.0, 0.5, 0.4, 50.0),
        ("stainless", [0.3, 0.4, 0.15], 6.0, 0.4, 0.1, 49.0),
        ("plywood", [0.5, 0.4, 0.044], 6.4, 0.6, 0.3, 57.0),
    ];
    for (name, [h, l, w], m, mu0, mu1, thr) in cases {
        let s = super::load(&root.join(format!("{name}.yaml")), &[]).unwrap();
        let p = &s.sim.plate;
        assert_eq!(
            (p.h, p.l, p.w, p.mass_kg, p.mu_table, p.mu_finger),
            (h, l, w, m, mu0, mu1),
            "{name}"
        );
        assert_eq!(p.com, hoist_sim::Com::Center);
        assert_eq!(s.planner.threshold_deg, thr, "{name}");
        assert!(s.tree.as_ref().unwrap().ends_with("flip_plate.xml"));
        let sim = s.build_sim().expect("the shipped world builds");
        assert!(
            sim.ground_truth().flat && sim.events().is_empty(),
            "{name}: {:?}",
            sim.events()
        );
    }
    assert_eq!(load_default(&[]).unwrap().sim.plate.mass_kg, 6.4);
}

#[test]
fn odd_documents_are_errors_not_panics() {
    let nan = MINIMAL.replace("mass_kg: 6.4", "mass_kg: .nan");
    let huge = MINIMAL.replace("h_mm: 500", "h_mm: 1e400");
    let alias = format!("{MINIMAL}planner: &p {{seed: 1}}\nsim: *p\n");
    for src in [
        "",
        "---",
        "[]",
        "plate: []",
        "plate: 5",
        "plate: {h_mm: 1}\n  bad indent",
        &nan,
        &huge,
        &alias,
        "\u{0}",
    ] {
        assert!(load(src).is_err(), "accepted {src:?}");
    }
    for set in [
        "plate=5",
        "=5",
        "plate.h_mm=",
        "faults.0.x=1",
        "planner.weights.7=1",
    ] {
        assert!(load_set(MINIMAL, &[set]).is_err(), "accepted --set {set}");
    }
}

#[test]
fn five_mistakes_give_five_located_messages() {
    // A wrong type, an unknown key, a NaN, a value out of range and a missing key (issue 16).
    let src = "plate:\n  h_mm: 500\n  l_mm: tall\n  w_mm: .nan\n  mass_kg: -2\nplanner:\n  treshold_deg: 50\n  goal_samples: 1000000000\n";
    assert_eq!(
        lines(load(src)),
        [
            "t.yaml:3:9: plate.l_mm: expected a number, got `tall`",
            "t.yaml:4:9: plate.w_mm: is NaN (not a number): a finite number is needed",
            "t.yaml:5:12: plate.mass_kg: must be above 0 and at most 200 kg, got -2",
            "t.yaml:7:3: planner.treshold_deg: unknown key; did you mean `threshold_deg`?",
            "t.yaml:8:17: planner.goal_samples: must be from 1 to 100000, got 1000000000",
        ]
    );
}

#[test]
fn friction_keys_are_optional_and_a_bad_mass_is_named() {
    // Issue 16 case 9: a negative mass without mu_table reported only "missing field mu_table".
    let p = lines(load(
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: -6.4}\n",
    ));
    assert_eq!(
        p,
        ["t.yaml:1:50: plate.mass_kg: must be above 0 and at most 200 kg, got -6.4"]
    );
    let s = load("plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\n").unwrap();
    assert_eq!((s.sim.plate.mu_table, s.sim.plate.mu_finger), (0.6, 0.3));
}

#[test]
fn huge_values_are_refused_where_they_are_written() {
    // Issue 16 cases 4 and 9: 1e9 forces and sizes were accepted or blamed on center_mm.
    let p = lines(load(&MINIMAL.replace("l_mm: 400", "l_mm: 1e9")));
    assert_eq!(
        p,
        ["t.yaml:1:26: plate.l_mm: must be from 10 to 3000 mm, got 1e9"]
    );
    let p = lines(load(&format!(
        "{MINIMAL}planner: {{push_force_max_n: 1e9, hand_force_max_n: 1e9, v_max_mm_s: 1e9}}\n"
    )));
    assert_eq!(p.len(), 3, "{p:?}");
    assert!(p.iter().all(|l| l.contains("got 1e9")), "{p:?}");
    // A plate too long for the table, placed by default: the plate is named, not center_mm.
    let p = invalid(load(&MINIMAL.replace("h_mm: 500", "h_mm: 2900")));
    assert_eq!(p.len(), 1, "{p:?}");
    assert_eq!(p[0].key, "plate");
    assert!(p[0].message.contains("give center_mm"), "{}", p[0]);
    let p = lines(load(&format!(
        "{MINIMAL}pulley: {{pin_mm: [1e12, 0, 2500]}}\n"
    )));
    assert_eq!(
        p,
        ["t.yaml:2:18: pulley.pin_mm: every value must be from -10000 to 10000 mm, got 1e12"]
    );
}

#[test]
fn show_fills_every_default_in_the_files_units() {
    let s = load(MINIMAL).unwrap();
    let text = super::show::to_yaml(&s).unwrap();
    for needle in [
        "threshold_deg: 50",
        "goal_samples: 300",
        "rate_hz: 240",
        "falls: 4",
        "pin_mm:",
        "- 580",
        "top_mm: 1094",
        "com: center",
        "hook: top_left",
        "center_mm:",
        "fov_deg:",
        "left_q_deg:",
    ] {
        assert!(text.contains(needle), "{needle} missing in\n{text}");
    }
    // The shown file loads to the same world.
    let again = load_str(&text, Path::new("shown.yaml"), Path::new("dir"), &[]).unwrap();
    let placed = s.sim.plate.default_center(&s.sim.layout);
    let shown = again.sim.plate.center.expect("center_mm shown");
    assert!((shown[0] - placed[0]).abs() < 1e-9 && (shown[1] - placed[1]).abs() < 1e-9);
    assert_eq!(
        hoist_sim::PlateSpec {
            center: None,
            ..again.sim.plate
        },
        s.sim.plate
    );
    assert_eq!(again.planner, s.planner);
    assert!((again.sim.layout.pulley_pin - s.sim.layout.pulley_pin).norm() < 1e-12);
}
