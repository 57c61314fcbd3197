//! The scenario's `planner:` settings on the tree's root blackboard, written before the first
//! tick under the scenario's own key names and units (`threshold_deg`, `v_max_mm_s`, ...), so a
//! tree reads them as `{@threshold_deg}` and can still hard-code a value instead.
//!
//! Numbers are written as numbers (`goal_samples` and `seed` as integers); the three-number
//! settings (`weights`, `tumble_weights`) as BehaviorTree.CPP's vector literal `1;1;1`, which
//! the blackboard converts to the type of the ports the key is connected to — or, if that
//! type only reads JSON, as `[1, 1, 1]`.

use hoist_engine::{Tree, Value};

use crate::scenario::PlannerFile;

/// The keys written, in order.
pub const PLANNER_KEYS: [&str; 10] = [
    "weights",
    "threshold_deg",
    "goal_samples",
    "v_max_mm_s",
    "gamma_deg",
    "push_force_max_n",
    "hand_force_max_n",
    "seed",
    "tilt_step_deg",
    "tumble_weights",
];

/// One setting: a typed value, or a vector with its two literal spellings.
#[derive(Clone, Debug, PartialEq)]
pub enum Setting {
    Number(Value),
    Vector { literal: String, json: String },
}

fn vector(v: [f64; 3]) -> Setting {
    let parts: Vec<String> = v.iter().map(|x| x.to_string()).collect();
    Setting::Vector {
        literal: parts.join(";"),
        json: format!("[{}]", parts.join(", ")),
    }
}

/// The settings as (key, value), as the file wrote them.
pub fn planner_entries(p: &PlannerFile) -> Vec<(&'static str, Setting)> {
    let n = |x: f64| Setting::Number(Value::Double(x));
    vec![
        ("weights", vector(p.weights)),
        ("threshold_deg", n(p.threshold_deg)),
        (
            "goal_samples",
            Setting::Number(Value::Int(i64::from(p.goal_samples))),
        ),
        ("v_max_mm_s", n(p.v_max_mm_s)),
        ("gamma_deg", n(p.gamma_deg)),
        ("push_force_max_n", n(p.push_force_max_n)),
        ("hand_force_max_n", n(p.hand_force_max_n)),
        // Seeds above i64::MAX keep their bits.
        ("seed", Setting::Number(Value::Int(p.seed as i64))),
        ("tilt_step_deg", n(p.tilt_step_deg)),
        ("tumble_weights", vector(p.tumble_weights)),
    ]
}

/// Write the settings to the root blackboard. An error names the key and why its entry
/// refused the value (a port of an incompatible type connected to it).
pub fn write_planner_keys(tree: &mut Tree, p: &PlannerFile) -> Result<(), String> {
    for (key, setting) in planner_entries(p) {
        let result = match setting {
            Setting::Number(v) => tree.set(key, v),
            Setting::Vector { literal, json } => tree
                .set(key, Value::str(&literal))
                .or_else(|_| tree.set(key, Value::str(&json))),
        };
        result.map_err(|e| format!("scenario setting planner.{key}: {e}"))?;
    }
    Ok(())
}
