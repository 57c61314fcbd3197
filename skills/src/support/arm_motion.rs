//! The joint-space motion behind MoveJoints and MoveHome: plan with RRT-Connect in the planning
//! scene (other arm, grippers, table, frame, known obstacles, the plate), time-parameterise
//! under the UR3e's speed limits, execute through the Backend, then poll it.

use std::sync::Arc;

use hoist_engine::{NodeStatus, TickCtx, TickResult};
use hoist_robot::{
    ArmId, Backend, Joints, MotionState, PlanningScene, RrtConfig, SceneBox, rrt_connect,
    time_parameterize,
};
use nalgebra::{Rotation3, Unit, Vector3};

use crate::support::{PlateKnowledge, SkillContext};

/// Joint changes below this (rad, every joint) count as already there.
const AT_GOAL_RAD: f64 = 1e-4;

/// One arm motion in progress.
pub(crate) struct ArmMotion {
    /// Set on the first start.
    pub context: Option<Arc<SkillContext>>,
    pub arm: ArmId,
    /// Hash of the node's path: each node instance draws its own stream from the run's seed.
    path_hash: u64,
    /// Plans made so far (the next plan's seed offset, so a run is reproducible).
    plans: u64,
}

impl ArmMotion {
    pub fn new(path: &str) -> Self {
        let mut h = 0x9e37_79b9_7f4a_7c15u64;
        for b in path.bytes() {
            h = h.rotate_left(5) ^ u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        ArmMotion {
            context: None,
            arm: ArmId::Left,
            path_hash: h,
            plans: 0,
        }
    }

    /// The skill context, looked up once.
    pub fn context(
        &mut self,
        ctx: &TickCtx<'_>,
    ) -> Result<Arc<SkillContext>, hoist_engine::NodeError> {
        if self.context.is_none() {
            self.context = Some(crate::support::skill_context(ctx)?);
        }
        Ok(self.context.clone().expect("just set"))
    }

    /// Plan from where the arm is to `goal` and start executing; SUCCESS at once if the arm is
    /// already there.
    pub fn start(
        &mut self,
        ctx: &mut TickCtx<'_>,
        goal: Joints,
        speed_scale: f64,
        plate_tilt_deg: Option<f64>,
    ) -> TickResult {
        if !(speed_scale > 0.0 && speed_scale <= 1.0) {
            return Err(ctx.fail(format!("speed_scale must be in (0, 1], got {speed_scale}")));
        }
        let arm = self.arm;
        let c = &self.context(ctx)?;
        let (start, other_q, widths) = {
            let mut b = crate::support::lock_backend(&c);
            let read = |b: &mut dyn Backend| -> Result<_, hoist_robot::BackendError> {
                Ok((
                    b.joint_state(arm)?.q,
                    b.joint_state(arm.other())?.q,
                    [
                        b.gripper_state(ArmId::Left)?.width_m,
                        b.gripper_state(ArmId::Right)?.width_m,
                    ],
                ))
            };
            read(&mut *b).map_err(|e| ctx.fail(e.to_string()))?
        };
        if start
            .iter()
            .zip(&goal)
            .all(|(a, b)| (a - b).abs() < AT_GOAL_RAD)
        {
            return Ok(NodeStatus::Success);
        }
        let mut scene = PlanningScene::new(c.robot.clone());
        scene.set_joints(arm.other(), other_q);
        for a in ArmId::BOTH {
            scene.set_gripper_width(a, widths[a.index()]);
        }
        scene.set_obstacles(c.obstacles.clone());
        scene.set_plate(Some(plate_box(&c.plate, plate_tilt_deg.unwrap_or(0.0))));
        let config = RrtConfig {
            seed: (c.seed ^ self.path_hash).wrapping_add(self.plans),
            ..RrtConfig::default()
        };
        self.plans += 1;
        let path = rrt_connect(&scene, arm, &start, &goal, &config)
            .map_err(|e| ctx.fail(format!("{arm} arm: no path to the goal: {e}")))?;
        let trajectory = time_parameterize(&path, speed_scale)
            .map_err(|e| ctx.fail(format!("{arm} arm: {e}")))?;
        crate::support::lock_backend(&c)
            .execute(arm, trajectory)
            .map_err(|e| ctx.fail(e.to_string()))?;
        Ok(NodeStatus::Running)
    }

    /// RUNNING while the arm moves, SUCCESS when it arrived, FAILURE with the back end's reason.
    pub fn poll(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let arm = self.arm;
        let state = crate::support::lock_backend(&*self.context(ctx)?)
            .motion_state(arm)
            .map_err(|e| ctx.fail(e.to_string()))?;
        match state {
            MotionState::Running { .. } => Ok(NodeStatus::Running),
            MotionState::Succeeded => Ok(NodeStatus::Success),
            MotionState::Halted => Err(ctx.fail(format!("{arm} arm: the motion was halted"))),
            MotionState::Failed { reason } => {
                Err(ctx.fail(format!("{arm} arm: motion failed: {reason}")))
            }
            MotionState::Idle => Err(ctx.fail(format!(
                "{arm} arm: the back end reports no motion after one was started"
            ))),
        }
    }

    /// Stop the arm where it is; the gripper is left alone.
    pub fn halt(&mut self) {
        let arm = self.arm;
        let Some(c) = &self.context else { return };
        if let Err(e) = crate::support::lock_backend(&c).halt(arm) {
            tracing::warn!(target: "hoist_skills", "halting the {arm} arm: {e}");
        }
    }
}

/// The plate as a box, turned by `tilt_deg` about its pivot edge from where it lay flat.
pub(crate) fn plate_box(plate: &PlateKnowledge, tilt_deg: f64) -> SceneBox {
    let m = &plate.model;
    let u = plate.toward_hook.normalize();
    let up = Vector3::z();
    // Lifting the hooked edge turns u toward up: about u × up.
    let axis = Unit::new_normalize(u.cross(&up));
    let r = Rotation3::from_axis_angle(&axis, tilt_deg.to_radians());
    let center = plate.pivot_mid + r * (u * (m.h / 2.0) + up * (m.w / 2.0));
    // Box axes: x along the pivot edge, y from the hooked edge to the pivot edge, z thickness.
    let x = (-u).cross(&up).normalize();
    let rot = r * Rotation3::from_basis_unchecked(&[x, -u, up]);
    SceneBox {
        pose: nalgebra::Isometry3::from_parts(
            nalgebra::Translation3::from(center.coords),
            nalgebra::UnitQuaternion::from_rotation_matrix(&rot),
        ),
        half_extents: Vector3::new(m.l / 2.0, m.h / 2.0, m.w / 2.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PlateModel;
    use nalgebra::Point3;

    #[test]
    fn plate_box_turns_about_the_pivot_edge() {
        let plate = PlateKnowledge {
            model: PlateModel::plywood(),
            pivot_mid: Point3::new(0.5, 0.3, 1.094),
            toward_hook: -Vector3::y(),
        };
        let flat = plate_box(&plate, 0.0);
        let c = flat.pose.translation.vector;
        assert!(
            (c - Vector3::new(0.5, 0.05, 1.094 + 0.022)).norm() < 1e-12,
            "{c}"
        );
        // Standing: the centre is above the pivot edge, the hooked edge up.
        let up = plate_box(&plate, 90.0);
        let c = up.pose.translation.vector;
        // The pivot edge stays put; the body lies beyond it.
        assert!(
            (c - Vector3::new(0.5, 0.3 + 0.022, 1.094 + 0.25)).norm() < 1e-9,
            "{c}"
        );
        let pivot = up.pose * Point3::new(0.0, 0.25, -0.022);
        assert!((pivot - plate.pivot_mid).norm() < 1e-9, "{pivot}");
        let hooked = up.pose * Point3::new(0.0, -0.25, -0.022);
        assert!(
            (hooked - Point3::new(0.5, 0.3, 1.594)).norm() < 1e-9,
            "{hooked}"
        );
    }
}
