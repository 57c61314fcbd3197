//! The first pass: the files as a whole — duplicate tree IDs, subtree cycles, and which
//! tree is the main one.

use std::collections::{HashMap, HashSet};

use super::build::Build;
use crate::document::{Document, Element};
use crate::error::{Diagnostic, Location, Pos, Problem};
use crate::registry::suggest;

impl Build<'_> {
    pub(super) fn check_duplicates(&mut self) {
        let mut first: HashMap<&str, Location> = HashMap::new();
        let files = self.files;
        for d in &files.docs {
            for t in &d.trees {
                let here = Location {
                    file: d.file.clone(),
                    pos: t.pos,
                };
                match first.get(t.id.as_str()) {
                    Some(loc) => {
                        let problem = Problem::DuplicateTree {
                            id: t.id.clone(),
                            first_at: loc.to_string(),
                        };
                        self.push(d, t.pos, None, problem);
                    }
                    None => {
                        first.insert(&t.id, here);
                    }
                }
            }
        }
    }

    pub(super) fn main_tree_id(&mut self) -> Option<String> {
        let top = self.files.top();
        if let Some((id, pos)) = &top.main_tree {
            if self.trees.contains_key(id.as_str()) {
                return Some(id.clone());
            }
            let problem = Problem::UnknownSubtree {
                id: id.clone(),
                suggestion: suggest(id, self.tree_ids()),
            };
            self.push(top, *pos, None, problem);
            return None;
        }
        if top.trees.len() == 1 {
            return Some(top.trees[0].id.clone());
        }
        let all: Vec<&str> = self
            .files
            .docs
            .iter()
            .flat_map(|d| d.trees.iter().map(|t| t.id.as_str()))
            .collect();
        match all.as_slice() {
            [one] => Some(one.to_string()),
            [] => {
                let problem = Problem::BadStructure {
                    reason: "the file defines no <BehaviorTree>".into(),
                };
                self.push(top, Pos::new(1, 1), None, problem);
                None
            }
            many => {
                let problem = Problem::NoMainTree {
                    ids: many.iter().map(|s| s.to_string()).collect(),
                };
                self.push(top, Pos::new(1, 1), None, problem);
                None
            }
        }
    }

    /// Report every subtree cycle once, at the SubTree element that closes it.
    pub(super) fn check_cycles(&mut self) {
        fn refs<'e>(e: &'e Element, out: &mut Vec<(&'e str, Pos)>) {
            if let Some(id) = e.attr("ID").filter(|_| e.is_subtree()) {
                out.push((&id.value, e.pos));
            }
            e.children.iter().for_each(|c| refs(c, out));
        }
        let mut graph: Graph = HashMap::new();
        for (id, (doc, t)) in &self.trees {
            let mut out = Vec::new();
            refs(&t.root, &mut out);
            graph.insert(id, (doc, out));
        }
        let mut done: HashSet<&str> = HashSet::new();
        let mut reported: HashSet<Vec<String>> = HashSet::new();
        let mut ids: Vec<&str> = graph.keys().copied().collect();
        ids.sort();
        let mut found = Vec::new();
        for start in ids {
            let mut stack: Vec<&str> = Vec::new();
            dfs(
                start,
                &graph,
                &mut stack,
                &mut done,
                &mut |cycle, doc, pos| {
                    let mut key: Vec<String> = cycle.iter().map(|s| s.to_string()).collect();
                    key.sort();
                    if reported.insert(key) {
                        found.push((doc.file.clone(), pos, cycle));
                    }
                },
            );
        }
        for (file, pos, cycle) in found {
            self.diags.push(Diagnostic {
                location: Location { file, pos },
                node_path: None,
                problem: Problem::SubtreeCycle { cycle },
            });
        }

        type Graph<'g> = HashMap<&'g str, (&'g Document, Vec<(&'g str, Pos)>)>;
        fn dfs<'g>(
            id: &'g str,
            graph: &Graph<'g>,
            stack: &mut Vec<&'g str>,
            done: &mut HashSet<&'g str>,
            report: &mut dyn FnMut(Vec<String>, &'g Document, Pos),
        ) {
            // Deeper chains are reported by `check_expansion`; do not recurse past them.
            if done.contains(id) || stack.len() > super::MAX_TREE_DEPTH {
                return;
            }
            let Some((doc, edges)) = graph.get(id) else {
                return;
            };
            stack.push(id);
            for (to, pos) in edges {
                if let Some(i) = stack.iter().position(|s| s == to) {
                    let mut cycle: Vec<String> = stack[i..].iter().map(|s| s.to_string()).collect();
                    cycle.push(to.to_string());
                    report(cycle, doc, *pos);
                } else {
                    dfs(to, graph, stack, done, report);
                }
            }
            stack.pop();
            done.insert(id);
        }
    }

    /// Every tree's size and depth with its subtrees expanded, checked before anything is
    /// built (so a small file of nested subtrees cannot make the build take gigabytes, and a
    /// long chain of subtrees cannot overflow the builder's stack). Iterative over the subtree
    /// graph; run only when it has no cycle. A tree past a limit is reported at the innermost
    /// SubTree element where it crosses the limit.
    pub(super) fn check_expansion(&mut self) {
        use super::{MAX_TREE_DEPTH, MAX_TREE_NODES};
        /// A tree's own elements and its SubTree references (target, element depth, position).
        struct Shape<'g> {
            doc: &'g Document,
            root: Pos,
            nodes: u64,
            depth: u64,
            refs: Vec<(&'g str, u64, Pos)>,
        }
        let mut shapes: HashMap<&str, Shape> = HashMap::new();
        for (id, (doc, t)) in &self.trees {
            let mut shape = Shape {
                doc,
                root: t.root.pos,
                nodes: 0,
                depth: 0,
                refs: Vec::new(),
            };
            let mut stack = vec![(&t.root, 1u64)];
            while let Some((e, d)) = stack.pop() {
                shape.nodes += 1;
                shape.depth = shape.depth.max(d);
                if let Some(target) = e.attr("ID").filter(|_| e.is_subtree()) {
                    shape.refs.push((&target.value, d, e.pos));
                }
                stack.extend(e.children.iter().map(|c| (c, d + 1)));
            }
            shapes.insert(id, shape);
        }
        // (nodes, depth) of each tree expanded, children first.
        let mut done: HashMap<&str, (u64, u64)> = HashMap::new();
        let mut ids: Vec<&str> = shapes.keys().copied().collect();
        ids.sort();
        for start in &ids {
            let mut stack = vec![(*start, false)];
            while let Some((id, expanded)) = stack.pop() {
                if done.contains_key(id) {
                    continue;
                }
                let Some(shape) = shapes.get(id) else {
                    continue;
                };
                if !expanded {
                    stack.push((id, true));
                    for (to, _, _) in &shape.refs {
                        if !done.contains_key(to) && shapes.contains_key(to) {
                            stack.push((to, false));
                        }
                    }
                    continue;
                }
                let (mut nodes, mut depth) = (shape.nodes, shape.depth);
                for (to, d, _) in &shape.refs {
                    let (n, dd) = done.get(to).copied().unwrap_or((0, 0));
                    nodes = nodes.saturating_add(n);
                    depth = depth.max(d.saturating_add(dd));
                }
                done.insert(id, (nodes, depth));
            }
        }
        // Only the trees nothing includes (the main tree among them): the others are part of
        // their expansion, and are reported there.
        let referenced: HashSet<&str> = shapes
            .values()
            .flat_map(|s| s.refs.iter().map(|(to, _, _)| *to))
            .collect();
        let mut found = Vec::new();
        for id in ids.iter().filter(|id| !referenced.contains(**id)) {
            let (nodes, depth) = done.get(id).copied().unwrap_or((0, 0));
            if depth > MAX_TREE_DEPTH as u64 {
                // Follow the deepest path to where it crosses the limit.
                let (mut here, mut budget) = (*id, MAX_TREE_DEPTH as u64);
                let at = loop {
                    let shape = &shapes[here];
                    let next = shape
                        .refs
                        .iter()
                        .find(|(to, d, _)| d + done.get(to).map_or(0, |x| x.1) > budget);
                    match next {
                        Some((to, d, _)) if *d < budget && shapes.contains_key(to) => {
                            budget -= d;
                            here = to;
                        }
                        Some((_, _, pos)) => break (shape.doc, *pos),
                        None => break (shape.doc, shape.root),
                    }
                };
                found.push((at, format!(
                    "tree {id} with its subtrees expanded is {depth} levels deep, more than the {MAX_TREE_DEPTH} a tree may have; the limit is crossed here"
                )));
            } else if nodes > MAX_TREE_NODES as u64 {
                // Follow the largest subtree while it alone is past the limit.
                let mut here = *id;
                let mut at = (shapes[here].doc, shapes[here].root);
                while let Some((to, _, pos)) = shapes[here]
                    .refs
                    .iter()
                    .max_by_key(|(to, _, _)| done.get(to).map_or(0, |x| x.0))
                {
                    at = (shapes[here].doc, *pos);
                    if done.get(to).map_or(0, |x| x.0) <= MAX_TREE_NODES as u64 {
                        break;
                    }
                    here = to;
                }
                found.push((at, format!(
                    "tree {id} with its subtrees expanded has {nodes} nodes, more than the {MAX_TREE_NODES} a tree may have; the largest expansion is here"
                )));
            }
        }
        for ((doc, pos), what) in found {
            self.diags.push(Diagnostic {
                location: Location {
                    file: doc.file.clone(),
                    pos,
                },
                node_path: None,
                problem: Problem::TooLarge { what },
            });
        }
    }
}
