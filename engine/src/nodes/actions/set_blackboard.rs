//! SetBlackboard.

use crate::blackboard::EntryId;
use crate::leaf::SyncAction;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;
use crate::value::Value;

/// Writes `value` into the entry named by `output_key` and returns SUCCESS. `value="{src}"`
/// copies another entry (FAILURE if it has no value, leaving the destination existing but
/// empty, as BT.CPP does); a literal is stored as a string, or
/// converted to the type of a typed destination entry.
///
/// Ports: `value` (any, required), `output_key` (inout string: the key to write, required).
///
/// ```xml
/// <SetBlackboard output_key="arm" value="left"/>
/// ```
pub struct SetBlackboard {
    /// The destination, when `output_key` is a literal (resolved at build time).
    pub fixed_key: Option<EntryId>,
}

impl SyncAction for SetBlackboard {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let dst = match self.fixed_key {
            Some(id) => id,
            None => {
                let key: String = ctx.get_input("output_key")?;
                ctx.resolve_entry(&key)
            }
        };
        let value = match ctx.port_entry("value") {
            Some(src) => match ctx.entry(src) {
                Some(v) => v.clone(),
                None => {
                    ctx.blackboard().entry_mut(dst).exists = true;
                    return Ok(NodeStatus::Failure);
                }
            },
            None => Value::str(ctx.port_literal("value").unwrap_or("")),
        };
        let value = match (ctx.blackboard().entry(dst).ty, &value) {
            (Some(t), Value::Str(s)) if t.strongly_typed && t.name != "std::string" => {
                t.parse(s)
                    .map_err(|e| ctx.fail(format!("can't convert \"{s}\" to {}: {e}", t.name)))?
            }
            _ => value,
        };
        ctx.set_entry(dst, value);
        Ok(NodeStatus::Success)
    }
}
