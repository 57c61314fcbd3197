//! The joint-space motion behind MoveJoints and MoveHome: plan with RRT-Connect in the planning
//! scene (other arm, grippers, table, frame, known obstacles, the plate), time-parameterise
//! under the UR3e's speed limits, and hand the trajectory to the [`Executor`] as one step.

use std::marker::PhantomData;
use std::sync::Arc;

use hoist_engine::{NodeError, NodeStatus, TickCtx, TickResult};
use hoist_robot::{ArmId, Joints, PlanningScene, RrtConfig, rrt_connect, time_parameterize};

use super::moving::MovingSkill;
use super::{ArmPort, Executor, Seeds, SkillContext, SkillError, Step, lock_backend};

/// Joint changes below this (rad, every joint) count as already there.
const AT_GOAL_RAD: f64 = 1e-4;

/// Where a joint motion goes.
pub trait JointGoal: Send + 'static {
    /// The node's ID.
    const ID: &'static str;
    /// The goal configuration of `arm`, from the node's ports or the layout.
    fn goal(t: &TickCtx<'_>, ctx: &SkillContext, arm: ArmId) -> Result<Joints, NodeError>;
}

/// One arm moving to a [`JointGoal`].
pub struct JointMotion<G: JointGoal> {
    ctx: Arc<SkillContext>,
    goal: PhantomData<G>,
}

impl<G: JointGoal> MovingSkill for JointMotion<G> {
    const ID: &'static str = G::ID;

    fn start(
        t: &mut TickCtx<'_>,
        ctx: Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult> {
        match plan::<G>(t, &ctx, seeds) {
            Ok(Some(exec)) => Ok((
                JointMotion {
                    ctx,
                    goal: PhantomData,
                },
                exec,
            )),
            // Already at the goal: nothing to do.
            Ok(None) => Err(Ok(NodeStatus::Success)),
            Err(e) => Err(Err(e)),
        }
    }

    fn context(&self) -> &SkillContext {
        &self.ctx
    }

    fn next(
        &mut self,
        _t: &mut TickCtx<'_>,
        _done: Executor,
    ) -> Result<Option<Executor>, SkillError> {
        Ok(None)
    }
}

/// Plan from where the arm is to the goal: the executor with the motion, `None` when the arm
/// is already there.
fn plan<G: JointGoal>(
    t: &TickCtx<'_>,
    c: &SkillContext,
    seeds: &mut Seeds,
) -> Result<Option<Executor>, NodeError> {
    let arm = t.get_input::<ArmPort>("arm")?.0;
    let goal = G::goal(t, c, arm)?;
    let speed_scale: f64 = t.get_input("speed_scale")?;
    let plate_tilt_deg: Option<f64> = t.get_input_opt("plate_tilt_deg")?;
    if !(speed_scale > 0.0 && speed_scale <= 1.0) {
        return Err(t.fail(format!("speed_scale must be in (0, 1], got {speed_scale}")));
    }
    let (start, other_q, widths) = {
        let mut b = lock_backend(c);
        let read = |b: &mut dyn hoist_robot::Backend| -> Result<_, hoist_robot::BackendError> {
            Ok((
                b.joint_state(arm)?.q,
                b.joint_state(arm.other())?.q,
                [
                    b.gripper_state(ArmId::Left)?.width_m,
                    b.gripper_state(ArmId::Right)?.width_m,
                ],
            ))
        };
        read(&mut *b).map_err(|e| t.fail(e.to_string()))?
    };
    if start
        .iter()
        .zip(&goal)
        .all(|(a, b)| (a - b).abs() < AT_GOAL_RAD)
    {
        return Ok(None);
    }
    let mut scene = PlanningScene::new(c.robot.clone());
    scene.set_joints(arm.other(), other_q);
    for a in ArmId::BOTH {
        scene.set_gripper_width(a, widths[a.index()]);
    }
    scene.set_obstacles(c.obstacles.clone());
    scene.set_plate(Some(
        c.plate.box_at(plate_tilt_deg.unwrap_or(0.0).to_radians()),
    ));
    let config = RrtConfig {
        seed: seeds.next_seed(),
        ..RrtConfig::default()
    };
    let path = rrt_connect(&scene, arm, &start, &goal, &config)
        .map_err(|e| t.fail(format!("{arm} arm: no path to the goal: {e}")))?;
    let trajectory =
        time_parameterize(&path, speed_scale).map_err(|e| t.fail(format!("{arm} arm: {e}")))?;
    Ok(Some(Executor::new(
        c.robot.clone(),
        vec![Step::Move {
            arm,
            what: "motion to the goal",
            trajectory,
            pull: false,
        }],
        f64::INFINITY,
    )))
}
