//! The `summary` section: per-arm action counts and averages from the pull records, and the
//! run's measured maxima and times.

use serde::Serialize;

use super::records::{PullKind, PullRecord, TumbleRecord};
use hoist_robot::ArmId;

/// One value per arm.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct PerArm<T> {
    pub left: T,
    pub right: T,
}

impl<T> PerArm<T> {
    pub fn get(&self, arm: ArmId) -> &T {
        match arm {
            ArmId::Left => &self.left,
            ArmId::Right => &self.right,
        }
    }
}

/// SPEC §7 `summary`.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Summary {
    /// Pulling actions per arm (regrips are not counted).
    pub actions: PerArm<u32>,
    /// Mean rope pulled per action (mm); `null` for an arm that did not pull.
    pub avg_distance_mm: PerArm<Option<f64>>,
    /// Mean of each action's largest hand force (N); `null` for an arm that did not pull.
    pub avg_force_n: PerArm<Option<f64>>,
    /// Largest hand force over the whole run (N), measured by the back end: the simulator's
    /// rope force on either hand at every physics step, the wrist sensors on the real robot
    /// (sampled every tick).
    pub max_hand_force_n: Option<f64>,
    /// Times the loaded rope ran back with no grip holding it (simulator; `null` on the robot).
    pub rope_drops: Option<u32>,
    /// Time on the back end's clock from the first tick to the end (s): virtual in the
    /// simulator, the controller-synchronised clock on the robot.
    pub sim_time_s: f64,
    pub wall_time_s: f64,
    /// Wall-clock seconds the skills spent planning (pulls and the tumbling optimisation).
    pub planning_time_s: f64,
}

impl Summary {
    /// Counts, averages and planning time from the skills' records; the measured fields are
    /// left for the caller.
    pub fn from_records(pulls: &[PullRecord], tumble: Option<&TumbleRecord>) -> Summary {
        let stats = |arm: ArmId| {
            let mine: Vec<&PullRecord> = pulls
                .iter()
                .filter(|p| p.arm == arm && p.kind == PullKind::Pull)
                .collect();
            let n = mine.len();
            let mean = |f: &dyn Fn(&PullRecord) -> f64| {
                (n > 0).then(|| mine.iter().map(|p| f(p)).sum::<f64>() / n as f64)
            };
            (n as u32, mean(&|p| p.distance_mm), mean(&|p| p.force_n))
        };
        let (l, r) = (stats(ArmId::Left), stats(ArmId::Right));
        Summary {
            actions: PerArm {
                left: l.0,
                right: r.0,
            },
            avg_distance_mm: PerArm {
                left: l.1,
                right: r.1,
            },
            avg_force_n: PerArm {
                left: l.2,
                right: r.2,
            },
            planning_time_s: pulls.iter().map(|p| p.planning_s.total()).sum::<f64>()
                + tumble.map_or(0.0, |t| t.planning_s),
            ..Summary::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pull(arm: ArmId, kind: PullKind, d: f64, f: f64) -> PullRecord {
        PullRecord {
            arm,
            kind,
            distance_mm: d,
            force_n: f,
            ..PullRecord::new(arm, kind)
        }
    }

    #[test]
    fn averages_are_per_arm_over_pulls_only() {
        let mut pulls = vec![
            pull(ArmId::Right, PullKind::Pull, 400.0, 8.0),
            pull(ArmId::Left, PullKind::Pull, 300.0, 5.0),
            pull(ArmId::Right, PullKind::Pull, 200.0, 6.0),
            pull(ArmId::Right, PullKind::Regrip, 0.0, 1.0),
        ];
        pulls[0].planning_s.motion = 0.5;
        let tumble = TumbleRecord {
            planning_s: 0.25,
            ..TumbleRecord::default()
        };
        let s = Summary::from_records(&pulls, Some(&tumble));
        assert_eq!(s.actions, PerArm { left: 1, right: 2 });
        assert_eq!(s.avg_distance_mm.right, Some(300.0));
        assert_eq!(s.avg_force_n.left, Some(5.0));
        assert_eq!(s.avg_force_n.right, Some(7.0));
        assert!((s.planning_time_s - 0.75).abs() < 1e-12);
        let none = Summary::from_records(&[], None);
        assert_eq!(none.avg_distance_mm.left, None);
    }
}
