//! `expect:` — what a scenario test asserts about a run, checked against its report.
//!
//! ```yaml
//! expect:
//!   status: success                     # or failure
//!   flipped: true                       # report plate.flipped
//!   failure: {node: Pull, reason: "hand force"}   # failure node, substring of its reason
//!   nodes: {Pull: success, SwitchArm: success}    # final status of named nodes
//!   summary.max_hand_force_n: {max: 30}           # any report field by dotted path:
//!   summary.rope_drops: 0                         #   {min, max} bounds or an exact value
//!   pulls.0.arm: right
//! ```
//! Field paths start at a report section (`status`, `failure`, `plate`, `pulls`, `tumble`,
//! `summary`); list items are numbered from 0.

use serde::Serialize;
use serde_json::Value;

/// Report sections a field check may start at (SPEC §7).
pub const REPORT_ROOTS: [&str; 6] = ["status", "failure", "plate", "pulls", "tumble", "summary"];

/// Node statuses a `nodes:` check may name.
pub const NODE_STATUSES: [&str; 5] = ["idle", "running", "success", "failure", "skipped"];

/// A check of one report value.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Bound {
    /// A number within [min, max] (either may be open).
    Range { min: Option<f64>, max: Option<f64> },
    /// Exactly this value.
    Equals(Value),
}

impl Bound {
    /// Why `value` fails the check, if it does.
    pub fn violation(&self, value: Option<&Value>) -> Option<String> {
        let Some(v) = value else {
            return Some("is missing from the report".to_owned());
        };
        match self {
            Bound::Range { min, max } => {
                let Some(x) = v.as_f64() else {
                    return Some(format!("is {v}, not a number"));
                };
                match (min, max) {
                    (Some(lo), _) if x < *lo => Some(format!("is {x}, below the minimum {lo}")),
                    (_, Some(hi)) if x > *hi => Some(format!("is {x}, above the maximum {hi}")),
                    _ => None,
                }
            }
            Bound::Equals(want) => {
                let same = match (want.as_f64(), v.as_f64()) {
                    (Some(a), Some(b)) => (a - b).abs() <= 1e-9 * a.abs().max(1.0),
                    _ => want == v,
                };
                (!same).then(|| format!("is {v}, expected {want}"))
            }
        }
    }
}

/// The expected end of the run's failure.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct FailureExpect {
    pub node: Option<String>,
    pub reason: Option<String>,
}

/// Everything `expect:` asserts.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Expect {
    /// "success" or "failure".
    pub status: Option<String>,
    pub flipped: Option<bool>,
    pub failure: Option<FailureExpect>,
    /// (node name or path, final status)
    pub nodes: Vec<(String, String)>,
    /// (dotted report path, check)
    pub fields: Vec<(String, Bound)>,
}

/// The value at a dotted path (`summary.max_hand_force_n`, `pulls.0.arm`) of a JSON report.
pub fn lookup<'a>(report: &'a Value, path: &str) -> Option<&'a Value> {
    path.split('.').try_fold(report, |v, part| match v {
        Value::Array(items) => part.parse::<usize>().ok().and_then(|i| items.get(i)),
        Value::Object(map) => map.get(part),
        _ => None,
    })
}

impl Expect {
    /// Every way the run (its JSON `report` and the final status of each named node, by
    /// `node_status`) misses the expectations; empty when it meets them all.
    pub fn failures(
        &self,
        report: &Value,
        node_status: &dyn Fn(&str) -> Option<String>,
    ) -> Vec<String> {
        let mut out = Vec::new();
        if let Some(want) = &self.status
            && let Some(why) =
                Bound::Equals(Value::from(want.as_str())).violation(report.get("status"))
        {
            out.push(format!("status {why}"));
        }
        if let Some(want) = self.flipped
            && let Some(why) =
                Bound::Equals(Value::from(want)).violation(lookup(report, "plate.flipped"))
        {
            out.push(format!("plate.flipped {why}"));
        }
        if let Some(f) = &self.failure {
            let failure = report.get("failure").filter(|v| !v.is_null());
            match failure {
                None => out.push("the run did not fail".to_owned()),
                Some(fv) => {
                    if let Some(node) = &f.node {
                        let got = fv.get("node").and_then(Value::as_str).unwrap_or("");
                        if !got.contains(node.as_str()) {
                            out.push(format!("failed at '{got}', expected '{node}'"));
                        }
                    }
                    if let Some(reason) = &f.reason {
                        let got = fv.get("reason").and_then(Value::as_str).unwrap_or("");
                        if !got.contains(reason.as_str()) {
                            out.push(format!(
                                "failure reason '{got}' does not contain '{reason}'"
                            ));
                        }
                    }
                }
            }
        }
        for (node, want) in &self.nodes {
            match node_status(node) {
                Some(got) if got.eq_ignore_ascii_case(want) => {}
                Some(got) => out.push(format!("node {node} ended {got}, expected {want}")),
                None => out.push(format!("node {node} is not in the tree")),
            }
        }
        for (path, bound) in &self.fields {
            if let Some(why) = bound.violation(lookup(report, path)) {
                out.push(format!("{path} {why}"));
            }
        }
        out
    }
}

/// The JSON Schema of `expect:` (for `hoist schema scenario`), from the same names the checks
/// use: [`REPORT_ROOTS`] and [`NODE_STATUSES`].
pub fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    let bound = serde_json::json!({
        "description": "an exact value, or bounds {min, max} or {eq} on a number",
        "anyOf": [
            {"type": ["string", "number", "boolean", "null", "array"]},
            {
                "type": "object",
                "properties": {
                    "min": {"type": "number"},
                    "max": {"type": "number"},
                    "eq": {"type": "number"},
                },
                "additionalProperties": false,
                "minProperties": 1,
            },
        ],
    });
    let statuses: Vec<String> = NODE_STATUSES
        .iter()
        .flat_map(|s| [s.to_string(), s.to_ascii_uppercase()])
        .collect();
    // A report field is a dotted path (`status` and `failure` alone are the checks above).
    let fields = format!("^({})\\.", REPORT_ROOTS.join("|"));
    schemars::json_schema!({
        "description": "What a scenario test asserts about the run (hoist test)",
        "type": "object",
        "properties": {
            "status": {"enum": ["success", "failure"], "description": "the run's end"},
            "flipped": {"type": "boolean", "description": "report plate.flipped"},
            "failure": {
                "description": "the failing node's path contains `node`, its reason contains `reason`",
                "type": "object",
                "properties": {"node": {"type": "string"}, "reason": {"type": "string"}},
                "additionalProperties": false,
            },
            "nodes": {
                "description": "last status of nodes, by path, name or ID",
                "type": "object",
                "additionalProperties": {"enum": statuses},
            },
        },
        "patternProperties": { fields: bound },
        "additionalProperties": false,
    })
}
