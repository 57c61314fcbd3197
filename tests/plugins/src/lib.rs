//! hoist-test-plugins: node types and entry points for the plugin tests (`tests/plugins.rs`).
//! Each file in `examples/` is one plugin library; this library holds what they share.
//!
//! Not for use outside the tests: these plugins panic and lie about their builds on purpose.

pub mod explode;
pub mod needs_clock;
pub mod pass_through;

use hoist_engine::{DuplicateNode, PortDef, Registry};

/// Register the good plugin's nodes: `Explode`, `ExplodeOnBuild`, `NeedsClock`,
/// `PassThrough`, and a `WaitUntil` that collides with the example plugin's.
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    explode::register(registry)?;
    needs_clock::register(registry)?;
    pass_through::register(registry)?;
    registry
        .register_sync(
            "WaitUntil",
            vec![PortDef::input::<String>("condition")],
            |_| Ok(explode::Explode),
        )?
        .doc("registers an ID that the example plugin registers too");
    Ok(())
}

/// A `hoist_plugin_entry` whose header is this build's, changed by `$corrupt` (a
/// `fn(&mut PluginHeader)`), with `$register` as the registration function.
#[macro_export]
macro_rules! test_plugin_entry {
    ($corrupt:expr, $register:expr) => {
        #[unsafe(no_mangle)]
        pub extern "C" fn hoist_plugin_entry() -> *const hoist_engine::plugin::PluginHeader {
            unsafe extern "C" fn register(out: *mut ::core::ffi::c_void) {
                // SAFETY: the host calls this only after the handshake, with a valid slot.
                unsafe { hoist_engine::plugin::register_into(out, $register) }
            }
            static HEADER: ::std::sync::OnceLock<hoist_engine::plugin::PluginHeader> =
                ::std::sync::OnceLock::new();
            HEADER.get_or_init(|| {
                let mut h = hoist_engine::plugin::PluginHeader::current(register);
                let corrupt: fn(&mut hoist_engine::plugin::PluginHeader) = $corrupt;
                corrupt(&mut h);
                h
            })
        }
    };
}
