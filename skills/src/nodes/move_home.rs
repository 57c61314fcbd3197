//! MoveHome.

use hoist_engine::{NodeError, PortDef, TickCtx};
use hoist_robot::{ArmId, Joints};

use super::move_joints::motion_ports;
use crate::support::SkillContext;
use crate::support::joint_motion::{JointGoal, JointMotion};
use crate::support::moving::Moving;

/// Moves one arm to its home configuration from the layout (folded, clear of the table, the
/// frame, the other arm and the rope), exactly as [`MoveJoints`](super::MoveJoints) would.
///
/// Returns RUNNING while the arm moves, SUCCESS at home, FAILURE with the reason (no path, the
/// back end refused or aborted the motion). Halt: stops the arm; the gripper keeps its state.
///
/// Ports: `arm` (left|right), `speed_scale` (default 0.25), `plate_tilt_deg` (optional).
///
/// ```xml
/// <MoveHome arm="right"/>
/// ```
pub type MoveHome = Moving<JointMotion<Home>>;

/// MoveHome's goal: the layout's home of the arm.
pub struct Home;

impl JointGoal for Home {
    const ID: &'static str = "MoveHome";
    fn goal(_t: &TickCtx<'_>, ctx: &SkillContext, arm: ArmId) -> Result<Joints, NodeError> {
        Ok(ctx.robot.layout().home[arm.index()])
    }
}

/// MoveHome's ports: MoveJoints' without a goal.
pub fn ports() -> Vec<PortDef> {
    motion_ports()
}
