//! Graphviz DOT: one cluster per tree, top to bottom, a shape per kind; a SubTree not expanded
//! points (dashed) to the tree it opens.

use std::fmt::Write;

use super::Drawing;
use crate::node_kind::NodeKind;

fn quote(s: &str) -> String {
    format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""))
}

fn shape(k: NodeKind) -> &'static str {
    match k {
        NodeKind::Control => "shape=box, style=\"rounded,filled\", fillcolor=\"#dbe8fb\"",
        NodeKind::Decorator => "shape=hexagon, style=filled, fillcolor=\"#efe3fa\"",
        NodeKind::Action => "shape=box, style=filled, fillcolor=\"#ffffff\"",
        NodeKind::Condition => "shape=ellipse, style=filled, fillcolor=\"#fff4d6\"",
        NodeKind::SubTree => "shape=component, style=filled, fillcolor=\"#e1f3e4\"",
    }
}

/// The drawing as a DOT `digraph`.
pub fn to_dot(d: &Drawing) -> String {
    let mut out = String::from(
        "digraph behavior_tree {\n  rankdir=TB;\n  node [fontname=\"Helvetica\", fontsize=11];\n  edge [arrowsize=0.6];\n",
    );
    let mut seen = vec![false; d.nodes.len()];
    for (t, (tree_id, root)) in d.trees.iter().enumerate() {
        let _ = writeln!(
            out,
            "  subgraph cluster_{t} {{\n    label={};",
            quote(tree_id)
        );
        let mut stack = vec![*root];
        while let Some(i) = stack.pop() {
            if std::mem::replace(&mut seen[i], true) {
                continue;
            }
            let n = &d.nodes[i];
            let _ = writeln!(
                out,
                "    n{i} [label={}, {}];",
                quote(&n.label_lines().join("\n")),
                shape(n.kind)
            );
            for &c in &n.children {
                let _ = writeln!(out, "    n{i} -> n{c};");
            }
            stack.extend(n.children.iter().rev());
        }
        out.push_str("  }\n");
    }
    for (from, to) in &d.links {
        let _ = writeln!(out, "  n{from} -> n{to} [style=dashed];");
    }
    out.push_str("}\n");
    out
}
