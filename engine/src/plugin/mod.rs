//! Skill plugins: the ABI header, the export macro's support, the loader (see the crate docs,
//! "Plugins", for what crosses the boundary and why).

pub use error::{Mismatch, PluginError};
pub use export::{PluginRegistration, RegisterResult, register_into};
pub use header::{
    ENTRY_SYMBOL, HeaderPrefix, PLUGIN_ABI_VERSION, PluginHeader, RawStr, RegisterFn,
};
pub use loader::{
    LoadedPlugin, PluginInfo, load_plugin, load_plugin_unpinned, load_plugins, register_plugins,
};
pub use search_path::{PLUGIN_PATH_VAR, expand_plugin_path, plugin_path_from_env};

pub mod error;
pub mod export;
pub mod fingerprint;
pub mod header;
pub mod loader;
mod port_types;
pub mod search_path;
