//! A shared library that is not a hoist plugin: no `hoist_plugin_entry`.
#[unsafe(no_mangle)]
pub extern "C" fn not_a_hoist_plugin() -> i32 {
    42
}
