//! The host side: open a plugin library, check its header, register its node types.

use std::ffi::c_void;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use libloading::Library;

use super::error::{Mismatch, PluginError};
use super::export::{PluginRegistration, RegisterSlot};
use super::fingerprint::{layout_fingerprint, type_identity};
use super::header::{
    self, ENTRY_SYMBOL, HeaderPrefix, MAGIC, PLUGIN_ABI_VERSION, PluginHeader, RegisterFn,
    build_flags,
};
use super::port_types::engine_port_types;
use crate::build_context::BuildContext;
use crate::build_context::Factory;
use crate::registry::Registry;

/// The entry symbol, NUL-terminated for `dlsym`.
const ENTRY_SYMBOL_C: &[u8] = b"hoist_plugin_entry\0";

/// What a plugin's header said about its build (all of it equal to the host's, except
/// `same_build`, which is informational).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PluginInfo {
    pub hoist_version: String,
    pub rustc_version: String,
    pub target: String,
    /// Built with debug assertions (a debug build).
    pub debug_build: bool,
    /// The plugin's hoist-engine has the host's `TypeId`s: it came out of the same cargo
    /// build. Only then do `TypeId`-keyed lookups of types from other crates (resources,
    /// custom port values) find the host's values; see the [module docs](super).
    pub same_build: bool,
}

/// A plugin library that passed the handshake. Cheap to clone.
///
/// Libraries opened with [`load_plugin`] are pinned: they stay mapped until the process
/// exits, so nothing built from them — node types in a [`Registry`], the nodes of a
/// [`Tree`](crate::Tree), values a node left on a blackboard, threads the plugin started —
/// can outlive the code it points into.
#[derive(Clone)]
pub struct LoadedPlugin {
    /// The path as given (for messages and node models).
    path: PathBuf,
    lib: Arc<Opened>,
}

struct Opened {
    canonical: PathBuf,
    info: PluginInfo,
    register: RegisterFn,
    /// Keeps the library mapped; dropped (closed) only for unpinned loads.
    _library: Library,
}

impl std::fmt::Debug for LoadedPlugin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("LoadedPlugin")
            .field("path", &self.path)
            .field("info", &self.lib.info)
            .finish()
    }
}

/// Every pinned library, by canonical path: loading the same file again returns it.
static PINNED: Mutex<Vec<Arc<Opened>>> = Mutex::new(Vec::new());

/// Open a plugin library and check its header against this build. The same file (by
/// canonical path) is opened once per process; later calls return the pinned library.
pub fn load_plugin(path: &Path) -> Result<LoadedPlugin, PluginError> {
    let canonical = check_file(path)?;
    let mut pinned = PINNED.lock().unwrap_or_else(|e| e.into_inner());
    let lib = match pinned.iter().find(|o| o.canonical == canonical) {
        Some(o) => o.clone(),
        None => {
            let o = Arc::new(open(path, canonical)?);
            pinned.push(o.clone());
            o
        }
    };
    Ok(LoadedPlugin {
        path: path.to_path_buf(),
        lib,
    })
}

/// Load several plugins in order; a file named twice (by any path) is loaded once.
pub fn load_plugins(paths: &[PathBuf]) -> Result<Vec<LoadedPlugin>, PluginError> {
    let mut out: Vec<LoadedPlugin> = Vec::new();
    for p in paths {
        let plugin = load_plugin(p)?;
        if !out.iter().any(|q| Arc::ptr_eq(&q.lib, &plugin.lib)) {
            out.push(plugin);
        }
    }
    Ok(out)
}

/// Register every plugin's node types into `registry`, in order.
pub fn register_plugins(
    registry: &mut Registry,
    plugins: &[LoadedPlugin],
) -> Result<(), PluginError> {
    for p in plugins {
        p.register(registry)?;
    }
    Ok(())
}

/// Open a plugin without pinning it: the library is closed when the last clone of the
/// returned handle is dropped. For hosts that must unload (and for measuring a cold load).
///
/// # Safety
/// Before the last clone is dropped, everything that came from the plugin must be gone:
/// registries holding its node types and every tree built from them, values its nodes put on
/// a blackboard, and any thread it started. Its thread-local destructors must have run.
pub unsafe fn load_plugin_unpinned(path: &Path) -> Result<LoadedPlugin, PluginError> {
    let canonical = check_file(path)?;
    Ok(LoadedPlugin {
        path: path.to_path_buf(),
        lib: Arc::new(open(path, canonical)?),
    })
}

impl LoadedPlugin {
    /// The path the plugin was loaded from, as given.
    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn info(&self) -> &PluginInfo {
        &self.lib.info
    }

    /// Call the plugin's registration function and move its node types into `registry`, with
    /// this plugin's path as their source. Returns the IDs it registered. If one of them is
    /// taken, nothing is registered and the error names both sources.
    pub fn register(&self, registry: &mut Registry) -> Result<Vec<String>, PluginError> {
        let mut slot: RegisterSlot = None;
        // SAFETY: the header matched this build (checked in `open`), so the plugin's
        // `RegisterSlot` is this one; the function catches its own panics.
        unsafe { (self.lib.register)((&raw mut slot).cast::<c_void>()) };
        let fail = |reason: String| PluginError::Register {
            path: self.path.clone(),
            reason,
        };
        let PluginRegistration {
            registry: mut theirs,
            port_types,
        } = match slot {
            Some(Ok(r)) => r,
            Some(Err(reason)) => return Err(fail(reason)),
            None => return Err(fail("the registration function wrote no result".into())),
        };

        let source = self.path.display().to_string();
        // A separately built hoist-engine has other TypeIds for its own port types (the
        // ScriptCode marker, the Loop queues...): give the plugin's ports the host's.
        let host_types = engine_port_types();
        let same_build = self.lib.info.same_build;
        for m in theirs.manifests_mut() {
            m.source = source.clone();
            m.catch_panics = true;
            for port in &mut m.ports {
                if let Some(i) = port_types.iter().position(|t| t.id == port.ty.id) {
                    port.ty = host_types[i];
                }
            }
            if !same_build {
                m.factory = explain_missing_resources(m.factory.clone());
            }
        }
        for (name, &value) in theirs.enums() {
            if let Some(&registered) = registry.enums().get(name)
                && registered != value
            {
                return Err(PluginError::EnumConflict {
                    path: self.path.clone(),
                    name: name.clone(),
                    value,
                    registered,
                });
            }
        }
        let ids = theirs.manifests().map(|m| m.id.clone()).collect();
        registry.merge(theirs).map_err(PluginError::Duplicate)?;
        Ok(ids)
    }
}

/// The start of `BuildContext::resource`'s error.
const NO_RESOURCE: &str = "the host did not provide the resource";

/// For a plugin from another cargo build, say why a resource the host does provide is not
/// found: the plugin's type has another `TypeId`.
fn explain_missing_resources(inner: Factory) -> Factory {
    Arc::new(move |b: &mut BuildContext<'_>| {
        inner(b).map_err(|mut e| {
            if e.reason.starts_with(NO_RESOURCE) {
                e.reason.push_str(
                    " (if it does provide one: this plugin comes from another cargo build than \
                     hoist, so its types have other TypeIds and cannot match the host's; build \
                     it in the hoist workspace, with the same `cargo build` as hoist)",
                );
            }
            e
        })
    })
}

fn check_file(path: &Path) -> Result<PathBuf, PluginError> {
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => Err(PluginError::IsDirectory {
            path: path.to_path_buf(),
        }),
        Ok(_) => std::fs::canonicalize(path).map_err(|e| PluginError::Open {
            path: path.to_path_buf(),
            reason: e.to_string(),
        }),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Err(PluginError::NotFound {
            path: path.to_path_buf(),
        }),
        Err(e) => Err(PluginError::Open {
            path: path.to_path_buf(),
            reason: e.to_string(),
        }),
    }
}

/// libloading's own message is generic; the dynamic loader's text is in `source()`.
fn loader_text(e: &libloading::Error) -> String {
    std::error::Error::source(e)
        .map(|s| s.to_string())
        .unwrap_or_else(|| e.to_string())
}

fn open(path: &Path, canonical: PathBuf) -> Result<Opened, PluginError> {
    let err_path = || path.to_path_buf();
    // Always open by absolute path: a bare file name would make the dynamic loader search
    // the system library directories instead of the current directory.
    // SAFETY: loading a library runs its initialisers. That is the one thing a plugin can do
    // before the handshake; a Rust cdylib's initialisers only record the program arguments.
    let library = unsafe { Library::new(&canonical) }.map_err(|e| {
        let text = loader_text(&e);
        // dlerror() repeats the file name; the message already starts with it.
        let prefix = format!("{}: ", canonical.display());
        PluginError::Open {
            path: err_path(),
            reason: text.strip_prefix(&prefix).unwrap_or(&text).to_string(),
        }
    })?;
    // SAFETY: every hoist plugin defines the symbol with this signature; a library that
    // defines it otherwise is not one we can protect against.
    let entry =
        unsafe { library.get::<unsafe extern "C" fn() -> *const PluginHeader>(ENTRY_SYMBOL_C) }
            .map_err(|_| PluginError::NoEntry {
                path: err_path(),
                symbol: ENTRY_SYMBOL,
            })?;
    // SAFETY: as above; the entry point only returns a pointer to its static header.
    let ptr = unsafe { entry() };
    if ptr.is_null() {
        return Err(PluginError::BadMagic {
            path: err_path(),
            symbol: ENTRY_SYMBOL,
        });
    }
    // Read only the version-independent prefix until the ABI version is known to be ours.
    // SAFETY: every ABI version starts with a `HeaderPrefix` (`#[repr(C)]`, offset 0).
    let prefix = unsafe { ptr.cast::<HeaderPrefix>().read() };
    if prefix.magic != MAGIC {
        return Err(PluginError::BadMagic {
            path: err_path(),
            symbol: ENTRY_SYMBOL,
        });
    }
    let host_size = std::mem::size_of::<PluginHeader>() as u32;
    if prefix.abi_version != PLUGIN_ABI_VERSION || prefix.header_size != host_size {
        return Err(PluginError::AbiVersion {
            path: err_path(),
            plugin: prefix.abi_version,
            host: PLUGIN_ABI_VERSION,
            plugin_size: prefix.header_size,
            host_size,
        });
    }
    // SAFETY: same ABI version and size: the whole header has this layout.
    let h = unsafe { ptr.read() };
    let text = |s: header::RawStr, what: &str| {
        // SAFETY: the header's strings point into the library's static data, which stays
        // mapped while `library` lives; we copy them out.
        unsafe { s.to_str() }
            .map(str::to_string)
            .map_err(|e| PluginError::BadHeader {
                path: err_path(),
                reason: format!("its {what} is not UTF-8: {e}"),
            })
    };
    let info = PluginInfo {
        hoist_version: text(h.hoist_version, "hoist version")?,
        rustc_version: text(h.rustc_version, "compiler version")?,
        target: text(h.target, "target")?,
        debug_build: h.build_flags & build_flags::DEBUG_ASSERTIONS != 0,
        same_build: h.type_identity == type_identity(),
    };
    let mismatches = compare(&h, &info);
    if !mismatches.is_empty() {
        return Err(PluginError::BuildMismatch {
            path: err_path(),
            mismatches,
        });
    }
    Ok(Opened {
        canonical,
        info,
        register: h.register,
        _library: library,
    })
}

/// Every build fact on which the plugin differs from this host.
fn compare(h: &PluginHeader, info: &PluginInfo) -> Vec<Mismatch> {
    let mut out = Vec::new();
    let mut check = |what: &'static str, plugin: String, host: String| {
        if plugin != host {
            out.push(Mismatch { what, plugin, host });
        }
    };
    check(
        "hoist version",
        info.hoist_version.clone(),
        header::HOIST_VERSION.into(),
    );
    check(
        "compiler",
        info.rustc_version.clone(),
        header::RUSTC_VERSION.into(),
    );
    check("target", info.target.clone(), header::TARGET.into());
    let profile = |flags: u32| {
        if flags & build_flags::DEBUG_ASSERTIONS != 0 {
            "a debug build (debug assertions on)"
        } else {
            "a release build (debug assertions off)"
        }
        .to_string()
    };
    let host_flags = header::current_build_flags();
    check("profile", profile(h.build_flags), profile(host_flags));
    let panics = |flags: u32| {
        if flags & build_flags::PANIC_UNWIND != 0 {
            "panic = \"unwind\""
        } else {
            "panic = \"abort\" (a panicking skill would abort hoist)"
        }
        .to_string()
    };
    check("panic strategy", panics(h.build_flags), panics(host_flags));
    check(
        "hoist-engine sources (digest)",
        format!("{:016x}", h.source_digest),
        format!("{:016x}", header::SOURCE_DIGEST),
    );
    check(
        "layout of the shared types (fingerprint)",
        format!("{:016x}", h.layout_fingerprint),
        format!("{:016x}", layout_fingerprint()),
    );
    out
}
