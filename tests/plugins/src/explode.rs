//! Explode and ExplodeOnBuild: skills that panic.

use hoist_engine::{DuplicateNode, Registry, SyncAction, TickCtx, TickResult};

/// Panics on every tick with "the skill blew up".
pub struct Explode;

impl SyncAction for Explode {
    fn tick(&mut self, _ctx: &mut TickCtx<'_>) -> TickResult {
        panic!("the skill blew up")
    }
}

pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    registry
        .register_sync("Explode", Vec::new(), |_| Ok(Explode))?
        .doc("panics on every tick");
    registry
        .register_sync("ExplodeOnBuild", Vec::new(), |_| -> Result<Explode, _> {
            panic!("the factory blew up")
        })?
        .doc("panics when the tree is built");
    Ok(())
}
