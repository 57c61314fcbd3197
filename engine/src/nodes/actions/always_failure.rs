//! AlwaysFailure.

use crate::leaf::SyncAction;
use crate::node::{TickCtx, TickResult};
use crate::status::NodeStatus;

/// Returns FAILURE. No ports.
///
/// ```xml
/// <AlwaysFailure/>
/// ```
#[derive(Default)]
pub struct AlwaysFailure;

impl SyncAction for AlwaysFailure {
    fn tick(&mut self, _ctx: &mut TickCtx<'_>) -> TickResult {
        Ok(NodeStatus::Failure)
    }
}
