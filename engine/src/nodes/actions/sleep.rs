//! Sleep.

use std::time::Duration;

use crate::leaf::StatefulAction;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;

/// Returns RUNNING until `msec` milliseconds have passed on the tree's clock since its
/// first tick, then SUCCESS (`msec="0"`: SUCCESS at once). The tree is woken up when the
/// time is over. Halt: cancels the wait.
///
/// Ports: `msec` (unsigned int, required).
///
/// ```xml
/// <Sleep msec="250"/>
/// ```
#[derive(Default)]
pub struct Sleep {
    deadline: Duration,
}

impl StatefulAction for Sleep {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let msec: u32 = ctx.get_input("msec")?;
        if msec == 0 {
            return Ok(NodeStatus::Success);
        }
        self.deadline = ctx.now() + Duration::from_millis(u64::from(msec));
        ctx.wake_at(self.deadline);
        Ok(NodeStatus::Running)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        Ok(if ctx.now() >= self.deadline {
            NodeStatus::Success
        } else {
            NodeStatus::Running
        })
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_>) {
        ctx.cancel_timers();
    }
}
