//! The plugin side: [`export_plugin!`](crate::export_plugin) and what its expansion calls.

use std::ffi::c_void;
use std::fmt::Display;
use std::panic::{AssertUnwindSafe, catch_unwind};

use crate::error::panic_message;
use crate::registry::Registry;
use crate::value::PortType;

/// What a plugin's registration hands to the host: the node types it registered, and its own
/// view of the engine's port types (so the host can map them to its `TypeId`s).
pub struct PluginRegistration {
    pub registry: Registry,
    pub(crate) port_types: Vec<PortType>,
}

/// The slot the host passes to the plugin's [`RegisterFn`](super::RegisterFn).
pub type RegisterSlot = Option<Result<PluginRegistration, String>>;

/// What a registration function may return: nothing, or a `Result` whose error is shown.
pub trait RegisterResult {
    fn into_result(self) -> Result<(), String>;
}

impl RegisterResult for () {
    fn into_result(self) -> Result<(), String> {
        Ok(())
    }
}

impl<E: Display> RegisterResult for Result<(), E> {
    fn into_result(self) -> Result<(), String> {
        self.map_err(|e| e.to_string())
    }
}

/// Run the plugin's registration function into a fresh, empty registry and write the outcome
/// to the host's slot. A panic is caught here, by the plugin's own standard library, and
/// becomes an error (`panicked: ...`).
///
/// # Safety
/// `out` must point to a valid, initialised [`RegisterSlot`] owned by the caller, and the
/// caller must have established that this plugin's build matches its own (the handshake):
/// the slot's type is shared between two separately compiled binaries.
pub unsafe fn register_into<R: RegisterResult>(
    out: *mut c_void,
    register: impl FnOnce(&mut Registry) -> R,
) {
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        let mut registry = Registry::empty();
        register(&mut registry).into_result()?;
        Ok(PluginRegistration {
            registry,
            port_types: super::port_types::engine_port_types(),
        })
    }))
    .unwrap_or_else(|p| Err(panic_message(p)));
    // SAFETY: the caller guarantees `out` is a valid `*mut RegisterSlot`.
    unsafe { *out.cast::<RegisterSlot>() = Some(outcome) };
}

/// Export a plugin's skills: one line at the root of a `cdylib` crate.
///
/// ```
/// use hoist_engine::{DuplicateNode, NodeStatus, Registry, SyncAction, TickCtx, TickResult};
///
/// /// SUCCESS, always.
/// struct Noop;
/// impl SyncAction for Noop {
///     fn tick(&mut self, _ctx: &mut TickCtx<'_>) -> TickResult {
///         Ok(NodeStatus::Success)
///     }
/// }
///
/// pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
///     registry.register_sync("Noop", Vec::new(), |_| Ok(Noop))?.doc("does nothing");
///     Ok(())
/// }
///
/// hoist_engine::export_plugin!(register);
/// # let header = unsafe { &*hoist_plugin_entry() };
/// # assert_eq!(header.prefix.abi_version, hoist_engine::plugin::PLUGIN_ABI_VERSION);
/// ```
///
/// The function gets an empty [`Registry`](crate::Registry) and returns `()` or a
/// `Result<(), E: Display>`. The macro defines the entry symbol `hoist_plugin_entry`, which
/// returns this build's [`PluginHeader`](crate::plugin::PluginHeader); the host calls the
/// function only after the header matched its own. A crate can export one plugin; two crates
/// that both export one cannot be linked into the same (debug) binary, because both define
/// the entry symbol.
#[macro_export]
macro_rules! export_plugin {
    ($register:expr $(,)?) => {
        /// The hoist plugin entry point (defined by `hoist_engine::export_plugin!`).
        #[unsafe(no_mangle)]
        pub extern "C" fn hoist_plugin_entry() -> *const $crate::plugin::PluginHeader {
            unsafe extern "C" fn __hoist_register(out: *mut ::core::ffi::c_void) {
                // SAFETY: the host calls this only after the handshake, with a valid slot.
                unsafe { $crate::plugin::export::register_into(out, $register) }
            }
            static __HOIST_HEADER: ::std::sync::OnceLock<$crate::plugin::PluginHeader> =
                ::std::sync::OnceLock::new();
            __HOIST_HEADER.get_or_init(|| $crate::plugin::PluginHeader::current(__hoist_register))
        }
    };
}
