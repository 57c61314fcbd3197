//! The [`SkillContext`] of a run, from the scenario and the back end: the robot in the
//! scenario's layout, the shipped grasp set, the known obstacles, what is known of the plate
//! before it is seen, the seed, and an empty log.

use std::sync::{Arc, Mutex};

use hoist_robot::{GraspSet, Layout, Robot, SceneBox, SharedBackend};
use hoist_sim::{Com, HookCorner, PlateSpec};
use hoist_skills::records::SkillLog;
use hoist_skills::support::{ComPosition, HookCorner as PlannerHook, PlateModel};
use hoist_skills::support::{PlateKnowledge, SkillContext};
use hoist_skills::viz::Viz;
use nalgebra::{Point3, Vector3};

use super::error::SetupError;
use crate::scenario::Scenario;

/// The planner's model of the scenario's plate.
pub fn plate_model(spec: &PlateSpec) -> PlateModel {
    PlateModel {
        h: spec.h,
        w: spec.w,
        l: spec.l,
        mass: spec.mass_kg,
        // Both measure u from the pivot edge along h and v from the lower face along w.
        com: match spec.com {
            Com::Center => ComPosition::Center,
            Com::Quarter => ComPosition::Quarter,
            Com::At { u, v } => ComPosition::At { u, v },
        },
        hook: match spec.hook {
            HookCorner::TopLeft => PlannerHook::TopLeft,
            HookCorner::TopRight => PlannerHook::TopRight,
        },
        mu_table: spec.mu_table,
        mu_finger: spec.mu_finger,
    }
}

/// What the skills know of the plate: its model, and where its pivot edge lies — given
/// (`pivot_mid`, the unit vector `toward_hook`), or from the scenario's placement when the
/// plate is not simulated.
pub fn plate_knowledge(
    spec: &PlateSpec,
    layout: &Layout,
    placed: Option<(Point3<f64>, Vector3<f64>)>,
) -> PlateKnowledge {
    let (pivot_mid, toward_hook) = placed.unwrap_or_else(|| {
        // Lying flat: the pivot edge is the lower face's far (+y) edge (SPEC §3).
        let [x, y] = spec.center.unwrap_or_else(|| spec.default_center(layout));
        (
            Point3::new(x, y + spec.h / 2.0, layout.table.top_z),
            -Vector3::y(),
        )
    });
    PlateKnowledge {
        model: plate_model(spec),
        pivot_mid,
        toward_hook,
    }
}

/// The skill context of a run on `backend` in `layout` (the scenario's, with the real arm
/// bases on the robot), with the plate's pivot edge where it really lies if known.
pub fn skill_context(
    scenario: &Scenario,
    layout: Layout,
    backend: SharedBackend,
    placed: Option<(Point3<f64>, Vector3<f64>)>,
) -> Result<SkillContext, SetupError> {
    let plate = plate_knowledge(&scenario.sim.plate, &layout, placed);
    let robot = Robot::new(layout).map_err(|e| SetupError::Model(e.to_string()))?;
    let grasps = GraspSet::default_2f85().map_err(|e| SetupError::Model(e.to_string()))?;
    let obstacles = scenario
        .sim
        .obstacles
        .iter()
        .map(|o| SceneBox::axis_aligned(o.center.coords, o.size))
        .collect();
    Ok(SkillContext {
        backend,
        robot: Arc::new(robot),
        grasps: Arc::new(grasps),
        obstacles,
        plate,
        seed: scenario.planner.seed,
        log: Arc::new(Mutex::new(SkillLog::default())),
        viz: Viz::none(),
    })
}
