//! Engine benchmarks: ticking ≥1000-node trees of built-ins, and loading + validating +
//! building them. The same XML files are measured side by side with BehaviorTree.CPP by
//! `scripts/bench_btcpp.py` (docs/results/engine.md has the numbers).

use std::path::Path;
use std::sync::Arc;

use criterion::{Criterion, criterion_group, criterion_main};
use hoist_engine::{Format, ManualClock, Registry, TreeBuilder, TreeFiles};

fn tree_xml(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("benches/trees")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn benches(c: &mut Criterion) {
    let registry = Registry::new();
    for name in ["big_nested.xml", "big_static.xml", "big_scripts.xml"] {
        let xml = tree_xml(name);
        let build = || {
            let files = TreeFiles::from_text(&xml, name.as_ref(), Format::Xml).expect("parses");
            TreeBuilder::new(&registry)
                .clock(Arc::new(ManualClock::new()))
                .build(&files)
                .expect("builds")
        };
        let mut tree = build();
        let nodes = tree.node_count();
        assert!(nodes >= 1000, "{name}: {nodes} nodes");
        c.bench_function(&format!("tick_once/{name} ({nodes} nodes)"), |b| {
            b.iter(|| tree.tick_once())
        });
        c.bench_function(&format!("load_validate_build/{name}"), |b| b.iter(build));
    }
}

criterion_group!(engine, benches);
criterion_main!(engine);
