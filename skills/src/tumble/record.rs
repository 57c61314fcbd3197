//! What TumblePush and ReturnRope did, for the report's `tumble` section (SPEC §7): the plan's
//! points, planning time and largest planned push (the SPEC fields), plus what was measured while
//! executing it. Written to [`crate::context::SkillLog::tumble`] as JSON.

use serde::{Deserialize, Serialize};

use super::plan::{TumblePlan, TumbleReportPoint};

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
    /// The plan (for the trajectory plot next to the report).
    pub plan: TumblePlan,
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

impl TumbleRecord {
    pub fn new(plan: &TumblePlan) -> TumbleRecord {
        let report = plan.report();
        TumbleRecord {
            points: report.points,
            planning_s: report.planning_s,
            max_push_force_n: report.max_push_force_n,
            pushing_arm: String::new(),
            holding_arm: String::new(),
            start_tilt_deg: plan.instants.first().map_or(0.0, |p| p.tilt.to_degrees()),
            planned_end_tilt_deg: plan.instants.last().map_or(0.0, |p| p.tilt.to_degrees()),
            pushed_to_tilt_deg: 0.0,
            segments: Vec::new(),
            measured_max_push_force_n: 0.0,
            measured_max_hand_force_n: 0.0,
            rope_taken_mm: 0.0,
            hand_overs: 0,
            start_s: 0.0,
            end_s: 0.0,
            plan: plan.clone(),
            return_rope: None,
        }
    }
}
