//! Reading the skills' log into typed records.
//!
//! The log is read through its serialised form, so whatever the skills store — JSON values or
//! their own typed records — works as long as it serialises to SPEC §7's shape. A record that
//! does not fit is left out with a warning in the report, never silently.
//!
//! What the log may hold (keys of [`hoist_skills::context::SkillLog`] as JSON):
//! - `pulls`: a list of [`PullRecord`]s, one per pulling action or regrip, in order;
//! - `tumble`: one [`TumbleRecord`];
//! - `plate_tilts` (optional): the tilts DetectPlate measured, in order, each a number (deg) or
//!   `{tilt_deg, time_s}` — on the real robot the report's `plate` section comes from these.

use serde_json::Value;

use super::records::{PullRecord, TumbleRecord};

/// The typed records of one run.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LogRecords {
    pub pulls: Vec<PullRecord>,
    pub tumble: Option<TumbleRecord>,
    /// Tilts measured by DetectPlate (deg), in order.
    pub plate_tilts: Vec<f64>,
    /// Records that could not be read, and why.
    pub warnings: Vec<String>,
}

/// Read the serialised skill log.
pub fn read_log(log: &Value) -> LogRecords {
    let mut out = LogRecords::default();
    if let Some(pulls) = log.get("pulls").and_then(Value::as_array) {
        for (i, p) in pulls.iter().enumerate() {
            match serde_json::from_value::<PullRecord>(p.clone()) {
                Ok(r) => out.pulls.push(r),
                Err(e) => out.warnings.push(format!("skill log pulls[{i}]: {e}")),
            }
        }
    }
    match log.get("tumble") {
        None | Some(Value::Null) => {}
        Some(t) => match serde_json::from_value::<TumbleRecord>(t.clone()) {
            Ok(r) => out.tumble = Some(r),
            Err(e) => out.warnings.push(format!("skill log tumble: {e}")),
        },
    }
    if let Some(tilts) = log.get("plate_tilts").and_then(Value::as_array) {
        for (i, t) in tilts.iter().enumerate() {
            match t
                .as_f64()
                .or_else(|| t.get("tilt_deg").and_then(Value::as_f64))
            {
                Some(x) => out.plate_tilts.push(x),
                None => out.warnings.push(format!(
                    "skill log plate_tilts[{i}]: {t} is not a tilt in degrees"
                )),
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::PullKind;
    use hoist_robot::ArmId;
    use serde_json::json;

    #[test]
    fn records_are_read_leniently_and_misfits_are_reported() {
        let log = json!({
            "pulls": [
                {"arm": "right", "kind": "pull", "distance_mm": 443.6, "force_n": 8.5,
                 "tilt_before_deg": 0.0, "tilt_after_deg": 12.0,
                 "planning_s": {"initial_grasps": 0.002, "init_goal": 0.01, "motion": 0.004},
                 "q": {"length": 0.9, "load": 0.8, "grasps": 1.0, "total": 2.7},
                 "element": 3},
                {"arm": "left", "kind": "regrip"},
                {"arm": "middle"}
            ],
            "tumble": {"points": [{"tilt_deg": 57, "contact_mm": 120, "f1_n": [3, 4]}],
                       "planning_s": 0.01},
            "plate_tilts": [0.2, {"tilt_deg": 12.5, "time_s": 40}, "x"]
        });
        let r = read_log(&log);
        assert_eq!(r.pulls.len(), 2);
        assert_eq!(r.pulls[0].arm, Some(ArmId::Right));
        assert_eq!(r.pulls[0].extra["element"], 3);
        assert!((r.pulls[0].planning_s.total() - 0.016).abs() < 1e-12);
        assert_eq!(r.pulls[1].kind, PullKind::Regrip);
        assert_eq!(r.pulls[1].distance_mm, 0.0);
        let t = r.tumble.expect("tumble");
        assert_eq!(t.points[0].f1_n, Some([3.0, 4.0]));
        assert_eq!(r.plate_tilts, vec![0.2, 12.5]);
        assert_eq!(r.warnings.len(), 2, "{:?}", r.warnings);
        assert!(
            r.warnings[0].starts_with("skill log pulls[2]"),
            "{:?}",
            r.warnings
        );
    }
}
