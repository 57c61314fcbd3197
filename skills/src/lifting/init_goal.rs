//! [`InitGoalPairs`]: what ScoreGoals hands to SwitchArm, Pull and Regrip — the initial grasp
//! point with its collision-free grasps, and the ranked init-goal pairs with their shared grasps
//! and qualities (paper §IV-A/B).

use hoist_engine::CustomPortType;
use hoist_robot::{ArmId, GraspId, IkBranch, Joints};
use nalgebra::{Isometry3, Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::records::{PlanningTimes, Quality};
pub use crate::support::error::SkippedElements;

/// One collision-free arm configuration holding the rope with an annotated grasp.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GraspConfig {
    /// The annotated grasp.
    pub grasp: GraspId,
    /// Index of its IK branch ([`IkBranch::index`]).
    pub branch: u8,
    /// Joints (rad).
    pub q: Joints,
}

impl GraspConfig {
    pub fn ik_branch(&self) -> IkBranch {
        IkBranch::ALL[usize::from(self.branch) & 7]
    }
}

/// The initial grasp point: the rope element a pull starts from (paper §IV-A).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialGrasp {
    /// Index of the element in the detected rope (top-most first).
    pub element: usize,
    /// World ← element (z along the rope toward the guide sheave).
    pub pose: Isometry3<f64>,
    /// l_init: distance from the guide sheave to the element (m).
    pub l_init_m: f64,
    /// The arm already holds the rope here, alone: its grasp is fixed (`candidates` is the
    /// held configuration only).
    pub held: bool,
    /// n_init: annotated grasps with a collision-free IK solution here.
    pub n_init: usize,
    /// The configurations a pull may start from (all collision-free solutions, or the held one).
    pub candidates: Vec<GraspConfig>,
    /// Elements above this one that were passed over, and why.
    pub skipped: SkippedElements,
}

impl InitialGrasp {
    /// Centre of the element (m).
    pub fn center(&self) -> Point3<f64> {
        Point3::from(self.pose.translation.vector)
    }
}

/// A grasp shared by the initial and the goal element, with the pulling poses at both.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SharedGraspPlan {
    pub grasp: GraspId,
    /// IK branch index of both configurations.
    pub branch: u8,
    /// Joints (rad) at the initial element.
    pub q_init: Joints,
    /// Joints (rad) at the goal element.
    pub q_goal: Joints,
}

/// One init-goal pair.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitGoalPair {
    /// The goal point (m).
    pub goal: Point3<f64>,
    /// l_i: distance from the guide sheave to the goal (m).
    pub l_goal_m: f64,
    /// Rope pulled by this pair: l_goal − l_init (m).
    pub pull_m: f64,
    /// θ_i: the rope's tilt from vertical between the guide and the goal (deg).
    pub theta_deg: f64,
    /// n_goal: shared, IK-feasible, collision-free grasps.
    pub n_goal: usize,
    /// f values and Q.
    pub quality: Quality,
    /// The shared grasps a pull may use (for a held rope, only the held grasp).
    pub grasps: Vec<SharedGraspPlan>,
}

/// How many goals took part at each stage of the scoring.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ScoringStats {
    /// Goals sampled in the arm's region.
    pub sampled: usize,
    /// Goals that pull at least the minimum length (the others would give rope back).
    pub pulling: usize,
    /// Goals whose shared grasps were computed (the rest could not beat the ranking).
    pub evaluated: usize,
    /// Goals with at least one usable shared grasp.
    pub feasible: usize,
}

/// The output of ScoreGoals for one arm.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitGoalPairs {
    pub arm: ArmId,
    /// The plate's tilt the pairs were scored at (deg).
    pub tilt_deg: f64,
    /// Where the rope leaves the guide sheave (m).
    pub guide: Point3<f64>,
    pub init: InitialGrasp,
    /// Ranked by Q, best first; empty when no goal has a usable shared grasp.
    pub pairs: Vec<InitGoalPair>,
    pub stats: ScoringStats,
    /// Initial grasps and init-goal pairs (motion is 0 here).
    pub planning_s: PlanningTimes,
}

impl CustomPortType for InitGoalPairs {
    const TYPE_NAME: &'static str = "hoist::InitGoalPairs";
}

/// The rope element frame at a goal point: z toward the guide sheave (the way the rope runs
/// from a hand that has pulled it there).
pub fn goal_element(goal: &Point3<f64>, guide: &Point3<f64>) -> Isometry3<f64> {
    let up = (guide - goal)
        .try_normalize(1e-12)
        .unwrap_or_else(Vector3::z);
    hoist_robot::element_frame(goal, &up)
}
