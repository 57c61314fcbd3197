//! Sequence and AsyncSequence.

use crate::node::{Node, TickCtx, TickResult};
use crate::status::NodeStatus;

/// Ticks its children in order until one fails.
///
/// - child FAILURE → halts the children, restarts from the first next time, returns FAILURE;
/// - child RUNNING → returns RUNNING; the next tick resumes at the same child;
/// - child SUCCESS or SKIPPED → moves on; all done → SUCCESS (SKIPPED if all were skipped).
///
/// `AsyncSequence` also returns RUNNING after each child that succeeds on its first tick and
/// asks to be woken up: the tree ticks again at once (inside the same `tick_once`), so other
/// branches get a chance to run in between. Halt: halts the children, resets the index.
/// No ports.
///
/// ```xml
/// <Sequence><OpenGripper/><MoveTo goal="{pose}"/><CloseGripper/></Sequence>
/// ```
pub struct Sequence {
    asynch: bool,
    index: usize,
    skipped: usize,
}

impl Sequence {
    pub fn new(asynch: bool) -> Self {
        Sequence {
            asynch,
            index: 0,
            skipped: 0,
        }
    }
}

impl Node for Sequence {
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
                NodeStatus::Failure => {
                    ctx.reset_children();
                    self.index = 0;
                    return Ok(NodeStatus::Failure);
                }
                NodeStatus::Success => {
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
            NodeStatus::Success
        })
    }

    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        self.index = 0;
        self.skipped = 0;
        ctx.reset_children();
    }
}
