//! Mermaid `flowchart TD` (GitHub renders it in Markdown): one subgraph per tree, a shape per
//! kind; a SubTree not expanded points (dotted) to the tree it opens.

use std::fmt::Write;

use super::Drawing;
use crate::node_kind::NodeKind;

/// A label inside Mermaid's `["..."]`: quotes and markup characters as entities.
fn text(s: &str) -> String {
    s.replace('&', "#amp;")
        .replace('"', "#quot;")
        .replace('<', "#lt;")
        .replace('>', "#gt;")
}

/// The drawing as a Mermaid flowchart.
pub fn to_mermaid(d: &Drawing) -> String {
    let mut out = String::from("flowchart TD\n");
    let mut seen = vec![false; d.nodes.len()];
    for (t, (tree_id, root)) in d.trees.iter().enumerate() {
        let _ = writeln!(out, "  subgraph t{t}[\"{}\"]", text(tree_id));
        let mut stack = vec![*root];
        let mut edges = String::new();
        while let Some(i) = stack.pop() {
            if std::mem::replace(&mut seen[i], true) {
                continue;
            }
            let n = &d.nodes[i];
            let label = n
                .label_lines()
                .iter()
                .map(|l| text(l))
                .collect::<Vec<_>>()
                .join("<br/>");
            let (open, close) = match n.kind {
                NodeKind::Control => ("(", ")"),
                NodeKind::Decorator => ("{{", "}}"),
                NodeKind::Action => ("[", "]"),
                NodeKind::Condition => ("([", "])"),
                NodeKind::SubTree => ("[[", "]]"),
            };
            let _ = writeln!(out, "    n{i}{open}\"{label}\"{close}");
            for &c in &n.children {
                let _ = writeln!(edges, "    n{i} --> n{c}");
            }
            stack.extend(n.children.iter().rev());
        }
        out.push_str(&edges);
        out.push_str("  end\n");
    }
    for (from, to) in &d.links {
        let _ = writeln!(out, "  n{from} -.-> n{to}");
    }
    out
}
