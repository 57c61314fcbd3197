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
            if done.contains(id) {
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
}
