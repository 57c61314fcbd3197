//! Collision checks with configurations known to collide and to be free: table, frame, other
//! arm, self, a tilted plate, obstacles, the gripper opening, the margin; and agreement between
//! the boolean check and the clearance query.

use std::sync::Arc;

use hoist_robot::{ArmId, Body, BodyKind, Joints, PlanningScene, SceneBox};
use nalgebra::{Isometry3, Rotation3, Translation3, UnitQuaternion, Vector3};
use proptest::prelude::*;

use crate::common::robot;

fn scene() -> PlanningScene {
    PlanningScene::new(robot())
}

/// A TCP pose at `p` approaching along `approach`, closing along world x.
fn tcp_pose(p: Vector3<f64>, approach: Vector3<f64>) -> Isometry3<f64> {
    let z = approach.normalize();
    let x = (Vector3::x() - z * z.x).normalize();
    let y = z.cross(&x);
    Isometry3::from_parts(
        Translation3::from(p),
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z])),
    )
}

/// The first collision-free IK solution for the TCP at `pose`, if any.
fn free_ik(scene: &PlanningScene, arm: ArmId, pose: &Isometry3<f64>) -> Option<Joints> {
    scene
        .robot()
        .ik_tcp(arm, pose)
        .iter()
        .map(|s| s.q)
        .find(|q| scene.check(arm, q).is_ok())
}

/// The 45°-tilted plate of these tests: 500 × 400 × 44 mm, centred at (0.45, 0.35, 1.3).
fn tilted_plate() -> SceneBox {
    SceneBox {
        pose: Isometry3::from_parts(
            Translation3::new(0.45, 0.35, 1.3),
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), 45f64.to_radians()),
        ),
        half_extents: Vector3::new(0.2, 0.25, 0.022),
    }
}

fn plate_normal() -> Vector3<f64> {
    tilted_plate().pose.rotation * Vector3::z()
}

#[test]
fn home_configurations_are_free() {
    let s = scene();
    for arm in ArmId::BOTH {
        assert_eq!(s.check(arm, s.joints(arm)), Ok(()), "{arm}");
        assert!(s.clearance(arm, s.joints(arm)).distance > 0.02);
    }
    assert_eq!(
        s.check_both(s.joints(ArmId::Left), s.joints(ArmId::Right)),
        Ok(())
    );
}

#[test]
fn hand_below_the_table_top_hits_the_table() {
    let s = scene();
    let pose = tcp_pose(Vector3::new(0.3, 0.3, 1.08), -Vector3::z());
    let sols = s.robot().ik_tcp(ArmId::Left, &pose);
    assert!(!sols.is_empty());
    for sol in &sols {
        let hits = s.collisions(ArmId::Left, &sol.q);
        assert!(
            hits.iter()
                .any(|c| c.other == Body::Table && c.link.contains("pad")),
            "{:?}: {hits:?}",
            sol.q
        );
    }
    // 10 cm higher the same hand is clear of the table.
    let up = tcp_pose(Vector3::new(0.3, 0.3, 1.25), -Vector3::z());
    let q = free_ik(&s, ArmId::Left, &up).expect("a free solution above the table");
    assert!(s.clearance(ArmId::Left, &q).distance > 0.0);
}

#[test]
fn folded_elbow_collides_with_own_shoulder() {
    let s = scene();
    let q = [0.94, 0.19, -2.8, -0.22, 0.4, 2.1];
    let c = s.check(ArmId::Left, &q).unwrap_err();
    assert_eq!(c.other.kind(), BodyKind::SelfCollision, "{c}");
    assert_eq!(&*c.link, "left_shoulder_link");
    assert_eq!(
        c.other,
        Body::SelfLink {
            link: "left_wrist_1_link".into()
        }
    );
    // Opening the elbow frees it.
    assert_eq!(
        s.check(ArmId::Left, &[0.94, 0.19, -1.8, -0.22, 0.4, 2.1]),
        Ok(())
    );
}

/// The left hand at (0.3, 0, 1.35) approaching along −y, and a right-hand pose 10 mm from it
/// facing it: the right arm there must hit the left.
fn hands_face_to_face() -> (PlanningScene, Joints, Isometry3<f64>) {
    let mut s = scene();
    let p = Vector3::new(0.3, 0.0, 1.35);
    let ql = free_ik(&s, ArmId::Left, &tcp_pose(p, Vector3::new(0.0, -1.0, 0.0))).expect("left");
    s.set_joints(ArmId::Left, ql);
    let pose_r = tcp_pose(
        p + Vector3::new(0.0, 0.01, 0.0),
        Vector3::new(0.0, 1.0, 0.0),
    );
    (s, ql, pose_r)
}

#[test]
fn hands_at_the_same_point_hit_the_other_arm() {
    let (s, ql, pose_r) = hands_face_to_face();
    let sols = s.robot().ik_tcp(ArmId::Right, &pose_r);
    assert!(!sols.is_empty());
    for sol in &sols {
        let c = s.check(ArmId::Right, &sol.q);
        assert!(c.is_err(), "{:?}", sol.q);
    }
    let hits: Vec<_> = sols
        .iter()
        .flat_map(|sol| s.collisions(ArmId::Right, &sol.q))
        .collect();
    assert!(
        hits.iter().any(|c| matches!(
            &c.other,
            Body::OtherArm {
                arm: ArmId::Left,
                ..
            }
        )),
        "{hits:?}"
    );
    // The same check with both arms moving agrees.
    assert!(sols.iter().all(|sol| s.check_both(&ql, &sol.q).is_err()));
}

#[test]
fn arm_against_a_tilted_plate() {
    let mut s = scene();
    let centre = tilted_plate().pose.translation.vector;
    let n = plate_normal();
    // The hand on the plate's upper face, approaching along −n: inside the plate.
    let inside = tcp_pose(centre + n * 0.01, -n);
    let away = tcp_pose(centre + n * 0.08, -n);
    let q_away = free_ik(&s, ArmId::Left, &away).expect("reachable above the plate");
    let sols_in = s.robot().ik_tcp(ArmId::Left, &inside);
    let q_in = sols_in
        .iter()
        .map(|s| s.q)
        .min_by(|a, b| {
            hoist_robot::ik::joint_distance_sq(a, &q_away)
                .total_cmp(&hoist_robot::ik::joint_distance_sq(b, &q_away))
        })
        .expect("reachable");
    // Without the plate both are free.
    assert_eq!(s.check(ArmId::Left, &q_in), Ok(()));
    s.set_plate(Some(tilted_plate()));
    let c = s.check(ArmId::Left, &q_in).unwrap_err();
    assert_eq!(c.other, Body::Plate, "{c}");
    assert_eq!(s.check(ArmId::Left, &q_away), Ok(()));
    let clear = s.clearance_to(
        ArmId::Left,
        &q_away,
        &[BodyKind::Plate, BodyKind::Table, BodyKind::Frame],
    );
    assert_eq!(clear.other, Body::Plate);
    // 80 mm stand-off minus the half thickness (22 mm) minus what the open pads reach past the
    // TCP (about 7 mm).
    assert!((clear.distance - 0.051).abs() < 0.004, "{clear:?}");
    // The same plate flat on the table is out of the way of the hand at q_in.
    let mut flat = tilted_plate();
    flat.pose = Isometry3::translation(0.45, 0.35, 1.094 + 0.022);
    s.set_plate(Some(flat));
    assert_eq!(s.check(ArmId::Left, &q_in), Ok(()));
}

#[test]
fn obstacles_are_reported_by_index() {
    let mut s = scene();
    let q = *s.joints(ArmId::Left);
    let tcp = s.robot().tcp_pose(ArmId::Left, &q);
    s.set_obstacles(vec![
        SceneBox::axis_aligned(Vector3::new(0.6, -0.6, 1.2), Vector3::new(0.1, 0.1, 0.1)),
        // A bar across the fingers (along the closing axis).
        SceneBox {
            pose: tcp,
            half_extents: Vector3::new(0.1, 0.005, 0.005),
        },
    ]);
    let c = s.check(ArmId::Left, &q).unwrap_err();
    assert_eq!(c.other, Body::Obstacle { index: 1 });
    assert_eq!(s.check(ArmId::Right, s.joints(ArmId::Right)), Ok(()));
}

#[test]
fn closing_the_gripper_on_a_bar_between_the_pads_collides() {
    let mut s = scene();
    let q = *s.joints(ArmId::Left);
    let tcp = s.robot().tcp_pose(ArmId::Left, &q);
    // A 10 mm bar through the grasp centre along the TCP's y axis (between the pads), a little
    // closer to the palm so the open pads straddle it.
    let bar = SceneBox {
        pose: tcp * Isometry3::translation(0.0, 0.0, -0.01),
        half_extents: Vector3::new(0.005, 0.03, 0.005),
    };
    s.set_obstacles(vec![bar]);
    assert_eq!(
        s.check(ArmId::Left, &q),
        Ok(()),
        "open 85 mm: the bar is between the pads"
    );
    s.set_gripper_width(ArmId::Left, 0.0);
    let hits = s.collisions(ArmId::Left, &q);
    assert!(
        hits.iter()
            .filter(|c| c.other == Body::Obstacle { index: 0 } && c.link.contains("pad"))
            .count()
            == 2,
        "{hits:?}"
    );
}

/// Leaving the other arm out: a right-arm configuration whose only contact is the left arm
/// passes `check_without_other_arm` and fails `check`; one in the table fails both.
#[test]
fn the_check_without_the_other_arm_sees_everything_else() {
    let (s, _, pose_r) = hands_face_to_face();
    let only_the_other_arm = s
        .robot()
        .ik_tcp(ArmId::Right, &pose_r)
        .iter()
        .map(|sol| sol.q)
        .find(|q| {
            let hits = s.collisions(ArmId::Right, q);
            !hits.is_empty()
                && hits
                    .iter()
                    .all(|c| matches!(c.other, Body::OtherArm { .. }))
        })
        .expect("a right-arm configuration touching only the left arm");
    assert!(s.check(ArmId::Right, &only_the_other_arm).is_err());
    assert_eq!(
        s.check_without_other_arm(ArmId::Right, &only_the_other_arm),
        Ok(())
    );
    let table_z = s.robot().layout().table.top_z;
    let in_table = tcp_pose(Vector3::new(0.3, -0.2, table_z - 0.02), -Vector3::z());
    let q = s
        .robot()
        .ik_tcp(ArmId::Right, &in_table)
        .iter()
        .next()
        .expect("ik")
        .q;
    let c = s
        .check_without_other_arm(ArmId::Right, &q)
        .expect_err("in the table");
    assert_eq!(c.other, Body::Table, "{c:?}");
}

#[test]
fn margin_turns_near_misses_into_collisions() {
    let mut s = scene();
    let q = *s.joints(ArmId::Left);
    let d = s.clearance(ArmId::Left, &q).distance;
    assert!(d > 0.0);
    s.set_margin(d * 0.9);
    assert_eq!(s.check(ArmId::Left, &q), Ok(()));
    s.set_margin(d * 1.1);
    assert!(s.check(ArmId::Left, &q).is_err());
}

/// Found by the property test below: f32 GJK called this forearm–gripper pair touching while
/// its own distance query said 8 mm; sampling the cylinder's surface gives 6.5 mm. The scene
/// queries in f64, where check, clearance and the sampled truth agree.
#[test]
fn forearm_near_gripper_base_agrees_with_clearance() {
    let s: &PlanningScene = &SCENE;
    let q = [0.0, 0.0, 0.0, 0.333_066_75, -1.091_495_02, -0.308_132_45];
    let c = s.clearance(ArmId::Left, &q);
    assert!((0.0005..0.003).contains(&c.distance), "nearest pair {c:?}");
    assert_eq!(s.collisions(ArmId::Left, &q), vec![]);
    let close = s.clearance_to(ArmId::Left, &q, &[BodyKind::SelfCollision]);
    assert_eq!(&*close.link, "left_forearm_link");
}

fn any_joints() -> impl Strategy<Value = Joints> {
    proptest::array::uniform6(-3.2f64..3.2)
}

proptest! {
    #![proptest_config(crate::common::proptest_config(300))]

    /// The boolean check and the distance query are two parry paths: they must agree.
    #[test]
    fn check_agrees_with_clearance(q in any_joints()) {
        let s: &PlanningScene = &SCENE;
        let d = s.clearance(ArmId::Left, &q).distance;
        let free = s.check(ArmId::Left, &q).is_ok();
        if d > 1e-4 { prop_assert!(free, "clearance {d} but in collision"); }
        if d == 0.0 { prop_assert!(!free, "touching but free"); }
    }
}

static SCENE: std::sync::LazyLock<PlanningScene> = std::sync::LazyLock::new(|| {
    let mut s = PlanningScene::new(Arc::clone(&robot()));
    s.set_plate(Some(tilted_plate()));
    s
});
