//! [`Session`]: the back end of one run with its skill context, and what it can measure.

use std::sync::{Arc, Mutex};

use hoist_engine::Resources;
use hoist_robot::{ArmId, SharedBackend};
use hoist_sim::Sim;
use hoist_skills::support::SkillContext;
use hoist_ur3e::{RobotFile, Ur3eBackend};
use nalgebra::Vector3;

use super::context::skill_context;
use super::error::SetupError;
use super::watch::Attach;
use crate::scenario::{PlannerFile, Scenario};

/// What the report's measured numbers come from.
pub enum World {
    /// The simulator: ground truth, events and running maxima.
    Sim(Arc<Mutex<Sim>>),
    /// The real robot (or the fake controllers): only what the robot's sensors report.
    Robot,
}

/// A back end ready to run a tree, with the skills' context.
pub struct Session {
    pub backend: SharedBackend,
    pub world: World,
    pub context: Arc<SkillContext>,
    pub planner: PlannerFile,
    pub scenario_name: Option<String>,
    /// Stop the run as a failure after this much back-end time (s).
    pub time_limit_s: Option<f64>,
    /// Back-end time between ticks (s) while the tree is RUNNING (sooner if a timer is due).
    pub tick_s: f64,
}

/// Virtual time between ticks in the simulator (s).
pub const SIM_TICK_S: f64 = 0.01;
/// Time between ticks on the robot (s): the back end sleeps while RTDE streams at 500 Hz.
pub const ROBOT_TICK_S: f64 = 0.01;

impl Session {
    /// The scenario's simulated world. The skills get the plate's pivot edge where the
    /// simulator actually placed it.
    pub fn sim(scenario: &Scenario, mut attach: Attach) -> Result<Session, SetupError> {
        let sim = scenario.build_sim()?;
        let placed = {
            let pose = sim.ground_truth().plate_pose;
            let pivot = pose * sim.plate_geometry().pivot;
            let hook = pose.rotation * -Vector3::y();
            (pivot, Vector3::new(hook.x, hook.y, 0.0).normalize())
        };
        let sim = Arc::new(Mutex::new(sim));
        let backend: SharedBackend = sim.clone();
        let backend = attach.wrap(backend);
        let mut context = skill_context(
            scenario,
            scenario.layout().clone(),
            backend.clone(),
            Some(placed),
        )?;
        context.viz = attach.viz;
        Ok(Session {
            backend,
            world: World::Sim(sim),
            context: Arc::new(context),
            planner: scenario.planner.clone(),
            scenario_name: scenario.name.clone(),
            time_limit_s: Some(scenario.time_limit_s),
            tick_s: SIM_TICK_S,
        })
    }

    /// The two controllers of `robot` (connected and pre-flight checked), in the scenario's
    /// layout with the robot file's arm bases.
    pub fn ur3e(
        scenario: &Scenario,
        robot: &RobotFile,
        mut attach: Attach,
    ) -> Result<Session, SetupError> {
        let mut layout = scenario.layout().clone();
        for arm in ArmId::BOTH {
            layout.arm_base[arm.index()] = robot.arm(arm).base;
        }
        let backend = Ur3eBackend::connect(robot).map_err(SetupError::Connect)?;
        let backend: SharedBackend = Arc::new(Mutex::new(backend));
        let backend = attach.wrap(backend);
        let mut context = skill_context(scenario, layout, backend.clone(), None)?;
        context.viz = attach.viz;
        Ok(Session {
            backend,
            world: World::Robot,
            context: Arc::new(context),
            planner: scenario.planner.clone(),
            scenario_name: scenario.name.clone(),
            time_limit_s: None,
            tick_s: ROBOT_TICK_S,
        })
    }

    /// `sim` or `ur3e`.
    pub fn backend_name(&self) -> String {
        self.backend
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .name()
            .to_owned()
    }

    /// The resources skills are built with: the skill context.
    pub fn resources(&self) -> Resources {
        let mut r = Resources::new();
        r.insert(self.context.clone());
        r
    }
}
