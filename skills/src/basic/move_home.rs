//! MoveHome.

use hoist_engine::{DuplicateNode, Registry, StatefulAction, TickCtx, TickResult};

use super::motion::ArmMotion;
use super::move_joints::motion_ports;
use super::ports::ArmPort;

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

pub(crate) fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_stateful("MoveHome", motion_ports(), |b| {
            Ok(MoveHome {
                motion: ArmMotion::new(b.path()),
            })
        })?
        .doc(
            "move an arm to its home configuration along a collision-free path; halt stops the arm",
        );
    Ok(())
}
