//! A tree file with everything it includes: the input of a build.

use std::collections::HashSet;
use std::path::{Path, PathBuf};

use crate::document::{Document, Format};
use crate::error::{Diagnostic, Diagnostics, Problem};

/// The top file and its includes (depth-first, each file once).
#[derive(Clone, Debug)]
pub struct TreeFiles {
    /// `docs[0]` is the top file.
    pub docs: Vec<Document>,
}

impl TreeFiles {
    /// Read a file and, recursively, what it includes (paths relative to the including file,
    /// inside the top file's directory: see [`TreeFiles::load_allowing`]).
    pub fn load(path: &Path) -> Result<TreeFiles, Diagnostics> {
        Self::load_allowing(path, &[])
    }

    /// [`TreeFiles::load`], letting includes also read files under the directories `allowed`
    /// (`--allow-path DIR`). Without it an include must resolve (symbolic links followed)
    /// inside the top file's directory: a tree from elsewhere cannot read `/etc` or `../..`.
    pub fn load_allowing(path: &Path, allowed: &[PathBuf]) -> Result<TreeFiles, Diagnostics> {
        let doc = Document::read(path).map_err(|d| Diagnostics(vec![d]))?;
        Self::with_includes_allowing(doc, allowed)
    }

    /// Parse text (its includes are read from disk relative to `name`).
    pub fn from_text(text: &str, name: &Path, format: Format) -> Result<TreeFiles, Diagnostics> {
        let doc = Document::parse(text, name, format).map_err(|d| Diagnostics(vec![d]))?;
        Self::with_includes(doc)
    }

    /// A single document, includes resolved from disk (inside its file's directory).
    pub fn with_includes(doc: Document) -> Result<TreeFiles, Diagnostics> {
        Self::with_includes_allowing(doc, &[])
    }

    /// A single document, includes resolved from disk inside its file's directory or under
    /// one of `allowed`.
    pub fn with_includes_allowing(
        doc: Document,
        allowed: &[PathBuf],
    ) -> Result<TreeFiles, Diagnostics> {
        let dir = match doc.file.parent() {
            Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let mut roots = vec![canonical(&dir)];
        roots.extend(allowed.iter().map(|a| canonical(a)));
        let mut files = TreeFiles { docs: Vec::new() };
        let mut walk = Walk {
            roots,
            seen: HashSet::new(),
            chain: vec![canonical(&doc.file)],
            diags: Diagnostics::default(),
        };
        walk.seen.insert(canonical(&doc.file));
        files.add(doc, &mut walk);
        if walk.diags.is_empty() {
            Ok(files)
        } else {
            Err(walk.diags)
        }
    }

    fn add(&mut self, doc: Document, walk: &mut Walk) {
        let base = doc.file.parent().map(Path::to_path_buf).unwrap_or_default();
        let includes = doc.includes.clone();
        let file = doc.file.clone();
        self.docs.push(doc);
        for inc in includes {
            let path = base.join(&inc.path);
            let include_error = |reason: String| {
                Diagnostic::at(
                    &file,
                    inc.pos,
                    Problem::Include {
                        path: inc.path.clone(),
                        reason,
                    },
                )
            };
            if walk.chain.len() > MAX_INCLUDE_DEPTH {
                let reason = format!("includes are nested deeper than {MAX_INCLUDE_DEPTH} files");
                walk.diags.push(include_error(reason));
                continue;
            }
            let real = canonical(&path);
            if !walk.roots.iter().any(|r| real.starts_with(r)) {
                let reason = format!(
                    "{} is outside the tree's directory {}; allow it with --allow-path DIR",
                    real.display(),
                    walk.roots[0].display()
                );
                walk.diags.push(include_error(reason));
                continue;
            }
            if let Some(i) = walk.chain.iter().position(|p| *p == real) {
                let cycle: Vec<String> = walk.chain[i..]
                    .iter()
                    .chain([&real])
                    .map(|p| short(p))
                    .collect();
                let reason = format!("include cycle: {}", cycle.join(" -> "));
                walk.diags.push(include_error(reason));
                continue;
            }
            if !walk.seen.insert(real.clone()) {
                // Included already through another file (a diamond): its trees load once.
                continue;
            }
            match Document::read(&path) {
                Ok(d) => {
                    walk.chain.push(real);
                    self.add(d, walk);
                    walk.chain.pop();
                }
                Err(d) if matches!(d.problem, Problem::Unreadable { .. }) => {
                    walk.diags.push(include_error(d.problem.to_string()))
                }
                Err(d) => walk.diags.push(d),
            }
        }
    }

    pub fn top(&self) -> &Document {
        &self.docs[0]
    }

    /// Number of node elements in all trees of all files.
    pub fn element_count(&self) -> usize {
        self.docs
            .iter()
            .flat_map(|d| &d.trees)
            .map(|t| t.root.count())
            .sum()
    }
}

/// The deepest chain of files including each other.
pub const MAX_INCLUDE_DEPTH: usize = 32;

/// What a walk over the includes keeps: the directories includes may read, the files read,
/// the chain of files including the current one (a file on it again is a cycle), and the
/// problems.
struct Walk {
    roots: Vec<PathBuf>,
    seen: HashSet<PathBuf>,
    chain: Vec<PathBuf>,
    diags: Diagnostics,
}

/// A file's name for a cycle message.
fn short(p: &Path) -> String {
    p.file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| p.display().to_string())
}

/// `p` with symbolic links resolved and made absolute; for a file that does not exist, its
/// directory resolved (so a missing include is reported as missing, not as outside).
fn canonical(p: &Path) -> PathBuf {
    if let Ok(c) = std::fs::canonicalize(p) {
        return c;
    }
    let absolute = std::path::absolute(p).unwrap_or_else(|_| p.to_path_buf());
    match (absolute.parent(), absolute.file_name()) {
        (Some(dir), Some(name)) => canonical(dir).join(name),
        _ => absolute,
    }
}
