//! ScoreGoals — the initial grasp point and the ranked init-goal pairs of the active arm
//! (paper §IV-A/B).

use hoist_engine::{NodeStatus, PortDef, PortError, SyncAction, TickCtx, TickResult};
use hoist_robot::ArmId;

use crate::lifting::{InitGoalPairs, LiftMemory, ScoreRequest, score_pairs};
use crate::perception::DetectedRope;
use crate::support::{ArmPort, Seeds, Weights, skill_context};
use crate::support::{SkillError, measure};
use crate::viz::GoalSample;

/// ScoreGoals: for `arm`, finds the initial grasp point — the first element from the top of
/// `rope` that is not invalidated (`memory`) and whose annotated grasps have collision-free IK
/// (the plate at `tilt_deg`, the other arm where it is, the scenario's obstacles in the scene),
/// or the element in the hand when `arm` holds the rope alone — then samples `goal_samples`
/// goals in the arm's own region ([`GoalRegion::for_arm`](crate::lifting::GoalRegion::for_arm)), computes for each f_length =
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
            PortDef::input::<ArmPort>("arm").doc("the arm to plan for: left or right"),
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
        let seed = Seeds::next_for(&mut self.seeds, &ctx, t.path());
        let arm: ArmId = t.get_input::<ArmPort>("arm")?.0;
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
        let m = measure(&ctx).map_err(|e| hoist_engine::NodeError::new(e.to_string()))?;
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
            Err(e @ (SkillError::RopeExhausted { .. } | SkillError::NotInHand { .. })) => {
                return t.fail_with(e.to_string());
            }
            Err(e) => return Err(hoist_engine::NodeError::new(e.to_string())),
        };
        if ctx.viz.is_attached() {
            // The goals that were scored in full (the rest were bounded out), with their Q.
            let goals: Vec<GoalSample> = out
                .pairs
                .iter()
                .map(|p| GoalSample {
                    point: p.goal,
                    q: p.quality.total,
                })
                .collect();
            ctx.viz.goals(arm, &goals);
        }
        t.set_output("pairs", out)?;
        Ok(NodeStatus::Success)
    }
}
