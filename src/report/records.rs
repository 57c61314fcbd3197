//! Typed records of what the crane skills did, as SPEC §7 spells them.
//!
//! The pulling actions (`pulls`) are the skills' own typed records, re-exported here:
//! [`hoist_skills::records::PullRecord`] is the one schema, written by Pull and Regrip and read
//! by the report as it is. The tumbling push (`tumble`) is stored by its skill as JSON; its
//! record is read here leniently: every field is optional, so a skill that does not know a
//! value leaves it out; fields beyond these are kept as they are.

pub use hoist_skills::records::{PlanningTimes, Quality};
pub use hoist_skills::records::{PullKind, PullRecord};
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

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
