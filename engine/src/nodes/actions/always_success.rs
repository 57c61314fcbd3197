//! AlwaysSuccess.

use crate::leaf::SyncAction;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;

/// Returns SUCCESS. No ports.
///
/// ```xml
/// <AlwaysSuccess/>
/// ```
#[derive(Default)]
pub struct AlwaysSuccess;

impl SyncAction for AlwaysSuccess {
    fn tick(&mut self, _ctx: &mut TickCtx<'_>) -> TickResult {
        Ok(NodeStatus::Success)
    }
}
