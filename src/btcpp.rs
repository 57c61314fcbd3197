//! `hoist validate --btcpp`: what hoist accepts but BehaviorTree.CPP 4 does not run the same,
//! as warnings with FILE:LINE:COL. hoist's own validation still decides whether a tree loads;
//! these say where the same file would behave differently in BT.CPP 4.x (checked against
//! BT.CPP 4.8: `xml_parsing.cpp`, `blackboard.cpp`).
//!
//! - `{@key}` as a SubTree remapping (an attribute of `<SubTree>`, or a port default of the
//!   SubTree's model): BT.CPP remaps the subtree's port to a key literally named `@key` of
//!   the calling tree's blackboard when it creates the entry (`createEntryImpl` does not
//!   resolve `@`), so values written inside never reach the root key, and a read finds an
//!   entry that was never set. hoist resolves it to the root blackboard.
//!   (`{@key}` on a node's own port resolves to the root in both engines.)
//! - a file without `BTCPP_format="4"` (BT.CPP prints a warning and reads it as version 4).
//! - BehaviorTree.CPP 3 names, with their version 4 replacement (`SequenceStar` →
//!   `SequenceWithMemory`; `__shared_blackboard` → `_autoremap`; Parallel's thresholds).

use hoist_engine::document::{Element, Format};
use hoist_engine::registry::BTCPP3_NAMES;
use hoist_engine::{Document, Pos, TreeFiles};
use serde::Serialize;

/// One portability warning.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Warning {
    pub file: String,
    pub line: u32,
    pub col: u32,
    /// The tree (`BehaviorTree ID`) it is in, if any.
    pub tree: Option<String>,
    pub message: String,
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}:{}:{}: warning (BT.CPP 4): {}",
            self.file, self.line, self.col, self.message
        )?;
        if let Some(t) = &self.tree {
            write!(f, " [in tree {t}]")?;
        }
        Ok(())
    }
}

/// BT.CPP 3 port names of nodes whose BT.CPP 4 ports have other names.
const BTCPP3_PORTS: &[(&str, &str, &str)] = &[
    ("Parallel", "success_threshold", "success_count"),
    ("Parallel", "failure_threshold", "failure_count"),
];

fn root_pointer(value: &str) -> Option<&str> {
    let v = value.trim();
    v.strip_prefix("{@").and_then(|r| r.strip_suffix('}'))
}

struct Check<'a> {
    doc: &'a Document,
    main_tree: Option<&'a str>,
    out: Vec<Warning>,
}

impl Check<'_> {
    fn warn(&mut self, pos: Pos, tree: Option<&str>, message: String) {
        self.out.push(Warning {
            file: self.doc.file.display().to_string(),
            line: pos.line,
            col: pos.col,
            tree: tree.map(str::to_owned),
            message,
        });
    }

    fn element(&mut self, tree: &str, el: &Element) {
        let id = el.node_id();
        if let Some((_, v4)) = BTCPP3_NAMES.iter().find(|(v3, _)| *v3 == id) {
            self.warn(
                el.pos,
                Some(tree),
                format!("\"{id}\" is BehaviorTree.CPP 3's name: BT.CPP 4 has \"{v4}\""),
            );
        }
        for (node, v3, v4) in BTCPP3_PORTS {
            if *node == id
                && let Some(a) = el.attr(v3)
            {
                self.warn(
                    a.name_pos,
                    Some(tree),
                    format!("{id}'s \"{v3}\" is BehaviorTree.CPP 3's: BT.CPP 4 calls it \"{v4}\""),
                );
            }
        }
        let in_root = self.main_tree == Some(tree);
        if el.is_subtree() {
            for a in &el.attrs {
                if a.name == "__shared_blackboard" {
                    self.warn(
                        a.name_pos,
                        Some(tree),
                        "\"__shared_blackboard\" is BehaviorTree.CPP 3's: BT.CPP 4 ignores it; write _autoremap=\"true\"".into(),
                    );
                }
                if a.name.starts_with('_') || a.name == "ID" || a.name == "name" {
                    continue;
                }
                if let Some(key) = root_pointer(&a.value) {
                    let fix = if in_root {
                        format!(
                            "write {}=\"{{{key}}}\" (this is the root tree: its keys are the root's)",
                            a.name
                        )
                    } else {
                        format!(
                            "remap \"{key}\" from the root tree down with {{{key}}}, or read {{@{key}}} inside the subtree"
                        )
                    };
                    self.warn(
                        a.value_pos,
                        Some(tree),
                        format!(
                            "SubTree remapping {}=\"{}\": BT.CPP 4 remaps the port to a key literally named \"@{key}\" of this tree's blackboard, not to the root's \"{key}\"; {fix}",
                            a.name, a.value
                        ),
                    );
                }
            }
        }
        for c in &el.children {
            self.element(tree, c);
        }
    }
}

/// The portability warnings of every file of `files`, in file order.
pub fn check(files: &TreeFiles) -> Vec<Warning> {
    let main_tree = files
        .top()
        .main_tree
        .as_ref()
        .map(|(m, _)| m.as_str())
        .or_else(|| {
            // One tree and no main_tree_to_execute: BT.CPP executes that one.
            match files.top().trees.as_slice() {
                [only] => Some(only.id.as_str()),
                _ => None,
            }
        });
    let mut out = Vec::new();
    for doc in &files.docs {
        let mut c = Check {
            doc,
            main_tree,
            out: Vec::new(),
        };
        match doc.btcpp_format.as_deref() {
            None => {
                let how = match doc.format {
                    Format::Xml => "<root BTCPP_format=\"4\">",
                    Format::Yaml => "BTCPP_format: 4",
                };
                c.warn(
                    Pos::new(1, 1),
                    None,
                    format!("no BTCPP_format: BT.CPP 4 prints a warning and reads the file as version 4; write {how}"),
                );
            }
            Some(v) if v.trim() != "4" => c.warn(
                Pos::new(1, 1),
                None,
                format!("BTCPP_format is \"{v}\": BT.CPP 4 reads version 4 files"),
            ),
            Some(_) => {}
        }
        for m in &doc.models {
            if m.kind != "SubTree" {
                continue;
            }
            for p in &m.ports {
                if let Some(key) = p.default.as_deref().and_then(root_pointer) {
                    c.warn(
                        m.pos,
                        None,
                        format!(
                            "SubTree {}'s model: port \"{}\" defaults to \"{{@{key}}}\", which BT.CPP 4 remaps to a key literally named \"@{key}\" of the calling tree, not to the root's \"{key}\"; remap it where the SubTree is used (from the root tree: {}=\"{{{key}}}\") and leave the model without that default",
                            m.id, p.name, p.name
                        ),
                    );
                }
            }
        }
        for t in &doc.trees {
            c.element(&t.id, &t.root);
        }
        out.extend(c.out);
    }
    out
}
