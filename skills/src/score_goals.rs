//! ScoreGoals — the initial grasp point and the ranked init-goal pairs of the active arm
//! (paper §IV-A/B, SPEC §4.3).

use hoist_engine::{NodeStatus, PortDef, PortError, SyncAction, TickCtx, TickResult};
use hoist_robot::ArmId;

use hoist_robot::RopeModel;

use crate::context::SkillContext;
use crate::perception::DetectedRope;
use crate::pulling::node_support::{Seeds, arm_input, skill_context};
use crate::pulling::{
    Exclusions, GoalRegion, Held, InitGoalPairs, LiftMemory, Measured, PlanningTimes, PullingError,
    ScoreSettings, Weights, initial_grasp, measure, scene, score_goals,
};

/// How close to an invalidated grasp point an element counts as invalidated (m).
const INVALID_RADIUS_M: f64 = 0.03;

/// ScoreGoals: for `arm`, finds the initial grasp point — the first element from the top of
/// `rope` that is not invalidated (`memory`) and whose annotated grasps have collision-free IK
/// (the plate at `tilt_deg`, the other arm where it is, the scenario's obstacles in the scene),
/// or the element in the hand when `arm` holds the rope alone — then samples `goal_samples`
/// goals in the arm's own region ([`GoalRegion::for_arm`]), computes for each f_length =
/// (l_i − l_min)/(l_max − l_min) with l_i the distance from the guide sheave, f_load = cos θ_i,
/// f_grasps = n_goal/n_init over shared IK-feasible collision-free grasps, and Q = ω·f with ω =
/// `weights`, and writes the best `max_pairs` pairs, ranked, to `pairs`. Goal sampling is
/// seeded from the run's seed.
///
/// - SUCCESS: `pairs` is written — possibly with no pair (then Regrip can still use its initial
///   grasps).
/// - FAILURE: every element of the rope is exhausted (the paper's final failure for this arm),
///   or the arm holds the rope but no detected element is in its hand.
/// - Synchronous; halting does nothing.
///
/// Ports: `arm` (in: left | right); `rope` (in, `hoist::DetectedRope`); `tilt_deg` (in);
/// `weights` (in, `hoist::Weights`, default `1;1;1`); `goal_samples` (in, default 300);
/// `min_pull_mm` (in, default 50); `max_pairs` (in, default 30); `memory` (in,
/// `hoist::LiftMemory`, optional); `pairs` (out, `hoist::InitGoalPairs`).
///
/// ```xml
/// <ScoreGoals arm="{arm}" rope="{rope}" tilt_deg="{tilt_deg}" weights="{weights}" pairs="{pairs}"/>
/// ```
#[derive(Default)]
pub struct ScoreGoals {
    seeds: Option<Seeds>,
}

impl ScoreGoals {
    pub fn ports() -> Vec<PortDef> {
        vec![
            PortDef::input::<String>("arm").doc("the arm to plan for: left or right"),
            PortDef::input::<DetectedRope>("rope").doc("the rope from DetectRope"),
            PortDef::input::<f64>("tilt_deg").doc("the plate's measured tilt (deg)"),
            PortDef::input::<Weights>("weights")
                .default("1;1;1")
                .doc("ω = [ω_length, ω_load, ω_grasps] of Q = ω·f"),
            PortDef::input::<usize>("goal_samples")
                .default("300")
                .doc("goals sampled in the arm's region"),
            PortDef::input::<f64>("min_pull_mm")
                .default("50")
                .doc("goals that pull less rope than this are not pulls (mm)"),
            PortDef::input::<usize>("max_pairs")
                .default("30")
                .doc("ranked pairs written"),
            PortDef::input::<LiftMemory>("memory")
                .optional()
                .doc("the lift's memory: invalidated grasp points"),
            PortDef::output::<InitGoalPairs>("pairs").doc("ranked init-goal pairs, best first"),
        ]
    }
}

impl SyncAction for ScoreGoals {
    fn tick(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let seed = self
            .seeds
            .get_or_insert_with(|| Seeds::new(&ctx, t.path()))
            .next_seed();
        let arm: ArmId = arm_input(t, "arm")?;
        let rope = t.get_input_arc::<DetectedRope>("rope")?;
        let tilt_deg: f64 = t.get_input("tilt_deg")?;
        let weights: Weights = t.get_input("weights")?;
        let samples: usize = t.get_input("goal_samples")?;
        let min_pull: f64 = t.get_input::<f64>("min_pull_mm")? * 1e-3;
        let max_pairs: usize = t.get_input::<usize>("max_pairs")?.max(1);
        let memory = match t.get_input_opt::<LiftMemory>("memory") {
            Ok(m) => m.unwrap_or_default(),
            Err(PortError::EntryNotSet { .. }) => LiftMemory::default(),
            Err(e) => return Err(e.into()),
        };
        let m = measure(&ctx.backend).map_err(|e| hoist_engine::NodeError::new(e.to_string()))?;
        let request = ScoreRequest {
            arm,
            tilt_deg,
            weights,
            samples,
            min_pull_m: min_pull,
            max_pairs,
            seed,
        };
        let out = match score_pairs(&ctx, &m, &rope.rope, &memory, &request) {
            Ok(out) => out,
            Err(e @ (PullingError::RopeExhausted { .. } | PullingError::NotInHand { .. })) => {
                return t.fail_with(e.to_string());
            }
            Err(e) => return Err(hoist_engine::NodeError::new(e.to_string())),
        };
        t.set_output("pairs", out)?;
        Ok(NodeStatus::Success)
    }
}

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
) -> Result<InitGoalPairs, PullingError> {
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
        approach_m: crate::pulling::MotionSettings::default().approach_m,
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
