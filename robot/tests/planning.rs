//! Motion planning: RRT-Connect solves fixed transfer problems around the table and a tilted
//! plate on every seed tried, with collision-free edges; failures are named; straight lines stay
//! within 1 mm of the line and inside the limits; trajectories respect the speed limits.

use hoist_robot::{
    ArmId, Body, BodyKind, Joints, LineConfig, PlanError, PlanningScene, RrtConfig, SceneBox,
    rrt_connect, straight_line, time_parameterize, ur3e,
};
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

use crate::common::robot;

/// A rope grasp: TCP at `p`, approaching horizontally along `approach`, the rope (world z)
/// between the pads.
fn rope_grasp(p: Vector3<f64>, approach: Vector3<f64>) -> Isometry3<f64> {
    let z = approach.normalize();
    let y = Vector3::z();
    let x = y.cross(&z);
    Isometry3::from_parts(
        Translation3::from(p),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z])),
    )
}

fn free_ik_near(scene: &PlanningScene, arm: ArmId, pose: &Isometry3<f64>, seed: &Joints) -> Joints {
    let sols = scene.robot().ik_tcp(arm, pose);
    let mut free: Vec<Joints> = sols
        .iter()
        .map(|s| hoist_robot::ik::wrap_near(&s.q, seed))
        .filter(|q| scene.check(arm, q).is_ok())
        .collect();
    free.sort_by(|a, b| {
        hoist_robot::ik::joint_distance_sq(a, seed)
            .total_cmp(&hoist_robot::ik::joint_distance_sq(b, seed))
    });
    *free
        .first()
        .unwrap_or_else(|| panic!("{arm}: no free IK at {pose:?}"))
}

fn tilted_plate() -> SceneBox {
    SceneBox {
        pose: Isometry3::from_parts(
            Translation3::new(0.58, 0.3, 1.094 + 0.2),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 50f64.to_radians()),
        ),
        half_extents: Vector3::new(0.2, 0.25, 0.022),
    }
}

/// An obstacle between each arm's home and its rope grasps.
fn wall(arm: ArmId) -> SceneBox {
    let s = if arm == ArmId::Left { 1.0 } else { -1.0 };
    SceneBox::axis_aligned(
        Vector3::new(0.3, s * 0.2, 1.45),
        Vector3::new(0.2, 0.04, 0.25),
    )
}

/// The fixed transfer problems: (name, arm, plate?, wall?, start, goal).
type Problem = (&'static str, ArmId, bool, bool, Joints, Joints);

fn problems() -> Vec<Problem> {
    let mut scene = PlanningScene::new(robot());
    let mut out = Vec::new();
    for arm in ArmId::BOTH {
        let s = if arm == ArmId::Left { 1.0 } else { -1.0 };
        let home = *scene.joints(arm);
        let high = free_ik_near(
            &scene,
            arm,
            &rope_grasp(Vector3::new(0.25, 0.0, 1.7), Vector3::new(0.0, -s, 0.0)),
            &home,
        );
        let low = free_ik_near(
            &scene,
            arm,
            &rope_grasp(Vector3::new(0.25, 0.0, 1.35), Vector3::new(0.3, -s, 0.0)),
            &home,
        );
        let side = free_ik_near(
            &scene,
            arm,
            &rope_grasp(
                Vector3::new(0.35, s * 0.45, 1.3),
                Vector3::new(1.0, 0.0, 0.0),
            ),
            &home,
        );
        out.push(("home to high rope grasp", arm, false, false, home, high));
        out.push(("high to low rope grasp", arm, false, false, high, low));
        out.push(("low rope grasp to the side", arm, false, false, low, side));
        scene.set_plate(Some(tilted_plate()));
        if scene.check(arm, &low).is_ok() && scene.check(arm, &side).is_ok() {
            out.push(("around the tilted plate", arm, true, false, side, low));
        }
        scene.set_plate(None);
        // The same low grasp in every other collision-free IK branch: large joint motions.
        let pose = scene.robot().tcp_pose(arm, &low);
        for sol in &scene.robot().ik_tcp(arm, &pose) {
            let q = hoist_robot::ik::wrap_near(&sol.q, &low);
            if scene.check(arm, &q).is_ok() && hoist_robot::ik::joint_distance_sq(&q, &low) > 1.0 {
                out.push(("low rope grasp, other IK branch", arm, false, false, low, q));
            }
        }
        scene.set_obstacles(vec![wall(arm)]);
        if scene.check(arm, &home).is_ok() && scene.check(arm, &high).is_ok() {
            out.push((
                "home to high rope grasp past a wall",
                arm,
                false,
                true,
                home,
                high,
            ));
        }
        scene.set_obstacles(vec![]);
    }
    out
}

/// Every segment of `path` is free, checked at samples between which no point of the arm moves
/// more than 4 mm (a fifth of the planner's edge resolution).
fn assert_path_free(scene: &PlanningScene, arm: ArmId, path: &[Joints]) {
    let levers = *scene.robot().arm(arm).lever_arms();
    for w in path.windows(2) {
        let sweep: f64 = (0..6).map(|j| (w[1][j] - w[0][j]).abs() * levers[j]).sum();
        let n = (sweep / 0.004).ceil().max(1.0) as usize;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            let q: Joints = std::array::from_fn(|j| w[0][j] + (w[1][j] - w[0][j]) * t);
            assert_eq!(scene.check(arm, &q), Ok(()), "at {q:?}");
            assert!(ur3e::within_limits(&q, 1e-9));
        }
    }
}

#[test]
fn rrt_connect_solves_every_transfer_problem_on_every_seed() {
    let problems = problems();
    assert!(problems.len() >= 7, "{}", problems.len());
    assert!(
        problems.iter().any(|p| p.2),
        "a problem with the tilted plate"
    );
    let mut needed_a_tree = 0;
    for (name, arm, plate, walled, start, goal) in &problems {
        let mut scene = PlanningScene::new(robot());
        if *plate {
            scene.set_plate(Some(tilted_plate()));
        }
        if *walled {
            scene.set_obstacles(vec![wall(*arm)]);
        }
        for seed in 1..=4 {
            let cfg = RrtConfig {
                seed,
                ..RrtConfig::default()
            };
            let path = rrt_connect(&scene, *arm, start, goal, &cfg)
                .unwrap_or_else(|e| panic!("{name} ({arm}) seed {seed}: {e}"));
            assert_eq!(path.first(), Some(start));
            assert_eq!(path.last(), Some(goal));
            assert_path_free(&scene, *arm, &path);
            if path.len() > 2 {
                needed_a_tree += 1;
            }
            eprintln!("{name} ({arm}) seed {seed}: {} waypoints", path.len());
        }
    }
    // The set must exercise the trees, not only direct connections.
    assert!(
        needed_a_tree >= 20,
        "only {needed_a_tree} runs needed more than a straight segment"
    );
}

/// A goal set: the search ends at one of its goals, the path is free, and a goal in collision
/// among them is skipped rather than failing the search; with only such goals it fails.
#[test]
fn rrt_connect_to_a_goal_set_reaches_one_of_its_free_goals() {
    let problems = problems();
    let scene = PlanningScene::new(robot());
    let (name, arm, _, _, start, goal) = problems
        .iter()
        .find(|p| !p.2 && !p.3)
        .expect("a problem without plate or wall");
    // A configuration with the forearm in the table: the shoulder lift pointing down.
    let buried: Joints = [0.0, 1.2, 0.0, 0.0, 0.0, 0.0];
    assert!(
        scene.check(*arm, &buried).is_err(),
        "{name}: not in collision"
    );
    let goals = [buried, *goal, *start];
    let cfg = RrtConfig::default();
    let (path, k) = hoist_robot::rrt_connect_to_set(&scene, *arm, start, &goals[..2], &cfg)
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    assert_eq!(k, 1);
    assert_eq!(path.last(), Some(goal));
    assert_path_free(&scene, *arm, &path);
    // The start itself among the goals: reached without a tree.
    let (path, k) = hoist_robot::rrt_connect_to_set(&scene, *arm, start, &goals, &cfg).unwrap();
    assert!(k == 1 || k == 2, "{k}");
    assert_eq!(path.last(), Some(&goals[k]));
    assert!(hoist_robot::rrt_connect_to_set(&scene, *arm, start, &goals[..1], &cfg).is_err());
}

/// An arm that starts (or ends) 3 mm from an obstacle — as one does just after backing off a
/// rope or a plate — still gets out: the edges next to it are certified at a finer resolution
/// instead of asking 10 mm of clearance of every interior sample (which trapped such starts).
#[test]
fn rrt_connect_leaves_and_reaches_a_configuration_close_to_an_obstacle() {
    let (_, _, _, _, high, low) = problems()
        .into_iter()
        .find(|p| p.0 == "high to low rope grasp" && p.1 == ArmId::Left)
        .unwrap();
    let arm = ArmId::Left;
    let mut scene = PlanningScene::new(robot());
    // A wall across the approach, just in front of the fingers, moved until 3 mm away.
    let tcp = scene.robot().tcp_pose(arm, &high);
    let z = tcp.rotation * Vector3::z();
    let wall_at = |gap: f64| SceneBox {
        pose: Isometry3::from_parts(
            Translation3::from(tcp.translation.vector + z * (gap + 0.01)),
            tcp.rotation,
        ),
        half_extents: Vector3::new(0.08, 0.08, 0.01),
    };
    scene.set_obstacles(vec![wall_at(0.05)]);
    let c = scene.clearance_to(arm, &high, &[BodyKind::Obstacle]);
    scene.set_obstacles(vec![wall_at(0.05 - (c.distance - 0.003))]);
    let c = scene.clearance(arm, &high);
    assert!(
        (c.distance - 0.003).abs() < 5e-4 && c.other == Body::Obstacle { index: 0 },
        "{c:?}"
    );
    for seed in 1..=3 {
        let cfg = RrtConfig {
            seed,
            time_limit_s: Some(10.0),
            ..RrtConfig::default()
        };
        for (start, goal) in [(&high, &low), (&low, &high)] {
            let path = rrt_connect(&scene, arm, start, goal, &cfg)
                .unwrap_or_else(|e| panic!("seed {seed}: {e}"));
            assert_eq!((path.first(), path.last()), (Some(start), Some(goal)));
            assert_path_free(&scene, arm, &path);
        }
    }
}

#[test]
fn rrt_connect_is_reproducible_from_its_seed() {
    let (_, arm, _, _, start, goal) = problems().into_iter().find(|p| p.2).unwrap();
    let mut scene = PlanningScene::new(robot());
    scene.set_plate(Some(tilted_plate()));
    let cfg = RrtConfig {
        seed: 42,
        ..RrtConfig::default()
    };
    let a = rrt_connect(&scene, arm, &start, &goal, &cfg).unwrap();
    let b = rrt_connect(&scene, arm, &start, &goal, &cfg).unwrap();
    assert_eq!(a, b);
}

#[test]
fn rrt_connect_names_its_failures() {
    let scene = PlanningScene::new(robot());
    let home = *scene.joints(ArmId::Left);
    let folded = [0.94, 0.19, -2.8, -0.22, 0.4, 2.1];
    let cfg = RrtConfig::default();
    match rrt_connect(&scene, ArmId::Left, &folded, &home, &cfg) {
        Err(PlanError::StartInCollision(c)) => assert_eq!(&*c.link, "left_shoulder_link"),
        other => panic!("{other:?}"),
    }
    match rrt_connect(&scene, ArmId::Left, &home, &folded, &cfg) {
        Err(PlanError::GoalInCollision(c)) => {
            assert!(c.to_string().contains("left_wrist_1_link"), "{c}")
        }
        other => panic!("{other:?}"),
    }
    let mut beyond = home;
    beyond[2] = 3.5;
    assert!(matches!(
        rrt_connect(&scene, ArmId::Left, &home, &beyond, &cfg),
        Err(PlanError::OutsideLimits { which: "goal", .. })
    ));
    let (_, arm, plate, _, start, goal) = problems().into_iter().find(|p| p.2).unwrap();
    let mut scene = PlanningScene::new(robot());
    scene.set_plate(plate.then(tilted_plate));
    let tiny = RrtConfig {
        max_iterations: 1,
        ..RrtConfig::default()
    };
    match rrt_connect(&scene, arm, &start, &goal, &tiny) {
        Err(PlanError::IterationBudget { iterations: 1 }) => {}
        Ok(path) => assert_eq!(path.len(), 2, "only a direct path fits in one iteration"),
        other => panic!("{other:?}"),
    }
}

fn pull_start(scene: &PlanningScene, arm: ArmId) -> Joints {
    let s = if arm == ArmId::Left { 1.0 } else { -1.0 };
    free_ik_near(
        scene,
        arm,
        &rope_grasp(Vector3::new(0.25, 0.0, 1.68), Vector3::new(0.0, -s, 0.0)),
        scene.joints(arm),
    )
}

#[test]
fn straight_pull_stays_within_1_mm_and_the_limits() {
    let scene = PlanningScene::new(robot());
    for arm in ArmId::BOTH {
        let start = pull_start(&scene, arm);
        let from = scene.robot().tcp_pose(arm, &start);
        // Pull the rope 30 cm down and 5 cm toward the arm's side.
        let s = if arm == ArmId::Left { 1.0 } else { -1.0 };
        let goal = Isometry3::from_parts(
            (from.translation.vector + Vector3::new(0.0, s * 0.05, -0.3)).into(),
            from.rotation,
        );
        let cfg = LineConfig::default();
        let plan = straight_line(&scene, arm, &start, &goal, &cfg)
            .unwrap_or_else(|e| panic!("{arm}: {e}"));
        assert!(plan.max_deviation_m <= 0.001);
        let (a, b) = (from.translation.vector, goal.translation.vector);
        for q in &plan.path {
            assert!(ur3e::within_limits(q, 1e-9));
            let p = scene.robot().tcp_pose(arm, q).translation.vector;
            let t = ((p - a).dot(&(b - a)) / (b - a).norm_squared()).clamp(0.0, 1.0);
            assert!(
                (p - (a + (b - a) * t)).norm() <= 0.001 + 1e-9,
                "{arm}: off the line"
            );
            assert!(scene.check(arm, q).is_ok());
        }
        let end = scene.robot().tcp_pose(arm, plan.path.last().unwrap());
        assert!((end.translation.vector - b).norm() <= 0.001);
        // Consecutive waypoints are close: no branch flips.
        for w in plan.path.windows(2) {
            let jump = w[0]
                .iter()
                .zip(&w[1])
                .map(|(x, y)| (y - x).abs())
                .fold(0.0, f64::max);
            assert!(jump < 0.1, "{arm}: joint jump {jump}");
        }
        let traj = time_parameterize(&plan.path, 1.0).unwrap();
        assert_speeds_within_limits(&traj, 1.0);
    }
}

#[test]
fn straight_line_failures_say_where() {
    let scene = PlanningScene::new(robot());
    let start = pull_start(&scene, ArmId::Left);
    let from = scene.robot().tcp_pose(ArmId::Left, &start);
    // Far out of reach.
    let far = Isometry3::from_parts(
        (from.translation.vector + Vector3::new(0.9, 0.0, 0.0)).into(),
        from.rotation,
    );
    match straight_line(&scene, ArmId::Left, &start, &far, &LineConfig::default()) {
        Err(PlanError::LineLeavesWorkspace { s, .. }) => assert!(s > 0.0 && s < 1.0, "s {s}"),
        other => panic!("{other:?}"),
    }
    // Down through an obstacle across the line.
    let down = Isometry3::from_parts(
        (from.translation.vector - Vector3::new(0.0, 0.0, 0.25)).into(),
        from.rotation,
    );
    let mut blocked = scene.clone();
    blocked.set_obstacles(vec![SceneBox::axis_aligned(
        from.translation.vector - Vector3::new(0.0, 0.0, 0.15),
        Vector3::new(0.2, 0.2, 0.02),
    )]);
    assert!(straight_line(&scene, ArmId::Left, &start, &down, &LineConfig::default()).is_ok());
    match straight_line(&blocked, ArmId::Left, &start, &down, &LineConfig::default()) {
        Err(PlanError::LineInCollision { s, collision }) => {
            assert_eq!(collision.other, Body::Obstacle { index: 0 }, "{collision}");
            assert!(s > 0.3 && s < 0.6, "s {s}");
        }
        other => panic!("{other:?}"),
    }
}

fn assert_speeds_within_limits(traj: &hoist_robot::JointTrajectory, scale: f64) {
    // Sampled densely within every segment, where the spline peaks.
    for w in traj.points.windows(2) {
        let h = w[1].time_s - w[0].time_s;
        let m = 200;
        for k in 0..=m {
            let (_, qd) = traj.sample(w[0].time_s + h * k as f64 / m as f64).unwrap();
            for (j, v) in qd.iter().enumerate() {
                let limit = ur3e::MAX_JOINT_SPEED[j] * scale;
                assert!(
                    v.abs() <= limit * (1.0 + 1e-6),
                    "joint {j}: {v} rad/s > {limit}"
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(crate::common::proptest_config(64))]

    #[test]
    fn timed_paths_respect_speed_limits_and_pass_their_waypoints(
        path in proptest::collection::vec(proptest::array::uniform6(-3.0f64..3.0), 2..8),
        scale in 0.1f64..1.0,
    ) {
        let traj = time_parameterize(&path, scale).unwrap();
        assert_speeds_within_limits(&traj, scale);
        prop_assert_eq!(traj.points.first().unwrap().qd, [0.0; 6]);
        prop_assert_eq!(traj.points.last().unwrap().qd, [0.0; 6]);
        for (p, q) in traj.points.iter().zip(&path) {
            prop_assert_eq!(&p.q, q);
        }
        prop_assert!(traj.points.windows(2).all(|w| w[1].time_s > w[0].time_s));
    }
}

#[test]
fn nearest_free_ik_says_why_a_pose_cannot_be_taken() {
    let scene = PlanningScene::new(robot());
    let seed = *scene.joints(ArmId::Left);
    let far = Isometry3::translation(2.0, 0.0, 1.5);
    assert_eq!(
        hoist_robot::nearest_free_ik(&scene, ArmId::Left, &far, &seed),
        Err(PlanError::NoIk)
    );
    let down = UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI);
    let in_table = Isometry3::from_parts(Translation3::new(0.3, 0.3, 1.08), down);
    match hoist_robot::nearest_free_ik(&scene, ArmId::Left, &in_table, &seed) {
        Err(PlanError::AllIkInCollision(c)) => assert_eq!(c.other, Body::Table, "{c}"),
        other => panic!("{other:?}"),
    }
    let above = Isometry3::from_parts(Translation3::new(0.3, 0.3, 1.3), down);
    let q = hoist_robot::nearest_free_ik(&scene, ArmId::Left, &above, &seed).unwrap();
    assert!(scene.check(ArmId::Left, &q).is_ok());
    let t = scene.robot().tcp_pose(ArmId::Left, &q);
    assert!((t.translation.vector - above.translation.vector).norm() < 1e-9);
}
