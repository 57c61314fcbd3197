//! What a file may hold: past a limit reading stops with a located message, never with memory,
//! time or stack growing with the input.

/// The largest file read (bytes); hoist's own are a few KB.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The deepest nesting of mappings and lists.
pub const MAX_DEPTH: usize = 64;

/// The most nodes (scalars, lists, mappings) in a document, aliases expanded: an alias bomb
/// stops here.
pub const MAX_NODES: usize = 100_000;

/// The most problems reported for one file; the rest are counted.
pub const MAX_PROBLEMS: usize = 100;
