//! The `#[repr(C)]` header a plugin's entry symbol returns, and the build facts in it.

use std::ffi::c_void;

use super::fingerprint;

/// The symbol every plugin exports (`extern "C" fn() -> *const PluginHeader`).
pub const ENTRY_SYMBOL: &str = "hoist_plugin_entry";

/// First eight bytes of every header, in every ABI version.
pub const MAGIC: [u8; 8] = *b"HOISTPLG";

/// The layout of [`PluginHeader`] and the meaning of its `register` function. Bump it when
/// either changes; [`HeaderPrefix`] stays the same in every version.
pub const PLUGIN_ABI_VERSION: u32 = 1;

/// The plugin's registration function: writes an
/// `Option<Result<PluginRegistration, String>>` through `out` (see
/// [`register_into`](super::export::register_into)). Never unwinds.
pub type RegisterFn = unsafe extern "C" fn(out: *mut c_void);

/// A `'static` UTF-8 string in the plugin's read-only data, as pointer and length.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct RawStr {
    pub ptr: *const u8,
    pub len: usize,
}

impl RawStr {
    pub const fn new(s: &'static str) -> Self {
        RawStr {
            ptr: s.as_ptr(),
            len: s.len(),
        }
    }

    /// The string, if it is valid UTF-8 (the host does not trust the plugin's bytes).
    ///
    /// # Safety
    /// `ptr` must point to `len` readable bytes that live as long as the returned string.
    pub unsafe fn to_str<'a>(self) -> Result<&'a str, std::str::Utf8Error> {
        if self.len == 0 {
            return Ok("");
        }
        // SAFETY: the caller guarantees `ptr..ptr+len` is readable for `'a`.
        let bytes = unsafe { std::slice::from_raw_parts(self.ptr, self.len) };
        std::str::from_utf8(bytes)
    }
}

/// The part of the header that is the same in every ABI version: the host reads only this
/// until it knows the plugin speaks its version.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct HeaderPrefix {
    pub magic: [u8; 8],
    pub abi_version: u32,
    /// `size_of::<PluginHeader>()` in the plugin's build.
    pub header_size: u32,
}

/// Bits of [`PluginHeader::build_flags`].
pub mod build_flags {
    /// hoist-engine was compiled with debug assertions (a debug build).
    pub const DEBUG_ASSERTIONS: u32 = 1 << 0;
    /// Panics unwind (`panic = "unwind"`): a panicking skill can be turned into a FAILURE.
    pub const PANIC_UNWIND: u32 = 1 << 1;
}

/// What `hoist_plugin_entry` returns. The host checks, in this order, the magic, the ABI
/// version and header size, then every build fact; only if all agree does it call
/// `register`.
#[repr(C)]
#[derive(Clone, Copy, Debug)]
pub struct PluginHeader {
    pub prefix: HeaderPrefix,
    /// hoist-engine's crate version (the workspace version of hoist).
    pub hoist_version: RawStr,
    /// `rustc -vV` of the compiler that built the plugin's hoist-engine: release, commit, LLVM.
    pub rustc_version: RawStr,
    /// Target triple.
    pub target: RawStr,
    /// [`build_flags`] bits.
    pub build_flags: u32,
    /// Digest of hoist-engine's sources (`Cargo.toml`, `build.rs`, `src/**`).
    pub source_digest: u64,
    /// [`fingerprint::layout_fingerprint`]: names, sizes and alignments of the boundary types.
    pub layout_fingerprint: u64,
    /// [`fingerprint::type_identity`]: the `TypeId`s of hoist-engine's types. Informational:
    /// equal only when plugin and host come out of the same cargo build.
    pub type_identity: u64,
    /// Called once per registry the host fills, after every check passed.
    pub register: RegisterFn,
}

// SAFETY: the header is immutable after construction and its pointers point to `'static`
// read-only strings.
unsafe impl Sync for PluginHeader {}
// SAFETY: as above; nothing in it is tied to a thread.
unsafe impl Send for PluginHeader {}

impl PluginHeader {
    /// The header of this build of hoist-engine, with the plugin's registration function.
    /// [`export_plugin!`](crate::export_plugin) calls this; hand-written entry points (test
    /// plugins) may too.
    pub fn current(register: RegisterFn) -> Self {
        PluginHeader {
            prefix: HeaderPrefix {
                magic: MAGIC,
                abi_version: PLUGIN_ABI_VERSION,
                header_size: std::mem::size_of::<PluginHeader>() as u32,
            },
            hoist_version: RawStr::new(HOIST_VERSION),
            rustc_version: RawStr::new(RUSTC_VERSION),
            target: RawStr::new(TARGET),
            build_flags: current_build_flags(),
            source_digest: SOURCE_DIGEST,
            layout_fingerprint: fingerprint::layout_fingerprint(),
            type_identity: fingerprint::type_identity(),
            register,
        }
    }
}

/// hoist-engine's version.
pub const HOIST_VERSION: &str = env!("CARGO_PKG_VERSION");
/// The compiler, as recorded by the build script.
pub const RUSTC_VERSION: &str = env!("HOIST_RUSTC_VERSION");
/// The target triple, as recorded by the build script.
pub const TARGET: &str = env!("HOIST_TARGET");

/// This build's [`build_flags`].
pub fn current_build_flags() -> u32 {
    let mut f = 0;
    if cfg!(debug_assertions) {
        f |= build_flags::DEBUG_ASSERTIONS;
    }
    if cfg!(panic = "unwind") {
        f |= build_flags::PANIC_UNWIND;
    }
    f
}

/// The digest of hoist-engine's sources, as recorded by the build script (checked at compile
/// time, so the entry point cannot fail on it).
pub const SOURCE_DIGEST: u64 = match u64::from_str_radix(env!("HOIST_ENGINE_SOURCE_DIGEST"), 16) {
    Ok(d) => d,
    Err(_) => panic!("the build script writes 16 hex digits"),
};
