//! Typed records of what the crane skills did: one per pulling action (`pulls`) and one for
//! the tumbling push (`tumble`), as SPEC §7 spells them. Every field is optional on input, so a
//! skill that does not know a value leaves it out; fields beyond these are kept as they are.

use hoist_robot::ArmId;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// Pulling the rope, or re-grasping it without a pull.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PullKind {
    #[default]
    Pull,
    Regrip,
}

/// The quality terms of the chosen init-goal pair (paper eq. J): Q = ωᵀ[f_length, f_load,
/// f_grasps].
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct QScores {
    pub length: Option<f64>,
    pub load: Option<f64>,
    pub grasps: Option<f64>,
    pub total: Option<f64>,
}

/// Wall-clock seconds of planning only, by part (the paper's Table IV rows).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlanningTimes {
    pub initial_grasps: f64,
    pub init_goal: f64,
    pub motion: f64,
}

impl PlanningTimes {
    pub fn total(&self) -> f64 {
        self.initial_grasps + self.init_goal + self.motion
    }
}

/// One pulling action.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PullRecord {
    pub arm: Option<ArmId>,
    pub kind: PullKind,
    /// Rope pulled in this action (mm).
    pub distance_mm: f64,
    /// Largest hand force during it (N).
    pub force_n: f64,
    pub tilt_before_deg: Option<f64>,
    pub tilt_after_deg: Option<f64>,
    pub predicted_tilt_deg: Option<f64>,
    pub goal_mm: Option<[f64; 3]>,
    pub q: Option<QScores>,
    pub planning_s: PlanningTimes,
    /// Anything else the skill recorded.
    #[serde(flatten)]
    pub extra: Map<String, Value>,
}

/// A number or a vector (the contact point may be given as a position along the pushing face
/// or as a point in the vertical plane).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Vector {
    Scalar(f64),
    Components(Vec<f64>),
}

/// One time instant of the tumbling push.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TumblePoint {
    pub tilt_deg: f64,
    pub contact_mm: Option<Vector>,
    pub f0_n: Option<[f64; 2]>,
    pub f1_n: Option<[f64; 2]>,
    pub tension_n: Option<f64>,
    #[serde(flatten)]
    pub extra: Map<String, Value>,
}

/// The tumbling push.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TumbleRecord {
    pub points: Vec<TumblePoint>,
    /// Wall-clock seconds of the optimisation.
    pub planning_s: f64,
    pub max_push_force_n: Option<f64>,
    #[serde(flatten)]
    pub extra: Map<String, Value>,
}
