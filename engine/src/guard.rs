//! Panic guards for nodes from outside the engine.
//!
//! A plugin carries its own copy of the standard library, and a panic can only be caught by
//! the copy that raised it: the host's `catch_unwind` aborts the process on a panic that
//! started in a plugin ("Rust cannot catch foreign exceptions"), and the other way round. So
//! the guard must sit on the node's side of every call. [`Registry::register_node`] wraps
//! every factory of a node type from outside the engine with [`guard_factory`]; registration
//! runs in the binary that registers (a plugin is statically linked with its own copy of
//! hoist-engine), so a plugin's nodes are guarded by the plugin's standard library and the
//! host's skills by the host's.
//!
//! [`Registry::register_node`]: crate::Registry::register_node

use std::mem::ManuallyDrop;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;

use crate::build_context::{BuildContext, Factory};
use crate::error::{NodeError, panic_message};
use crate::node::{Node, TickCtx, TickResult};

/// Wrap a factory: a panic while building becomes a build error, and every node it builds is
/// a [`PanicGuard`].
pub(crate) fn guard_factory(
    inner: impl Fn(&mut BuildContext<'_>) -> Result<Box<dyn Node>, NodeError> + Send + Sync + 'static,
) -> Factory {
    Arc::new(
        move |b: &mut BuildContext<'_>| match catch_unwind(AssertUnwindSafe(|| inner(b))) {
            Ok(Ok(node)) => Ok(Box::new(PanicGuard(ManuallyDrop::new(node))) as Box<dyn Node>),
            Ok(Err(e)) => Err(e),
            Err(p) => Err(NodeError::new(panic_message(p))),
        },
    )
}

/// A node whose tick, halt and drop cannot unwind into its caller: a panic in `tick` becomes
/// FAILURE with the panic message as the reason (`panicked: ...`); one in `halt` or in the
/// node's destructor is swallowed (there is nobody to report it to).
pub(crate) struct PanicGuard(ManuallyDrop<Box<dyn Node>>);

impl Node for PanicGuard {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        catch_unwind(AssertUnwindSafe(|| self.0.tick(ctx)))
            .unwrap_or_else(|p| Err(NodeError::new(panic_message(p))))
    }

    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        let _ = catch_unwind(AssertUnwindSafe(|| self.0.halt(ctx)));
    }
}

impl Drop for PanicGuard {
    fn drop(&mut self) {
        // SAFETY: the node is taken exactly once, here, and `self.0` is not used afterwards.
        let node = unsafe { ManuallyDrop::take(&mut self.0) };
        let _ = catch_unwind(AssertUnwindSafe(move || drop(node)));
    }
}
