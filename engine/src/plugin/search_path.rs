//! `HOIST_PLUGIN_PATH`: plugins to load into every run, from the environment.

use std::ffi::OsStr;
use std::path::PathBuf;

use super::error::PluginError;

/// The variable's name.
pub const PLUGIN_PATH_VAR: &str = "HOIST_PLUGIN_PATH";

/// Expand a `HOIST_PLUGIN_PATH` value into library files, in order.
///
/// The value is a list separated like `PATH` (`:` on Unix, `;` on Windows). Each entry is a
/// library file, loaded as is, or a directory, whose files ending in the platform's library
/// suffix (`.so`, `.dylib`, `.dll`) are loaded in name order (not its subdirectories).
/// Empty entries are ignored; an entry that does not exist is an error.
///
/// ```
/// # use hoist_engine::plugin::expand_plugin_path;
/// assert!(expand_plugin_path("".as_ref()).unwrap().is_empty());
/// assert!(expand_plugin_path("/no/such/dir".as_ref()).is_err());
/// ```
pub fn expand_plugin_path(value: &OsStr) -> Result<Vec<PathBuf>, PluginError> {
    let mut out = Vec::new();
    for entry in std::env::split_paths(value) {
        if entry.as_os_str().is_empty() {
            continue;
        }
        let err = |reason: String| PluginError::SearchPath {
            var: PLUGIN_PATH_VAR,
            entry: entry.clone(),
            reason,
        };
        let meta = std::fs::metadata(&entry).map_err(|e| match e.kind() {
            std::io::ErrorKind::NotFound => err("no such file or directory".into()),
            _ => err(e.to_string()),
        })?;
        if !meta.is_dir() {
            out.push(entry);
            continue;
        }
        let mut libs = Vec::new();
        for f in std::fs::read_dir(&entry).map_err(|e| err(e.to_string()))? {
            let p = f.map_err(|e| err(e.to_string()))?.path();
            if p.is_file() && p.extension() == Some(OsStr::new(std::env::consts::DLL_EXTENSION)) {
                libs.push(p);
            }
        }
        libs.sort();
        out.extend(libs);
    }
    Ok(out)
}

/// [`expand_plugin_path`] of the `HOIST_PLUGIN_PATH` variable (nothing if it is unset).
pub fn plugin_path_from_env() -> Result<Vec<PathBuf>, PluginError> {
    match std::env::var_os(PLUGIN_PATH_VAR) {
        Some(v) => expand_plugin_path(&v),
        None => Ok(Vec::new()),
    }
}
