//! [`BuildContext`]: what a node factory sees when the tree is built, and [`Factory`].

use std::any::Any;
use std::sync::Arc;

use crate::binding::PortBinding;
use crate::blackboard::EntryId;
use crate::error::NodeError;
use crate::node::Node;
use crate::port::PortDef;
use crate::resources::Resources;
use crate::script::CompiledScript;
use crate::value::PortValue;

/// Builds one node instance from its build context.
pub type Factory =
    Arc<dyn Fn(&mut BuildContext<'_>) -> Result<Box<dyn Node>, NodeError> + Send + Sync>;

/// What a node factory gets when the tree is built: the node's identity, its ports as written
/// in the tree, and the host's resources.
pub struct BuildContext<'a> {
    pub(crate) id: &'a str,
    pub(crate) name: &'a str,
    pub(crate) path: &'a str,
    pub(crate) ports: &'a [PortDef],
    pub(crate) bindings: &'a [PortBinding],
    pub(crate) scripts: &'a [Option<CompiledScript>],
    pub(crate) resources: &'a Resources,
    pub(crate) resolve: &'a mut dyn FnMut(&str) -> EntryId,
    pub(crate) enums: &'a crate::script::Enums,
}

impl BuildContext<'_> {
    /// Registration ID (`"Sequence"`, `"Pull"`).
    pub fn id(&self) -> &str {
        self.id
    }
    /// Instance name (the `name` attribute, else the ID).
    pub fn name(&self) -> &str {
        self.name
    }
    /// Full path in the tree, as BT.CPP builds it.
    pub fn path(&self) -> &str {
        self.path
    }

    /// A resource the host provided, or an error naming the missing type.
    pub fn resource<T: Any + Send + Sync>(&self) -> Result<Arc<T>, NodeError> {
        self.resources.get::<T>().ok_or_else(|| {
            NodeError::new(format!(
                "the host did not provide the resource {}",
                std::any::type_name::<T>()
            ))
        })
    }

    pub fn resources(&self) -> &Resources {
        self.resources
    }

    fn index(&self, port: &str) -> Option<usize> {
        self.ports.iter().position(|p| p.name == port)
    }

    /// The literal written for a port (None if the port is unset or a `{key}`).
    pub fn literal(&self, port: &str) -> Option<&str> {
        match &self.bindings[self.index(port)?] {
            PortBinding::Literal { raw, .. } => Some(raw),
            _ => None,
        }
    }

    /// The literal of a port converted to `T` (for settings fixed at build time).
    pub fn literal_as<T: PortValue>(&self, port: &str) -> Option<Result<T, String>> {
        self.literal(port).map(T::parse)
    }

    /// The entry a port is connected to (`port="{key}"`).
    pub fn port_entry(&self, port: &str) -> Option<EntryId> {
        match &self.bindings[self.index(port)?] {
            PortBinding::Entry { id, .. } => Some(*id),
            _ => None,
        }
    }

    /// Whether a port is connected to a blackboard entry.
    pub fn is_entry(&self, port: &str) -> bool {
        self.index(port)
            .is_some_and(|i| matches!(self.bindings[i], PortBinding::Entry { .. }))
    }

    /// Whether the tree sets the port at all (literal, entry or default).
    pub fn is_set(&self, port: &str) -> bool {
        self.index(port)
            .is_some_and(|i| !matches!(self.bindings[i], PortBinding::Unset))
    }

    /// The script given to a port of type [`ScriptCode`](crate::ScriptCode), parsed and bound.
    pub fn script(&self, port: &str) -> Option<CompiledScript> {
        self.scripts.get(self.index(port)?)?.clone()
    }

    /// The blackboard entry a key names in this node's scope (created if needed).
    pub fn entry(&mut self, key: &str) -> EntryId {
        (self.resolve)(key)
    }

    /// Scripting enums registered with the host.
    pub fn enums(&self) -> &crate::script::Enums {
        self.enums
    }
}
