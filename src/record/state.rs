//! What moves, logged at every recorded step on the back end's time line: each arm link's pose
//! (forward kinematics of the measured joints and gripper opening), the wrist forces; in the
//! simulator also the plate's pose, the rope (the pulling side from the guide sheave to its
//! end, and the tackle from the pulley pin to the hook and the plate), the plate's tilt and the
//! hand forces it measures.

use super::rr::{LineStrips3D, Scalars};
use hoist_robot::ArmId;
use hoist_sim::Sim;

use super::convert::{self, point, transform};
use super::scene::link_entity;
use super::stream::Stream;
use crate::run::{Session, World};

/// The arms as the back end reports them; an arm that cannot be read is left where it was.
fn log_arms(stream: &Stream, session: &Session, time_s: f64) {
    let robot = &session.context.robot;
    let mut backend = session.backend.lock().unwrap_or_else(|e| e.into_inner());
    for arm in ArmId::BOTH {
        let Ok(joints) = backend.joint_state(arm) else {
            continue;
        };
        let width = backend.gripper_state(arm).map_or(0.085, |g| g.width_m);
        let poses = robot.link_poses(arm, &joints.q, width);
        for (link, pose) in robot.arm(arm).links().iter().zip(poses.as_slice()) {
            stream.log_at(time_s, link_entity(arm, &link.name), &transform(pose));
        }
        if !matches!(session.world, World::Sim(_))
            && let Ok(w) = backend.wrench(arm)
        {
            stream.log_at(
                time_s,
                format!("plots/wrist_force_n/{}", arm.name()),
                &Scalars::single(w.force.norm()),
            );
        }
    }
}

/// The simulator's ground truth: plate, rope, tilt, hand forces.
fn log_sim(stream: &Stream, sim: &Sim, time_s: f64) {
    let gt = sim.ground_truth();
    stream.log_at(time_s, "world/plate", &transform(&gt.plate_pose));
    let rope: Vec<[f32; 3]> = sim.pulling_rope().iter().map(|(p, _)| point(p)).collect();
    let anchors = sim.plate_geometry().world_anchors(&gt.plate_pose);
    let pin = sim.config().layout.pulley_pin;
    let tackle = vec![
        vec![point(&pin), point(&gt.hook)],
        vec![point(&anchors[0]), point(&gt.hook), point(&anchors[1])],
    ];
    stream.log_at(
        time_s,
        "world/rope/pulling",
        &LineStrips3D::new([rope])
            .with_colors([convert::ROPE])
            .with_radii([0.004_f32]),
    );
    stream.log_at(
        time_s,
        "world/rope/tackle",
        &LineStrips3D::new(tackle)
            .with_colors([convert::ROPE])
            .with_radii([0.004_f32]),
    );
    stream.log_at(time_s, "plots/tilt_deg", &Scalars::single(gt.tilt_deg));
    stream.log_at(
        time_s,
        "plots/hook_tension_n",
        &Scalars::single(gt.hook_tension_n),
    );
    for arm in ArmId::BOTH {
        stream.log_at(
            time_s,
            format!("plots/hand_force_n/{}", arm.name()),
            &Scalars::single(gt.hand_force_n[arm.index()]),
        );
    }
}

/// One recorded step at back-end time `time_s`.
pub fn log_state(stream: &Stream, session: &Session, time_s: f64) {
    log_arms(stream, session, time_s);
    if let World::Sim(sim) = &session.world {
        log_sim(
            stream,
            &sim.lock().unwrap_or_else(|e| e.into_inner()),
            time_s,
        );
    }
}
