//! Building a [`Tree`] from parsed files against a [`Registry`]: the second stage of loading.
//!
//! Every check runs here and every problem is collected (not just the first): unknown node
//! IDs and subtrees, unknown attributes, missing required ports, literals that do not convert,
//! type clashes between ports sharing an entry, wrong child counts, subtree cycles, duplicate
//! tree IDs, script syntax. Trees not reachable from the main tree are checked too.
//!
//! The passes, one file each, as methods of the build's state (`build.rs`): the files as a
//! whole (`documents.rs`: duplicate tree IDs, subtree cycles, which tree is the main one),
//! then the main tree element by element (`element.rs`), each element's ports and conditions
//! (`ports.rs`) and each SubTree's scope and remapping (`subtree.rs`).

/// The deepest a tree may be with its subtrees expanded (levels of nodes): the builder and the
/// tick recurse once per level.
pub const MAX_TREE_DEPTH: usize = 256;

/// The most nodes a tree may have with its subtrees expanded: a 2 KB file of nested subtrees
/// could otherwise ask for millions.
pub const MAX_TREE_NODES: usize = 200_000;

mod build;
mod documents;
mod element;
mod ports;
mod subtree;

use std::collections::HashSet;
use std::sync::Arc;

use crate::clock::{Clock, SystemClock};
use crate::error::Diagnostics;
use crate::files::TreeFiles;
use crate::registry::Registry;
use crate::resources::Resources;
use crate::substitution::SubstitutionRules;
use crate::tree::Tree;
use build::{Build, Options};

pub(crate) use ports::METADATA_ATTRS;

/// Builds trees: registry + host resources + clock (+ substitution rules for tests).
pub struct TreeBuilder<'r> {
    registry: &'r Registry,
    resources: Resources,
    clock: Arc<dyn Clock>,
    rules: Option<SubstitutionRules>,
}

impl<'r> TreeBuilder<'r> {
    pub fn new(registry: &'r Registry) -> Self {
        TreeBuilder {
            registry,
            resources: Resources::new(),
            clock: Arc::new(SystemClock::new()),
            rules: None,
        }
    }

    /// Resources node factories may ask for (the robot back end, settings...).
    pub fn resources(mut self, r: Resources) -> Self {
        self.resources = r;
        self
    }

    /// The tree's clock (default: the system clock).
    pub fn clock(mut self, c: Arc<dyn Clock>) -> Self {
        self.clock = c;
        self
    }

    /// Replace nodes as the rules say (BT.CPP's substitution rules).
    pub fn substitutions(mut self, rules: SubstitutionRules) -> Self {
        self.rules = Some(rules);
        self
    }

    /// Build the main tree (`main_tree_to_execute`, or the only tree). Fails with every
    /// problem found in any tree of the files.
    pub fn build(&self, files: &TreeFiles) -> Result<Tree, Diagnostics> {
        self.build_impl(files, None)
    }

    /// Build a named tree of the files.
    pub fn build_tree(&self, files: &TreeFiles, id: &str) -> Result<Tree, Diagnostics> {
        self.build_impl(files, Some(id))
    }

    /// Every problem of the files (empty when the main tree builds).
    pub fn validate(&self, files: &TreeFiles) -> Diagnostics {
        match self.build(files) {
            Ok(_) => Diagnostics::default(),
            Err(d) => d,
        }
    }

    fn build_impl(&self, files: &TreeFiles, id: Option<&str>) -> Result<Tree, Diagnostics> {
        let opts = Options {
            registry: self.registry,
            resources: &self.resources,
            clock: &self.clock,
            rules: self.rules.as_ref(),
        };
        let mut b = Build::new(opts, files);
        b.check_duplicates();
        let before = b.diags.len();
        b.check_cycles();
        // With a cycle the expansion has no size (the build stops at the cycle); without one a
        // tree past a limit is not built at all: that is what the limit is for.
        if b.diags.len() == before {
            b.check_expansion();
            if b.diags.len() > before {
                return Err(std::mem::take(&mut b.diags));
            }
        }
        let main = match id {
            Some(id) => b.named_tree_id(id),
            None => b.main_tree_id(),
        };
        let mut used = HashSet::new();
        if let Some(main) = &main {
            b.build_root(main, "");
            used.extend(b.instantiated.drain());
        }
        let (state, behaviors) = b.take_tree();
        // Trees nothing instantiates are still checked, each on its own scratch tree.
        let mut others: Vec<String> = files
            .docs
            .iter()
            .flat_map(|d| d.trees.iter().map(|t| t.id.clone()))
            .filter(|t| !used.contains(t))
            .collect();
        others.dedup();
        for other in others {
            if used.contains(&other) {
                continue;
            }
            b.take_tree();
            b.typed.clear();
            b.uid = 0;
            b.build_root(&other, &format!("{other}/"));
            used.extend(b.instantiated.drain());
        }
        let mut diags = b.diags;
        diags.normalize();
        if !diags.is_empty() {
            return Err(diags);
        }
        // Without a problem reported, every node got its behaviour.
        let behaviors = behaviors.into_iter().map(|b| b.expect("built")).collect();
        Ok(Tree::from_parts(state, behaviors))
    }
}
