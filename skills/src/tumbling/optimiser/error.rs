//! Why a tumbling plan could not be made.

use thiserror::Error;

use super::force::RopeState;
use crate::support::InvalidPlate;

/// A tumbling planner failure, with what made it fail.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum TumbleError {
    #[error("invalid tumbling setting `{field}` = {value}: expected {expected}")]
    InvalidSetting {
        field: &'static str,
        value: f64,
        expected: &'static str,
    },
    #[error(transparent)]
    InvalidPlate(#[from] InvalidPlate),
    #[error("invalid tumbling site: {reason}")]
    InvalidSite { reason: String },
    #[error(
        "start tilt {start_deg:.1}° is outside (0°, {tipping_deg:.1}°): tumbling starts from a \
         plate that has not yet tipped"
    )]
    StartTilt { start_deg: f64, tipping_deg: f64 },
    #[error(
        "the rope has no direction at step {step} (tilt {tilt_deg:.1}°): the hook is at the pin"
    )]
    DegenerateRope { step: usize, tilt_deg: f64 },
    #[error(
        "no pushing point holds the plate at step {step} (tilt {tilt_deg:.1}°, {state} state): \
         {reason}"
    )]
    NoFeasiblePoint {
        step: usize,
        tilt_deg: f64,
        state: RopeState,
        reason: Infeasibility,
    },
    #[error(
        "no pushing sequence reaches step {step} (tilt {tilt_deg:.1}°): {block}{}",
        rejections(.rejected)
    )]
    NoSequence {
        step: usize,
        tilt_deg: f64,
        block: SequenceBlock,
        /// `(step, candidate)` pairs the kinematic check had rejected.
        rejected: Vec<(usize, usize)>,
    },
    #[error("the fingertip cannot leave the plate at the final tilt {tilt_deg:.1}°: {reason}")]
    Release { tilt_deg: f64, reason: ReleaseBlock },
    #[error("clarabel rejected the force problem: {reason}")]
    Solver { reason: String },
}

/// Why no pushing point of an instant balances the plate.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum Infeasibility {
    #[error(
        "the least push that holds the plate is {needed_n:.1} N (at {at_mm:.0} mm up the face), \
         above the {limit_n:.1} N limit"
    )]
    PushLimit {
        needed_n: f64,
        limit_n: f64,
        at_mm: f64,
    },
    #[error(
        "no push on the face balances gravity and the rope within the friction cones \
         (μ0 = {mu_table}, μ1 = {mu_finger}), whatever its strength"
    )]
    NoEquilibrium { mu_table: f64, mu_finger: f64 },
    #[error(
        "the centre of mass is {beyond_mm:.1} mm beyond the contact edge and the rope pulls the \
         plate forward too: nothing on the pushing face can hold it back, it topples forward"
    )]
    NothingHoldsBack { beyond_mm: f64 },
    #[error("the force solver did not converge ({status})")]
    Numerical { status: String },
}

/// What stops every sequence of pushing points at one step.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum SequenceBlock {
    #[error(
        "the nearest usable pushing point is {nearest_mm:.1} mm from every reachable one, more \
         than v_max·Δt = {limit_mm:.1} mm (speed constraint)"
    )]
    Speed { nearest_mm: f64, limit_mm: f64 },
    #[error(
        "every usable next point turns the push direction by at least {smallest_turn_deg:.1}°, \
         more than γ = {limit_deg:.1}° (direction constraint)"
    )]
    Direction {
        smallest_turn_deg: f64,
        limit_deg: f64,
    },
    #[error("no pushing point of this instant is usable")]
    NoCandidate,
}

/// Why the plate cannot be left to the rope and the table at the end of the push.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ReleaseBlock {
    #[error(
        "the rope would have to push ({tension_n:.1} N): the plate has not tipped over the \
         contact edge"
    )]
    RopeWouldPush { tension_n: f64 },
    #[error("the table would have to pull the plate down ({normal_n:.1} N)")]
    TableLifts { normal_n: f64 },
    #[error("the table force needs friction {needed:.2}, above μ0 = {mu_table:.2}: it would slide")]
    TableSlips { needed: f64, mu_table: f64 },
}

/// "; after the kinematic check rejected N pushing points (at steps a, b)", or nothing.
fn rejections(rejected: &[(usize, usize)]) -> String {
    if rejected.is_empty() {
        return String::new();
    }
    let mut steps: Vec<usize> = rejected.iter().map(|&(step, _)| step).collect();
    steps.sort_unstable();
    steps.dedup();
    let steps: Vec<String> = steps.iter().map(usize::to_string).collect();
    format!(
        "; after the kinematic check rejected {} pushing points (at steps {})",
        rejected.len(),
        steps.join(", ")
    )
}

impl From<TumbleError> for crate::support::SkillError {
    fn from(e: TumbleError) -> Self {
        crate::support::SkillError::Planner(std::sync::Arc::new(e))
    }
}
