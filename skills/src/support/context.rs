//! What every crane skill needs from the host, put into the tree's [`hoist_engine::Resources`]
//! by the run assembly (the root package) — the same for the simulator and the real robot.

use std::sync::{Arc, Mutex};

use hoist_robot::{GraspSet, Robot, SceneBox, SharedBackend};

use super::plate_knowledge::PlateKnowledge;
use crate::records::SkillLog;
use crate::viz::Viz;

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
    /// Where the planners show their goals, chosen pairs and pushes ([`crate::viz`]); a no-op
    /// unless the run is recorded.
    pub viz: Viz,
}
