//! [`Build`]: the state of one build — the files' index, the tree being built, the problems
//! found so far — which each pass (`documents.rs`, `element.rs`, `ports.rs`, `subtree.rs`)
//! extends with its own methods.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use crate::blackboard::{EntryId, ScopeId};
use crate::clock::Clock;
use crate::document::{Document, ModelDef, TreeDef};
use crate::error::{Diagnostic, Diagnostics, Location, Pos, Problem};
use crate::files::TreeFiles;
use crate::node::Node;
use crate::node_id::NodeId;
use crate::registry::{Registry, suggest};
use crate::resources::Resources;
use crate::state::{SubtreeInstance, TreeState};
use crate::substitution::SubstitutionRules;
use crate::value::PortType;

/// What the host gave the builder.
pub(super) struct Options<'a> {
    pub registry: &'a Registry,
    pub resources: &'a Resources,
    pub clock: &'a Arc<dyn Clock>,
    pub rules: Option<&'a SubstitutionRules>,
}

/// Where an element sits: its scope, its path prefix, its subtree instance, its parent.
#[derive(Clone, Copy)]
pub(super) struct Place<'p> {
    pub scope: ScopeId,
    pub prefix: &'p str,
    pub subtree_name: &'p str,
    pub parent: Option<NodeId>,
    pub depth: usize,
}

/// One build: the files' index, the tree being built, and the problems found so far.
pub(super) struct Build<'a> {
    pub reg: &'a Registry,
    pub opts: Options<'a>,
    pub files: &'a TreeFiles,
    pub trees: HashMap<&'a str, (&'a Document, &'a TreeDef)>,
    pub models: HashMap<&'a str, &'a ModelDef>,
    pub diags: Diagnostics,
    pub state: TreeState,
    /// One per node of `state`; `None` where the node could not be built (a problem says why).
    pub behaviors: Vec<Option<Box<dyn Node>>>,
    pub uid: u32,
    pub typed: HashMap<EntryId, (PortType, String, Location)>,
    pub stack: Vec<String>,
    pub instantiated: HashSet<String>,
}

impl<'a> Build<'a> {
    pub fn new(opts: Options<'a>, files: &'a TreeFiles) -> Self {
        let mut trees = HashMap::new();
        let mut models = HashMap::new();
        for d in &files.docs {
            for t in &d.trees {
                trees.entry(t.id.as_str()).or_insert((d, t));
            }
            for m in &d.models {
                if m.kind == "SubTree" {
                    models.entry(m.id.as_str()).or_insert(m);
                }
            }
        }
        Build {
            reg: opts.registry,
            files,
            trees,
            models,
            diags: Diagnostics::default(),
            state: TreeState::new(opts.clock.clone(), opts.resources.clone()),
            opts,
            behaviors: Vec::new(),
            uid: 0,
            typed: HashMap::new(),
            stack: Vec::new(),
            instantiated: HashSet::new(),
        }
    }

    /// The tree built so far; a fresh one takes its place.
    pub fn take_tree(&mut self) -> (TreeState, Vec<Option<Box<dyn Node>>>) {
        let fresh = TreeState::new(self.opts.clock.clone(), self.opts.resources.clone());
        (
            std::mem::replace(&mut self.state, fresh),
            std::mem::take(&mut self.behaviors),
        )
    }

    pub fn tree_ids(&self) -> impl Iterator<Item = &str> {
        self.trees.keys().copied()
    }

    pub fn push(&mut self, doc: &Document, pos: Pos, path: Option<&str>, problem: Problem) {
        self.diags.push(Diagnostic {
            location: Location {
                file: doc.file.clone(),
                pos,
            },
            node_path: path.map(str::to_string),
            problem,
        });
    }

    pub fn build_root(&mut self, tree_id: &str, prefix: &str) {
        let Some(&(doc, t)) = self.trees.get(tree_id) else {
            return;
        };
        self.instantiated.insert(tree_id.to_string());
        self.stack.push(tree_id.to_string());
        self.state.subtrees.push(SubtreeInstance {
            tree_id: Arc::from(tree_id),
            name: Arc::from(""),
            root: NodeId(self.state.nodes.len() as u32),
            subtree_node: None,
            scope: ScopeId::ROOT,
            attrs: Box::new([]),
        });
        let at = Place {
            scope: ScopeId::ROOT,
            prefix,
            subtree_name: "",
            parent: None,
            depth: 0,
        };
        self.element(doc, &t.root, at);
        self.stack.pop();
    }

    pub fn next_uid(&mut self) -> u32 {
        self.uid += 1;
        self.uid
    }

    /// The tree `id` asked for by name, or a problem saying it does not exist.
    pub fn named_tree_id(&mut self, id: &str) -> Option<String> {
        if self.trees.contains_key(id) {
            return Some(id.to_string());
        }
        let top = self.files.top();
        self.diags.push(Diagnostic::at(
            &top.file,
            Pos::new(1, 1),
            Problem::UnknownSubtree {
                id: id.to_string(),
                suggestion: suggest(id, self.tree_ids()),
            },
        ));
        None
    }
}
