//! PassThrough: a plugin decorator, so that plugin code ticks host nodes.

use hoist_engine::{DuplicateNode, Node, NodeKind, NodeStatus, Registry, TickCtx, TickResult};

/// Ticks its child and returns what the child returned (resetting a finished child), as
/// BT.CPP's decorators do. Halt: halts the child.
pub struct PassThrough;

impl Node for PassThrough {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        ctx.set_status(NodeStatus::Running);
        let s = ctx.tick_child(0);
        if s.is_completed() {
            ctx.reset_children();
        }
        Ok(s)
    }
}

pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_node("PassThrough", NodeKind::Decorator, Vec::new(), |_| {
            Ok(Box::new(PassThrough))
        })?
        .doc("returns what its child returns");
    Ok(())
}
