//! How one world's run ended, read from its report and its exit: the outcome class the sweep
//! counts, the failing node and the failure class of the taxonomy, and what the run measured.

use serde::{Deserialize, Serialize};
use serde_json::Value;

/// What a sweep counts a world as.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OutcomeClass {
    /// The run succeeded (exit 0).
    Succeeded,
    /// The run failed cleanly or not (exit 1).
    Failed,
    /// The whole-task feasibility check refused the world before any arm moved: the report
    /// says `feasibility: {accepted: false, reason}`. Not counted against the success rate.
    Rejected,
    /// The run did not end by itself with a report: a crash, a signal, bad input (exit 2), or
    /// the sweep's wall-clock bound.
    Crashed,
}

impl OutcomeClass {
    pub fn as_str(self) -> &'static str {
        match self {
            OutcomeClass::Succeeded => "succeeded",
            OutcomeClass::Failed => "failed",
            OutcomeClass::Rejected => "rejected",
            OutcomeClass::Crashed => "crashed",
        }
    }
}

/// How the run's process ended.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", tag = "how")]
pub enum Exit {
    Code {
        code: i32,
    },
    Signal,
    /// Killed by the sweep after its wall-clock bound (s).
    Timeout {
        after_s: u64,
    },
    /// The process could not be started.
    NotStarted {
        error: String,
    },
}

/// One world's result (everything here is reproducible from the seed; wall times are kept
/// apart, in the sweep's timing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    pub outcome: OutcomeClass,
    pub exit: Exit,
    /// The report was written and parsed.
    pub report: bool,
    /// The failing node's path, with repetition counters (`::8`) removed.
    pub node: Option<String>,
    pub reason: Option<String>,
    /// The failure class of the taxonomy ([`failure_class`]).
    pub class: Option<String>,
    pub flipped: Option<bool>,
    pub final_tilt_deg: Option<f64>,
    pub rope_drops: Option<u64>,
    /// Names of the invariants the simulator found violated (`report.invariants`).
    pub violations: Vec<String>,
    pub max_hand_force_n: Option<f64>,
    pub max_push_force_n: Option<f64>,
    pub sim_time_s: Option<f64>,
    /// A failure that ended cleanly: exit 1, a report, no rope drop, and the loaded rope held
    /// throughout (no `rope_held` violation).
    pub clean: bool,
}

/// A failure reason's class, for counting: the first rule whose every fragment the reason
/// contains names it; otherwise `other: ` and the reason's first clause with numbers
/// removed, so new kinds of failure still group.
const CLASSES: &[(&str, &[&str])] = &[
    ("infeasible: feasibility check", &["infeasible"]),
    ("lift: below the threshold", &["below the threshold"]),
    ("lift: no init-goal pair", &["no init-goal pair"]),
    (
        "lift: rope elements exhausted",
        &["rope elements exhausted"],
    ),
    (
        "grasp: gripper missed the rope",
        &["closed without catching the rope"],
    ),
    (
        "hand-over: no grasp of the rope",
        &["hand-over", "no collision-free grasp"],
    ),
    ("hand-over: no path", &["hand-over", "no path"]),
    (
        "push approach: no path to the face",
        &["no path to the pushing face"],
    ),
    (
        "push approach: no pose behind the point",
        &["cannot reach a pose behind"],
    ),
    ("push: link would touch", &["the push", "would touch"]),
    ("push: IK branch jump", &["change its configuration by"]),
    ("tumbling plan: topples forward", &["topple"]),
    (
        "tumbling plan: no holding push",
        &["no pushing point holds the plate"],
    ),
    ("tumbling plan: other", &["tumbling plan"]),
    ("force: push above the limit", &["push force limit"]),
    ("force: hand above the limit", &["hand force"]),
    ("rope: dropped or lost", &["rope"]),
    ("time limit", &["time limit"]),
    ("fault", &["protective stop"]),
];

/// The taxonomy's class of a failure reason.
pub fn failure_class(reason: &str) -> String {
    let lower = reason.to_lowercase();
    for (name, fragments) in CLASSES {
        if fragments.iter().all(|f| lower.contains(f)) {
            return (*name).to_owned();
        }
    }
    let first = lower.split([':', ';', '\n']).next().unwrap_or_default();
    let words: Vec<&str> = first
        .split_whitespace()
        .filter(|w| !w.chars().any(|c| c.is_ascii_digit()))
        .take(8)
        .collect();
    format!("other: {}", words.join(" "))
}

/// `lift/LiftTurn::8/take_over` → `lift/LiftTurn/take_over`.
pub fn node_kind(path: &str) -> String {
    path.split('/')
        .map(|part| match part.split_once("::") {
            Some((name, n)) if n.chars().all(|c| c.is_ascii_digit()) => name,
            _ => part,
        })
        .collect::<Vec<_>>()
        .join("/")
}

fn f64_at(v: &Value, path: &[&str]) -> Option<f64> {
    path.iter().try_fold(v, |v, k| v.get(*k))?.as_f64()
}

impl RunResult {
    /// The result of a run that ended with `exit` and wrote `report` (if it parses).
    pub fn from_run(exit: Exit, report: Option<&Value>) -> RunResult {
        let code = match exit {
            Exit::Code { code } => Some(code),
            _ => None,
        };
        let failure = report
            .and_then(|r| r.get("failure"))
            .filter(|f| !f.is_null());
        let node = failure.and_then(|f| f["node"].as_str()).map(|n| {
            if n.is_empty() {
                "start".to_owned()
            } else {
                node_kind(n)
            }
        });
        let mut reason = failure
            .and_then(|f| f["reason"].as_str())
            .map(str::to_owned);
        let rejected = report
            .and_then(|r| r.get("feasibility"))
            .and_then(|f| f.get("accepted"))
            .and_then(Value::as_bool)
            == Some(false);
        let outcome = match (code, report.is_some()) {
            _ if rejected => OutcomeClass::Rejected,
            (Some(0), true) => OutcomeClass::Succeeded,
            (Some(1), true) => OutcomeClass::Failed,
            _ => OutcomeClass::Crashed,
        };
        if reason.is_none() && outcome == OutcomeClass::Crashed {
            reason = Some(match &exit {
                Exit::Code { code } => format!("exit {code} without a report"),
                Exit::Signal => "killed by a signal".to_owned(),
                Exit::Timeout { after_s } => format!("still running after {after_s} s wall time"),
                Exit::NotStarted { error } => format!("could not start: {error}"),
            });
        }
        if rejected && reason.is_none() {
            reason = report
                .and_then(|r| r["feasibility"]["reason"].as_str())
                .map(str::to_owned);
        }
        let class = match outcome {
            OutcomeClass::Succeeded => None,
            OutcomeClass::Crashed => Some(match exit {
                Exit::Timeout { .. } => "crash: wall-clock bound".to_owned(),
                _ => "crash: no report".to_owned(),
            }),
            _ => reason.as_deref().map(failure_class),
        };
        let violations: Vec<String> = report
            .and_then(|r| r["invariants"]["violations"].as_array())
            .map(|v| {
                v.iter()
                    .filter_map(|x| x["invariant"].as_str().map(str::to_owned))
                    .collect()
            })
            .unwrap_or_default();
        let rope_drops = report.and_then(|r| r["summary"]["rope_drops"].as_u64());
        let clean = outcome == OutcomeClass::Failed
            && rope_drops == Some(0)
            && !violations.iter().any(|v| v == "rope_held");
        let r = report.cloned().unwrap_or(Value::Null);
        RunResult {
            outcome,
            exit,
            report: report.is_some(),
            node,
            reason,
            class,
            flipped: r["plate"]["flipped"].as_bool(),
            final_tilt_deg: f64_at(&r, &["plate", "final_tilt_deg"]),
            rope_drops,
            violations,
            max_hand_force_n: f64_at(&r, &["summary", "max_hand_force_n"]),
            max_push_force_n: f64_at(&r, &["tumble", "measured_max_push_force_n"]),
            sim_time_s: f64_at(&r, &["summary", "sim_time_s"]),
            clean,
        }
    }

    /// `node: class` of a world that did not succeed.
    pub fn taxon(&self) -> Option<(String, String)> {
        Some((self.node.clone().unwrap_or_default(), self.class.clone()?))
    }

    /// How it ended, for a reproducer's first line.
    pub fn ended(&self) -> String {
        let at = self.node.as_deref().unwrap_or("start");
        let why = self.reason.as_deref().unwrap_or("no reason given");
        format!("{} at {at}: {why}", self.outcome.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reasons_fall_into_the_issue_s_classes() {
        let cases = [
            (
                "the plate is at 12.6°, below the threshold 49.0° (less 2.0° of tolerance)",
                "lift: below the threshold",
            ),
            (
                "the left arm: no path to the pushing face: no path found within the budget of 4000 iterations",
                "push approach: no path to the face",
            ),
            (
                "the push: the left arm's left_wrist_2_link would touch Table 1.1 s into the push (54.9°)",
                "push: link would touch",
            ),
            (
                "hand-over before the push: the left arm: no collision-free grasp of the rope at (171, -403, 937) mm",
                "hand-over: no grasp of the rope",
            ),
            (
                "push force limit: the left fingertip pressed 171.6 N, above the 30.0 N limit",
                "force: push above the limit",
            ),
            (
                "hand force limit: the left hand bore 91.5 N while holding the rope, above the 30.0 N limit",
                "force: hand above the limit",
            ),
            (
                "tumbling plan: no pushing point holds the plate at step 6 (tilt 87.0°)",
                "tumbling plan: no holding push",
            ),
        ];
        for (reason, class) in cases {
            assert_eq!(failure_class(reason), class, "{reason}");
        }
        assert_eq!(
            failure_class("Something 12 new: went 3.4 mm wrong"),
            "other: something new"
        );
        assert_eq!(
            node_kind("lift/LiftTurn::8/take_over"),
            "lift/LiftTurn/take_over"
        );
    }

    #[test]
    fn outcomes_come_from_the_exit_and_the_report() {
        let failed = serde_json::json!({
            "status": "failure",
            "failure": {"node": "flip/tumble", "reason": "push force limit: 40 N"},
            "plate": {"flipped": false, "final_tilt_deg": 60.0},
            "summary": {"rope_drops": 0, "max_hand_force_n": 12.0, "sim_time_s": 80.0},
            "invariants": {"violations": []}
        });
        let r = RunResult::from_run(Exit::Code { code: 1 }, Some(&failed));
        assert_eq!(r.outcome, OutcomeClass::Failed);
        assert!(r.clean);
        assert_eq!(r.taxon().unwrap().1, "force: push above the limit");
        assert!(
            r.ended()
                .starts_with("failed at flip/tumble: push force limit")
        );
        let mut rejected = failed.clone();
        rejected["feasibility"] = serde_json::json!({"accepted": false, "reason": "too heavy"});
        let r = RunResult::from_run(Exit::Code { code: 1 }, Some(&rejected));
        assert_eq!(r.outcome, OutcomeClass::Rejected);
        let r = RunResult::from_run(Exit::Timeout { after_s: 300 }, None);
        assert_eq!(r.outcome, OutcomeClass::Crashed);
        assert!(!r.clean);
        assert_eq!(r.class.as_deref(), Some("crash: wall-clock bound"));
        let mut dropped = failed;
        dropped["summary"]["rope_drops"] = 1.into();
        assert!(!RunResult::from_run(Exit::Code { code: 1 }, Some(&dropped)).clean);
    }
}
