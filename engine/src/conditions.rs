//! Pre- and post-conditions (BT.CPP's `_failureIf`, `_successIf`, `_skipIf`, `_while`,
//! `_onHalted`, `_onFailure`, `_onSuccess`, `_post`): their names, their compiled scripts and
//! what they decide. The tick (`node.rs`) acts on the decision.

use crate::blackboard::Blackboard;
use crate::script::CompiledScript;
use crate::status::NodeStatus;

/// Pre-conditions in BT.CPP's evaluation order, and post-conditions.
pub(crate) const PRE_NAMES: [&str; 4] = ["_failureIf", "_successIf", "_skipIf", "_while"];
pub(crate) const POST_NAMES: [&str; 4] = ["_onHalted", "_onFailure", "_onSuccess", "_post"];

/// The condition scripts of one node, indexed as [`PRE_NAMES`] and [`POST_NAMES`].
#[derive(Clone, Debug, Default)]
pub(crate) struct Conditions {
    pub pre: [Option<CompiledScript>; 4],
    pub post: [Option<CompiledScript>; 4],
}

/// What the pre-conditions decide before a node ticks.
pub(crate) enum Pre {
    /// Tick the node.
    Tick,
    /// Return this status without ticking.
    Return(NodeStatus),
    /// `_while` turned false while RUNNING: halt the node, return SKIPPED.
    HaltAndSkip,
}

impl Conditions {
    /// BT.CPP's `checkPreConditions`: an IDLE (or skipped) node checks all four in order; a
    /// RUNNING node only `_while`.
    pub fn check_pre(&self, status: NodeStatus, bb: &mut Blackboard) -> Result<Pre, String> {
        for (k, script) in self.pre.iter().enumerate() {
            let Some(script) = script else { continue };
            if status == NodeStatus::Idle || status == NodeStatus::Skipped {
                let v = script.eval_bool(bb)?;
                match (k, v) {
                    (0, true) => return Ok(Pre::Return(NodeStatus::Failure)),
                    (1, true) => return Ok(Pre::Return(NodeStatus::Success)),
                    (2, true) => return Ok(Pre::Return(NodeStatus::Skipped)),
                    (3, false) => return Ok(Pre::Return(NodeStatus::Skipped)),
                    _ => {}
                }
            } else if status == NodeStatus::Running && k == 3 && !script.eval_bool(bb)? {
                return Ok(Pre::HaltAndSkip);
            }
        }
        Ok(Pre::Tick)
    }

    /// `_onSuccess` or `_onFailure`, then `_post`, after the node finished with `status`.
    pub fn run_post(&self, status: NodeStatus, bb: &mut Blackboard) -> Result<(), String> {
        let which = if status == NodeStatus::Success { 2 } else { 1 };
        for k in [which, 3] {
            if let Some(s) = &self.post[k] {
                s.eval(bb)?;
            }
        }
        Ok(())
    }

    /// `_onHalted`, after the node was halted.
    pub fn run_on_halted(&self, bb: &mut Blackboard) {
        if let Some(s) = &self.post[0] {
            // An error in _onHalted has nowhere to go but the trace of the next failure.
            let _ = s.eval(bb);
        }
    }
}
