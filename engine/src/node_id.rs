//! [`NodeId`]: a node's index in a built tree.

/// Index of a node in a built tree: its position in the flat node table (depth-first order,
/// so a node's descendants follow it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);
