//! TestNode: the scripted stand-in that substitution rules put in place of real nodes.

use std::time::Duration;

use crate::leaf::{StatefulAction, StatefulAdapter};
use crate::node::{Node, TickCtx, TickResult};
use crate::script::CompiledScript;
use crate::status::NodeStatus;
use crate::substitution::TestNodeConfig;

/// Returns RUNNING for `async_delay` (tree clock; 0: not at all), then `return_status`,
/// running `success_script` or `failure_script` and then `post_script` when it completes.
/// Halt: cancels the wait. No ports (the substituted node's ports are ignored).
///
/// Not used in trees by name: substitution rules create it (see [`crate::substitution`]).
pub struct TestNode {
    config: TestNodeConfig,
    on_success: Option<CompiledScript>,
    on_failure: Option<CompiledScript>,
    post: Option<CompiledScript>,
    deadline: Duration,
}

impl TestNode {
    pub fn boxed(
        config: TestNodeConfig,
        on_success: Option<CompiledScript>,
        on_failure: Option<CompiledScript>,
        post: Option<CompiledScript>,
    ) -> Box<dyn Node> {
        Box::new(StatefulAdapter(TestNode {
            config,
            on_success,
            on_failure,
            post,
            deadline: Duration::ZERO,
        }))
    }

    fn complete(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let s = self.config.return_status;
        let script = match s {
            NodeStatus::Success => self.on_success.as_ref(),
            NodeStatus::Failure => self.on_failure.as_ref(),
            _ => None,
        };
        if let Some(script) = script {
            ctx.eval(script)?;
        }
        if let Some(post) = &self.post {
            ctx.eval(post)?;
        }
        Ok(s)
    }
}

impl StatefulAction for TestNode {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        if self.config.async_delay.is_zero() {
            return self.complete(ctx);
        }
        self.deadline = ctx.now() + self.config.async_delay;
        ctx.wake_at(self.deadline);
        Ok(NodeStatus::Running)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        if ctx.now() >= self.deadline {
            self.complete(ctx)
        } else {
            Ok(NodeStatus::Running)
        }
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_>) {
        ctx.cancel_timers();
    }
}
