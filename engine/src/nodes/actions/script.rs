//! Script.

use crate::leaf::SyncAction;
use crate::node::{TickCtx, TickResult};
use crate::script::CompiledScript;
use crate::status::NodeStatus;

/// Runs the script `code` (parsed at load time) and returns SUCCESS; a run-time error in
/// the script (an unset variable, a type error) is a FAILURE with the error as reason.
///
/// An empty `code` does nothing (BT.CPP). Ports: `code` (script, required).
///
/// ```xml
/// <Script code="attempts := 0; msg := 'start'"/>
/// ```
pub struct Script {
    pub script: Option<CompiledScript>,
}

impl SyncAction for Script {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        if let Some(s) = &self.script {
            ctx.eval(s)?;
        }
        Ok(NodeStatus::Success)
    }
}
