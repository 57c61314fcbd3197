//! ScoreGoals' planning without its ports: the initial grasp point on the detected rope and the
//! ranked init-goal pairs of one arm in the measured world, with their planning times. The node,
//! the benchmark and the tests call [`score_pairs`].

use hoist_robot::{ArmId, RopeModel};

use super::{
    Exclusions, GoalRegion, Held, InitGoalPairs, LiftMemory, ScoreSettings, initial_grasp,
    score_goals,
};
use crate::records::PlanningTimes;
use crate::support::{Measured, SkillContext, SkillError, Weights, scene};

/// How close to an invalidated grasp point an element counts as invalidated (m).
const INVALID_RADIUS_M: f64 = 0.03;

/// What ScoreGoals is asked for (its ports, SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct ScoreRequest {
    pub arm: ArmId,
    /// The plate's measured tilt (deg).
    pub tilt_deg: f64,
    pub weights: Weights,
    /// Goal samples in the arm's region.
    pub samples: usize,
    /// Goals that pull less than this are not pulls (m).
    pub min_pull_m: f64,
    /// Ranked pairs kept.
    pub max_pairs: usize,
    /// Seed of the goal sampling.
    pub seed: u64,
}

/// ScoreGoals' planning on the measured world `m`: the initial grasp point on `rope` and the
/// ranked init-goal pairs, with their planning times (the node's work without the ports; the
/// benchmark and the tests call it directly).
pub fn score_pairs(
    ctx: &SkillContext,
    m: &Measured,
    rope: &RopeModel,
    memory: &LiftMemory,
    req: &ScoreRequest,
) -> Result<InitGoalPairs, SkillError> {
    let arm = req.arm;
    let tilt_deg = req.tilt_deg;
    let i = arm.index();
    let held = m.holds_alone(arm).then_some(Held { q: m.q[i] });
    let mut sc = scene(ctx, m, tilt_deg.to_radians());
    if held.is_none() {
        // The arm will approach with the gripper open.
        sc.set_gripper_width(arm, ctx.robot.arm(arm).gripper().max_width());
    }
    let other = arm.other();
    let exclude = Exclusions {
        invalid: memory.invalid_for(arm, tilt_deg),
        radius_m: INVALID_RADIUS_M,
        approach_m: crate::lifting::MotionSettings::default().approach_m,
        other_grip: m.holds[other.index()].then(|| {
            nalgebra::Point3::from(
                ctx.robot
                    .tcp_pose(other, &m.q[other.index()])
                    .translation
                    .vector,
            )
        }),
    };
    let guide = ctx.robot.layout().guide_sheave;
    let t0 = std::time::Instant::now();
    let (initial, init) =
        initial_grasp(&sc, arm, &ctx.grasps, rope, &guide, &m.q[i], held, &exclude)?;
    let t_init = t0.elapsed().as_secs_f64();
    let settings = ScoreSettings {
        weights: req.weights,
        samples: req.samples,
        seed: req.seed,
        min_pull_m: req.min_pull_m,
        max_pairs: req.max_pairs,
        region: GoalRegion::for_arm(ctx.robot.layout(), arm),
    };
    let t1 = std::time::Instant::now();
    let (pairs, stats) = score_goals(&sc, arm, &ctx.grasps, &guide, &initial, &init, &settings);
    let t_goals = t1.elapsed().as_secs_f64();
    tracing::info!(
        %arm,
        element = initial.element,
        held = initial.held,
        n_init = initial.n_init,
        pairs = pairs.len(),
        feasible = stats.feasible,
        evaluated = stats.evaluated,
        "init-goal pairs scored in {:.1} ms",
        (t_init + t_goals) * 1e3
    );
    Ok(InitGoalPairs {
        arm,
        tilt_deg,
        guide,
        init: initial,
        pairs,
        stats,
        planning_s: PlanningTimes {
            initial_grasps: t_init,
            init_goal: t_goals,
            motion: 0.0,
        },
    })
}
