//! The report document.

use serde::Serialize;
use serde_json::{Map, Value};

use super::records::{PullRecord, TumbleRecord};
use super::summary::Summary;

/// How the run ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    Success,
    Failure,
}

/// Where and why a run failed. `node` is the tree path of the failing node (empty when the run
/// failed before the tree was built).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct FailureReport {
    pub node: String,
    pub reason: String,
}

/// The plate as measured: its rotation about the pivot axis (deg) at the start and the end, and
/// whether it ended resting on the table turned 180° ± 5°. `null` when nothing measured it.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PlateReport {
    pub initial_tilt_deg: Option<f64>,
    pub final_tilt_deg: Option<f64>,
    pub flipped: Option<bool>,
}

/// What was run, for reading a report later.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct RunInfo {
    pub tree: String,
    pub scenario: Option<String>,
    /// `sim` or `ur3e`.
    pub backend: Option<String>,
    pub seed: Option<u64>,
    pub ticks: u64,
}

/// The JSON report of a run (SPEC §7), plus the run's identity, the simulator's events, the
/// root blackboard at the end, and warnings about records that could not be read.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Report {
    pub status: Status,
    pub failure: Option<FailureReport>,
    pub plate: PlateReport,
    pub pulls: Vec<PullRecord>,
    pub tumble: Option<TumbleRecord>,
    pub summary: Summary,
    pub run: RunInfo,
    /// Rope drops, arm contacts, slips and injected faults (simulator), in time order.
    pub events: Vec<Value>,
    pub warnings: Vec<String>,
    pub blackboard: Map<String, Value>,
}

impl Report {
    /// A failed run that never ticked (bad input, a back end that would not start).
    pub fn failed_before_start(tree: &str, reason: impl Into<String>) -> Report {
        Report {
            status: Status::Failure,
            failure: Some(FailureReport {
                node: String::new(),
                reason: reason.into(),
            }),
            plate: PlateReport::default(),
            pulls: Vec::new(),
            tumble: None,
            summary: Summary::default(),
            run: RunInfo {
                tree: tree.to_owned(),
                ..RunInfo::default()
            },
            events: Vec::new(),
            warnings: Vec::new(),
            blackboard: Map::new(),
        }
    }

    pub fn succeeded(&self) -> bool {
        self.status == Status::Success
    }

    /// The report as a JSON value (what `expect:` checks are evaluated on).
    pub fn to_json(&self) -> Value {
        serde_json::to_value(self).unwrap_or(Value::Null)
    }

    /// Write the report as pretty JSON.
    pub fn write(&self, path: &std::path::Path) -> std::io::Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(std::io::Error::other)?;
        std::fs::write(path, text + "\n")
    }
}
