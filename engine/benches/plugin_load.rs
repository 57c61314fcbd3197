//! Plugin load time: opening the example plugin (`skills/examples/example_skills`, built here
//! in release), checking its header and registering its two skills.
//!
//! - `plugin/cold_load_and_register`: `dlopen` of a library that is not mapped yet, the
//!   handshake, registration into an empty registry (the library is closed again between
//!   iterations, outside the timing, through `load_plugin_unpinned`);
//! - `plugin/register`: registration alone, from a library already loaded (what every further
//!   registry — one per scenario — costs);
//! - `plugin/load_pinned_again`: `load_plugin` of a file already loaded (a cache hit).

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use criterion::{BatchSize, Criterion, criterion_group, criterion_main};
use hoist_engine::Registry;
use hoist_engine::plugin::{load_plugin, load_plugin_unpinned};

/// Build the example plugin with the bench's profile (release) and return its path.
fn example_plugin() -> PathBuf {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("the workspace root")
        .to_path_buf();
    let target = repo.join("target/plugin-bench");
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(&repo)
        .args([
            "build",
            "--quiet",
            "--release",
            "--manifest-path",
            "skills/examples/example_skills/Cargo.toml",
        ])
        .arg("--target-dir")
        .arg(&target)
        .status()
        .expect("run cargo");
    assert!(status.success(), "building the example plugin failed");
    target.join("release").join(format!(
        "{}hoist_example_skills{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    ))
}

/// Whether the library is mapped into this process (Linux; elsewhere: unknown, `false`).
fn is_mapped(lib: &Path) -> bool {
    let canonical = std::fs::canonicalize(lib).expect("exists");
    std::fs::read_to_string("/proc/self/maps")
        .map(|m| m.contains(canonical.to_str().expect("UTF-8")))
        .unwrap_or(false)
}

fn benches(c: &mut Criterion) {
    let lib = example_plugin();
    let mut g = c.benchmark_group("plugin");

    // SAFETY (all unpinned loads below): the registry holding the plugin's node types is
    // dropped before the plugin handle, nothing else from it is kept, and the example plugin
    // starts no threads.
    let once = unsafe { load_plugin_unpinned(&lib) }.expect("the example plugin loads");
    let mut r = Registry::empty();
    once.register(&mut r).expect("registers");
    drop(r);
    drop(once);
    assert!(
        !is_mapped(&lib) || !cfg!(target_os = "linux"),
        "the library stayed mapped after closing it: cold loads cannot be measured"
    );
    g.bench_function("cold_load_and_register", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let mut registry = Registry::empty();
                let start = Instant::now();
                let plugin = unsafe { load_plugin_unpinned(&lib) }.expect("loads");
                plugin.register(&mut registry).expect("registers");
                total += start.elapsed();
                drop(registry);
                drop(plugin);
            }
            total
        })
    });

    let pinned = load_plugin(&lib).expect("loads");
    g.bench_function("register", |b| {
        b.iter_batched(
            Registry::empty,
            |mut registry| {
                pinned.register(&mut registry).expect("registers");
                registry
            },
            BatchSize::SmallInput,
        )
    });
    g.bench_function("load_pinned_again", |b| {
        b.iter(|| load_plugin(&lib).expect("loads"))
    });
    g.finish();
}

criterion_group!(plugin, benches);
criterion_main!(plugin);
