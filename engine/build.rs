//! Records what the plugin handshake compares (see `src/plugin/header.rs`): the compiler that
//! builds this crate, the target, and a digest of this crate's own sources. A plugin carries
//! its copy of these values; the host refuses it unless they equal its own.

use std::hash::{DefaultHasher, Hash, Hasher};
use std::path::{Path, PathBuf};

fn main() {
    let meta = rustc_version::version_meta()
        .unwrap_or_else(|e| panic!("cannot run `rustc -vV` to record the compiler version: {e}"));
    // The short version names the release; the commit hash and LLVM version pin the exact
    // build of the compiler (a distribution's patched rustc has the same short version).
    let rustc = format!(
        "{} (commit {}, LLVM {})",
        meta.short_version_string,
        meta.commit_hash.as_deref().unwrap_or("unknown"),
        meta.llvm_version
            .map(|v| v.to_string())
            .unwrap_or_else(|| "unknown".into()),
    );
    println!("cargo:rustc-env=HOIST_RUSTC_VERSION={rustc}");
    let target = std::env::var("TARGET").unwrap_or_else(|_| "unknown".into());
    println!("cargo:rustc-env=HOIST_TARGET={target}");

    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let mut files = vec![root.join("Cargo.toml"), root.join("build.rs")];
    collect_files(&root.join("src"), &mut files);
    files.sort();
    let mut h = DefaultHasher::new();
    for f in &files {
        let rel = f.strip_prefix(&root).unwrap_or(f);
        // Path separators differ between platforms; the digest must not.
        rel.to_string_lossy().replace('\\', "/").hash(&mut h);
        std::fs::read(f)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", f.display()))
            .hash(&mut h);
    }
    println!(
        "cargo:rustc-env=HOIST_ENGINE_SOURCE_DIGEST={:016x}",
        h.finish()
    );
    println!("cargo:rerun-if-changed=src");
    println!("cargo:rerun-if-changed=Cargo.toml");
    println!("cargo:rerun-if-changed=build.rs");
}

fn collect_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let entries =
        std::fs::read_dir(dir).unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()));
    for entry in entries {
        let path = entry
            .unwrap_or_else(|e| panic!("cannot list {}: {e}", dir.display()))
            .path();
        if path.is_dir() {
            collect_files(&path, out);
        } else {
            out.push(path);
        }
    }
}
