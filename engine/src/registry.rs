//! The node registry: every node type a tree may use, with its model (kind, ports,
//! description, long-running flag) and its factory. Built-ins come from one table,
//! `nodes::BUILTINS` (which also defines [`Registry::new`], the registry with them, so that
//! the registry does not depend on the nodes); skills and plugins register the same way.

use std::collections::BTreeMap;
use std::sync::Arc;

use crate::build_context::BuildContext;
pub use crate::build_context::Factory;
use crate::error::NodeError;
use crate::leaf::{
    Condition, ConditionAdapter, StatefulAction, StatefulAdapter, SyncAction, SyncAdapter,
};
use crate::node::Node;
use crate::node_kind::NodeKind;
use crate::port::PortDef;
use crate::script::Enums;

/// How many children a node takes (checked at load time).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ChildCount {
    None,
    Exactly(usize),
    AtLeast(usize),
    Between(usize, usize),
}

impl ChildCount {
    pub fn accepts(self, n: usize) -> bool {
        match self {
            ChildCount::None => n == 0,
            ChildCount::Exactly(k) => n == k,
            ChildCount::AtLeast(k) => n >= k,
            ChildCount::Between(a, b) => (a..=b).contains(&n),
        }
    }

    pub fn describe(self) -> String {
        let kids = |k: usize| if k == 1 { "child" } else { "children" };
        match self {
            ChildCount::None => "no children".into(),
            ChildCount::Exactly(k) => format!("exactly {k} {}", kids(k)),
            ChildCount::AtLeast(k) => format!("at least {k} {}", kids(k)),
            ChildCount::Between(a, b) => format!("{a} to {b} children"),
        }
    }
}

/// The model of a node type: what `hoist nodes` prints and what validation checks against.
#[derive(Clone)]
pub struct NodeManifest {
    pub id: String,
    pub kind: NodeKind,
    pub ports: Vec<PortDef>,
    pub children: ChildCount,
    pub description: String,
    /// Takes more than one tick (a StatefulAction); shown in models and the console view.
    pub long_running: bool,
    /// Where the type came from (`"built-in"`, a plugin's file name).
    pub source: String,
    pub(crate) factory: Factory,
    /// Panics inside the node become FAILURE (always on for nodes from outside the engine).
    pub(crate) catch_panics: bool,
}

impl NodeManifest {
    /// Set the description shown in node models.
    pub fn doc(&mut self, text: impl Into<String>) -> &mut Self {
        self.description = text.into();
        self
    }

    pub fn children(&mut self, c: ChildCount) -> &mut Self {
        self.children = c;
        self
    }

    pub fn long_running(&mut self, yes: bool) -> &mut Self {
        self.long_running = yes;
        self
    }

    pub fn port(&self, name: &str) -> Option<&PortDef> {
        self.ports.iter().find(|p| p.name == name)
    }
}

impl std::fmt::Debug for NodeManifest {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("NodeManifest")
            .field("id", &self.id)
            .field("kind", &self.kind)
            .field("ports", &self.ports)
            .finish_non_exhaustive()
    }
}

/// Registering a node ID that is already taken.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("node ID \"{id}\" is registered twice: by {first} and by {second}")]
pub struct DuplicateNode {
    pub id: String,
    pub first: String,
    pub second: String,
}

/// All node types known to a build, plus the scripting enums.
#[derive(Clone)]
pub struct Registry {
    nodes: BTreeMap<String, Arc<NodeManifest>>,
    enums: Enums,
    source: String,
}

impl Registry {
    /// An empty registry (no built-ins).
    pub fn empty() -> Self {
        Registry {
            nodes: BTreeMap::new(),
            enums: Enums::new(),
            source: "host".into(),
        }
    }

    /// Name the origin of the registrations that follow (a plugin's path, for messages).
    pub fn set_source(&mut self, source: impl Into<String>) {
        self.source = source.into();
    }

    /// Register a node type with a factory that builds a [`Node`] (controls, decorators).
    pub fn register_node(
        &mut self,
        id: &str,
        kind: NodeKind,
        ports: Vec<PortDef>,
        factory: impl Fn(&mut BuildContext<'_>) -> Result<Box<dyn Node>, NodeError>
        + Send
        + Sync
        + 'static,
    ) -> Result<&mut NodeManifest, DuplicateNode> {
        if let Some(prev) = self.nodes.get(id) {
            return Err(DuplicateNode {
                id: id.to_string(),
                first: prev.source.clone(),
                second: self.source.clone(),
            });
        }
        let children = match kind {
            NodeKind::Action | NodeKind::Condition => ChildCount::None,
            NodeKind::Decorator | NodeKind::SubTree => ChildCount::Exactly(1),
            NodeKind::Control => ChildCount::AtLeast(1),
        };
        let catch_panics = self.source != "built-in";
        // Nodes from outside the engine catch their own panics, on their side of the call:
        // a plugin's panic can only be caught by the plugin's copy of std (guard.rs).
        let factory: Factory = if catch_panics {
            crate::guard::guard_factory(factory)
        } else {
            Arc::new(factory)
        };
        let m = NodeManifest {
            id: id.to_string(),
            kind,
            ports,
            children,
            description: String::new(),
            long_running: false,
            catch_panics,
            source: self.source.clone(),
            factory,
        };
        let slot = self.nodes.entry(id.to_string()).or_insert(Arc::new(m));
        Ok(Arc::get_mut(slot).expect("a new manifest is not shared"))
    }

    /// Register a synchronous action.
    pub fn register_sync<T: SyncAction>(
        &mut self,
        id: &str,
        ports: Vec<PortDef>,
        factory: impl Fn(&mut BuildContext<'_>) -> Result<T, NodeError> + Send + Sync + 'static,
    ) -> Result<&mut NodeManifest, DuplicateNode> {
        self.register_node(id, NodeKind::Action, ports, move |b| {
            Ok(Box::new(SyncAdapter(factory(b)?)))
        })
    }

    /// Register a condition.
    pub fn register_condition<T: Condition>(
        &mut self,
        id: &str,
        ports: Vec<PortDef>,
        factory: impl Fn(&mut BuildContext<'_>) -> Result<T, NodeError> + Send + Sync + 'static,
    ) -> Result<&mut NodeManifest, DuplicateNode> {
        self.register_node(id, NodeKind::Condition, ports, move |b| {
            Ok(Box::new(ConditionAdapter(factory(b)?)))
        })
    }

    /// Register a long-running action (marked long-running in its model).
    pub fn register_stateful<T: StatefulAction>(
        &mut self,
        id: &str,
        ports: Vec<PortDef>,
        factory: impl Fn(&mut BuildContext<'_>) -> Result<T, NodeError> + Send + Sync + 'static,
    ) -> Result<&mut NodeManifest, DuplicateNode> {
        let m = self.register_node(id, NodeKind::Action, ports, move |b| {
            Ok(Box::new(StatefulAdapter(factory(b)?)))
        })?;
        m.long_running = true;
        Ok(m)
    }

    /// Register a scripting enum value (usable by name in scripts and Switch cases).
    pub fn register_enum(&mut self, name: &str, value: i64) {
        self.enums.insert(name.to_string(), value);
    }

    pub fn enums(&self) -> &Enums {
        &self.enums
    }

    pub fn get(&self, id: &str) -> Option<&Arc<NodeManifest>> {
        self.nodes.get(id)
    }

    pub fn contains(&self, id: &str) -> bool {
        self.nodes.contains_key(id)
    }

    /// All manifests, sorted by ID.
    pub fn manifests(&self) -> impl Iterator<Item = &NodeManifest> {
        self.nodes.values().map(|m| &**m)
    }

    /// The registered ID closest to `id` (for "did you mean").
    pub fn suggest(&self, id: &str) -> Option<String> {
        if let Some(v4) = btcpp4_name(id).filter(|v4| self.contains(v4)) {
            return Some(v4.to_owned());
        }
        suggest(id, self.nodes.keys().map(String::as_str))
    }

    /// Unregister (tests; substitution of built-ins).
    pub fn remove(&mut self, id: &str) -> Option<Arc<NodeManifest>> {
        self.nodes.remove(id)
    }

    /// Move every node type and scripting enum of `other` into this registry, each manifest
    /// keeping its `source`. If an ID is taken, nothing is moved and the error names both
    /// sources. An enum name already registered keeps its first value (the plugin loader
    /// reports a conflicting one before merging).
    pub fn merge(&mut self, other: Registry) -> Result<(), DuplicateNode> {
        if let Some((id, m)) = other
            .nodes
            .iter()
            .find(|(id, _)| self.nodes.contains_key(*id))
        {
            return Err(DuplicateNode {
                id: id.clone(),
                first: self.nodes[id].source.clone(),
                second: m.source.clone(),
            });
        }
        self.nodes.extend(other.nodes);
        for (name, value) in other.enums {
            self.enums.entry(name).or_insert(value);
        }
        Ok(())
    }

    /// Every manifest, for the plugin loader to adopt a plugin's registrations (unshares a
    /// manifest that the plugin kept a second handle to).
    pub(crate) fn manifests_mut(&mut self) -> impl Iterator<Item = &mut NodeManifest> {
        self.nodes.values_mut().map(Arc::make_mut)
    }
}

/// Node IDs of BehaviorTree.CPP 3 that version 4 renamed or replaced, with the version 4
/// node to use: an unknown-node message names the replacement instead of a look-alike.
pub const BTCPP3_NAMES: &[(&str, &str)] = &[
    ("SequenceStar", "SequenceWithMemory"),
    ("SubTreePlus", "SubTree"),
    ("RetryUntilSuccesful", "RetryUntilSuccessful"),
    ("BlackboardCheckInt", "ScriptCondition"),
    ("BlackboardCheckDouble", "ScriptCondition"),
    ("BlackboardCheckString", "ScriptCondition"),
    ("BlackboardCheckBool", "ScriptCondition"),
];

/// The BehaviorTree.CPP 4 replacement of a version 3 node ID.
pub fn btcpp4_name(id: &str) -> Option<&'static str> {
    BTCPP3_NAMES
        .iter()
        .find(|(v3, _)| *v3 == id)
        .map(|(_, v4)| *v4)
}

/// The candidate closest to `word` by edit distance, if it is close enough to be a typo.
pub fn suggest<'a>(word: &str, candidates: impl Iterator<Item = &'a str>) -> Option<String> {
    let lower = word.to_lowercase();
    candidates
        .map(|c| {
            let d = strsim::damerau_levenshtein(&lower, &c.to_lowercase());
            (d, c)
        })
        .filter(|(d, c)| *d <= (c.len().max(word.len()) / 3).max(1))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c.to_string())
}
