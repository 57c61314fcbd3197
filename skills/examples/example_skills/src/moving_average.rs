//! MovingAverage.

use std::collections::VecDeque;

use hoist_engine::{DuplicateNode, NodeStatus, PortDef, Registry, SyncAction, TickCtx, TickResult};

/// Each tick reads `value` and writes the mean of the last `window` values it read to
/// `average` and how many values that mean is over (fewer than `window` at first) to
/// `samples`; SUCCESS. The history belongs to the node instance and survives halts and
/// restarts of the tree, so the node smooths a signal read once per tick (a wrist force, a
/// measured tilt). FAILURE if `value` is not a finite number or `window` is 0. A smaller
/// `window` than before drops the oldest values.
///
/// Ports: `value` (double, required), `window` (unsigned int, default 5), `average`
/// (output, double), `samples` (output, unsigned int).
///
/// ```xml
/// <MovingAverage value="{force_n}" window="10" average="{force_avg_n}"/>
/// ```
#[derive(Default)]
pub struct MovingAverage {
    history: VecDeque<f64>,
}

pub(crate) fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_sync(
            "MovingAverage",
            vec![
                PortDef::input::<f64>("value").doc("the sample of this tick"),
                PortDef::input::<u32>("window")
                    .default("5")
                    .doc("how many of the latest samples to average"),
                PortDef::output::<f64>("average").doc("mean of the latest samples"),
                PortDef::output::<u32>("samples").doc("how many samples the mean is over"),
            ],
            |_| Ok(MovingAverage::default()),
        )?
        .doc("moving average of a numeric port over the last N ticks");
    Ok(())
}

impl SyncAction for MovingAverage {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let value: f64 = ctx.get_input("value")?;
        let window: u32 = ctx.get_input("window")?;
        if window == 0 {
            return Err(ctx.fail("window must be at least 1"));
        }
        if !value.is_finite() {
            return Err(ctx.fail(format!("value is {value}, not a finite number")));
        }
        self.history.push_back(value);
        while self.history.len() > window as usize {
            self.history.pop_front();
        }
        let mean = self.history.iter().sum::<f64>() / self.history.len() as f64;
        if ctx.port_entry("average").is_some() {
            ctx.set_output("average", mean)?;
        }
        if ctx.port_entry("samples").is_some() {
            ctx.set_output("samples", self.history.len() as u32)?;
        }
        Ok(NodeStatus::Success)
    }
}
