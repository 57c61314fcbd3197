//! Fingerprints of the types that cross the plugin boundary.
//!
//! [`layout_fingerprint`] hashes, for every type in [`boundary_types`], its
//! `std::any::type_name`, `size_of` and `align_of`, as this build of hoist-engine sees them.
//! Together with the source digest and the compiler version (checked separately, so that a
//! mismatch gets a precise message) it establishes that the host and the plugin lay out
//! every shared type the same way. What it adds to those two: the layouts of the standard
//! library and third-party types inside the engine's types (`serde_json::Value` with or without
//! `preserve_order`, `HashMap`, `Arc<str>`, ...) — a different version or feature set of a
//! dependency that changes their size or alignment shows up here.
//!
//! What it does not cover: a dependency version with the same sizes but a different field
//! order; the layouts of resource and custom port types (the engine cannot name them — they
//! are protected by `TypeId` instead, see the [module docs](super)).

use std::any::{Any, TypeId};
use std::collections::{BTreeMap, HashMap, VecDeque};
use std::hash::{DefaultHasher, Hash, Hasher};
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::binding::PortBinding;
use crate::blackboard::{Blackboard, Entry, EntryId, ScopeId};
use crate::build_context::{BuildContext, Factory};
use crate::clock::{Clock, ManualClock};
use crate::error::{NodeError, PortError};
use crate::node::{Node, TickCtx, TickResult};
use crate::node_kind::NodeKind;
use crate::observer::{Observer, Transition};
use crate::plugin::export::PluginRegistration;
use crate::port::{PortDef, PortDirection, ScriptCode};
use crate::registry::{ChildCount, DuplicateNode, NodeManifest, Registry};
use crate::resources::Resources;
use crate::script::{CompiledScript, Enums};
use crate::state::Failure;
use crate::status::NodeStatus;
use crate::tree::Tree;
use crate::value::{CustomValue, PortType, Queue, SharedQueue, Value};

/// Bump when the list below or the way it is hashed changes.
const SCHEMA: u32 = 1;

/// How one type is laid out in this build.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct TypeLayout {
    pub name: &'static str,
    pub size: usize,
    pub align: usize,
}

impl TypeLayout {
    pub fn of<T>() -> Self {
        TypeLayout {
            name: std::any::type_name::<T>(),
            size: std::mem::size_of::<T>(),
            align: std::mem::align_of::<T>(),
        }
    }
}

/// Every type a plugin and the host exchange by value or by reference: the node API, the
/// tree the node's context points into, registration, values and errors, and the standard
/// library and dependency types inside them.
pub fn boundary_types() -> Vec<TypeLayout> {
    vec![
        // The node API and what it points into.
        TypeLayout::of::<Box<dyn Node>>(),
        TypeLayout::of::<TickCtx<'static>>(),
        TypeLayout::of::<BuildContext<'static>>(),
        TypeLayout::of::<TickResult>(),
        TypeLayout::of::<Result<Box<dyn Node>, NodeError>>(),
        TypeLayout::of::<Tree>(),
        TypeLayout::of::<PortBinding>(),
        TypeLayout::of::<Failure>(),
        TypeLayout::of::<Blackboard>(),
        TypeLayout::of::<Entry>(),
        TypeLayout::of::<EntryId>(),
        TypeLayout::of::<ScopeId>(),
        TypeLayout::of::<CompiledScript>(),
        TypeLayout::of::<Enums>(),
        TypeLayout::of::<Arc<dyn Clock>>(),
        TypeLayout::of::<ManualClock>(),
        TypeLayout::of::<Box<dyn Observer>>(),
        TypeLayout::of::<Transition<'static>>(),
        TypeLayout::of::<Resources>(),
        // Registration.
        TypeLayout::of::<Registry>(),
        TypeLayout::of::<NodeManifest>(),
        TypeLayout::of::<Factory>(),
        TypeLayout::of::<NodeKind>(),
        TypeLayout::of::<ChildCount>(),
        TypeLayout::of::<PortDef>(),
        TypeLayout::of::<PortDirection>(),
        TypeLayout::of::<PortType>(),
        TypeLayout::of::<DuplicateNode>(),
        TypeLayout::of::<PluginRegistration>(),
        TypeLayout::of::<Option<Result<PluginRegistration, String>>>(),
        // Values and errors.
        TypeLayout::of::<Value>(),
        TypeLayout::of::<CustomValue>(),
        TypeLayout::of::<SharedQueue>(),
        TypeLayout::of::<Queue<f64>>(),
        TypeLayout::of::<ScriptCode>(),
        TypeLayout::of::<NodeStatus>(),
        TypeLayout::of::<NodeError>(),
        TypeLayout::of::<PortError>(),
        // Standard library and dependency types inside the above.
        TypeLayout::of::<String>(),
        TypeLayout::of::<Vec<u8>>(),
        TypeLayout::of::<Arc<str>>(),
        TypeLayout::of::<Box<dyn Any + Send>>(),
        TypeLayout::of::<Arc<dyn Any + Send + Sync>>(),
        TypeLayout::of::<HashMap<String, Value>>(),
        TypeLayout::of::<BTreeMap<String, Arc<NodeManifest>>>(),
        TypeLayout::of::<VecDeque<Value>>(),
        TypeLayout::of::<Mutex<VecDeque<Value>>>(),
        TypeLayout::of::<Duration>(),
        TypeLayout::of::<serde_json::Value>(),
        TypeLayout::of::<serde_json::Map<String, serde_json::Value>>(),
    ]
}

/// Hash of [`boundary_types`].
pub fn layout_fingerprint() -> u64 {
    let mut h = DefaultHasher::new();
    SCHEMA.hash(&mut h);
    boundary_types().hash(&mut h);
    h.finish()
}

/// Hash of the `TypeId`s of hoist-engine's own types. A `TypeId` depends on the crate's cargo
/// metadata (package source, version, features, dependency graph, profile, compiler), so this
/// is equal only when the plugin's hoist-engine is the very build the host links — in
/// practice, when both come out of one `cargo build` of one workspace.
pub fn type_identity() -> u64 {
    let mut h = DefaultHasher::new();
    for id in [
        TypeId::of::<Value>(),
        TypeId::of::<Tree>(),
        TypeId::of::<Registry>(),
        TypeId::of::<ScriptCode>(),
        TypeId::of::<NodeStatus>(),
    ] {
        id.hash(&mut h);
    }
    h.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fingerprint_changes_with_any_layout() {
        let base = boundary_types();
        let mut changed = base.clone();
        changed[0].size += 8;
        let hash = |t: &Vec<TypeLayout>| {
            let mut h = DefaultHasher::new();
            SCHEMA.hash(&mut h);
            t.hash(&mut h);
            h.finish()
        };
        assert_eq!(hash(&base), layout_fingerprint());
        assert_ne!(hash(&changed), layout_fingerprint());
    }

    #[test]
    fn boundary_types_are_listed_once() {
        let types = boundary_types();
        let mut names: Vec<_> = types.iter().map(|t| t.name).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), types.len());
    }
}
