//! Why a plugin could not be loaded or registered. Every message starts with the file.

use std::fmt;
use std::path::PathBuf;

use crate::registry::DuplicateNode;

/// One build fact on which a plugin and the host disagree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mismatch {
    /// What differs (`"hoist version"`, `"compiler"`, ...).
    pub what: &'static str,
    pub plugin: String,
    pub host: String,
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}: the plugin has {}, this hoist has {}",
            self.what, self.plugin, self.host
        )
    }
}

fn list(m: &[Mismatch]) -> String {
    m.iter()
        .map(Mismatch::to_string)
        .collect::<Vec<_>>()
        .join("; ")
}

/// A failed plugin load or registration.
#[derive(Debug, thiserror::Error)]
pub enum PluginError {
    #[error("{}: no such file", path.display())]
    NotFound { path: PathBuf },

    #[error(
        "{}: a scenario's `plugins:` entry loads only if the command line allows it (loading a \
         plugin runs its code): add `--plugin {}` or `--allow-plugin DIR`",
        path.display(),
        path.display()
    )]
    NotAllowed { path: PathBuf },

    #[error("{}: is a directory, not a plugin library", path.display())]
    IsDirectory { path: PathBuf },

    #[error("{}: cannot be loaded as a shared library: {reason}", path.display())]
    Open { path: PathBuf, reason: String },

    #[error(
        "{}: not a hoist plugin: it exports no `{symbol}` symbol (a plugin crate ends with \
         `hoist_engine::export_plugin!(register);`)",
        path.display()
    )]
    NoEntry { path: PathBuf, symbol: &'static str },

    #[error(
        "{}: not a hoist plugin: `{symbol}` did not return a hoist plugin header (bad magic)",
        path.display()
    )]
    BadMagic { path: PathBuf, symbol: &'static str },

    #[error(
        "{}: plugin ABI version {plugin} (header of {plugin_size} bytes), but this hoist loads \
         version {host} ({host_size} bytes): rebuild the plugin against this hoist",
        path.display()
    )]
    AbiVersion {
        path: PathBuf,
        plugin: u32,
        host: u32,
        plugin_size: u32,
        host_size: u32,
    },

    #[error(
        "{}: built differently from this hoist ({}); rebuild the plugin against this hoist's \
         sources, with the same compiler and profile (debug or release)",
        path.display(),
        list(mismatches)
    )]
    BuildMismatch {
        path: PathBuf,
        mismatches: Vec<Mismatch>,
    },

    #[error("{}: the plugin's header is unreadable: {reason}", path.display())]
    BadHeader { path: PathBuf, reason: String },

    #[error("{}: registering its nodes failed: {reason}", path.display())]
    Register { path: PathBuf, reason: String },

    #[error("{0}")]
    Duplicate(DuplicateNode),

    #[error(
        "{}: scripting enum \"{name}\" = {value}, but {name} is already registered as \
         {registered}",
        path.display()
    )]
    EnumConflict {
        path: PathBuf,
        name: String,
        value: i64,
        registered: i64,
    },

    #[error("{var} entry \"{}\": {reason}", entry.display())]
    SearchPath {
        var: &'static str,
        entry: PathBuf,
        reason: String,
    },
}
