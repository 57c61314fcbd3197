//! Joint paths along Cartesian TCP paths (analytic IK, nearest to the previous configuration),
//! timed trajectories through sampled configurations, back-offs along them, and the log line of
//! a failed RRT-Connect search.

use hoist_robot::ik::joint_distance_sq;
use hoist_robot::ur3e::{MAX_JOINT_SPEED, within_limits};
use hoist_robot::{
    ArmId, JointTrajectory, Joints, PlanError, PlanningScene, Robot, TrajectoryPoint,
};

use crate::support::SkillError;
use nalgebra::{Isometry3, Translation3, Vector3};

/// The largest joint change (rad) allowed between two samples of a Cartesian path: more means
/// the IK switched branch.
pub const MAX_SAMPLE_JUMP: f64 = 0.35;

/// The IK solution of `pose` for `arm` nearest to `seed`, if it is within the joint limits and
/// no joint moves more than `max_jump` (rad).
pub fn ik_near(
    robot: &Robot,
    arm: ArmId,
    pose: &Isometry3<f64>,
    seed: &Joints,
    max_jump: f64,
) -> Option<Joints> {
    let q = robot.ik_tcp(arm, pose).nearest(seed)?;
    let jump = q
        .iter()
        .zip(seed)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    (within_limits(&q, 0.0) && jump <= max_jump).then_some(q)
}

/// Every collision-free IK solution of `pose`, nearest to `seed` first.
pub fn ik_free_sorted(
    scene: &PlanningScene,
    arm: ArmId,
    pose: &Isometry3<f64>,
    seed: &Joints,
) -> Vec<Joints> {
    let mut out: Vec<Joints> = scene
        .robot()
        .ik_tcp(arm, pose)
        .iter()
        .map(|s| hoist_robot::ik::wrap_near(&s.q, seed))
        .filter(|q| within_limits(q, 0.0) && !scene.collides(arm, q))
        .collect();
    out.sort_by(|a, b| joint_distance_sq(a, seed).total_cmp(&joint_distance_sq(b, seed)));
    out
}

/// The TCP moved along a straight line from `start` (orientation kept): samples every `step`
/// m up to `length`, each collision-free in `scene` and within [`MAX_SAMPLE_JUMP`] of the one
/// before. Returns the configurations reached (the first is `q0`) and the length covered: the
/// path stops before the first sample that fails.
pub fn line_path(
    scene: &PlanningScene,
    arm: ArmId,
    q0: &Joints,
    start: &Isometry3<f64>,
    direction: &Vector3<f64>,
    length: f64,
    step: f64,
) -> (Vec<Joints>, f64) {
    let dir = direction.normalize();
    let n = (length / step).ceil().max(1.0) as usize;
    let mut path = vec![*q0];
    let mut covered = 0.0;
    for k in 1..=n {
        let s = length * k as f64 / n as f64;
        let pose = Translation3::from(dir * s) * start;
        let Some(q) = ik_near(
            scene.robot(),
            arm,
            &pose,
            path.last().expect("q0"),
            MAX_SAMPLE_JUMP,
        ) else {
            break;
        };
        if scene.collides(arm, &q) {
            break;
        }
        path.push(q);
        covered = s;
    }
    (path, covered)
}

/// A trajectory through `samples` (time s from 0, configuration): velocities by central
/// differences, at rest at both ends. Fails if a joint would pass `speed_scale` of its limit.
pub fn timed(samples: &[(f64, Joints)], speed_scale: f64) -> Result<JointTrajectory, PlanError> {
    if samples.len() < 2 {
        return Err(PlanError::InvalidInput(
            "a trajectory needs at least two samples".into(),
        ));
    }
    let too_fast = |t: f64, qd: &Joints| -> Result<(), PlanError> {
        for j in 0..6 {
            let limit = MAX_JOINT_SPEED[j] * speed_scale;
            if qd[j].abs() > limit {
                return Err(PlanError::TooFast {
                    joint: j + 1,
                    speed: qd[j],
                    limit,
                    at_s: t,
                });
            }
        }
        Ok(())
    };
    let n = samples.len();
    let mut points = Vec::with_capacity(n);
    for i in 0..n {
        let (t, q) = samples[i];
        let qd: Joints = if i == 0 || i == n - 1 {
            [0.0; 6]
        } else {
            let (ta, qa) = samples[i - 1];
            let (tb, qb) = samples[i + 1];
            std::array::from_fn(|j| (qb[j] - qa[j]) / (tb - ta))
        };
        too_fast(t, &qd)?;
        if i > 0 && t <= samples[i - 1].0 {
            return Err(PlanError::InvalidInput(format!(
                "sample times must increase (at {t} s)"
            )));
        }
        points.push(TrajectoryPoint { time_s: t, q, qd });
    }
    let traj = JointTrajectory { points };
    // The cubic between samples can be faster than its ends (a jump between two samples is
    // twice its central difference): check inside each segment as the back ends do.
    for w in traj.points.windows(2) {
        for k in 1..8 {
            let t = w[0].time_s + (w[1].time_s - w[0].time_s) * f64::from(k) / 8.0;
            if let Some((_, qd)) = traj.sample(t) {
                too_fast(t, &qd)?;
            }
        }
    }
    Ok(traj)
}

/// Samples of a path at constant TCP speed: `path[k]` is `spacing` m after `path[k − 1]`;
/// the first and last segments take twice as long (a gentle start and stop).
pub fn at_speed(path: &[Joints], spacing: f64, speed: f64) -> Vec<(f64, Joints)> {
    let dt = spacing / speed;
    let mut t = 0.0;
    let mut out = Vec::with_capacity(path.len());
    for (k, q) in path.iter().enumerate() {
        if k > 0 {
            t += if k == 1 || k + 1 == path.len() {
                2.0 * dt
            } else {
                dt
            };
        }
        out.push((t, *q));
    }
    out
}

/// In which order [`back_off`] tries its directions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    AsGiven,
    FurthestFirst,
}

/// The TCP backed off from where `arm` is along the first of `directions` (in `order`) it can
/// move at least `min` m along (up to `length`), timed at `speed` m/s — or at a third of it
/// where a joint needs that (near a singularity a small step of the tool is a large one of the
/// wrist).
pub fn back_off(
    scene: &PlanningScene,
    arm: ArmId,
    directions: &[Vector3<f64>],
    order: Order,
    (length, min, speed): (f64, f64, f64),
) -> Result<JointTrajectory, SkillError> {
    let paths = directions
        .iter()
        .filter(|d| d.norm() > 0.5)
        .map(|d| back_off_path(scene, arm, d, length));
    if order == Order::AsGiven {
        return first_timed(paths, arm, min, speed);
    }
    let mut paths: Vec<_> = paths.collect();
    paths.sort_by(|a, b| b.1.total_cmp(&a.1));
    first_timed(paths.into_iter(), arm, min, speed)
}

fn back_off_path(
    scene: &PlanningScene,
    arm: ArmId,
    direction: &Vector3<f64>,
    length: f64,
) -> (Vec<Joints>, f64) {
    let q0 = *scene.joints(arm);
    let pose = scene.robot().tcp_pose(arm, &q0);
    line_path(scene, arm, &q0, &pose, &direction.normalize(), length, 0.01)
}

/// The first of `paths` at least `min` m long that times at `speed`, or a third of it.
fn first_timed(
    paths: impl Iterator<Item = (Vec<Joints>, f64)>,
    arm: ArmId,
    min: f64,
    speed: f64,
) -> Result<JointTrajectory, SkillError> {
    let mut last = SkillError::NoBackOff {
        arm,
        min_mm: min * 1e3,
    };
    for (path, _) in paths.filter(|p| p.1 >= min) {
        for v in [speed, speed / 3.0] {
            match timed(&at_speed(&path, 0.01, v), 1.0) {
                Ok(t) => return Ok(t),
                Err(reason) => last = SkillError::BackOffTiming { arm, reason },
            }
        }
    }
    Err(last)
}

/// Log why RRT-Connect found no path for `arm` from `start` to `goal` (`what`), with the
/// clearance at both ends: an end close to something is the usual reason.
pub fn log_no_path(
    scene: &PlanningScene,
    arm: ArmId,
    start: &Joints,
    goal: &Joints,
    what: &str,
    error: &dyn std::fmt::Display,
) {
    let (c0, c1) = (scene.clearance(arm, start), scene.clearance(arm, goal));
    tracing::debug!(
        target: "hoist_skills",
        "{what}: {error}; clearance at the start {:.1} mm ({} to {:?}), at the goal {:.1} mm \
         ({} to {:?})",
        c0.distance * 1e3,
        c0.link,
        c0.other,
        c1.distance * 1e3,
        c1.link,
        c1.other
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Joint 1 moves 0.5 rad in one 0.1 s step between samples at rest: the central differences
    /// (2.5 rad/s) are within π rad/s, the cubic through them is not, so it is refused —
    /// and accepted once the step takes three times as long.
    #[test]
    fn a_jump_between_two_samples_is_refused() {
        let q = |a: f64| [a, 0.0, 0.0, 0.0, 0.0, 0.0];
        let fast = [(0.0, q(0.0)), (0.1, q(0.0)), (0.2, q(0.5)), (0.3, q(0.5))];
        let err = timed(&fast, 1.0).unwrap_err();
        assert!(
            err.to_string().starts_with("joint 1 would move at"),
            "{err}"
        );
        let slow: Vec<_> = fast.iter().map(|&(t, q)| (3.0 * t, q)).collect();
        assert!(timed(&slow, 1.0).is_ok());
    }
}
