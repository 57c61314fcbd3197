//! Fallback and AsyncFallback.

use crate::node::{Node, TickCtx, TickResult};
use crate::status::NodeStatus;

/// Ticks its children in order until one succeeds.
///
/// - child SUCCESS → halts the children, returns SUCCESS;
/// - child RUNNING → RUNNING (resumes at that child next tick);
/// - child FAILURE or SKIPPED → next; all done → FAILURE (SKIPPED if all were skipped).
///
/// `AsyncFallback` yields (RUNNING + wake-up) after each child that fails on its first tick.
/// Halt: halts the children, resets the index. No ports.
///
/// ```xml
/// <Fallback><IsDoorOpen/><OpenDoor/></Fallback>
/// ```
pub struct Fallback {
    asynch: bool,
    index: usize,
    skipped: usize,
}

impl Fallback {
    pub fn new(asynch: bool) -> Self {
        Fallback {
            asynch,
            index: 0,
            skipped: 0,
        }
    }
}

impl Node for Fallback {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let n = ctx.children_count();
        if !ctx.status().is_active() {
            self.skipped = 0;
        }
        ctx.set_status(NodeStatus::Running);
        while self.index < n {
            // AsyncSequence/AsyncFallback yield after a child that finished on its first tick.
            let first_tick = self.asynch && ctx.child_status(self.index) == NodeStatus::Idle;
            match ctx.tick_child(self.index) {
                NodeStatus::Running => return Ok(NodeStatus::Running),
                NodeStatus::Success => {
                    ctx.reset_children();
                    self.index = 0;
                    return Ok(NodeStatus::Success);
                }
                NodeStatus::Failure => {
                    self.index += 1;
                    if first_tick && self.index < n {
                        ctx.emit_wake_up();
                        return Ok(NodeStatus::Running);
                    }
                }
                NodeStatus::Skipped => {
                    self.index += 1;
                    self.skipped += 1;
                }
                NodeStatus::Idle => return Err("a child returned IDLE".into()),
            }
        }
        let all_skipped = self.skipped == n;
        ctx.reset_children();
        self.index = 0;
        self.skipped = 0;
        Ok(if all_skipped {
            NodeStatus::Skipped
        } else {
            NodeStatus::Failure
        })
    }

    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        self.index = 0;
        self.skipped = 0;
        ctx.reset_children();
    }
}
