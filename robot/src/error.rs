//! Errors of the robot model, planning and grasp data, and of back ends.

use std::sync::Arc;

use thiserror::Error;

use crate::arm::ArmId;
use crate::collision::Collision;

/// Why a [`crate::Backend`] call failed.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum BackendError {
    /// The connection to the arm's controller dropped.
    #[error("{arm} arm: connection lost: {reason}")]
    ConnectionLost {
        /// The arm concerned.
        arm: ArmId,
        /// What went wrong, in words.
        reason: String,
    },
    /// The arm is in a protective stop.
    #[error("{arm} arm: protective stop")]
    ProtectiveStop {
        /// The arm concerned.
        arm: ArmId,
    },
    /// The arm is in an emergency stop.
    #[error("{arm} arm: emergency stop")]
    EmergencyStop {
        /// The arm concerned.
        arm: ArmId,
    },
    /// A trajectory was refused (start mismatch, limits).
    #[error("{arm} arm: trajectory rejected: {reason}")]
    TrajectoryRejected {
        /// The arm concerned.
        arm: ArmId,
        /// What went wrong, in words.
        reason: String,
    },
    /// The gripper failed.
    #[error("{arm} arm: gripper: {reason}")]
    Gripper {
        /// The arm concerned.
        arm: ArmId,
        /// What went wrong, in words.
        reason: String,
    },
    /// A hand force exceeded its limit.
    #[error("{arm} arm: force limit: {force_n:.1} N exceeds {limit_n:.1} N")]
    ForceLimit {
        /// The arm concerned.
        arm: ArmId,
        /// Measured force (N).
        force_n: f64,
        /// The limit (N).
        limit_n: f64,
    },
    /// The camera gave no usable frame.
    #[error("camera: {reason}")]
    Camera {
        /// What went wrong, in words.
        reason: String,
    },
}

/// Where in a robot file a problem is: the file and, when it could be found, the line of the
/// element concerned (urdf-rs reports no positions, so hoist looks the element up itself).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FileLocation {
    /// The file.
    pub file: String,
    /// The line (1-based), when found.
    pub line: Option<usize>,
}

impl std::fmt::Display for FileLocation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.line {
            Some(line) => write!(f, "{}:{line}", self.file),
            None => f.write_str(&self.file),
        }
    }
}

/// Why a robot description (URDF) could not be loaded.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum UrdfError {
    /// The file could not be read.
    #[error("{file}: cannot read: {reason}")]
    Io {
        /// The file concerned.
        file: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// urdf-rs could not parse the file (its messages carry no position).
    #[error("{file}: not a valid URDF: {reason}")]
    Parse {
        /// The file concerned.
        file: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// A link hoist needs is not in the file.
    #[error("{at}: missing link '{link}' ({needed_for})")]
    MissingLink {
        /// Where in the file.
        at: FileLocation,
        /// The link's name.
        link: String,
        /// What hoist needs it for.
        needed_for: String,
    },
    /// A joint hoist needs is not in the file.
    #[error("{at}: missing joint '{joint}' ({needed_for})")]
    MissingJoint {
        /// Where in the file.
        at: FileLocation,
        /// The joint's name.
        joint: String,
        /// What hoist needs it for.
        needed_for: String,
    },
    /// A joint is not what hoist needs.
    #[error("{at}: joint '{joint}': {reason}")]
    Joint {
        /// Where in the file.
        at: FileLocation,
        /// The joint's name.
        joint: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// A link is not what hoist needs.
    #[error("{at}: link '{link}': {reason}")]
    Link {
        /// Where in the file.
        at: FileLocation,
        /// The link's name.
        link: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// An arm's joint chain does not reproduce the UR3e's DH kinematics.
    #[error(
        "{file}: {arm} arm: the URDF chain disagrees with the UR3e DH model by {position_mm:.3} mm \
         and {angle_deg:.4}° at q = {q:?} rad"
    )]
    WrongChain {
        /// The file concerned.
        file: String,
        /// The arm concerned.
        arm: ArmId,
        /// Flange position error (mm).
        position_mm: f64,
        /// Flange orientation error (degrees).
        angle_deg: f64,
        /// The joint configuration (rad).
        q: [f64; 6],
    },
}

/// Why a motion could not be planned.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum PlanError {
    /// The start configuration collides.
    #[error("start configuration is in collision: {0}")]
    StartInCollision(Collision),
    /// The goal configuration collides.
    #[error("goal configuration is in collision: {0}")]
    GoalInCollision(Collision),
    /// A configuration is outside the joint limits.
    #[error("{which} configuration {q:?} is outside the joint limits")]
    OutsideLimits {
        /// "start" or "goal".
        which: &'static str,
        /// The joint configuration (rad).
        q: [f64; 6],
    },
    /// The goal pose has no IK solution.
    #[error("goal pose is unreachable: no inverse-kinematics solution")]
    NoIk,
    /// Every IK solution of the goal pose collides.
    #[error("goal pose is unreachable: every inverse-kinematics solution collides (first: {0})")]
    AllIkInCollision(Collision),
    /// RRT-Connect used its iteration budget.
    #[error("no path found within the budget of {iterations} iterations")]
    IterationBudget {
        /// The iteration budget.
        iterations: usize,
    },
    /// RRT-Connect hit its wall-clock limit.
    #[error("no path found within the time limit of {limit_s:.3} s")]
    Timeout {
        /// The time limit (s).
        limit_s: f64,
    },
    /// A straight-line step's QP has no solution.
    #[error("straight line: QP infeasible at s = {s:.3} ({reason})")]
    QpInfeasible {
        /// Where along the line (0 at the start, 1 at the goal).
        s: f64,
        /// What went wrong, in words.
        reason: String,
    },
    /// The TCP cannot follow the line any further.
    #[error(
        "straight line leaves the workspace at s = {s:.3}: the hand is {deviation_mm:.2} mm off \
         the line (limit {limit_mm:.2} mm)"
    )]
    LineLeavesWorkspace {
        /// Where along the line (0 at the start, 1 at the goal).
        s: f64,
        /// Distance of the hand from the line (mm).
        deviation_mm: f64,
        /// The allowed distance (mm).
        limit_mm: f64,
    },
    /// A straight-line step collides.
    #[error("straight line collides at s = {s:.3}: {collision}")]
    LineInCollision {
        /// Where along the line (0 at the start, 1 at the goal).
        s: f64,
        /// What collides.
        collision: Collision,
    },
    /// The planner was given unusable input.
    #[error("invalid planner input: {0}")]
    InvalidInput(String),
    /// A timed trajectory would drive a joint past its speed limit.
    #[error("joint {joint} would move at {speed:.2} rad/s at {at_s:.2} s, above {limit:.2} rad/s")]
    TooFast {
        /// The joint, 1 (base) to 6 (wrist 3).
        joint: usize,
        /// Its speed there (rad/s, signed).
        speed: f64,
        /// The limit (rad/s).
        limit: f64,
        /// When (s from the trajectory's start).
        at_s: f64,
    },
}

/// Why a grasp file could not be loaded.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum GraspFileError {
    /// The file could not be read.
    #[error("{file}: cannot read: {reason}")]
    Io {
        /// The file concerned.
        file: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// The JSON is malformed or does not fit the format.
    #[error("{file}:{line}:{column}: {reason}")]
    Syntax {
        /// The file concerned.
        file: String,
        /// Line (1-based).
        line: usize,
        /// Column (1-based).
        column: usize,
        /// What went wrong, in words.
        reason: String,
    },
    /// A grasp is invalid.
    #[error("{file}: grasp '{grasp}': {reason}")]
    Grasp {
        /// The file concerned.
        file: String,
        /// The grasp's name.
        grasp: String,
        /// What went wrong, in words.
        reason: String,
    },
    /// The file as a whole is invalid.
    #[error("{file}: {reason}")]
    Set {
        /// The file concerned.
        file: String,
        /// What went wrong, in words.
        reason: String,
    },
}

/// A shared, cheaply cloned name (link names inside collision reports).
pub type Name = Arc<str>;
