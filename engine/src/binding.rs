//! [`PortBinding`]: how one port of one node is connected, decided when the tree is built.

use std::sync::Arc;

use crate::blackboard::EntryId;
use crate::value::Value;

/// How a port is connected, decided at build time.
#[derive(Clone, Debug)]
pub enum PortBinding {
    Unset,
    /// A literal, converted once if the port is typed.
    Literal {
        raw: Arc<str>,
        value: Option<Value>,
    },
    /// A blackboard entry (`{key}`).
    Entry {
        id: EntryId,
        key: Arc<str>,
    },
}
