//! The motions of a pulling action (paper §IV-C): the transfer to a pre-grasp pose by
//! RRT-Connect, the straight approach onto the rope, the straight-line QP pull, the released
//! arm's retreat — planned, then timed for the UR3e's joint speed limits and a hand speed.

use hoist_robot::{
    ArmId, BodyKind, JointTrajectory, Joints, LineConfig, PlanError, PlanningScene, RrtConfig,
    ik::wrap_near, rrt_connect, straight_line, time_parameterize,
};
use nalgebra::{Isometry3, Translation3, Vector3};

/// How the motions of an action are planned and timed.
#[derive(Clone, Debug, PartialEq)]
pub struct MotionSettings {
    pub rrt: RrtConfig,
    pub line: LineConfig,
    /// The pre-grasp pose is this far back along the grasp's approach axis (m).
    pub approach_m: f64,
    /// Share of the UR3e's joint speed limits for transfer motions (0, 1].
    pub speed_scale: f64,
    /// Hand speed of the straight approach (m/s).
    pub approach_speed_m_s: f64,
    /// Hand speed of the pull (m/s).
    pub pull_speed_m_s: f64,
}

impl Default for MotionSettings {
    fn default() -> Self {
        MotionSettings {
            rrt: RrtConfig {
                max_iterations: 4000,
                // Shortcutting beyond ~60 tries shortens transfer paths little and costs
                // milliseconds of edge checks per action.
                shortcut_attempts: 60,
                ..RrtConfig::default()
            },
            // 1 cm QP steps: the hand stays within the line's tolerance between them (the
            // joints interpolate a nearly straight piece), at half the solves of 5 mm steps.
            line: LineConfig {
                max_step_m: 0.01,
                ..LineConfig::default()
            },
            approach_m: 0.06,
            speed_scale: 0.5,
            approach_speed_m_s: 0.1,
            pull_speed_m_s: 0.1,
        }
    }
}

/// Clearance a pull must leave around the arm at its end (m): more than half RRT-Connect's edge
/// resolution, so the next transfer or retreat can start from there (an RRT edge needs that
/// much clearance at every check; a pull ending 4 mm above the table is a dead end).
pub const PULL_END_CLEARANCE_M: f64 = 0.015;

/// Why one candidate motion failed, by kind (for the "tried N pairs" summary).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MotionFailure {
    /// No IK solution for the pre-grasp pose in the grasp's branch.
    PreGraspIk,
    /// The pre-grasp pose collides.
    PreGraspCollision,
    /// RRT-Connect found no transfer path.
    Transfer,
    /// The straight approach onto the rope failed.
    Approach,
    /// The pull leaves the workspace or has no QP solution.
    PullWorkspace,
    /// The pull hits the plate (now or at its predicted tilt).
    PullHitsPlate,
    /// The pull hits the other arm.
    PullHitsOtherArm,
    /// The pull hits something else (the table, the frame, an obstacle, itself).
    PullCollision,
    /// The released arm has no retreat clear of the lifted plate.
    Retreat,
    /// The other arm could not take the rope over at the goal.
    NoHandOver,
    /// The goal does not share the grasp the arm holds the rope with.
    NotHeldGrasp,
}

impl MotionFailure {
    pub fn describe(self) -> &'static str {
        match self {
            MotionFailure::PreGraspIk => "pre-grasp pose unreachable",
            MotionFailure::PreGraspCollision => "pre-grasp pose in collision",
            MotionFailure::Transfer => "no RRT-Connect transfer",
            MotionFailure::Approach => "approach blocked",
            MotionFailure::PullWorkspace => "pull leaves the workspace",
            MotionFailure::PullHitsPlate => "pull hits the plate",
            MotionFailure::PullHitsOtherArm => "pull hits the other arm",
            MotionFailure::PullCollision => "pull collides",
            MotionFailure::Retreat => "no retreat for the released arm",
            MotionFailure::NoHandOver => "other arm could not take over",
            MotionFailure::NotHeldGrasp => "goal without the held grasp",
        }
    }

    /// The failure of a straight pull.
    pub fn of_pull(e: &PlanError) -> MotionFailure {
        match e {
            PlanError::LineInCollision { collision, .. }
            | PlanError::StartInCollision(collision) => match collision.other.kind() {
                BodyKind::Plate => MotionFailure::PullHitsPlate,
                BodyKind::OtherArm => MotionFailure::PullHitsOtherArm,
                _ => MotionFailure::PullCollision,
            },
            _ => MotionFailure::PullWorkspace,
        }
    }
}

/// A planned approach: transfer path to the pre-grasp pose, then the straight approach.
#[derive(Clone, Debug, PartialEq)]
pub struct Approach {
    pub transfer: Vec<Joints>,
    pub straight: Vec<Joints>,
}

impl Approach {
    /// Where the approach ends (the initial pulling pose).
    pub fn end(&self) -> Joints {
        *self.straight.last().expect("an approach has waypoints")
    }
}

/// The pose `approach_m` back along the TCP's approach axis (its z).
pub fn pre_grasp(tcp: &Isometry3<f64>, approach_m: f64) -> Isometry3<f64> {
    tcp * Translation3::from(Vector3::new(0.0, 0.0, -approach_m))
}

/// Plan `arm` from `q_now` to the grasp `tcp` (world) in IK branch `branch`, near `q_hint`:
/// RRT-Connect to the pre-grasp pose, then straight onto the rope. `scene` has the arm's
/// gripper open.
// The approach's inputs are all independent (scene, arm, start, grasp, branch, hint, settings,
// seed); a struct would only rename them.
#[allow(clippy::too_many_arguments)]
pub fn plan_approach(
    scene: &PlanningScene,
    arm: ArmId,
    q_now: &Joints,
    tcp: &Isometry3<f64>,
    branch: hoist_robot::IkBranch,
    q_hint: &Joints,
    s: &MotionSettings,
    seed: u64,
) -> Result<Approach, MotionFailure> {
    let robot = scene.robot();
    let pre = pre_grasp(tcp, s.approach_m);
    let sols = robot.ik_tcp_branches(arm, &pre, 1 << branch.index());
    let q_pre = wrap_near(
        &sols.branch(branch).ok_or(MotionFailure::PreGraspIk)?.q,
        q_hint,
    );
    if let Err(c) = scene.check(arm, &q_pre) {
        tracing::debug!(%arm, collision = %c, "pre-grasp pose in collision");
        return Err(MotionFailure::PreGraspCollision);
    }
    let rrt = RrtConfig {
        seed,
        ..s.rrt.clone()
    };
    let transfer = rrt_connect(scene, arm, q_now, &q_pre, &rrt).map_err(|e| {
        let c0 = scene.clearance(arm, q_now);
        let c1 = scene.clearance(arm, &q_pre);
        tracing::debug!(%arm, error = %e, start_clearance = c0.distance, start_near = ?(c0.link, c0.other), goal_clearance = c1.distance, goal_near = ?(c1.link, c1.other), "no transfer path");
        MotionFailure::Transfer
    })?;
    let straight = straight_line(scene, arm, &q_pre, tcp, &s.line)
        .map_err(|_| MotionFailure::Approach)?
        .path;
    Ok(Approach { transfer, straight })
}

/// Plan the pull of `arm` from `q_start` along the straight line to `tcp` in `scene` (gripper
/// closed), and check every waypoint against `later` too (the plate at its predicted tilt).
pub fn plan_pull(
    scene: &PlanningScene,
    later: &[PlanningScene],
    arm: ArmId,
    q_start: &Joints,
    tcp: &Isometry3<f64>,
    s: &MotionSettings,
) -> Result<Vec<Joints>, MotionFailure> {
    let plan =
        straight_line(scene, arm, q_start, tcp, &s.line).map_err(|e| MotionFailure::of_pull(&e))?;
    let q_end = plan.path.last().ok_or(MotionFailure::PullWorkspace)?;
    for sc in std::iter::once(scene).chain(later) {
        let c = sc.clearance(arm, q_end);
        if c.distance < sc.margin() + PULL_END_CLEARANCE_M {
            return Err(match c.other.kind() {
                BodyKind::Plate => MotionFailure::PullHitsPlate,
                BodyKind::OtherArm => MotionFailure::PullHitsOtherArm,
                _ => MotionFailure::PullCollision,
            });
        }
    }
    for sc in later {
        for q in &plan.path {
            if let Err(c) = sc.check(arm, q) {
                return Err(match c.other.kind() {
                    BodyKind::Plate => MotionFailure::PullHitsPlate,
                    BodyKind::OtherArm => MotionFailure::PullHitsOtherArm,
                    _ => MotionFailure::PullCollision,
                });
            }
        }
    }
    Ok(plan.path)
}

/// Plan `arm` (its gripper open, holding nothing) from `q_now` to the first of `targets` that
/// is free in every scene of `scenes` (the plate now and lifted) and reachable by RRT-Connect in
/// the first.
pub fn plan_retreat(
    scenes: &[PlanningScene],
    arm: ArmId,
    q_now: &Joints,
    targets: &[Joints],
    s: &MotionSettings,
    seed: u64,
) -> Result<Vec<Joints>, MotionFailure> {
    let rrt = RrtConfig {
        seed,
        ..s.rrt.clone()
    };
    for t in targets {
        if let Some(c) = scenes.iter().find_map(|sc| sc.check(arm, t).err()) {
            tracing::debug!(%arm, collision = %c, "retreat target in collision");
            continue;
        }
        match rrt_connect(&scenes[0], arm, q_now, t, &rrt) {
            Ok(path) => return Ok(path),
            Err(e) => {
                let c0 = scenes[0].clearance(arm, q_now);
                let c1 = scenes[0].clearance(arm, t);
                tracing::debug!(%arm, error = %e, margin = scenes[0].margin(), start_clearance = c0.distance, start_near = ?(c0.link, c0.other), goal_clearance = c1.distance, goal_near = ?(c1.link, c1.other), "no retreat path");
            }
        }
    }
    Err(MotionFailure::Retreat)
}

/// Where an arm at `q_now` may retreat to, nearest first: its home's hand pose in its current IK
/// branch (a short motion), the home configuration itself, and its hand backed off `back_m`
/// along the approach axis in the current branch.
pub fn retreat_targets(
    robot: &hoist_robot::Robot,
    arm: ArmId,
    q_now: &Joints,
    home: &Joints,
    back_m: f64,
) -> Vec<Joints> {
    let branch = robot
        .ik_tcp(arm, &robot.tcp_pose(arm, q_now))
        .iter()
        .min_by(|a, b| {
            hoist_robot::ik::joint_distance_sq(&wrap_near(&a.q, q_now), q_now).total_cmp(
                &hoist_robot::ik::joint_distance_sq(&wrap_near(&b.q, q_now), q_now),
            )
        })
        .map(|s| s.branch);
    let in_branch = |tcp: &Isometry3<f64>| -> Option<Joints> {
        let b = branch?;
        let sols = robot.ik_tcp_branches(arm, tcp, 1 << b.index());
        Some(wrap_near(&sols.branch(b)?.q, q_now))
    };
    let mut out = Vec::new();
    if let Some(q) = in_branch(&robot.tcp_pose(arm, home)) {
        out.push(q);
    }
    out.push(*home);
    if let Some(q) = in_branch(&pre_grasp(&robot.tcp_pose(arm, q_now), back_m)) {
        out.push(q);
    }
    out
}

/// A timed trajectory through `path` within `speed_scale` of the joint speed limits and, if
/// given, with the hand no faster than `tcp_speed` (m/s) between waypoints.
pub fn timed(
    scene: &PlanningScene,
    arm: ArmId,
    path: &[Joints],
    speed_scale: f64,
    tcp_speed: Option<f64>,
) -> Result<JointTrajectory, PlanError> {
    let mut traj = time_parameterize(path, speed_scale)?;
    if let Some(v) = tcp_speed {
        let robot = scene.robot();
        let mut stretch: f64 = 1.0;
        for w in traj.points.windows(2) {
            let a = robot.tcp_pose(arm, &w[0].q).translation.vector;
            let b = robot.tcp_pose(arm, &w[1].q).translation.vector;
            let dt = w[1].time_s - w[0].time_s;
            if dt > 0.0 {
                stretch = stretch.max((b - a).norm() / (v * dt));
            }
        }
        if stretch > 1.0 {
            for p in &mut traj.points {
                p.time_s *= stretch;
                for v in &mut p.qd {
                    *v /= stretch;
                }
            }
        }
    }
    Ok(traj)
}
