//! Reading the skills' log into the report's records.
//!
//! The pulling actions are the skills' typed [`PullRecord`]s and are taken as they are (one
//! schema, [`hoist_skills::records::PullRecord`]); the tilts DetectPlate measured too. The
//! tumble's record is JSON written by its skill and is read leniently into a [`TumbleRecord`]:
//! a record that does not fit is left out with a warning in the report, never silently.

use hoist_skills::records::SkillLog;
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

/// Read the skill log.
pub fn read_log(log: &SkillLog) -> LogRecords {
    let mut out = LogRecords {
        pulls: log.pulls.clone(),
        plate_tilts: log.plate_tilts.clone(),
        ..LogRecords::default()
    };
    match &log.tumble {
        None | Some(Value::Null) => {}
        Some(t) => match serde_json::from_value::<TumbleRecord>(t.clone()) {
            Ok(r) => out.tumble = Some(r),
            Err(e) => out.warnings.push(format!("skill log tumble: {e}")),
        },
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::report::{PlanningTimes, PullKind, Quality};
    use hoist_robot::ArmId;
    use serde_json::json;

    fn pull() -> PullRecord {
        PullRecord {
            arm: ArmId::Right,
            kind: PullKind::Pull,
            distance_mm: 443.6,
            force_n: 8.5,
            tilt_before_deg: 0.0,
            tilt_after_deg: None,
            predicted_tilt_deg: Some(11.0),
            goal_mm: [250.0, -150.0, 1300.0],
            q: Some(Quality {
                length: 0.9,
                load: 0.8,
                grasps: 1.0,
                total: 2.7,
            }),
            planning_s: PlanningTimes {
                initial_grasps: 0.002,
                init_goal: 0.01,
                motion: 0.004,
            },
            start_s: 1.0,
            end_s: 9.5,
            moved_other_arm: false,
        }
    }

    #[test]
    fn the_report_reads_what_the_skills_wrote() {
        let mut log = SkillLog::default();
        log.pulls.push(pull());
        log.complete_last(12.0);
        log.complete_last(12.5); // a second reading completes nothing more
        log.tumble = Some(
            json!({"points": [{"tilt_deg": 57, "contact_mm": 120, "f1_n": [3, 4]}],
                                 "planning_s": 0.01}),
        );
        let r = read_log(&log);
        assert_eq!(r.pulls.len(), 1);
        assert_eq!(r.pulls[0].tilt_after_deg, Some(12.0));
        assert!((r.pulls[0].planning_s.total() - 0.016).abs() < 1e-12);
        assert_eq!(r.plate_tilts, vec![12.0, 12.5]);
        let t = r.tumble.expect("tumble");
        assert_eq!(t.points[0].f1_n, Some([3.0, 4.0]));
        assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    }

    #[test]
    fn a_pull_serialises_with_the_spec_field_names() {
        let v = serde_json::to_value(pull()).expect("JSON");
        for key in [
            "arm",
            "kind",
            "distance_mm",
            "force_n",
            "tilt_before_deg",
            "tilt_after_deg",
            "predicted_tilt_deg",
            "goal_mm",
        ] {
            assert!(v.get(key).is_some(), "no `{key}` in {v:#}");
        }
        assert_eq!(v["arm"], "right");
        assert_eq!(v["kind"], "pull");
        for key in ["length", "load", "grasps", "total"] {
            assert!(v["q"].get(key).is_some(), "no q.{key} in {v:#}");
        }
        for key in ["initial_grasps", "init_goal", "motion"] {
            assert!(v["planning_s"].get(key).is_some(), "no planning_s.{key}");
        }
    }

    #[test]
    fn a_tumble_record_that_does_not_fit_is_a_warning() {
        let log = SkillLog {
            tumble: Some(json!({"points": "not a list"})),
            ..SkillLog::default()
        };
        let r = read_log(&log);
        assert!(r.tumble.is_none());
        assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
        assert!(
            r.warnings[0].starts_with("skill log tumble"),
            "{:?}",
            r.warnings
        );
    }
}
