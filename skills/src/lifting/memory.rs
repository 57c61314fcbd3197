//! [`LiftMemory`]: what the pulling skills remember between actions, on the blackboard so a
//! trace shows it — the pulls done (for the tilt prediction), the invalidated grasp points, and
//! planning already spent on the next pull by a hand-over.

use hoist_engine::CustomPortType;
use hoist_robot::ArmId;
use nalgebra::Point3;
use serde::{Deserialize, Serialize};

use crate::records::PlanningTimes;

/// One executed pull, for paper eq. (predictequation).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PullStep {
    pub arm: ArmId,
    /// α before the pull (deg).
    pub tilt_before_deg: f64,
    /// Rope pulled (m).
    pub distance_m: f64,
}

/// A grasp point that failed (paper §IV: "the planner will invalidate the failed grasping point
/// or pulling pose and try another candidate").
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Invalidated {
    pub arm: ArmId,
    /// Where on the rope (m, world).
    pub point: Point3<f64>,
    /// The plate's tilt when it failed (deg): a point blocked by the plate may be free again
    /// once the plate has moved.
    pub tilt_deg: f64,
}

/// The memory of one lift.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LiftMemory {
    pub pulls: Vec<PullStep>,
    pub invalid: Vec<Invalidated>,
    /// Planning a hand-over did for the next pull of each arm (indexed by [`ArmId::index`]);
    /// the pull adds it to its record.
    pub prepared: [PlanningTimes; 2],
}

impl CustomPortType for LiftMemory {
    const TYPE_NAME: &'static str = "hoist::LiftMemory";
}

/// Invalidated points are forgotten once the plate has turned this much since (deg).
const FORGET_AFTER_DEG: f64 = 5.0;

impl LiftMemory {
    /// The last pull (not a regrip).
    pub fn last_pull(&self) -> Option<&PullStep> {
        self.pulls.last()
    }

    /// Invalidated points of `arm` that still hold at tilt `tilt_deg`.
    pub fn invalid_for(&self, arm: ArmId, tilt_deg: f64) -> Vec<Point3<f64>> {
        self.invalid
            .iter()
            .filter(|i| i.arm == arm && (i.tilt_deg - tilt_deg).abs() < FORGET_AFTER_DEG)
            .map(|i| i.point)
            .collect()
    }

    pub fn invalidate(&mut self, arm: ArmId, point: Point3<f64>, tilt_deg: f64) {
        self.invalid.push(Invalidated {
            arm,
            point,
            tilt_deg,
        });
    }
}
