//! The recorder against a real simulated session, read back with rerun's own reader: the
//! camera frames a skill takes, the planners' data, the arm links.

use hoist_robot::ArmId;
use hoist_skills::viz::{ForceArrow, GoalSample, InitGoalPair, PushPlanView, PushStep};
use nalgebra::{Point3, Vector3};

use super::rr::{Arrows3D, Color, Component, ComponentDescriptor, Points3D, Position3D, Vector3D};
use super::*;

fn batch<C: Component>(rec: &Recording, entity: &str, component: ComponentDescriptor) -> Vec<C> {
    rec.latest::<C>(entity, &component)
        .unwrap_or_else(|| panic!("no {component} at {entity}"))
}

#[test]
fn a_recorded_session_holds_the_frames_the_skills_took_and_the_planners_data() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("session.rrd");
    let scenario = crate::scenario::load_default(&[]).expect("default scenario");
    let mut rec = Recorder::create(&path, "unit test").expect("create");
    let session = Session::sim(&scenario, rec.attach()).expect("session");
    assert!(session.context.viz.is_attached());

    rec.before_tick(&session, 0.0);
    session
        .backend
        .lock()
        .unwrap()
        .advance(0.2)
        .expect("advance");
    // What a skill does: take a frame, then plan.
    let cloud = session
        .backend
        .lock()
        .unwrap()
        .point_cloud()
        .expect("frame");
    assert!(cloud.points.len() > 100, "{} points", cloud.points.len());
    rec.before_tick(&session, 0.2);
    let goals = [0.2, 0.9, 0.5].map(|q| GoalSample {
        point: Point3::new(0.4, q, 1.0),
        q,
    });
    session.context.viz.goals(ArmId::Left, &goals);
    session.context.viz.init_goal(&InitGoalPair {
        arm: ArmId::Left,
        init: Point3::new(0.4, 0.0, 1.5),
        goal: goals[1].point,
        q: 0.9,
    });
    session.context.viz.push_plan(&PushPlanView {
        arm: Some(ArmId::Right),
        steps: vec![PushStep {
            tilt_deg: 90.0,
            contact: Point3::new(0.5, 0.3, 0.9),
            forces: vec![ForceArrow {
                name: "push".into(),
                at: Point3::new(0.5, 0.3, 0.9),
                force: Vector3::new(0.0, 0.0, -20.0),
            }],
        }],
    });
    rec.finished(&session, 0.2).expect("closed cleanly");

    let db = Recording::load(&path).expect("the file loads");
    assert_eq!(db.application_id, APP_ID);
    let paths = db.entity_paths();
    let robot = &session.context.robot;
    for arm in ArmId::BOTH {
        for link in robot.arm(arm).links() {
            let e = format!("/world/robot/{}/{}", arm.name(), link.name);
            assert!(paths.contains(&e), "{e} missing from {paths:?}");
            assert_eq!(db.rows(&e), 2, "{e}: one step per before_tick");
        }
    }
    for e in [
        "/world/plate",
        "/world/rope/pulling",
        "/world/point_cloud",
        "/world/planner/goals/left",
        "/world/planner/init_goal/left",
        "/world/planner/push/forces",
    ] {
        assert!(paths.contains(e), "{e} missing from {paths:?}");
    }

    // The frame as the skill got it, at the frame's time.
    let points: Vec<Position3D> =
        batch(&db, "/world/point_cloud", Points3D::descriptor_positions());
    assert_eq!(points.len(), cloud.points.len());
    let p = cloud.points[0];
    assert!((points[0].x() - p.x as f32).abs() < 1e-6);
    let (t0, t1) = db.time_range_s().expect("time line");
    assert!(t0.abs() < 1e-9 && (t1 - 0.2).abs() < 1e-6, "{t0}..{t1}");
    assert!(
        (cloud.stamp_s - 0.2).abs() < 1e-6,
        "stamp {}",
        cloud.stamp_s
    );

    // Goals coloured by Q: the best green, the worst red.
    let colours: Vec<Color> = batch(
        &db,
        "/world/planner/goals/left",
        Points3D::descriptor_colors(),
    );
    let [r0, g0, ..] = colours[0].to_array();
    let [r1, g1, ..] = colours[1].to_array();
    assert!(r0 > g0, "q 0.2 is red: {:?}", colours[0]);
    assert!(g1 > r1, "q 0.9 is green: {:?}", colours[1]);
    // Forces at 1 cm per newton.
    let arrows: Vec<Vector3D> = batch(
        &db,
        "/world/planner/push/forces",
        Arrows3D::descriptor_vectors(),
    );
    assert!((arrows[0].0.z() - (-20.0 * FORCE_SCALE_M_PER_N) as f32).abs() < 1e-6);
}

#[test]
fn a_path_that_cannot_be_written_is_refused_before_the_run() {
    let dir = tempfile::tempdir().expect("tmp");
    let path = dir.path().join("no/such/dir/run.rrd");
    let err = Recorder::create(&path, "x").err().expect("refused");
    assert!(err.contains("no/such/dir/run.rrd"), "{err}");
}
