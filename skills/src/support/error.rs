//! Why a pulling skill could not plan or carry out its action. Every message names the arm and
//! says what was tried, so it reads as the skill's failure reason in the trace and the report.

use hoist_robot::{ArmId, BackendError};
use thiserror::Error;

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, PartialEq, Error)]
pub enum SkillError {
    /// The paper's final failure: no element of the detected rope can start a pull.
    #[error(
        "all {elements} rope elements exhausted for the {arm} arm: none has an annotated grasp \
         with collision-free IK ({} invalidated, {} out of reach, {} without a free grasp, {} \
         below the other arm's grip)",
        skipped.invalidated, skipped.out_of_reach, skipped.no_grasp, skipped.below_other_grip
    )]
    RopeExhausted {
        arm: ArmId,
        elements: usize,
        skipped: SkippedElements,
    },
    /// The arm is said to hold the rope, but no detected element is in its hand.
    #[error(
        "the {arm} arm holds the rope, but the nearest detected rope element is {distance_mm:.0} \
         mm from its grasp centre"
    )]
    NotInHand { arm: ArmId, distance_mm: f64 },
    /// Every init-goal pair (or initial grasp) failed to plan.
    #[error("{what} for the {arm} arm: {summary}")]
    NoPlan {
        arm: ArmId,
        what: &'static str,
        summary: String,
    },
    /// Opening this gripper would leave the loaded rope unheld.
    #[error(
        "the {arm} gripper is the only one holding the loaded rope ({force_n:.1} N): it must not \
         open"
    )]
    OnlyHolder { arm: ArmId, force_n: f64 },
    /// A gripper closed on nothing.
    #[error(
        "the {arm} gripper closed without catching the rope (opening {width_mm:.1} mm, no object \
         detected)"
    )]
    MissedRope { arm: ArmId, width_mm: f64 },
    /// A holding gripper lost the rope.
    #[error("the rope slipped out of the {arm} gripper {during}")]
    LostRope { arm: ArmId, during: &'static str },
    /// A hand force above the limit.
    #[error(
        "hand force limit: the {arm} hand bore {force_n:.1} N {during}, above the {limit_n:.1} N \
         limit; the arm was stopped holding the rope"
    )]
    ForceLimit {
        arm: ArmId,
        force_n: f64,
        limit_n: f64,
        during: &'static str,
    },
    /// The fingertip pressed harder than the limit (a windowed mean).
    #[error(
        "push force limit: the {arm} fingertip pressed {force_n:.1} N, above the {limit_n:.1} N \
         limit"
    )]
    PushForceLimit {
        arm: ArmId,
        force_n: f64,
        limit_n: f64,
    },
    /// A motion did not complete.
    #[error("the {arm} arm's {what} did not complete: {reason}")]
    MotionFailed {
        arm: ArmId,
        what: &'static str,
        reason: String,
    },
    /// The back end refused a call or failed.
    #[error("{0}")]
    Backend(#[from] BackendError),
    /// The inputs do not fit together.
    #[error("{0}")]
    Input(String),
}

/// Why elements above the initial grasp point were not used.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SkippedElements {
    /// Invalidated by an earlier failure.
    pub invalidated: usize,
    /// Farther from the shoulder than the arm reaches.
    pub out_of_reach: usize,
    /// No annotated grasp has a collision-free IK solution.
    pub no_grasp: usize,
    /// Below the grip of the other arm (grasping there would leave slack when it lets go).
    pub below_other_grip: usize,
}
