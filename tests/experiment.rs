//! `hoist experiment paper`, reduced: one plate, two runs per goal figure, each run lifting only
//! to 25° (one pulling action), on two jobs. Checks that every table and figure is written and
//! that its numbers are sane: counts, distances and forces of the runs, the paper's columns as
//! the data file has them, the goal statistics the weights should produce, and the tumbling
//! ablations' constraints.

use std::path::Path;

use hoist::experiment::paper::PaperTables;
use serde_json::Value;

use crate::support::hoist;

fn read_json(dir: &Path, name: &str) -> Value {
    let path = dir.join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// The SVG parses as XML and has at least `dots` filled circles.
fn check_svg(dir: &Path, name: &str, dots: usize) {
    let path = dir.join(name);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let doc = roxmltree::Document::parse(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(doc.root_element().tag_name().name(), "svg", "{name}");
    let circles = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "circle")
        .count();
    assert!(
        circles >= dots,
        "{name}: {circles} circles, expected ≥ {dots}"
    );
}

#[test]
fn a_reduced_paper_experiment_writes_sane_tables_and_figures() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path();
    let out_arg = out.to_str().unwrap();
    let (code, stdout, stderr) = hoist(&[
        "experiment",
        "paper",
        "--out",
        out_arg,
        "--plates",
        "acrylic",
        "--figure-plate",
        "acrylic",
        "--runs",
        "2",
        "--jobs",
        "2",
        "--set",
        "planner.threshold_deg=25",
    ]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(stdout.contains("### ω = [0, 0, 1]"), "{stdout}");
    // One line per finished run on stderr (not a terminal: no bar).
    assert!(stderr.contains("[9/9] "), "{stderr}");
    for name in [
        "table2.md",
        "table3.md",
        "table4.md",
        "goals.md",
        "tumbling.md",
        "report.md",
    ] {
        assert!(out.join(name).is_file(), "{name} missing");
    }
    let paper = PaperTables::load().unwrap();
    let limit = 30.0; // the scenario's hand_force_max_n

    // Table II: four settings, one acrylic row each, the paper's numbers beside ours.
    let t2 = read_json(out, "table2.json");
    let settings = t2["settings"].as_array().unwrap();
    assert_eq!(settings.len(), 4);
    let mut w111_actions = 0.0;
    for s in settings {
        let w: Vec<f64> = s["weights"].as_array().unwrap().iter().map(f).collect();
        let row = &s["rows"][0];
        assert_eq!(row["plate"], "acrylic");
        assert_eq!(row["runs"], 1);
        assert_eq!(row["reached"], 1, "{row}");
        let ours = &row["ours"];
        let (l, r) = (f(&ours["actions"]["left"]), f(&ours["actions"]["right"]));
        assert!(l + r >= 1.0, "{w:?}: no action: {ours}");
        for arm in ["left", "right"] {
            if f(&ours["actions"][arm]) == 0.0 {
                assert!(ours["avg_distance_mm"][arm].is_null(), "{ours}");
                continue;
            }
            let d = f(&ours["avg_distance_mm"][arm]);
            let force = f(&ours["avg_force_n"][arm]);
            assert!(d > 10.0 && d < 2000.0, "{w:?} {arm}: distance {d} mm");
            assert!(
                force > 0.5 && force <= limit,
                "{w:?} {arm}: force {force} N"
            );
        }
        assert!(f(&ours["max_hand_force_n"]) <= limit, "{ours}");
        // Our total average of one plate is the mean of its two arms.
        assert!((f(&s["total_average"]["actions"]) - (l + r) / 2.0).abs() < 1e-9);
        let cell = paper.cell([w[0], w[1], w[2]], "acrylic").unwrap();
        assert_eq!(row["paper"], serde_json::to_value(cell).unwrap());
        let total = &paper.setting([w[0], w[1], w[2]]).unwrap().total_average;
        assert_eq!(
            f(&s["paper_total_average"]["avg_distance_mm"]),
            total.avg_distance_mm
        );
        if w == [1.0, 1.0, 1.0] {
            w111_actions = l + r;
        }
        if w == [0.0, 0.0, 1.0] {
            // The paper's Table II, ω = [0, 0, 1], acrylic board: L4, R5, (283.86, 257.14) mm.
            assert_eq!(row["paper"]["actions"], serde_json::json!([4, 5]));
            assert_eq!(f(&row["paper"]["avg_distance_mm"][1]), 257.14);
        }
    }

    // Table III: the ω = [1, 1, 1] run's actions, the paper's five beside them.
    let t3 = read_json(out, "table3.json");
    let plate = &t3["plates"][0];
    let actions = plate["actions"].as_array().unwrap();
    assert_eq!(actions.len() as f64, w111_actions);
    assert_eq!(plate["paper"].as_array().unwrap().len(), 5);
    assert_eq!(f(&plate["paper"][0]["distance_mm"]), 443.64);
    for a in actions {
        assert!(
            f(&a["distance_mm"]) > 10.0 && f(&a["force_n"]) <= limit,
            "{a}"
        );
        assert!(f(&a["planning_s"]) > 0.0, "{a}");
        assert!(f(&a["tilt_after_deg"]) > 20.0, "{a}");
    }

    // Table IV: the parts add up; the paper's whole action takes 4.59–6.66 s.
    let t4 = read_json(out, "table4.json");
    let mut pulls = 0;
    for arm in ["left", "right"] {
        let t = &t4["plates"][0]["ours"][arm];
        pulls += t["pulls"].as_u64().unwrap();
        if t["pulls"] == 0 {
            continue;
        }
        let parts = f(&t["initial_grasps_s"]) + f(&t["init_goal_s"]) + f(&t["motion_s"]);
        assert!((parts - f(&t["total_s"])).abs() < 1e-9, "{t}");
        assert!(f(&t["total_s"]) > 0.0 && f(&t["total_s"]) < 60.0, "{t}");
    }
    assert_eq!(pulls as f64, w111_actions);
    let range = &t4["paper_action_range_s"];
    assert!((f(&range[0]) - 4.59).abs() < 1e-9 && (f(&range[1]) - 6.66).abs() < 1e-9);

    // Figs. 8–10: every pulling action's goal; ω = [0, 1, 0] (load only) keeps the rope
    // nearer vertical than ω = [1, 0, 0] (length only).
    let goals = read_json(out, "goals.json");
    let figs = goals.as_array().unwrap();
    assert_eq!(figs.len(), 4);
    let tilt = |fig: &Value| {
        let st = &fig["stats"];
        let n = |arm: &str| st[arm]["goals"].as_u64().unwrap() as f64;
        let t = |arm: &str| st[arm]["mean_rope_tilt_deg"].as_f64().unwrap_or(0.0);
        (t("left") * n("left") + t("right") * n("right")) / (n("left") + n("right"))
    };
    for fig in figs {
        assert_eq!(fig["runs"], 2, "{fig}");
        let goals = fig["goals"].as_array().unwrap();
        assert!(goals.len() >= 2, "{}", fig["figure"]);
        for g in goals {
            let z = f(&g["goal_mm"][2]);
            assert!(z > 1094.0 && z < 2500.0, "{g}");
        }
        let stem = match fig["figure"].as_str().unwrap() {
            "8" => "fig08_goals_w100",
            "9" => "fig09_goals_w010",
            "10a" => "fig10a_goals_w001",
            _ => "fig10b_goals_w001_obstacle",
        };
        // Each goal is a dot in both views.
        check_svg(out, &format!("{stem}.svg"), 2 * goals.len());
    }
    assert!(figs[3]["obstacle"].is_object());
    assert!(
        tilt(&figs[1]) < tilt(&figs[0]),
        "rope tilt with ω = [0,1,0]: {}°, with [1,0,0]: {}°",
        tilt(&figs[1]),
        tilt(&figs[0])
    );

    // Figs. 12–14: the constraints do what they say.
    let tumbling = read_json(out, "tumbling.json");
    let figs = tumbling.as_array().unwrap();
    assert_eq!(figs.len(), 3);
    let panel = |fig: usize, row: usize| &figs[fig]["rows"][row]["panels"][0];
    for fig in figs {
        assert_eq!(fig["rows"].as_array().unwrap().len(), 4);
        check_svg(out, fig["file"].as_str().unwrap(), 10);
    }
    let both = panel(0, 0);
    assert!(both["error"].is_null(), "{both}");
    assert!(f(&both["max_step_mm"]) <= 30.0 + 1e-6, "{both}");
    assert!(f(&both["max_turn_deg"]) <= 20.0 + 1e-6, "{both}");
    assert!(f(&both["max_push_force_n"]) <= 30.0 + 1e-6, "{both}");
    let speed_only = panel(0, 1);
    assert!(f(&speed_only["max_step_mm"]) <= 30.0 + 1e-6, "{speed_only}");
    let neither = panel(0, 3);
    assert!(
        f(&neither["max_step_mm"]) > 30.0 || f(&neither["max_turn_deg"]) > 20.0,
        "{neither}"
    );
    let mu = panel(2, 0);
    assert_eq!(f(&mu["variant"]["mu_finger"]), 0.05);

    // The index: every run with its report on disk.
    let index = read_json(out, "experiment.json");
    let runs = index["runs"].as_array().unwrap();
    // Table II 4 + figures 4 × 2, of which 3 are Table II's seed-1 runs.
    assert_eq!(runs.len(), 9);
    for r in runs {
        assert_eq!(r["status"], "success", "{r}");
        let report = read_json(out, r["report"].as_str().unwrap());
        assert_eq!(report["status"], "success");
        assert_eq!(report["run"]["seed"], r["seed"], "{r}");
    }
}

#[test]
fn bad_options_exit_2_with_a_clear_message() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().to_str().unwrap().to_owned();
    let cases: [(&[&str], &str); 5] = [
        (&["--runs", "0"], "--runs must be at least 1"),
        (
            &["--plates", "acrylic,nosuch"],
            "plate 'nosuch': no scenario file",
        ),
        (
            &["--set", "planner.seed=3"],
            "--set planner.seed: the experiment sets this itself",
        ),
        (
            &["--tree", "trees/none.xml"],
            "trees/none.xml: no such tree file",
        ),
        (&["--set", "plate.mass_kg=-1"], "plate.mass_kg"),
    ];
    for (extra, message) in cases {
        let mut args = vec!["experiment", "paper", "--out", &out, "--quiet"];
        args.extend_from_slice(extra);
        let (code, stdout, stderr) = hoist(&args);
        assert_eq!(code, 2, "{extra:?}: {stdout}{stderr}");
        assert!(stderr.contains(message), "{extra:?}: {stderr}");
    }
    // Nothing ran: no run reports.
    assert!(!dir.path().join("runs").exists());
}
