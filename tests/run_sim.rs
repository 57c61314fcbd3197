//! `hoist run` on the simulator with the generic skills: the report's numbers are what the
//! physics measured (tilt from the hook's rise, hand force through the tackle, a rope drop when
//! the hand lets go), the scenario's planner settings reach the tree's blackboard, and every
//! way a run can fail still writes its report and trace with the reason.

use std::path::Path;

use hoist_robot::{ArmId, Layout, Robot};

use crate::support::{hoist, repo};

fn run_report(args: &[&str]) -> (i32, String, serde_json::Value) {
    let dir = tempfile::tempdir().expect("tmp");
    let report = dir.path().join("report.json");
    let mut all: Vec<&str> = args.to_vec();
    let report_s = report.to_string_lossy().into_owned();
    all.extend(["--report", &report_s]);
    let (code, out, err) = hoist(&all);
    let text = std::fs::read_to_string(&report)
        .unwrap_or_else(|e| panic!("no report ({e}); exit {code}\n{out}{err}"));
    let json = serde_json::from_str(&text).expect("the report is JSON");
    (code, format!("{out}{err}"), json)
}

fn num(r: &serde_json::Value, path: &str) -> f64 {
    hoist::scenario::expect::lookup(r, path)
        .and_then(|v| v.as_f64())
        .unwrap_or_else(|| panic!("{path} is not a number in {r:#}"))
}

/// `goal_deg` of the node named `name` in a tree file.
fn goal_deg(tree: &Path, name: &str) -> [f64; 6] {
    let text = std::fs::read_to_string(tree).expect("tree");
    let doc = roxmltree::Document::parse(&text).expect("XML");
    let node = doc
        .descendants()
        .find(|n| n.attribute("name") == Some(name))
        .unwrap_or_else(|| panic!("no node {name}"));
    let v: Vec<f64> = node
        .attribute("goal_deg")
        .expect("goal_deg")
        .split(';')
        .map(|x| x.parse::<f64>().expect("a number").to_radians())
        .collect();
    v.try_into().expect("six joints")
}

#[test]
fn basic_pull_tree_grasps_at_the_rope() {
    // The hard-coded joints are IK solutions for the default layout: if the layout moves,
    // the tree must follow.
    let layout = Layout::default();
    let robot = Robot::new(layout.clone()).expect("robot");
    let g = layout.guide_sheave;
    let tree = repo().join("trees/basic_pull.xml");
    for (name, z) in [("to_rope", 1.6), ("pull", 1.4)] {
        let tcp = robot.tcp_pose(ArmId::Left, &goal_deg(&tree, name));
        let p = tcp.translation.vector;
        let err = (p - nalgebra::Vector3::new(g.x, g.y, z)).norm();
        assert!(
            err < 1e-3,
            "{name}: the grasp centre is at {p}, {err} m off the rope"
        );
    }
}

#[test]
fn pulling_the_rope_tilts_the_plate_as_the_tackle_says() {
    let (code, out, r) = run_report(&["run", "trees/basic_pull.xml", "--quiet"]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(r["status"], "success");
    assert_eq!(r["run"]["backend"], "sim");
    assert_eq!(r["run"]["scenario"], "plywood");
    assert!(num(&r, "plate.initial_tilt_deg").abs() < 0.1, "{r:#}");
    // 200 mm of rope over 4 falls raise the hook 50 mm: asin(50/500) = 5.74° (less the
    // bridle's and the rope's stretch).
    let tilt = num(&r, "plate.final_tilt_deg");
    assert!((tilt - 5.74).abs() < 0.5, "tilt {tilt}");
    assert_eq!(r["plate"]["flipped"], false);
    // Half the plate's weight on the hook, over the tackle: 31.4 N / Σ0.95^k ≈ 8.9 N, plus
    // capstan friction over the guide; peaks while the plate starts to move.
    let held = r["blackboard"]["pull_force_n"]
        .as_f64()
        .expect("ReadWrench output");
    assert!((8.5..12.0).contains(&held), "wrist force {held}");
    let max = num(&r, "summary.max_hand_force_n");
    assert!(max >= held && max < 30.0, "max {max}");
    assert_eq!(num(&r, "summary.rope_drops"), 0.0);
    assert!(num(&r, "summary.sim_time_s") > 3.0);
    assert!(r["pulls"].as_array().is_some_and(|p| p.is_empty()));
    assert_eq!(r["blackboard"]["holding"], true);
}

#[test]
fn letting_go_of_the_loaded_rope_drops_the_plate_and_says_so() {
    // The fixture includes trees/basic_pull.xml, outside its own directory: allowed by name.
    let (code, out, r) = run_report(&[
        "run",
        "tests/fixtures/run/pull_and_release.xml",
        "--allow-path",
        "trees",
        "--quiet",
    ]);
    assert_eq!(code, 0, "{out}");
    assert_eq!(num(&r, "summary.rope_drops"), 1.0);
    assert!(num(&r, "plate.final_tilt_deg").abs() < 0.5, "{r:#}");
    let events = r["events"].as_array().expect("events");
    let drop = events
        .iter()
        .find(|e| e["event"] == "rope_drop")
        .expect("a rope_drop event");
    assert!(drop["tilt_deg"].as_f64().unwrap_or(0.0) > 4.0, "{drop}");
}

#[test]
fn same_seed_same_run() {
    let (_, _, a) = run_report(&["run", "trees/basic_pull.xml", "--quiet", "--seed", "3"]);
    let (_, _, b) = run_report(&["run", "trees/basic_pull.xml", "--quiet", "--seed", "3"]);
    for path in [
        "plate",
        "summary.max_hand_force_n",
        "summary.sim_time_s",
        "events",
    ] {
        assert_eq!(
            hoist::scenario::expect::lookup(&a, path),
            hoist::scenario::expect::lookup(&b, path),
            "{path}"
        );
    }
    assert_eq!(a["run"]["seed"], 3);
}

#[test]
fn planner_settings_reach_the_root_blackboard() {
    let (code, out, r) = run_report(&[
        "run",
        "tests/fixtures/run/planner_keys.xml",
        "--quiet",
        "--set",
        "planner.threshold_deg=55",
        "--set",
        "planner.weights=[1, 0, 0]",
        "--seed",
        "7",
    ]);
    assert_eq!(code, 0, "{out}\n{r:#}");
    let bb = &r["blackboard"];
    assert_eq!(bb["threshold_deg"], 55.0);
    assert_eq!(bb["weights"], "1;0;0");
    assert_eq!(bb["seed"], 7);
    // Sleep msec="{@v_max_mm_s}": 30 ms of virtual time.
    assert!(
        (num(&r, "summary.sim_time_s") - 0.03).abs() < 0.011,
        "{r:#}"
    );
    // Without the override the script's check fails, with its node named.
    let (code, _, r) = run_report(&["run", "tests/fixtures/run/planner_keys.xml", "--quiet"]);
    assert_eq!(code, 1);
    assert_eq!(r["failure"]["node"], "scalars");
}

#[test]
fn a_motion_with_no_path_fails_with_the_reason() {
    let (code, out, r) = run_report(&["run", "tests/fixtures/run/into_the_table.xml", "--quiet"]);
    assert_eq!(code, 1, "{out}");
    assert_eq!(r["failure"]["node"], "dive");
    let reason = r["failure"]["reason"].as_str().unwrap_or_default();
    assert!(
        reason.contains("left arm: no path to the goal") && reason.contains("in collision"),
        "{reason}"
    );
}

#[test]
fn the_time_limit_fails_the_run_in_virtual_time() {
    let (code, out, r) = run_report(&[
        "run",
        "tests/fixtures/run/sleep_forever.xml",
        "--quiet",
        "--set",
        "sim.time_limit_s=5",
    ]);
    assert_eq!(code, 1, "{out}");
    let reason = r["failure"]["reason"].as_str().unwrap_or_default();
    assert!(reason.starts_with("time limit"), "{reason}");
    assert!((num(&r, "summary.sim_time_s") - 5.0).abs() < 0.05, "{r:#}");
}

#[test]
fn bad_input_exits_2_and_still_writes_report_and_trace() {
    let dir = tempfile::tempdir().expect("tmp");
    let trace = dir.path().join("trace.jsonl");
    let trace_s = trace.to_string_lossy().into_owned();
    // A tree that does not load.
    let (code, out, r) = run_report(&[
        "run",
        "tests/fixtures/invalid/unknown_node.xml",
        "--trace",
        &trace_s,
        "--quiet",
    ]);
    assert_eq!(code, 2, "{out}");
    assert!(
        out.contains("unknown_node.xml:3:5: unknown node ID"),
        "{out}"
    );
    assert_eq!(r["status"], "failure");
    assert!(
        r["failure"]["reason"]
            .as_str()
            .unwrap_or_default()
            .contains("unknown node ID"),
        "{r:#}"
    );
    assert!(trace.exists(), "the trace is written too");
    // A scenario value out of range, named with its key.
    let (code, out, r) = run_report(&[
        "run",
        "trees/basic_pull.xml",
        "--set",
        "planner.threshold_deg=95",
    ]);
    assert_eq!(code, 2, "{out}");
    assert!(out.contains("planner.threshold_deg"), "{out}");
    assert!(
        r["failure"]["reason"]
            .as_str()
            .unwrap_or_default()
            .contains("planner.threshold_deg")
    );
    // The real back end needs its robot file.
    let (code, _, err) = hoist(&["run", "trees/basic_pull.xml", "--backend", "ur3e"]);
    assert_eq!(code, 2);
    assert!(err.contains("--robot"), "{err}");
    // An unreachable controller is a failed run (exit 1), not bad input.
    // Ports nobody listens on: bound for a moment by the OS's choice, then closed.
    let [left_port, right_port] = {
        let bind = || std::net::TcpListener::bind("127.0.0.1:0").expect("an ephemeral port");
        let (a, b) = (bind(), bind());
        let port = |l: &std::net::TcpListener| l.local_addr().expect("address").port();
        [port(&a), port(&b)]
    };
    let arm = |p: u16, y: f64, roll: f64| {
        format!(
            "{{host: 127.0.0.1, ports: {{rtde: {p}, secondary: {p}, realtime: {p}, dashboard: {p}, gripper: {p}}}, base: {{xyz_mm: [0, {y}, 1610.5], rpy_deg: [{roll}, 0, 0]}}}}"
        )
    };
    let robot = dir.path().join("robot.yaml");
    std::fs::write(
        &robot,
        format!(
            "arms:\n  left: {}\n  right: {}\nsettings: {{connect_timeout_ms: 200}}\n",
            arm(left_port, 258.5, -135.0),
            arm(right_port, -258.5, 135.0)
        ),
    )
    .expect("write");
    let robot_s = robot.to_string_lossy().into_owned();
    let (code, out, r) = run_report(&[
        "run",
        "trees/basic_pull.xml",
        "--backend",
        "ur3e",
        "--robot",
        &robot_s,
        "--quiet",
    ]);
    assert_eq!(code, 1, "{out}");
    assert_eq!(r["status"], "failure");
}

#[test]
fn the_console_table_shows_the_outcome() {
    let (code, out, err) = hoist(&["run", "trees/basic_pull.xml"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("plate: tilt 0.0° → 5."), "{out}");
    assert!(out.contains("rope drops 0"), "{out}");
    assert!(
        out.trim_end().ends_with("trees/basic_pull.xml: success"),
        "{out}"
    );
}
