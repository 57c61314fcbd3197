//! WaitUntil.

use std::time::Duration;

use hoist_engine::script::CompiledScript;
use hoist_engine::{
    DuplicateNode, NodeStatus, PortDef, Registry, ScriptCode, StatefulAction, TickCtx, TickResult,
};

/// Waits until `condition` — a script over the blackboard, evaluated on every tick — is
/// true. SUCCESS as soon as it is (on the first tick too), writing how long it waited to
/// `waited_msec`; FAILURE with the reason "timed out after N ms waiting for `condition`" once
/// `timeout_msec` has passed on the tree's clock (0: wait forever); RUNNING otherwise. A
/// script error (an unknown variable, a type error) is a FAILURE with that error. The tree is
/// woken up at the deadline. Halt: stops waiting.
///
/// Ports: `condition` (script, required), `timeout_msec` (unsigned long, default 0),
/// `waited_msec` (output, unsigned long).
///
/// ```xml
/// <WaitUntil condition="gripper_closed &amp;&amp; force_n > 5" timeout_msec="2000" waited_msec="{waited}"/>
/// ```
pub struct WaitUntil {
    condition: CompiledScript,
    started: Duration,
    deadline: Option<Duration>,
}

pub(crate) fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_stateful(
            "WaitUntil",
            vec![
                PortDef::input::<ScriptCode>("condition")
                    .doc("script over the blackboard; SUCCESS once it is true"),
                PortDef::input::<u64>("timeout_msec")
                    .default("0")
                    .doc("FAILURE after this long on the tree's clock; 0 waits forever"),
                PortDef::output::<u64>("waited_msec").doc("how long it waited, in ms"),
            ],
            |b| {
                let condition = b
                    .script("condition")
                    .ok_or_else(|| hoist_engine::NodeError::new("`condition` is not set"))?;
                Ok(WaitUntil {
                    condition,
                    started: Duration::ZERO,
                    deadline: None,
                })
            },
        )?
        .doc("wait until a blackboard condition holds, with a timeout");
    Ok(())
}

impl WaitUntil {
    fn check(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let now = ctx.now();
        if ctx.eval_bool(&self.condition)? {
            ctx.cancel_timers();
            let waited = (now - self.started).as_millis() as u64;
            if ctx.port_entry("waited_msec").is_some() {
                ctx.set_output("waited_msec", waited)?;
            }
            return Ok(NodeStatus::Success);
        }
        match self.deadline {
            Some(d) if now >= d => {
                let ms = (d - self.started).as_millis();
                let code = ctx
                    .port_literal("condition")
                    .unwrap_or("condition")
                    .to_string();
                ctx.fail_with(format!("timed out after {ms} ms waiting for `{code}`"))
            }
            _ => Ok(NodeStatus::Running),
        }
    }
}

impl StatefulAction for WaitUntil {
    fn on_start(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let timeout_msec: u64 = ctx.get_input("timeout_msec")?;
        self.started = ctx.now();
        self.deadline =
            (timeout_msec > 0).then(|| self.started + Duration::from_millis(timeout_msec));
        if let Some(d) = self.deadline {
            ctx.wake_at(d);
        }
        self.check(ctx)
    }

    fn on_running(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        self.check(ctx)
    }

    fn on_halted(&mut self, ctx: &mut TickCtx<'_>) {
        ctx.cancel_timers();
    }
}
