//! MoveJoints.

use hoist_engine::{NodeError, PortDef, TickCtx};
use hoist_robot::{ArmId, Joints};

use crate::support::joint_motion::{JointGoal, JointMotion};
use crate::support::moving::Moving;
use crate::support::{ArmPort, JointsDeg, SkillContext};

/// Moves one arm to a joint configuration: a collision-free path by RRT-Connect in the planning
/// scene (the other arm where it is, both grippers' openings, table, frame, known obstacles,
/// the plate lying flat or at `plate_tilt_deg` about its pivot edge; the rope is ignored),
/// time-parameterised at `speed_scale` of the UR3e's joint speed limits and executed through
/// the back end.
///
/// Returns RUNNING while the arm moves, SUCCESS when it arrived (at once if it is already
/// there), FAILURE with the reason when no path exists (start or goal in collision, goal
/// outside the joint limits), the back end refuses the trajectory, or the motion fails (a
/// protective stop, a lost connection). Halt: stops the arm where it is; the gripper keeps its
/// state (a held rope stays held).
///
/// Ports: `arm` (left|right), `goal_deg` (six joint angles in degrees, `0;-90;90;-90;-90;0`),
/// `speed_scale` (default 0.25), `plate_tilt_deg` (optional).
///
/// ```xml
/// <MoveJoints arm="left" goal_deg="154;-39;100;6;-50;124" speed_scale="0.25"/>
/// ```
pub type MoveJoints = Moving<JointMotion<ToJoints>>;

/// MoveJoints' goal: the `goal_deg` port.
pub struct ToJoints;

impl JointGoal for ToJoints {
    const ID: &'static str = "MoveJoints";
    fn goal(t: &TickCtx<'_>, _ctx: &SkillContext, _arm: ArmId) -> Result<Joints, NodeError> {
        Ok(t.get_input::<JointsDeg>("goal_deg")?.radians())
    }
}

/// The ports MoveJoints and MoveHome share.
pub(super) fn motion_ports() -> Vec<PortDef> {
    vec![
        PortDef::input::<ArmPort>("arm").doc("the arm to move: left or right"),
        PortDef::input::<f64>("speed_scale")
            .default("0.25")
            .doc("fraction of the UR3e's joint speed limits, in (0, 1]"),
        PortDef::input::<f64>("plate_tilt_deg")
            .optional()
            .doc("where the plate is for collision checks: its tilt about the pivot edge (deg); unset: lying flat as placed"),
    ]
}

/// MoveJoints' ports: the motion ports with the goal.
pub fn ports() -> Vec<PortDef> {
    let mut ports = motion_ports();
    ports.insert(
        1,
        PortDef::input::<JointsDeg>("goal_deg")
            .doc("goal joint angles in degrees, base to wrist 3: 0;-90;90;-90;-90;0"),
    );
    ports
}
