//! ScriptCondition.

use crate::leaf::Condition;
use crate::node::{TickCtx, TickResult};
use crate::script::CompiledScript;
use crate::status::NodeStatus;

/// Evaluates the script `code`: true → SUCCESS, false → FAILURE (a run-time error is a
/// FAILURE with the error as reason).
///
/// Ports: `code` (script, required).
///
/// ```xml
/// <ScriptCondition code="tilt_deg &gt;= threshold_deg"/>
/// ```
pub struct ScriptCondition {
    pub script: CompiledScript,
}

impl Condition for ScriptCondition {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        Ok(if ctx.eval_bool(&self.script)? {
            NodeStatus::Success
        } else {
            NodeStatus::Failure
        })
    }
}
