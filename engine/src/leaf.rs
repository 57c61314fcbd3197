//! The traits a leaf implements — [`SyncAction`], [`Condition`], [`StatefulAction`] — and
//! the adapters that make each a [`Node`] with BT.CPP's rules for its kind.

use crate::error::NodeError;
use crate::node::{Node, TickCtx, TickResult};
use crate::status::NodeStatus;

/// A leaf that finishes within one tick (SUCCESS or FAILURE; RUNNING is an error).
pub trait SyncAction: Send + 'static {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult;
}

/// A leaf that checks something; SUCCESS or FAILURE, never RUNNING.
pub trait Condition: Send + 'static {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult;
}

/// A long-running leaf (BT.CPP's `StatefulActionNode`): `on_start` on the first tick,
/// `on_running` on the following ticks while it returns RUNNING, `on_halted` when the tree
/// interrupts it.
///
/// A node whose status is already SUCCESS or FAILURE (a reactive parent re-ticking it before
/// resetting it) returns that status again without calling either, as in BT.CPP.
pub trait StatefulAction: Send + 'static {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult;
    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult;
    fn on_halted(&mut self, _ctx: &mut TickCtx<'_>) {}
}

pub(crate) struct SyncAdapter<T>(pub T);
pub(crate) struct ConditionAdapter<T>(pub T);
pub(crate) struct StatefulAdapter<T>(pub T);

fn never_running(kind: &str, s: NodeStatus) -> TickResult {
    match s {
        NodeStatus::Running => Err(NodeError::new(format!("{kind} returned RUNNING"))),
        s => Ok(s),
    }
}

impl<T: SyncAction> Node for SyncAdapter<T> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        never_running("a synchronous action", self.0.tick(ctx)?)
    }
    fn halt(&mut self, _ctx: &mut TickCtx<'_>) {}
}

impl<T: Condition> Node for ConditionAdapter<T> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        never_running("a condition", self.0.tick(ctx)?)
    }
    fn halt(&mut self, _ctx: &mut TickCtx<'_>) {}
}

impl<T: StatefulAction> Node for StatefulAdapter<T> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let s = match ctx.status() {
            NodeStatus::Idle => self.0.on_start(ctx)?,
            NodeStatus::Running => self.0.on_running(ctx)?,
            other => return Ok(other),
        };
        if s == NodeStatus::Idle {
            return Err(NodeError::new("a stateful action returned IDLE"));
        }
        Ok(s)
    }
    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        if ctx.status() == NodeStatus::Running {
            self.0.on_halted(ctx);
        }
    }
}
