//! The crate's folders depend on each other in one direction only: `nodes` on everything,
//! `lifting` and `tumbling` on `support`, `support` on `records`, and so on down — no cycle
//! between the top-level modules of `src/`. Read from the source: every `crate::X` path in a file
//! under `src/X'/` is an edge X' → X. (The same graph `cargo modules dependencies` draws,
//! collapsed to the top-level modules; this test keeps it so in CI without the tool.)

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).expect("src/").flatten() {
        let p = e.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// Top-level module → the top-level modules its files name through `crate::`.
fn folder_graph() -> BTreeMap<String, BTreeSet<String>> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut graph: BTreeMap<String, BTreeSet<String>> = BTreeMap::new();
    for f in files {
        let rel = f.strip_prefix(&src).expect("under src/");
        let first = rel.components().next().expect("a path");
        let from = first
            .as_os_str()
            .to_string_lossy()
            .trim_end_matches(".rs")
            .to_string();
        if from == "lib" {
            continue;
        }
        let text = std::fs::read_to_string(&f).expect("read");
        let edges = graph.entry(from.clone()).or_default();
        for (i, _) in text.match_indices("crate::") {
            let rest = &text[i + "crate::".len()..];
            let to: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if !to.is_empty() && to != from {
                edges.insert(to);
            }
        }
    }
    graph
}

/// A cycle through `start`, if there is one.
fn cycle_from(
    graph: &BTreeMap<String, BTreeSet<String>>,
    start: &str,
    at: &str,
    path: &mut Vec<String>,
) -> Option<Vec<String>> {
    for next in graph.get(at).into_iter().flatten() {
        if next == start {
            let mut c = path.clone();
            c.push(start.to_string());
            return Some(c);
        }
        if !path.contains(next) {
            path.push(next.clone());
            if let Some(c) = cycle_from(graph, start, next, path) {
                return Some(c);
            }
            path.pop();
        }
    }
    None
}

#[test]
fn no_cycle_between_the_top_level_modules() {
    let graph = folder_graph();
    for (from, to) in &graph {
        println!(
            "{from} -> {}",
            to.iter().cloned().collect::<Vec<_>>().join(", ")
        );
    }
    for start in graph.keys() {
        let mut path = vec![start.clone()];
        if let Some(c) = cycle_from(&graph, start, start, &mut path) {
            panic!("module cycle: {}", c.join(" -> "));
        }
    }
    // The layout the crate documents.
    for m in [
        "nodes",
        "support",
        "lifting",
        "tumbling",
        "perception",
        "records",
    ] {
        assert!(graph.contains_key(m), "no module {m}: {graph:?}");
    }
    // What every node shares knows no phase of the task and no node.
    for low in ["support", "records", "perception"] {
        for high in ["nodes", "lifting", "tumbling"] {
            assert!(!graph[low].contains(high), "{low} depends on {high}");
        }
    }
}
