//! Errors of the engine: load-time problems (each with file, line, column and node path, all
//! of a file reported at once) and the run-time errors a node can meet reading its ports.

use std::fmt;
use std::path::PathBuf;

/// A 1-based line and column in a tree file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Pos {
    pub line: u32,
    pub col: u32,
}

impl Pos {
    pub fn new(line: u32, col: u32) -> Self {
        Pos { line, col }
    }
}

/// A position in a named file.
#[derive(Clone, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Location {
    pub file: PathBuf,
    pub pos: Pos,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}",
            self.file.display(),
            self.pos.line,
            self.pos.col
        )
    }
}

fn did_you_mean(s: &Option<String>) -> String {
    match s {
        Some(s) => format!("; did you mean \"{s}\"?"),
        None => String::new(),
    }
}

/// "did you mean", or for a BehaviorTree.CPP 3 name its version 4 replacement.
fn unknown_node_hint(id: &str, s: &Option<String>) -> String {
    match (crate::registry::btcpp4_name(id), s) {
        (Some(v4), Some(s)) if v4 == s => {
            format!(": that is BehaviorTree.CPP 3's name; BT.CPP 4 and hoist call it \"{v4}\"")
        }
        _ => did_you_mean(s),
    }
}

/// What is wrong (the message of a [`Diagnostic`]).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum Problem {
    #[error("cannot read the file: {reason}")]
    Unreadable { reason: String },
    /// A byte that is not part of a UTF-8 character, located at it.
    #[error("not UTF-8 text: the byte here is not part of a UTF-8 character")]
    NotUtf8,
    #[error("malformed XML: {reason}")]
    MalformedXml { reason: String },
    #[error("malformed YAML: {reason}")]
    MalformedYaml { reason: String },
    #[error("malformed substitution rules: {reason}")]
    MalformedRules { reason: String },
    /// The file parses but does not have the shape of a tree file.
    #[error("{reason}")]
    BadStructure { reason: String },
    #[error("unknown node ID \"{id}\"{}", unknown_node_hint(.id, .suggestion))]
    UnknownNode {
        id: String,
        suggestion: Option<String>,
    },
    #[error("node {node_id} is missing the required port \"{port}\" (it has no default)")]
    MissingPort { node_id: String, port: String },
    #[error("node {node_id} has no port or attribute \"{attribute}\"{}", did_you_mean(.suggestion))]
    UnknownAttribute {
        node_id: String,
        attribute: String,
        suggestion: Option<String>,
    },
    #[error("port \"{port}\" of {node_id}: \"{value}\" is not a valid {ty}: {reason}")]
    BadLiteral {
        node_id: String,
        port: String,
        value: String,
        ty: String,
        reason: String,
    },
    #[error(
        "blackboard entry \"{key}\" is connected to ports of different types: {first_type} (port \"{first_port}\" at {first_at}) and {second_type} (port \"{second_port}\")"
    )]
    TypeMismatch {
        key: String,
        first_type: String,
        first_port: String,
        first_at: String,
        second_type: String,
        second_port: String,
    },
    #[error("subtree cycle: {}", .cycle.join(" -> "))]
    SubtreeCycle { cycle: Vec<String> },
    /// Expanding subtrees would make a tree too deep or too large (limits in
    /// [`crate::builder::MAX_TREE_DEPTH`] and [`crate::builder::MAX_TREE_NODES`]).
    #[error("{what}")]
    TooLarge { what: String },
    #[error("{node_id} needs {expected} but has {found}")]
    WrongChildCount {
        node_id: String,
        expected: String,
        found: usize,
    },
    #[error("unknown subtree \"{id}\"{}", did_you_mean(.suggestion))]
    UnknownSubtree {
        id: String,
        suggestion: Option<String>,
    },
    #[error("tree ID \"{id}\" is defined twice (first at {first_at})")]
    DuplicateTree { id: String, first_at: String },
    #[error("script syntax error in {attribute}: {reason}")]
    ScriptSyntax { attribute: String, reason: String },
    #[error("the file has several trees and no main_tree_to_execute (trees: {})", .ids.join(", "))]
    NoMainTree { ids: Vec<String> },
    #[error("include \"{path}\": {reason}")]
    Include { path: String, reason: String },
}

/// One load-time problem: `FILE:LINE:COL: message (node path)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub location: Location,
    /// Path of the node in the tree (`MainTree/Sequence/Pull`), when the problem is in one.
    pub node_path: Option<String>,
    pub problem: Problem,
}

impl Diagnostic {
    /// A problem at `pos` of `file`, in no particular node.
    pub fn at(file: &std::path::Path, pos: Pos, problem: Problem) -> Diagnostic {
        Diagnostic {
            location: Location {
                file: file.to_path_buf(),
                pos,
            },
            node_path: None,
            problem,
        }
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.location, self.problem)?;
        if let Some(p) = &self.node_path {
            write!(f, " [at {p}]")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostic {}

/// Every problem found in a load, in file order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Diagnostics(pub Vec<Diagnostic>);

impl Diagnostics {
    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }
    pub fn len(&self) -> usize {
        self.0.len()
    }
    pub fn iter(&self) -> impl Iterator<Item = &Diagnostic> {
        self.0.iter()
    }
    pub fn push(&mut self, d: Diagnostic) {
        self.0.push(d);
    }
    /// Sort by file and position and drop exact duplicates.
    pub fn normalize(&mut self) {
        self.0.sort_by(|a, b| a.location.cmp(&b.location));
        self.0.dedup();
    }
}

impl fmt::Display for Diagnostics {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

impl std::error::Error for Diagnostics {}

/// Why reading or writing a port failed at run time.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PortError {
    #[error("port \"{port}\" is not declared by this node")]
    NotDeclared { port: String },
    #[error("port \"{port}\" is not set in the tree")]
    Unbound { port: String },
    #[error("port \"{port}\": blackboard entry \"{key}\" has no value")]
    EntryNotSet { port: String, key: String },
    #[error("port \"{port}\": {reason}")]
    Conversion { port: String, reason: String },
    #[error("port \"{port}\" is an output and needs a blackboard entry ({{key}}), not \"{value}\"")]
    NotAnEntry { port: String, value: String },
}

/// The reason a node failed; it appears in the trace and the run report.
///
/// Port errors, strings and common errors convert into it, so a node can use `?`
/// (`.map_err(NodeError::of)` for others):
/// `let d: f64 = ctx.get_input("distance_mm")?;`
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct NodeError {
    pub reason: String,
}

impl NodeError {
    pub fn new(reason: impl Into<String>) -> Self {
        NodeError {
            reason: reason.into(),
        }
    }
}

impl fmt::Display for NodeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.reason)
    }
}

macro_rules! node_error_from {
    ($($t:ty),*) => {$(
        impl From<$t> for NodeError {
            fn from(e: $t) -> Self {
                NodeError::new(e.to_string())
            }
        }
    )*};
}

node_error_from!(PortError, TreeError, std::io::Error, serde_json::Error);

impl NodeError {
    /// From any error, keeping its message (`.map_err(NodeError::of)`).
    pub fn of(e: impl std::fmt::Display) -> Self {
        NodeError::new(e.to_string())
    }
}

impl From<&str> for NodeError {
    fn from(s: &str) -> Self {
        NodeError::new(s)
    }
}

impl From<String> for NodeError {
    fn from(s: String) -> Self {
        NodeError::new(s)
    }
}

/// Problems with an API call on a built tree (a node path that does not exist, ...).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum TreeError {
    #[error("no node matches \"{query}\"")]
    NoSuchNode { query: String },
    #[error("\"{query}\" matches several nodes: {}", .paths.join(", "))]
    Ambiguous { query: String, paths: Vec<String> },
    #[error("blackboard entry \"{key}\": {reason}")]
    Blackboard { key: String, reason: String },
}

/// `panicked: <message>`, the reason a caught panic is reported with.
pub(crate) fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    let msg = p
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".to_string());
    format!("panicked: {msg}")
}

/// Why a `.btlog` file (BT.CPP's FileLogger2 format) could not be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum BtlogError {
    #[error("not a .btlog file: it does not start with \"BTCPP4-FileLogger2\"")]
    BadMagic,
    #[error("format version {version} is not the one known (1)")]
    Version { version: u8 },
    #[error("the file ends at byte {len} inside {what}")]
    Truncated { len: usize, what: &'static str },
    #[error("the tree XML (bytes {start}..{end}) is not UTF-8")]
    NotUtf8 { start: usize, end: usize },
    #[error("the tree XML is malformed: {reason}")]
    BadXml { reason: String },
    #[error("transition {index} (byte {offset}) has status code {code}, not 0..4")]
    BadStatus {
        index: usize,
        offset: usize,
        code: u8,
    },
}
