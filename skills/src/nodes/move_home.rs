//! MoveHome.

use hoist_engine::{
    DuplicateNode, NodeManifest, PortDef, Registry, StatefulAction, TickCtx, TickResult,
};

use super::move_joints::motion_ports;
use crate::support::ArmPort;
use crate::support::arm_motion::ArmMotion;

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
pub struct MoveHome {
    motion: ArmMotion,
}

impl StatefulAction for MoveHome {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let arm = ctx.get_input::<ArmPort>("arm")?.0;
        self.motion.arm = arm;
        let home = self.motion.context(ctx)?.robot.layout().home[arm.index()];
        let speed: f64 = ctx.get_input("speed_scale")?;
        let tilt: Option<f64> = ctx.get_input_opt("plate_tilt_deg")?;
        self.motion.start(ctx, home, speed, tilt)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        self.motion.poll(ctx)
    }

    fn on_halted(&mut self, _ctx: &mut TickCtx<'_>) {
        self.motion.halt();
    }
}

/// MoveHome's ports: MoveJoints' without a goal.
pub fn ports() -> Vec<PortDef> {
    motion_ports()
}

pub(super) fn add<'r>(
    registry: &'r mut Registry,
    id: &str,
    ports: Vec<PortDef>,
) -> Result<&'r mut NodeManifest, DuplicateNode> {
    registry.register_stateful(id, ports, |b| {
        Ok(MoveHome {
            motion: ArmMotion::new(b.path()),
        })
    })
}
