//! [`SkillError`]: why a skill could not plan or carry out what it was asked — the one error of
//! the nodes, the executor and the phases' execution planning. Every message names the arm and
//! says what was tried, so it reads as the skill's failure reason in the trace and the report.
//! The planners' own errors (the tumbling optimiser's, perception's, the robot's motion
//! planning) are kept as its source.

use std::sync::Arc;

use hoist_robot::{ArmId, BackendError, PlanError};
use thiserror::Error;

use crate::perception::PerceptionError;

use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Error)]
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
    /// The camera gave no frame.
    #[error("no camera frame: {0}")]
    Camera(BackendError),
    /// The camera's frame shows no plate.
    #[error("no plate found: {0}")]
    NoPlate(#[from] PerceptionError),
    /// No gripper holds the rope, though the skill needs one that does.
    #[error("no gripper holds the rope")]
    NoHolder,
    /// No configuration of the arm gets to what it must.
    #[error("the {arm} arm cannot reach {what}")]
    Unreachable { arm: ArmId, what: &'static str },
    /// RRT-Connect found no path.
    #[error("the {arm} arm: no path to {what}: {reason}")]
    NoPath {
        arm: ArmId,
        what: &'static str,
        reason: PlanError,
    },
    /// A motion could not be planned or timed.
    #[error(transparent)]
    Motion(#[from] PlanError),
    /// A round of the rope hands (a take-over or a stroke) could not be planned.
    #[error("the {arm} arm: {why}")]
    RopeHand { arm: ArmId, why: String },
    /// The hand found no direction to back off along far enough.
    #[error("the {arm} hand cannot back off {min_mm:.0} mm")]
    NoBackOff { arm: ArmId, min_mm: f64 },
    /// The hand's back-off cannot be timed within the joint limits.
    #[error("the {arm} hand's back-off: {reason}")]
    BackOffTiming { arm: ArmId, reason: PlanError },
    /// A stroke along the rope would be too short to be worth a round.
    #[error(
        "the {arm} arm can move the rope only {length_mm:.0} mm {} the guide sheave from its grasp",
        if *.toward { "toward" } else { "away from" }
    )]
    ShortStroke {
        arm: ArmId,
        length_mm: f64,
        toward: bool,
    },
    /// The holder cannot stroke and no take-over plans either.
    #[error("the {arm} arm can move the rope no further toward the guide sheave, and {take_over}")]
    RopeStuck {
        arm: ArmId,
        take_over: Box<SkillError>,
    },
    /// The return used its strokes and the plate is not down.
    #[error("the plate is still at {tilt_deg:.1}° after {strokes} strokes")]
    NotLowered { tilt_deg: f64, strokes: usize },
    /// Along the push the arm would jump between IK branches.
    #[error(
        "the {arm} arm would have to change its configuration by {change_rad:.2} rad between \
         instants {} and {step} of the push",
        .step - 1
    )]
    PushBranchJump {
        arm: ArmId,
        change_rad: f64,
        step: usize,
    },
    /// A link other than the pads would touch something during the push.
    #[error(
        "the {arm} arm's {link} would touch {other} {at_s:.1} s into the push ({tilt_deg:.1}°)"
    )]
    PushTouch {
        arm: ArmId,
        link: String,
        other: String,
        at_s: f64,
        tilt_deg: f64,
    },
    /// The push cannot be timed within the joint speed limits, even slowed down.
    #[error("{0} even three times slower")]
    TooFastSlowed(PlanError),
    /// The holder's grasp cannot follow the rope the push needs.
    #[error(
        "the {arm} arm cannot move the rope {rope_mm:.0} mm {} the guide sheave from its grasp{}",
        if *.away { "away from" } else { "toward" },
        .touch.as_ref().map(|t| format!(" ({t})")).unwrap_or_default()
    )]
    RopeOutOfReach {
        arm: ArmId,
        rope_mm: f64,
        away: bool,
        /// What the arm would touch there, if that is why.
        touch: Option<String>,
    },
    /// Hand-overs did not leave the arms where the push needs them.
    #[error("no arrangement of the arms after {0} hand-overs")]
    NoArrangement(usize),
    /// The push went in as many stretches as allowed and the plate has not tipped.
    #[error("the push is not done after {stretches} stretches (at {tilt_deg:.1}°)")]
    PushUnfinished { stretches: usize, tilt_deg: f64 },
    /// A planner failed (the tumbling optimiser): its error, as the source.
    #[error(transparent)]
    Planner(Arc<dyn std::error::Error + Send + Sync>),
    /// A part of a larger task failed: which part, then why.
    #[error("{what}: {source}")]
    During {
        what: &'static str,
        source: Box<SkillError>,
    },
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

impl SkillError {
    /// This error as the failure of `what`, a part of a larger task.
    pub fn during(self, what: &'static str) -> SkillError {
        SkillError::During {
            what,
            source: Box::new(self),
        }
    }
}
