//! NeedsClock: a skill that needs a host resource (the `ManualClock` the host provides).

use std::sync::Arc;

use hoist_engine::{
    DuplicateNode, ManualClock, NodeStatus, PortDef, Registry, SyncAction, TickCtx, TickResult,
};

/// Writes the host clock's time to `now_msec`; SUCCESS. Its factory asks the host for a
/// `ManualClock` resource, found by `TypeId`.
pub struct NeedsClock(pub Arc<ManualClock>);

impl SyncAction for NeedsClock {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let ms = hoist_engine::Clock::now(&*self.0).as_millis() as u64;
        ctx.set_output("now_msec", ms)?;
        Ok(NodeStatus::Success)
    }
}

pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_sync(
            "NeedsClock",
            vec![PortDef::output::<u64>("now_msec")],
            |b| Ok(NeedsClock(b.resource::<ManualClock>()?)),
        )?
        .doc("reads the host's ManualClock resource");
    Ok(())
}
