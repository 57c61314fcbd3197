//! `hoist bench tick TREE [--ticks N]`: nanoseconds per `tick_once` of a tree;
//! `hoist bench load TREE [--reps N]`: milliseconds per load + validate + build.
//!
//! Both print one JSON object; `scripts/bench_btcpp.py` runs them beside BehaviorTree.CPP.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use hoist_engine::{Format, ManualClock, NodeStatus, Registry, TreeBuilder, TreeFiles};

use crate::cli::{BenchArgs, BenchCommand};
use crate::commands::{common, tick};
use crate::exit::Outcome;

pub fn run(args: &BenchArgs) -> Outcome {
    let (BenchCommand::Tick { plugins, .. } | BenchCommand::Load { plugins, .. }) = &args.what;
    let registry = match common::registry(plugins) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    match &args.what {
        BenchCommand::Tick { tree, ticks, .. } => bench_tick(&registry, tree, *ticks),
        BenchCommand::Load { tree, reps, .. } => bench_load(&registry, tree, *reps),
    }
}

fn bench_tick(registry: &Registry, tree: &Path, ticks: u64) -> Outcome {
    let mut t = match tick::build(registry, tree, None) {
        Ok(t) => t,
        Err(d) => {
            common::print_diagnostics(&d);
            return Outcome::BadInput;
        }
    };
    let n = ticks.max(1);
    // Warm up, then measure; a finished tree simply starts over on the next tick.
    for _ in 0..n.min(1000) {
        t.tick_once();
    }
    let start = Instant::now();
    let mut last = NodeStatus::Idle;
    for _ in 0..n {
        last = std::hint::black_box(t.tick_once());
    }
    let ns = start.elapsed().as_nanos() as f64 / n as f64;
    let _ = last;
    println!(
        "{{\"ns_per_tick\": {ns:.1}, \"nodes\": {}}}",
        t.node_count()
    );
    Outcome::Success
}

fn bench_load(registry: &Registry, tree: &Path, reps: u64) -> Outcome {
    let text = match hoist_engine::document::read_text(tree) {
        Ok(t) => t,
        Err(d) => {
            common::print_diagnostics(&hoist_engine::Diagnostics(vec![d]));
            return Outcome::BadInput;
        }
    };
    let format = if tree.extension().is_some_and(|e| e == "yaml" || e == "yml") {
        Format::Yaml
    } else {
        Format::Xml
    };
    let build = || -> Result<hoist_engine::Tree, hoist_engine::Diagnostics> {
        let files = TreeFiles::from_text(&text, tree, format)?;
        TreeBuilder::new(registry)
            .clock(Arc::new(ManualClock::new()))
            .build(&files)
    };
    let nodes = match build() {
        Ok(t) => t.node_count(),
        Err(d) => {
            common::print_diagnostics(&d);
            return Outcome::BadInput;
        }
    };
    let n = reps.max(1);
    let start = Instant::now();
    for _ in 0..n {
        let _ = std::hint::black_box(build());
    }
    let ms = start.elapsed().as_secs_f64() * 1e3 / n as f64;
    println!("{{\"ms_per_load\": {ms:.3}, \"nodes\": {nodes}}}");
    Outcome::Success
}
