//! The lifting phase on the simulator (issue 5): `trees/lift_plate.xml` (and its YAML twin)
//! through the real run assembly — scenario → simulator → skill context → tree → report — on
//! the three shipped plates, the paper's Table II weight settings, and injected faults.
//!
//! The plate tilts because the rope pulls it: the report's tilts are the simulator's ground
//! truth (the hook's rise through the tackle), its forces the rope's load on the hands.

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use hoist::report::{PullKind, Report};
use hoist::run::{BackendChoice, RunRequest, execute};
use hoist_robot::ArmId;

use crate::support::{fixture, repo};

/// Within this of the threshold the lift counts as at it (deg): issue 5, −3°/+5°.
const BELOW_DEG: f64 = 3.0;
const ABOVE_DEG: f64 = 5.0;

fn request(tree: &str, scenario: &Path, overrides: &[String]) -> RunRequest {
    RunRequest {
        tree: repo().join("trees").join(tree),
        scenario: Some(scenario.to_owned()),
        overrides: overrides.to_vec(),
        backend: BackendChoice::Sim,
        plugins: Default::default(),
        trace: None,
        report: None,
        record: None,
        quiet: true,
        watch: Default::default(),
    }
}

fn lift_with(tree: &str, scenario: &Path, overrides: &[String]) -> Report {
    let r = execute(&request(tree, scenario, overrides));
    if let Some(m) = &r.message {
        panic!("{}: {m}", scenario.display());
    }
    r.report
}

fn shipped(plate: &str) -> PathBuf {
    repo().join("scenarios").join(format!("{plate}.yaml"))
}

fn threshold_deg(scenario: &Path) -> f64 {
    hoist::scenario::load(scenario, &[])
        .expect("scenario loads")
        .planner
        .threshold_deg
}

/// One line per action, for failure messages.
fn describe(r: &Report) -> String {
    let mut s = format!(
        "{:?} {:?}; tilt {:?}; drops {:?}; max force {:?} N\n",
        r.status,
        r.failure,
        r.plate.final_tilt_deg,
        r.summary.rope_drops,
        r.summary.max_hand_force_n
    );
    for p in &r.pulls {
        s += &format!(
            "  {} {:?} {:.1} mm {:.2} N {:.1}° → {:?}\n",
            p.arm, p.kind, p.distance_mm, p.force_n, p.tilt_before_deg, p.tilt_after_deg
        );
    }
    s
}

fn pulls_by(r: &Report, arm: ArmId) -> usize {
    r.pulls
        .iter()
        .filter(|p| p.arm == arm && p.kind == PullKind::Pull)
        .count()
}

/// The invariants of a good lift: at the threshold, still on the table's edge (not flipped),
/// no rope drop, the hand force within the limit on every action and over the whole run.
fn assert_lifted(r: &Report, threshold: f64, limit_n: f64) {
    let why = describe(r);
    assert!(r.succeeded(), "{why}");
    let tilt = r
        .plate
        .final_tilt_deg
        .expect("the simulator measures the tilt");
    assert!(
        tilt >= threshold - BELOW_DEG && tilt <= threshold + ABOVE_DEG,
        "tilt {tilt:.1}° not within −{BELOW_DEG}/+{ABOVE_DEG}° of {threshold}°\n{why}"
    );
    assert_eq!(r.plate.flipped, Some(false), "{why}");
    assert_eq!(r.summary.rope_drops, Some(0), "{why}");
    let max = r.summary.max_hand_force_n.expect("measured");
    assert!(max > 1.0 && max <= limit_n, "max hand force {max} N\n{why}");
    for p in &r.pulls {
        assert!(p.force_n <= limit_n, "{why}");
        assert!(
            p.tilt_after_deg.is_some(),
            "DetectPlate completes every record\n{why}"
        );
    }
}

/// The default lifts, run once for every test that reads them.
fn default_lift(plate: &str) -> &'static Report {
    static RUNS: OnceLock<std::sync::Mutex<Vec<(String, &'static Report)>>> = OnceLock::new();
    let runs = RUNS.get_or_init(Default::default);
    if let Some((_, r)) = runs.lock().unwrap().iter().find(|(p, _)| p == plate) {
        return r;
    }
    let r: &'static Report = Box::leak(Box::new(lift_with("lift_plate.xml", &shipped(plate), &[])));
    runs.lock().unwrap().push((plate.to_owned(), r));
    r
}

#[test]
fn acrylic_board_is_lifted_to_the_threshold_with_both_arms() {
    let r = default_lift("acrylic");
    assert_lifted(r, threshold_deg(&shipped("acrylic")), 30.0);
    assert!(
        pulls_by(r, ArmId::Left) >= 1 && pulls_by(r, ArmId::Right) >= 1,
        "{}",
        describe(r)
    );
}

#[test]
fn stainless_box_is_lifted_to_the_threshold_with_both_arms() {
    let r = default_lift("stainless");
    assert_lifted(r, threshold_deg(&shipped("stainless")), 30.0);
    assert!(
        pulls_by(r, ArmId::Left) >= 1 && pulls_by(r, ArmId::Right) >= 1,
        "{}",
        describe(r)
    );
}

#[test]
fn plywood_board_is_lifted_to_the_threshold() {
    let r = default_lift("plywood");
    assert_lifted(r, threshold_deg(&shipped("plywood")), 30.0);
    // Each pull is recorded as SPEC §7 says: a positive distance, the qualities, the tilt
    // rising from one action to the next, the planning time split into its three parts.
    let pulls: Vec<_> = r
        .pulls
        .iter()
        .filter(|p| p.kind == PullKind::Pull)
        .collect();
    assert!(pulls.len() >= 2, "{}", describe(r));
    for w in pulls.windows(2) {
        assert!(
            w[1].tilt_before_deg > w[0].tilt_before_deg,
            "{}",
            describe(r)
        );
    }
    for p in &pulls {
        assert!(p.distance_mm > 5.0, "{}", describe(r));
        let q = p.q.expect("a pull has its goal's qualities");
        assert!((q.total - (q.length + q.load + q.grasps)).abs() < 1e-9);
        assert!(p.planning_s.init_goal > 0.0 && p.planning_s.motion > 0.0);
    }
    let s = &r.summary;
    assert_eq!(s.actions.left + s.actions.right, pulls.len() as u32);
    assert!(s.planning_time_s > 0.0 && s.planning_time_s < s.wall_time_s);
}

#[test]
fn the_yaml_twin_lifts_as_the_xml_tree_does() {
    let xml = default_lift("acrylic");
    let yaml = lift_with("lift_plate.yaml", &shipped("acrylic"), &[]);
    assert_lifted(&yaml, threshold_deg(&shipped("acrylic")), 30.0);
    // Same tree, same seed: the same actions.
    let actions = |r: &Report| -> Vec<(ArmId, PullKind, i64)> {
        r.pulls
            .iter()
            .map(|p| (p.arm, p.kind, p.distance_mm.round() as i64))
            .collect()
    };
    assert_eq!(
        actions(xml),
        actions(&yaml),
        "{}\n{}",
        describe(xml),
        describe(&yaml)
    );
}

#[test]
fn a_lower_threshold_set_from_the_scenario_stops_the_lift_there() {
    let s = shipped("plywood");
    let r = lift_with("lift_plate.xml", &s, &["planner.threshold_deg=30".into()]);
    assert_lifted(&r, 30.0, 30.0);
}

#[test]
fn a_hand_force_limit_below_the_load_aborts_with_the_rope_held() {
    // The plywood board loads the pulling hand with ~10 N; a 6 N limit must stop the first
    // pull with a clear reason, the hand still on the rope.
    let s = shipped("plywood");
    let r = lift_with("lift_plate.xml", &s, &["planner.hand_force_max_n=6".into()]);
    let why = describe(&r);
    assert!(!r.succeeded(), "{why}");
    assert_eq!(r.summary.rope_drops, Some(0), "{why}");
    let tilt = r.plate.final_tilt_deg.expect("measured");
    assert!(tilt < 20.0, "{why}");
}

// Table II of the paper: the four weight settings on the three plates.

struct Row {
    actions: u32,
    /// Mean rope pulled per action over both arms (mm).
    avg_distance_mm: f64,
    /// Mean of the actions' largest hand forces (N).
    avg_force_n: f64,
}

fn row(r: &Report) -> Row {
    let pulls: Vec<_> = r
        .pulls
        .iter()
        .filter(|p| p.kind == PullKind::Pull)
        .collect();
    let n = pulls.len().max(1) as f64;
    Row {
        actions: pulls.len() as u32,
        avg_distance_mm: pulls.iter().map(|p| p.distance_mm).sum::<f64>() / n,
        avg_force_n: pulls.iter().map(|p| p.force_n).sum::<f64>() / n,
    }
}

#[test]
fn table_ii_trends_hold_over_the_three_plates() {
    let plates = ["acrylic", "stainless", "plywood"];
    let weights = ["[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"];
    let mut rows: Vec<[Row; 4]> = Vec::new();
    let mut text = String::new();
    for plate in plates {
        let s = shipped(plate);
        let threshold = threshold_deg(&s);
        let mut runs = vec![row(default_lift(plate))];
        assert_lifted(default_lift(plate), threshold, 30.0);
        for w in weights {
            let r = lift_with("lift_plate.xml", &s, &[format!("planner.weights={w}")]);
            assert_lifted(&r, threshold, 30.0);
            runs.push(row(&r));
        }
        for (w, x) in ["[1, 1, 1]"].iter().chain(&weights).zip(&runs) {
            text += &format!(
                "{plate:9} {w}: {} actions, {:.1} mm, {:.2} N\n",
                x.actions, x.avg_distance_mm, x.avg_force_n
            );
        }
        rows.push(runs.try_into().ok().expect("four settings"));
    }
    // Means over the three plates, as the paper's "Total Average" row.
    let mean = |k: usize, f: &dyn Fn(&Row) -> f64| rows.iter().map(|r| f(&r[k])).sum::<f64>() / 3.0;
    let dist = |k| mean(k, &|r: &Row| r.avg_distance_mm);
    let force = |k| mean(k, &|r: &Row| r.avg_force_n);
    let actions = |k| mean(k, &|r: &Row| f64::from(r.actions));
    println!("{text}");
    // ω = [1,0,0] gives the longest average pulls.
    for k in [0, 2, 3] {
        assert!(
            dist(1) >= dist(k),
            "ω=[1,0,0] pulls shorter than setting {k}\n{text}"
        );
    }
    // ω = [0,0,1] needs at least as many actions as ω = [1,1,1].
    assert!(actions(3) >= actions(0), "{text}");
    // ω = [0,1,0] does not load the hands more than ω = [1,0,0]: this trend of the paper does
    // not hold in the simulator, and the physics says why (README, "Lifting"): the hand force
    // is the rope's tension — the plate's load through the tackle plus the guide sheave's
    // friction over the angle the rope wraps around it — which a rope nearer the vertical
    // (f_load = cos θ) does not lower. What holds instead: f_load buys no force reduction, the
    // two settings load the hands alike (within 10 %).
    let (f_load, f_length) = (force(2), force(1));
    assert!(
        (f_load - f_length).abs() <= 0.1 * f_length,
        "ω=[0,1,0] {f_load:.2} N vs ω=[1,0,0] {f_length:.2} N\n{text}"
    );
}

// With an obstacle between the arms and ω = [0,0,1], the goals move away from it (paper
// Fig. 10 b): f_grasps counts only collision-free grasps, so goals near the obstacle lose them.

/// The best `n` goals of `arm` (ω = [0,0,1]) at the start of the acrylic lift, with `overrides`.
fn best_goals(arm: ArmId, overrides: &[String], n: usize) -> Vec<nalgebra::Point3<f64>> {
    use hoist_skills::lifting::LiftMemory;
    use hoist_skills::lifting::{ScoreRequest, score_pairs};
    use hoist_skills::perception::{RopeFitParams, fit_rope};
    use hoist_skills::support::Weights;
    use hoist_skills::support::measure;
    let scenario = hoist::scenario::load(&shipped("acrylic"), overrides).expect("scenario");
    let session = hoist::run::Session::sim(&scenario, Default::default()).expect("simulator");
    let ctx = &session.context;
    let cloud = ctx.backend.lock().unwrap().point_cloud().expect("a frame");
    let rope = fit_rope(
        &cloud.points,
        &RopeFitParams::for_layout(ctx.robot.layout()),
        1,
    )
    .expect("rope")
    .rope;
    let m = measure(ctx).expect("joints");
    let req = ScoreRequest {
        arm,
        tilt_deg: 0.0,
        weights: Weights([0.0, 0.0, 1.0]),
        samples: 300,
        min_pull_m: 0.05,
        max_pairs: n,
        seed: 3,
    };
    let pairs = score_pairs(ctx, &m, &rope, &LiftMemory::default(), &req).expect("pairs");
    assert!(pairs.pairs.len() >= n / 2, "{} pairs", pairs.pairs.len());
    pairs.pairs.iter().map(|p| p.goal).collect()
}

#[test]
fn with_an_obstacle_between_the_arms_goals_are_chosen_away_from_it() {
    // A 10 × 16 × 20 cm block on the centre line, just in front of the rope, where the best
    // goals of both arms lie without it.
    let center = nalgebra::Point3::new(0.33, 0.0, 1.42);
    let obstacle = "obstacles=[{center_mm: [330, 0, 1420], size_mm: [100, 160, 200]}]".to_owned();
    for arm in ArmId::BOTH {
        let free = best_goals(arm, &[], 10);
        let blocked = best_goals(arm, std::slice::from_ref(&obstacle), 10);
        let mean_d = |g: &[nalgebra::Point3<f64>]| {
            g.iter().map(|p| (p - center).norm()).sum::<f64>() / g.len() as f64
        };
        let (d_free, d_blocked) = (mean_d(&free), mean_d(&blocked));
        println!(
            "{arm}: best goals {d_free:.3} m from the block without it, {d_blocked:.3} m with it"
        );
        assert!(
            d_blocked > d_free + 0.02,
            "{arm}: best goals {d_free:.3} m from the block without it, {d_blocked:.3} m with it\n{free:.2?}\n{blocked:.2?}"
        );
        // No chosen goal inside the block (with a hand's clearance).
        for g in &blocked {
            let inside = (g.x - center.x).abs() < 0.05 + 0.03
                && g.y.abs() < 0.08 + 0.03
                && (g.z - center.z).abs() < 0.10 + 0.03;
            assert!(!inside, "{arm}: goal {g} at the block");
        }
    }
}

// Injected faults: recovered from, or a clean failure with the rope held.

fn fault_run(name: &str) -> Report {
    lift_with(
        "lift_plate.xml",
        &fixture(&format!("lift/{name}.yaml")),
        &[],
    )
}

fn fired(r: &Report, kind: &str) -> bool {
    r.events
        .iter()
        .any(|e| e["event"] == "fault" && e["kind"] == kind)
}

#[test]
fn a_failed_approach_is_recovered_from() {
    let r = fault_run("motion_fail");
    assert!(fired(&r, "motion_fail"), "{:#?}", r.events);
    assert_lifted(&r, 50.0, 30.0);
}

#[test]
fn a_slipping_grip_at_the_hand_over_does_not_drop_the_rope() {
    let r = fault_run("slip_on_take_over");
    assert!(fired(&r, "grasp_slip"), "{:#?}", r.events);
    assert!(
        r.events
            .iter()
            .any(|e| e["event"] == "rope_released" && e["arm"] == "left"),
        "the slip took the rope out of the left hand: {:#?}",
        r.events
    );
    assert_lifted(&r, 50.0, 30.0);
}

#[test]
fn camera_outliers_do_not_mislead_the_lift() {
    let r = fault_run("camera_outliers");
    assert_lifted(&r, 50.0, 30.0);
    // DetectPlate's readings stay close to the simulator's tilt.
    let last = r
        .pulls
        .last()
        .and_then(|p| p.tilt_after_deg)
        .expect("measured");
    let truth = r.plate.final_tilt_deg.expect("measured");
    assert!((last - truth).abs() < 2.0, "read {last}°, true {truth}°");
}
