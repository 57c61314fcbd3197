//! UnsetBlackboard.

use crate::blackboard::EntryId;
use crate::leaf::SyncAction;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;

/// Removes the entry named by `key` (it no longer exists; scripts reading it fail until it
/// is created again) and returns SUCCESS. Only entries of the node's own blackboard are
/// removed: a key remapped to a parent subtree's entry is left alone (BT.CPP).
///
/// Ports: `key` (string, required).
///
/// ```xml
/// <UnsetBlackboard key="target_pose"/>
/// ```
pub struct UnsetBlackboard {
    pub fixed_key: Option<EntryId>,
}

impl SyncAction for UnsetBlackboard {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let id = match self.fixed_key {
            Some(id) => id,
            None => {
                let key: String = ctx.get_input("key")?;
                ctx.resolve_entry(&key)
            }
        };
        let scope = ctx.scope();
        if ctx.blackboard().entry(id).scope == scope {
            ctx.blackboard().unset(id);
        }
        Ok(NodeStatus::Success)
    }
}
