//! What the skills did, for the run's report: one module for every record the skills write.
//!
//! [`SkillLog`] is what the run assembly reads at the end: one [`PullRecord`] per pulling
//! action (the report's `pulls` entries as they are), the tumble's [`TumbleRecord`] (as JSON:
//! the report reads it leniently) and the tilts DetectPlate measured. These types depend on
//! nothing else in this crate, so every planner and node can fill them in.

use hoist_robot::ArmId;
use serde::{Deserialize, Serialize};

/// The tumble as carried out.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TumbleRecord {
    /// One per planned instant: tilt, contact point, F0, F1 and T of the rope-held state.
    pub points: Vec<TumbleReportPoint>,
    /// Wall-clock seconds of the tumbling optimisation (force problems, sequence, lazy IK).
    pub planning_s: f64,
    /// Largest fingertip force of the plan (N).
    pub max_push_force_n: f64,
    pub pushing_arm: String,
    pub holding_arm: String,
    /// Tilt the push started from, as measured (deg).
    pub start_tilt_deg: f64,
    /// Tilt of the last planned instant (deg).
    pub planned_end_tilt_deg: f64,
    /// Tilt of the last instant pushed to (deg): the planned end, or an earlier instant past the
    /// tipping tilt where the rope alone holds the plate.
    pub pushed_to_tilt_deg: f64,
    /// The push as carried out, one entry per stretch a holding grasp could follow (more than
    /// one when the rope the plate needs exceeds one arm's stroke: a thick plate).
    pub segments: Vec<PushSegment>,
    /// Largest fingertip force measured by the pushing arm's wrist sensor while pushing (N, mean
    /// over 0.1 s).
    pub measured_max_push_force_n: f64,
    /// Largest hand force of the holding arm while the push ran (N, mean over 0.1 s).
    pub measured_max_hand_force_n: f64,
    /// Rope the holding arms took in (+) or paid out (−) over the push, planned (mm).
    pub rope_taken_mm: f64,
    /// Hand-overs before the push (all stretches) so that the holding arm could follow the rope.
    pub hand_overs: usize,
    /// Back-end clock at the start and end of the push (s).
    pub start_s: f64,
    pub end_s: f64,
    /// The plan as the optimiser made it (the optimiser's `TumblePlan` as JSON),
    /// for the trajectory plot next to the report.
    pub plan: serde_json::Value,
    /// The return, once ReturnRope ran.
    #[serde(rename = "return")]
    pub return_rope: Option<ReturnRecord>,
}

/// One stretch of the push: from a measured tilt to an instant where the rope alone holds the
/// plate, with one holding grasp.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PushSegment {
    pub start_tilt_deg: f64,
    pub end_tilt_deg: f64,
    pub holding_arm: String,
    /// Rope the holding arm took in (+) or paid out (−), planned (mm).
    pub rope_taken_mm: f64,
    /// Hand-overs before this stretch.
    pub hand_overs: usize,
    /// Back-end clock at the start and end (s).
    pub start_s: f64,
    pub end_s: f64,
}

/// What ReturnRope did.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ReturnRecord {
    /// Hand-over-hand rounds (strokes).
    pub strokes: usize,
    /// Rope moved toward the guide sheave (mm).
    pub rope_returned_mm: f64,
    /// Tilts measured by the camera after each stroke (deg).
    pub measured_tilts_deg: Vec<f64>,
    /// Largest hand force while returning (N).
    pub max_hand_force_n: f64,
    /// Back-end clock at the start and end (s).
    pub start_s: f64,
    pub end_s: f64,
}

/// The planned part of the report's `tumble` section.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TumbleReport {
    pub points: Vec<TumbleReportPoint>,
    pub planning_s: f64,
    pub max_push_force_n: f64,
}

/// One instant in the report: forces of the rope-held state, plane components `[a, z]` (a
/// horizontal toward the hooked edge's side, z up).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TumbleReportPoint {
    pub tilt_deg: f64,
    /// The fingertip's contact point in the world (mm).
    pub contact_mm: [f64; 3],
    pub f0_n: [f64; 2],
    pub f1_n: [f64; 2],
    pub tension_n: f64,
}

/// Records the skills append during a run; the run assembly turns them into the report's
/// `pulls`, `tumble` and `plate` sections. [`PullRecord`] is the report's `pulls`
/// entry as it is (the report re-exports it); the tumble's record is the tumbling skill's JSON.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct SkillLog {
    /// One record per pulling action (Pull or Regrip), in order.
    pub pulls: Vec<PullRecord>,
    pub tumble: Option<serde_json::Value>,
    /// Every tilt DetectPlate measured (deg), in order: on the real robot the report's `plate`
    /// section comes from these.
    pub plate_tilts: Vec<f64>,
}

impl SkillLog {
    /// A tilt DetectPlate measured: kept in `plate_tilts`, and the tilt after the last action
    /// that has none yet (the paper's re-recognition after each action).
    pub fn complete_last(&mut self, tilt_deg: f64) {
        self.plate_tilts.push(tilt_deg);
        if let Some(r) = self.pulls.last_mut()
            && r.tilt_after_deg.is_none()
        {
            r.tilt_after_deg = Some(tilt_deg);
        }
    }
}

/// What kind of pulling action a record is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PullKind {
    /// The rope was pulled.
    Pull,
    /// No init-goal pair worked: the arm took hold of the rope at its initial pulling pose
    /// without pulling.
    Regrip,
}

/// One pulling action, as the report's `pulls` entries and the paper's Tables II–IV.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PullRecord {
    pub arm: ArmId,
    pub kind: PullKind,
    /// Rope pulled in this action (mm): the growth of the rope's run from the guide sheave to
    /// the grasping hand, measured from the arm's joints before and after. 0 for a regrip.
    pub distance_mm: f64,
    /// Largest hand force during the action (N), from the wrist force/torque sensor.
    pub force_n: f64,
    /// Tilt before the action (deg), as DetectPlate measured it.
    pub tilt_before_deg: f64,
    /// Tilt after the action (deg), as the next DetectPlate measured it.
    pub tilt_after_deg: Option<f64>,
    /// PredictAngle's tilt for the pull made (deg); none for a regrip.
    pub predicted_tilt_deg: Option<f64>,
    /// Where the pull ended (mm, world); for a regrip the initial grasp point.
    pub goal_mm: [f64; 3],
    /// The goal's qualities; none for a regrip.
    pub q: Option<Quality>,
    /// Planning time of the action (s): initial grasps, init-goal pairs, motion — including the
    /// hand-over (SwitchArm) that prepared it.
    pub planning_s: PlanningTimes,
    /// Back-end clock when the action started and ended (s): the run assembly can look up
    /// ground truth (the simulator's tilt) at these times.
    pub start_s: f64,
    pub end_s: f64,
    /// The other arm was moved away from the lifted plate first (the paper's "Yes²").
    pub moved_other_arm: bool,
}

impl PullRecord {
    /// A record of `kind` by `arm` with nothing measured yet (zeros, no tilts, no qualities).
    pub fn new(arm: ArmId, kind: PullKind) -> PullRecord {
        PullRecord {
            arm,
            kind,
            distance_mm: 0.0,
            force_n: 0.0,
            tilt_before_deg: 0.0,
            tilt_after_deg: None,
            predicted_tilt_deg: None,
            goal_mm: [0.0; 3],
            q: None,
            planning_s: PlanningTimes::default(),
            start_s: 0.0,
            end_s: 0.0,
            moved_other_arm: false,
        }
    }
}

/// The three qualities of one goal and their weighted sum (the report's `q`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Quality {
    /// f_length ∈ [0, 1].
    pub length: f64,
    /// f_load ∈ [0, 1].
    pub load: f64,
    /// f_grasps ∈ [0, 1].
    pub grasps: f64,
    /// Q = ωᵀf.
    pub total: f64,
}

/// Planning time (s) of one pulling action, by part (the report's `planning_s`, paper
/// Table IV).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PlanningTimes {
    /// Finding the initial grasp point and its collision-free grasps.
    pub initial_grasps: f64,
    /// Sampling goals, shared grasps, qualities and ranking.
    pub init_goal: f64,
    /// RRT-Connect and straight-line QP motions (approach, pull, hand-over retreat).
    pub motion: f64,
}

impl PlanningTimes {
    pub fn total(&self) -> f64 {
        self.initial_grasps + self.init_goal + self.motion
    }

    pub fn add(&mut self, other: &PlanningTimes) {
        self.initial_grasps += other.initial_grasps;
        self.init_goal += other.init_goal;
        self.motion += other.motion;
    }
}
