//! The simulator through the Backend trait, with the URDF arms: trajectories in virtual time and
//! their checks, the 2F-85's timing, grasping and pulling the rope with a real arm, the wrist
//! wrench, injected faults, and determinism.

use hoist_robot::{
    ArmId, Backend, BackendError, GripperCommand, JointTrajectory, Joints, MotionState, Robot,
    SharedBackend, TrajectoryPoint, time_parameterize,
};
use hoist_sim::{Fault, Sim, SimConfig, SimEvent};
use nalgebra::{Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

fn sim(cfg: SimConfig) -> Sim {
    Sim::new(cfg).unwrap()
}

fn line(from: Joints, to: Joints, duration: f64) -> JointTrajectory {
    JointTrajectory {
        points: vec![
            TrajectoryPoint {
                time_s: 0.0,
                q: from,
                qd: [0.0; 6],
            },
            TrajectoryPoint {
                time_s: duration,
                q: to,
                qd: [0.0; 6],
            },
        ],
    }
}

fn run_until_done(s: &mut Sim, arm: ArmId) -> MotionState {
    for _ in 0..10_000 {
        s.advance(0.01).unwrap();
        let st = s.motion_state(arm).unwrap();
        if !matches!(st, MotionState::Running { .. }) {
            return st;
        }
    }
    panic!("motion did not end");
}

/// Left-arm joints that put the grasp centre at `at` with the rope (vertical) along the pads'
/// width: fingers close along world x, approach towards −y.
fn rope_grasp_q(robot: &Robot, seed: &Joints, at: Point3<f64>) -> Joints {
    let r = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
        Vector3::x(),
        Vector3::z(),
        -Vector3::y(),
    ]));
    let pose = Isometry3::from_parts(
        Translation3::from(at.coords),
        UnitQuaternion::from_rotation_matrix(&r),
    );
    robot
        .ik_tcp(ArmId::Left, &pose)
        .nearest(seed)
        .expect("the rope is in reach")
}

fn move_joints(s: &mut Sim, arm: ArmId, to: Joints) {
    let from = s.joint_state(arm).unwrap().q;
    let traj = time_parameterize(&[from, to], 0.5).unwrap();
    s.execute(arm, traj).unwrap();
    assert_eq!(run_until_done(s, arm), MotionState::Succeeded);
}

#[test]
fn trajectories_run_in_virtual_time_and_bad_ones_are_rejected() {
    let mut s = sim(SimConfig::default());
    let arm = ArmId::Right;
    let home = s.joint_state(arm).unwrap().q;
    let mut goal = home;
    goal[0] += 0.5;
    goal[5] -= 0.5;
    let traj = line(home, goal, 2.0);
    let rejected = |s: &mut Sim, t: JointTrajectory| match s.execute(arm, t) {
        Err(BackendError::TrajectoryRejected { reason, .. }) => reason,
        other => panic!("expected a rejection, got {other:?}"),
    };
    let mut off = goal;
    off[1] += 0.01;
    assert!(rejected(&mut s, line(off, goal, 2.0)).contains("starts"));
    assert!(rejected(&mut s, line(home, goal, 0.1)).contains("speed"));
    let mut far = home;
    far[2] = 3.5;
    assert!(rejected(&mut s, line(home, far, 20.0)).contains("exceeds"));
    assert!(rejected(&mut s, JointTrajectory::default()).contains("no waypoints"));
    let mut back = line(home, goal, 2.0);
    back.points.push(TrajectoryPoint {
        time_s: 1.0,
        q: goal,
        qd: [0.0; 6],
    });
    assert!(rejected(&mut s, back).contains("increase"));
    assert_eq!(s.motion_state(arm).unwrap(), MotionState::Idle);

    s.execute(arm, traj.clone()).unwrap();
    s.advance(0.5).unwrap();
    let js = s.joint_state(arm).unwrap();
    let (want, _) = traj.sample(0.5).unwrap();
    assert!((js.q[0] - want[0]).abs() < 1e-9 && js.q[0] > home[0]);
    assert!(
        matches!(s.motion_state(arm).unwrap(), MotionState::Running { elapsed_s, .. } if (elapsed_s - 0.5).abs() < 1e-6)
    );
    assert_eq!(run_until_done(&mut s, arm), MotionState::Succeeded);
    assert!((s.now_s() - 2.0).abs() < 0.02, "ended at {}", s.now_s());
    assert_eq!(s.joint_state(arm).unwrap().q, goal);

    // Halt stops the arm where it is.
    s.execute(arm, line(goal, home, 2.0)).unwrap();
    s.advance(1.0).unwrap();
    s.halt(arm).unwrap();
    let stopped = s.joint_state(arm).unwrap().q;
    s.advance(1.0).unwrap();
    assert_eq!(s.joint_state(arm).unwrap().q, stopped);
    assert_eq!(s.motion_state(arm).unwrap(), MotionState::Halted);
    assert!(stopped[0] < goal[0] && stopped[0] > home[0]);
}

#[test]
fn gripper_closes_on_nothing_at_the_2f85_speed() {
    let mut s = sim(SimConfig::default());
    let arm = ArmId::Right;
    assert!(matches!(
        s.gripper(
            arm,
            GripperCommand {
                width_m: 0.0,
                speed_m_s: 0.5,
                force_n: 100.0
            }
        ),
        Err(BackendError::Gripper { .. })
    ));
    s.gripper(arm, GripperCommand::close()).unwrap();
    s.advance(0.3).unwrap();
    let g = s.gripper_state(arm).unwrap();
    assert!(
        g.moving && (g.width_m - (0.085 - 0.15 * 0.3)).abs() < 0.002,
        "{g:?}"
    );
    s.advance(0.5).unwrap();
    let g = s.gripper_state(arm).unwrap();
    assert!(!g.moving && g.width_m == 0.0 && !g.object_detected, "{g:?}");
}

#[test]
fn a_real_arm_grasps_and_pulls_the_rope_and_feels_it() {
    let cfg = SimConfig::default();
    let robot = Robot::new(cfg.layout.clone()).unwrap();
    let mut s = sim(cfg);
    let guide = s.config().layout.guide_sheave;
    let home = s.joint_state(ArmId::Left).unwrap().q;
    let high = rope_grasp_q(&robot, &home, Point3::new(guide.x, guide.y, 1.6));
    move_joints(&mut s, ArmId::Left, high);
    s.gripper(ArmId::Left, GripperCommand::close()).unwrap();
    s.advance(0.8).unwrap();
    let g = s.gripper_state(ArmId::Left).unwrap();
    assert!(
        g.object_detected && (g.width_m - 0.01).abs() < 1e-6,
        "{g:?}"
    );
    assert!(s.crane().grip(ArmId::Left).is_some());
    // Pull 20 cm down: rope comes over the guide, the plate's hook takes load.
    let low = rope_grasp_q(&robot, &high, Point3::new(guide.x, guide.y, 1.4));
    let before = s.crane().pulled();
    move_joints(&mut s, ArmId::Left, low);
    s.advance(1.0).unwrap();
    let pulled = s.crane().pulled() - before;
    assert!((pulled - 0.2).abs() < 0.02, "pulled {pulled}");
    let gt = s.ground_truth();
    assert!(gt.hook_tension_n > 20.0, "{gt:?}");
    // The wrist feels the rope pulling up towards the guide, as strong as the hand force.
    let w = s.wrench(ArmId::Left).unwrap();
    assert!(
        w.force.z > 0.9 * w.force.norm() && (w.force.norm() - gt.hand_force_n[0]).abs() < 1e-6,
        "{w:?}"
    );
    assert!(w.force.norm() > 0.2 * gt.hook_tension_n, "{w:?} {gt:?}");
    assert!(
        !s.events()
            .iter()
            .any(|e| matches!(e, SimEvent::ArmContact { .. })),
        "{:?}",
        s.events()
    );
}

#[test]
fn faults_fire_as_scheduled() {
    let cfg = SimConfig {
        faults: vec![
            Fault::MotionFail {
                arm: ArmId::Right,
                motion: 2,
                at_fraction: 0.5,
            },
            Fault::ProtectiveStop {
                arm: ArmId::Left,
                at_s: 3.0,
            },
        ],
        ..SimConfig::default()
    };
    let mut s = sim(cfg);
    let arm = ArmId::Right;
    let home = s.joint_state(arm).unwrap().q;
    let mut goal = home;
    goal[0] += 0.3;
    s.execute(arm, line(home, goal, 1.0)).unwrap();
    assert_eq!(run_until_done(&mut s, arm), MotionState::Succeeded);
    s.execute(arm, line(goal, home, 1.0)).unwrap();
    let st = run_until_done(&mut s, arm);
    assert!(
        matches!(&st, MotionState::Failed { reason } if reason.contains("motion_fail")),
        "{st:?}"
    );
    let q = s.joint_state(arm).unwrap().q;
    assert!((q[0] - (home[0] + 0.15)).abs() < 0.01, "stopped at {q:?}");
    assert!(s.check().is_ok());
    s.advance(3.0).unwrap();
    assert_eq!(
        s.check(),
        Err(BackendError::ProtectiveStop { arm: ArmId::Left })
    );
    assert!(s.execute(ArmId::Left, line(home, home, 1.0)).is_err());
    let kinds: Vec<String> = s
        .events()
        .iter()
        .filter_map(|e| match e {
            SimEvent::Fault { kind, .. } => Some(kind.clone()),
            _ => None,
        })
        .collect();
    assert_eq!(kinds, ["motion_fail", "protective_stop"]);
}

/// A scripted run: grasp with the left arm, pull, let a grasp slip, capture a frame.
fn scripted(seed: u64) -> (String, Vec<f64>) {
    let cfg = SimConfig {
        seed,
        faults: vec![Fault::GraspSlip {
            arm: ArmId::Left,
            grasp: 1,
            after_s: 1.5,
            hold_n: 4.0,
        }],
        ..SimConfig::default()
    };
    let robot = Robot::new(cfg.layout.clone()).unwrap();
    let mut s = sim(cfg);
    let guide = s.config().layout.guide_sheave;
    let home = s.joint_state(ArmId::Left).unwrap().q;
    let high = rope_grasp_q(&robot, &home, Point3::new(guide.x, guide.y, 1.6));
    move_joints(&mut s, ArmId::Left, high);
    s.gripper(ArmId::Left, GripperCommand::close()).unwrap();
    s.advance(0.8).unwrap();
    move_joints(
        &mut s,
        ArmId::Left,
        rope_grasp_q(&robot, &high, Point3::new(guide.x, guide.y, 1.35)),
    );
    s.advance(2.0).unwrap();
    // The slipping grip holds 4 N at most: the rope slid through it and the plate sank back.
    let gt = s.ground_truth();
    assert!(gt.holding[0] && gt.hand_force_n[0] <= 4.0 + 1e-6, "{gt:?}");
    assert!(
        gt.tilt_deg < s.stats().max_tilt_deg - 1.0,
        "{gt:?} {:?}",
        s.stats()
    );
    let cloud = s.point_cloud().unwrap();
    let state = format!("{:?}\n{:?}", s.ground_truth(), s.events());
    (
        state,
        cloud.points.iter().flat_map(|p| [p.x, p.y, p.z]).collect(),
    )
}

#[test]
fn same_seed_same_run_and_a_slipping_grasp_lowers_the_plate() {
    let (a, cloud_a) = scripted(5);
    let (b, cloud_b) = scripted(5);
    assert_eq!(a, b);
    assert_eq!(cloud_a, cloud_b);
    let (_, cloud_c) = scripted(6);
    assert_ne!(cloud_a, cloud_c, "another seed, other noise");
    assert!(a.contains("GraspSlip"), "{a}");
}

#[test]
fn the_sim_is_a_shared_backend() {
    let shared: SharedBackend =
        std::sync::Arc::new(std::sync::Mutex::new(sim(SimConfig::default())));
    let mut b = shared.lock().unwrap();
    assert_eq!(b.name(), "sim");
    b.advance(0.1).unwrap();
    assert!((b.now_s() - 0.1).abs() < 1e-9);
}

#[test]
fn an_arm_driven_into_the_table_is_recorded() {
    let cfg = SimConfig::default();
    let robot = Robot::new(cfg.layout.clone()).unwrap();
    let mut s = sim(cfg);
    assert!(
        s.events().is_empty(),
        "the home pose touches something: {:?}",
        s.events()
    );
    let home = s.joint_state(ArmId::Left).unwrap().q;
    // The home TCP points down 20 cm above the table: lower it to 1 cm below the top.
    let mut pose = robot.tcp_pose(ArmId::Left, &home);
    pose.translation.z = s.config().layout.table.top_z - 0.01;
    let q = robot.ik_tcp(ArmId::Left, &pose).nearest(&home).unwrap();
    move_joints(&mut s, ArmId::Left, q);
    let hit: Vec<_> = s
        .events()
        .iter()
        .filter_map(|e| match e {
            SimEvent::ArmContact {
                arm, link, touched, ..
            } => Some((*arm, link.clone(), *touched)),
            _ => None,
        })
        .collect();
    assert!(
        hit.iter()
            .any(|(arm, _, t)| *arm == ArmId::Left && *t == hoist_sim::Touched::Table),
        "{hit:?}"
    );
}

/// An arm that comes within a fraction of a millimetre of the table — inside rapier's contact
/// prediction distance — without touching it is not a collision; one more millimetre down is.
#[test]
fn an_arm_just_short_of_the_table_is_no_contact() {
    let cfg = SimConfig::default();
    let robot = std::sync::Arc::new(Robot::new(cfg.layout.clone()).unwrap());
    let mut s = sim(cfg);
    let home = s.joint_state(ArmId::Left).unwrap().q;
    let scene = hoist_robot::PlanningScene::new(robot.clone());
    let gap = scene
        .clearance_to(ArmId::Left, &home, &[hoist_robot::BodyKind::Table])
        .distance;
    let lowered = |by: f64| {
        let mut pose = robot.tcp_pose(ArmId::Left, &home);
        pose.translation.z -= by;
        robot.ik_tcp(ArmId::Left, &pose).nearest(&home).unwrap()
    };
    let contacts = |s: &Sim| {
        s.events()
            .iter()
            .filter(|e| matches!(e, SimEvent::ArmContact { .. }))
            .count()
    };
    move_joints(&mut s, ArmId::Left, lowered(gap - 0.0001));
    s.advance(0.5).unwrap();
    assert_eq!(contacts(&s), 0, "{:?}", s.events());
    move_joints(&mut s, ArmId::Left, lowered(gap + 0.005));
    assert!(contacts(&s) >= 1, "{:?}", s.events());
}

#[test]
fn taking_a_freed_hand_back_to_its_arm_is_no_collision() {
    let mut s = sim(SimConfig::default());
    let p = s.tcp(ArmId::Left);
    s.set_free_hand(ArmId::Left, Some(Box::new(move |_| p)));
    s.advance(0.2).unwrap();
    s.set_free_hand(ArmId::Left, None);
    s.advance(0.2).unwrap();
    // The base re-enters the world on its mount: that is not a contact to report.
    assert!(s.events().is_empty(), "{:?}", s.events());
}
