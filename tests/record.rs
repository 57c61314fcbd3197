//! `hoist run --record FILE.rrd`: without the `rerun` feature the flag is refused; with it, a
//! short simulated run (trees/basic_pull.xml) is recorded and read back with rerun's own
//! reader — the arm links, the plate, the rope, each node's lane and the plots are there, the
//! time line spans the run, and the last values are the report's.

use crate::support::hoist;

#[cfg(not(feature = "rerun"))]
#[test]
fn record_needs_the_rerun_feature() {
    let dir = tempfile::tempdir().expect("tmp");
    let rrd = dir.path().join("run.rrd");
    let (code, out, err) = hoist(&[
        "run",
        "trees/basic_pull.xml",
        "--quiet",
        "--record",
        &rrd.to_string_lossy(),
    ]);
    assert_eq!(code, 2, "{out}{err}");
    assert!(
        err.contains("--record needs hoist built with the `rerun` feature"),
        "{err}"
    );
    assert!(!rrd.exists(), "nothing is recorded");
}

#[cfg(feature = "rerun")]
#[test]
fn a_recorded_run_reads_back_with_its_entities_over_the_whole_run() {
    use hoist::record::{Recording, STATE_PERIOD_S, TREE};
    use hoist_robot::{ArmId, Layout, Robot};
    use re_sdk_types::archetypes::{Scalars, StateChange};
    use re_sdk_types::components::{Scalar, Text};

    let dir = tempfile::tempdir().expect("tmp");
    let rrd = dir.path().join("run.rrd");
    let report = dir.path().join("report.json");
    let (code, out, err) = hoist(&[
        "run",
        "trees/basic_pull.xml",
        "--quiet",
        "--record",
        &rrd.to_string_lossy(),
        "--report",
        &report.to_string_lossy(),
    ]);
    assert_eq!(code, 0, "{out}{err}");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).expect("report")).expect("JSON");
    assert!(
        r["warnings"].as_array().is_some_and(|w| w.is_empty()),
        "{r:#}"
    );

    let db = Recording::load(&rrd).expect("the recording loads");
    assert_eq!(db.application_id, "hoist");
    let paths = db.entity_paths();
    let robot = Robot::new(Layout::default()).expect("robot");
    let mut want: Vec<String> = ArmId::BOTH
        .iter()
        .flat_map(|&arm| {
            robot
                .arm(arm)
                .links()
                .iter()
                .map(move |l| format!("/world/robot/{}/{}", arm.name(), l.name))
        })
        .collect();
    want.extend(
        [
            "/world",
            "/world/table",
            "/world/plate",
            "/world/plate/box",
            "/world/rope/pulling",
            "/world/rope/tackle",
            "/world/camera",
            "/tree_log",
            "/plots/tilt_deg",
            "/plots/hand_force_n/left",
        ]
        .map(String::from),
    );
    for e in &want {
        assert!(paths.contains(e), "{e} missing from {paths:?}");
    }
    // One lane per node, nested as the tree is: the sequence, and its five children under it.
    let lanes: Vec<&String> = paths
        .iter()
        .filter(|p| p.starts_with(&format!("/{TREE}/")))
        .collect();
    assert_eq!(lanes.len(), 6, "{lanes:?}");
    let grasp = "/tree/0_basic_pull/3_grasp";
    assert!(lanes.iter().any(|l| *l == grasp), "{lanes:?}");

    // The time line spans the run: from the start to the simulated time the report gives,
    // with a step every STATE_PERIOD_S (and one at the end).
    let (start_s, end_s) = db.time_range_s().expect("time line");
    let sim_time_s = r["summary"]["sim_time_s"].as_f64().expect("sim time");
    assert!(start_s.abs() < 1e-9, "{start_s}");
    assert!((end_s - sim_time_s).abs() < 1e-6, "{end_s} vs {sim_time_s}");
    let steps = db.rows("/world/plate");
    // Ticks woken early by a timer may stretch the gaps a little beyond the period.
    let at_most = (sim_time_s / STATE_PERIOD_S).ceil() as usize + 1;
    assert!(
        steps <= at_most && steps * 5 >= at_most * 4,
        "{steps} steps, at most {at_most}"
    );

    // The last values are the run's end: the tilt the report measured, the nodes' results.
    let last_tilt = db
        .latest::<Scalar>("/plots/tilt_deg", &Scalars::descriptor_scalars())
        .expect("tilt");
    let final_tilt = r["plate"]["final_tilt_deg"].as_f64().expect("tilt");
    assert!(
        (last_tilt[0].0.0 - final_tilt).abs() < 1e-9,
        "{last_tilt:?}"
    );
    assert!(final_tilt > 5.0, "the pull tilted the plate");
    for lane in [grasp, "/tree/0_basic_pull"] {
        let state = db
            .latest::<Text>(lane, &StateChange::descriptor_state())
            .unwrap_or_else(|| panic!("no state in {lane}"));
        assert_eq!(state[0].as_str(), "SUCCESS", "{lane}");
    }
}
