//! What the pulling skills' nodes share: reading the arm port, the skill context, the back end,
//! and a seed that changes with every call but is the same in every run of the same tree.

use std::sync::Arc;

use hoist_engine::{NodeError, TickCtx};
use hoist_robot::{ArmId, Backend};

use super::error::PullingError;
use crate::context::SkillContext;

/// The context every crane skill needs, fetched when the node runs (so trees validate without a
/// robot).
pub fn skill_context(t: &TickCtx<'_>) -> Result<Arc<SkillContext>, NodeError> {
    t.resource::<SkillContext>().ok_or_else(|| {
        NodeError::new("the host provided no SkillContext (run the tree with a robot back end)")
    })
}

/// The arm named by a string port ("left" / "right").
pub fn arm_input(t: &TickCtx<'_>, port: &str) -> Result<ArmId, NodeError> {
    let s: String = t.get_input(port)?;
    s.trim()
        .parse::<ArmId>()
        .map_err(|e| NodeError::new(format!("port `{port}`: {e}")))
}

/// Run `f` on the locked back end.
pub fn with_backend<T>(
    ctx: &SkillContext,
    f: impl FnOnce(&mut dyn Backend) -> Result<T, PullingError>,
) -> Result<T, PullingError> {
    let mut b = ctx.backend.lock().unwrap_or_else(|e| e.into_inner());
    f(&mut *b)
}

/// Seeds for the randomised parts of one node: the run's seed, the node's path and how often it
/// ran — reproducible from the run's seed.
pub struct Seeds {
    base: u64,
    calls: u64,
}

impl Seeds {
    pub fn new(ctx: &SkillContext, path: &str) -> Seeds {
        // FNV-1a of the node's path: stable across runs and platforms.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in path.bytes() {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
        Seeds {
            base: ctx.seed ^ h,
            calls: 0,
        }
    }

    pub fn next_seed(&mut self) -> u64 {
        self.calls += 1;
        self.base
            .wrapping_add(self.calls.wrapping_mul(0x9e37_79b9_7f4a_7c15))
            .rotate_left(17)
    }
}

/// A node failure from a pulling error.
pub fn fail(e: PullingError) -> NodeError {
    NodeError::new(e.to_string())
}
