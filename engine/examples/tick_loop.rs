//! Build a tree and tick it N times, for profilers (docs/engine.md, "Profiling"):
//!
//! ```text
//! cargo build --release -p hoist-engine --example tick_loop
//! valgrind --tool=callgrind --toggle-collect='*tick_once*' \
//!     target/release/examples/tick_loop engine/benches/trees/big_nested.xml 200
//! ```
//!
//! With `--load` it loads, validates and builds the tree N times instead. With `--groot` a
//! Groot2 server (no client) watches the ticks, and with `--trace` a trace writer into a sink:
//! what an idle debugger and an observer cost.

use std::sync::Arc;

use hoist_engine::{Format, ManualClock, Registry, TreeBuilder, TreeFiles};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let flag = |f: &str| args.iter().any(|a| a == f);
    let (load, groot, trace) = (flag("--load"), flag("--groot"), flag("--trace"));
    let rest: Vec<&String> = args.iter().filter(|a| !a.starts_with("--")).collect();
    let (Some(path), Some(n)) = (
        rest.first(),
        rest.get(1).and_then(|n| n.parse::<u64>().ok()),
    ) else {
        eprintln!("usage: tick_loop [--load] [--groot] [--trace] TREE.xml N");
        std::process::exit(2);
    };
    let xml = std::fs::read_to_string(path).unwrap_or_else(|e| {
        eprintln!("{path}: {e}");
        std::process::exit(2);
    });
    let registry = Registry::new();
    let build = || {
        let files = TreeFiles::from_text(&xml, path.as_ref(), Format::Xml).expect("parses");
        TreeBuilder::new(&registry)
            .clock(Arc::new(ManualClock::new()))
            .build(&files)
            .expect("builds")
    };
    let mut tree = build();
    if trace {
        tree.add_observer(Box::new(hoist_engine::TraceWriter::new(std::io::sink())));
    }
    if groot {
        attach_groot(&mut tree, &registry);
    }
    let start = std::time::Instant::now();
    if load {
        for _ in 0..n {
            std::hint::black_box(build());
        }
    } else {
        for _ in 0..n {
            std::hint::black_box(tree.tick_once());
        }
    }
    let each = start.elapsed().as_secs_f64() / n.max(1) as f64;
    println!("{} nodes: {:.3} µs each", tree.node_count(), each * 1e6);
}

#[cfg(feature = "groot2")]
fn attach_groot(tree: &mut hoist_engine::Tree, registry: &Registry) {
    use hoist_engine::loggers::groot2::{Groot2Options, Groot2Publisher};
    let opts = Groot2Options {
        port: 0,
        ..Groot2Options::default()
    };
    let groot = Groot2Publisher::start(tree, registry, opts).expect("binds a free port");
    tree.set_inspector(Box::new(groot));
}

#[cfg(not(feature = "groot2"))]
fn attach_groot(_: &mut hoist_engine::Tree, _: &Registry) {
    eprintln!("--groot needs the groot2 feature");
    std::process::exit(2);
}
