//! WasEntryUpdated.

use crate::blackboard::EntryId;
use crate::leaf::Condition;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;

/// SUCCESS if the blackboard entry `entry` was written since this node last looked (the
/// first look counts any write), FAILURE otherwise or if the entry does not exist.
///
/// Ports: `entry` (a key, `{key}` or `key`, required).
///
/// ```xml
/// <WasEntryUpdated entry="{rope}"/>
/// ```
pub struct WasEntryUpdated {
    pub entry: EntryId,
    pub seen: u64,
}

impl Condition for WasEntryUpdated {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let e = ctx.blackboard().entry(self.entry);
        if !e.exists {
            return Ok(NodeStatus::Failure);
        }
        let current = e.sequence_id;
        let previous = std::mem::replace(&mut self.seen, current);
        Ok(if previous != current {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }
}
