//! What every crane skill needs from the host, put into the tree's [`hoist_engine::Resources`]
//! by the run assembly (the root package) — the same for the simulator and the real robot.

use std::sync::{Arc, Mutex};

use hoist_robot::{ArmId, GraspSet, Robot, SceneBox, SharedBackend};
use nalgebra::{Point3, Vector3};
use serde::{Deserialize, Serialize};

use crate::pulling::{PlanningTimes, Quality};
use crate::tumble::PlateModel;

/// The world knowledge and the connection the skills share. One per run.
pub struct SkillContext {
    /// The back end (simulator or real UR3e); skills act and sense only through it.
    pub backend: SharedBackend,
    /// The robot model, with the layout (arm bases, table, guide sheave, pulley pin, camera).
    pub robot: Arc<Robot>,
    /// The pre-annotated 2F-85 grasps on a rope element.
    pub grasps: Arc<GraspSet>,
    /// Known static obstacles (from the scenario or the robot cell's description).
    pub obstacles: Vec<SceneBox>,
    /// What is known about the plate before it is seen (dimensions, mass, friction, where its
    /// pivot edge lies). The tilt is measured (DetectPlate), not known.
    pub plate: PlateKnowledge,
    /// Seed for every randomised part of the skills (RANSAC, RRT, goal sampling).
    pub seed: u64,
    /// What the skills did, for the report.
    pub log: Arc<Mutex<SkillLog>>,
}

/// The plate as the planner knows it, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateKnowledge {
    /// Size, mass, centre of mass, hooking corner, friction coefficients.
    pub model: PlateModel,
    /// Middle of the pivot (far) bottom edge in the world while the plate lies flat (m).
    pub pivot_mid: Point3<f64>,
    /// Horizontal unit vector from the pivot edge toward the hooked edge of the flat plate.
    pub toward_hook: Vector3<f64>,
}

/// Records the skills append during a run; the run assembly turns them into the report's
/// `pulls`, `tumble` and `plate` sections (SPEC §7). [`PullRecord`] is the report's `pulls`
/// entry as it is (the report re-exports it); the tumble's record is the tumbling skill's JSON.
#[derive(Clone, Debug, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct SkillLog {
    /// One record per pulling action (Pull or Regrip), in order.
    pub pulls: Vec<PullRecord>,
    pub tumble: Option<serde_json::Value>,
    /// Every tilt DetectPlate measured (deg), in order: on the real robot the report's `plate`
    /// section comes from these.
    pub plate_tilts: Vec<f64>,
}

impl SkillLog {
    /// A tilt DetectPlate measured: kept in `plate_tilts`, and the tilt after the last action
    /// that has none yet (the paper's re-recognition after each action).
    pub fn complete_last(&mut self, tilt_deg: f64) {
        self.plate_tilts.push(tilt_deg);
        if let Some(r) = self.pulls.last_mut()
            && r.tilt_after_deg.is_none()
        {
            r.tilt_after_deg = Some(tilt_deg);
        }
    }
}

/// What kind of pulling action a record is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum PullKind {
    /// The rope was pulled.
    Pull,
    /// No init-goal pair worked: the arm took hold of the rope at its initial pulling pose
    /// without pulling.
    Regrip,
}

/// One pulling action, as the report's `pulls` entries (SPEC §7) and the paper's Tables II–IV.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PullRecord {
    pub arm: ArmId,
    pub kind: PullKind,
    /// Rope pulled in this action (mm): the growth of the rope's run from the guide sheave to
    /// the grasping hand, measured from the arm's joints before and after. 0 for a regrip.
    pub distance_mm: f64,
    /// Largest hand force during the action (N), from the wrist force/torque sensor.
    pub force_n: f64,
    /// Tilt before the action (deg), as DetectPlate measured it.
    pub tilt_before_deg: f64,
    /// Tilt after the action (deg), as the next DetectPlate measured it.
    pub tilt_after_deg: Option<f64>,
    /// PredictAngle's tilt for the pull made (deg); none for a regrip.
    pub predicted_tilt_deg: Option<f64>,
    /// Where the pull ended (mm, world); for a regrip the initial grasp point.
    pub goal_mm: [f64; 3],
    /// The goal's qualities; none for a regrip.
    pub q: Option<Quality>,
    /// Planning time of the action (s): initial grasps, init-goal pairs, motion — including the
    /// hand-over (SwitchArm) that prepared it.
    pub planning_s: PlanningTimes,
    /// Back-end clock when the action started and ended (s): the run assembly can look up
    /// ground truth (the simulator's tilt) at these times.
    pub start_s: f64,
    pub end_s: f64,
    /// The other arm was moved away from the lifted plate first (the paper's "Yes²").
    pub moved_other_arm: bool,
}

impl PullRecord {
    /// A record of `kind` by `arm` with nothing measured yet (zeros, no tilts, no qualities).
    pub fn new(arm: ArmId, kind: PullKind) -> PullRecord {
        PullRecord {
            arm,
            kind,
            distance_mm: 0.0,
            force_n: 0.0,
            tilt_before_deg: 0.0,
            tilt_after_deg: None,
            predicted_tilt_deg: None,
            goal_mm: [0.0; 3],
            q: None,
            planning_s: PlanningTimes::default(),
            start_s: 0.0,
            end_s: 0.0,
            moved_other_arm: false,
        }
    }
}
