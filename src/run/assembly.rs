//! [`Assembly`]: the registry, resources, clock and substitution rules a tree is built with.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use hoist_engine::{
    Clock, Diagnostics, Registry, Resources, SubstitutionRules, Tree, TreeBuilder, TreeFiles,
};

/// Everything a tree is built with.
pub struct Assembly {
    pub registry: Registry,
    pub resources: Resources,
    pub clock: Arc<dyn Clock>,
    pub rules: Option<SubstitutionRules>,
    /// Directories a tree's includes may read besides its own (`--allow-path`).
    pub allow_paths: Vec<PathBuf>,
}

impl Assembly {
    /// Load a tree file (with its includes) and build its main tree.
    pub fn build(&self, path: &Path) -> Result<Tree, Diagnostics> {
        let files = TreeFiles::load_allowing(path, &self.allow_paths)?;
        let mut b = TreeBuilder::new(&self.registry)
            .resources(self.resources.clone())
            .clock(self.clock.clone());
        if let Some(r) = &self.rules {
            b = b.substitutions(r.clone());
        }
        b.build(&files)
    }
}
