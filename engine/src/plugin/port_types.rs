//! The port types hoist-engine itself defines, which the handshake maps to the host's
//! `TypeId`s.

use crate::port::ScriptCode;
use crate::status::NodeStatus;
use crate::value::{PortType, Queue, Value};

/// The port types hoist-engine itself defines, in a fixed order. The loader uses them to
/// give a separately built plugin's ports the host's `TypeId`s (see
/// [`register_plugins`](super::register_plugins)).
pub(crate) fn engine_port_types() -> Vec<PortType> {
    vec![
        PortType::of::<ScriptCode>(),
        PortType::of::<NodeStatus>(),
        PortType::of::<Value>(),
        PortType::of::<Queue<i32>>(),
        PortType::of::<Queue<f64>>(),
        PortType::of::<Queue<bool>>(),
        PortType::of::<Queue<String>>(),
        PortType::of::<serde_json::Value>(),
    ]
}
