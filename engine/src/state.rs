//! [`TreeState`]: everything a built tree holds besides its nodes' behaviours — the node
//! table, statuses, blackboard, clock, timers, observers and the record of the last failure.
//!
//! The tick (`node.rs`) and the host API (`tree.rs`) work on it; it knows nothing of either.
//! Nodes live in one flat table in depth-first order; children are indices; every port is
//! bound at build time to a literal or a blackboard entry.

use std::sync::Arc;
use std::time::Duration;

use crate::binding::PortBinding;
use crate::blackboard::{Blackboard, ScopeId};
use crate::clock::Clock;
use crate::conditions::Conditions;
use crate::error::PortError;
use crate::inspector::{Hooks, Inspector};
use crate::node_id::NodeId;
use crate::node_kind::NodeKind;
use crate::observer::{Observer, Transition};
use crate::resources::Resources;
use crate::status::NodeStatus;
use crate::value::{PortValue, Value};

/// What the tick loop reads for every node, packed together (the rest is in `NodeRecord`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hot {
    pub status: NodeStatus,
    pub last: NodeStatus,
    /// Decorator or SubTree: a finished child is reset after the tick.
    pub resets_child: bool,
    /// No children and not a decorator: a FAILURE here can explain a failed tick.
    pub leaf: bool,
    pub has_conditions: bool,
    pub catch_panics: bool,
    /// `has_conditions || catch_panics`, or an inspector hooks the node: the tick takes the
    /// long way (kept by `TreeState::watch_changed`).
    pub guarded: bool,
    /// The node's `reason` is set (so a failure without one must clear it).
    pub has_reason: bool,
    pub first_child: u32,
    pub n_children: u32,
}

/// One node of the table, as the builder made it.
pub(crate) struct NodeRecord {
    pub kind: NodeKind,
    /// The registration ID (`"Sequence"`, `"Pull"`).
    pub registration_id: Arc<str>,
    pub long_running: bool,
    pub name: Arc<str>,
    pub path: Arc<str>,
    pub parent: Option<NodeId>,
    pub children: Box<[NodeId]>,
    /// Port names, in the order of `ports` (the node type's declaration order).
    pub port_names: Box<[&'static str]>,
    pub ports: Box<[PortBinding]>,
    pub scope: ScopeId,
    pub conditions: Option<Box<Conditions>>,
    pub catch_panics: bool,
    pub depth: u16,
    /// BT.CPP's `UID()`: 1, 2, ... in the order the builder met the elements.
    pub uid: u16,
    /// The reason of the node's last failure.
    pub reason: Option<Arc<str>>,
    /// `Hot::last` before the node was skipped (see [`TreeState::idle_from`]).
    pub idle_before_skip: NodeStatus,
}

/// One instance of a `<BehaviorTree>` in a built tree (BT.CPP's `Tree::Subtree`): the main
/// tree, or the tree a SubTree node opened.
#[derive(Clone, Debug)]
pub struct SubtreeInstance {
    /// The `<BehaviorTree ID>`.
    pub tree_id: Arc<str>,
    /// BT.CPP's instance name: `""` for the main tree, else the SubTree's path of names
    /// (`Sub::3`, `outer/inner`), which is also its blackboard's name.
    pub name: Arc<str>,
    /// Its root node.
    pub root: NodeId,
    /// The SubTree node that opened it (none for the main tree).
    pub subtree_node: Option<NodeId>,
    /// Its blackboard scope (its nodes are the nodes in this scope).
    pub scope: ScopeId,
    /// The SubTree element's attributes as written (remappings, constants, `_autoremap`,
    /// conditions), without `ID` and `name`.
    pub attrs: Box<[(Arc<str>, Arc<str>)]>,
}

/// Why a run failed: the node and its reason.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Failure {
    pub node: String,
    pub reason: String,
}

/// The state of a built tree, without the node behaviours.
pub(crate) struct TreeState {
    pub nodes: Vec<NodeRecord>,
    /// The main tree first, then each SubTree's in the order they were built.
    pub subtrees: Vec<SubtreeInstance>,
    /// Built by [`TreeState::finish`] from `nodes`.
    pub hot: Vec<Hot>,
    pub child_ids: Vec<NodeId>,
    pub blackboard: Blackboard,
    pub clock: Arc<dyn Clock>,
    pub resources: Resources,
    pub wake_up: bool,
    pub timers: Vec<(NodeId, Duration)>,
    pub observers: Vec<Box<dyn Observer>>,
    /// What explains the last tick's failure (`Tree::last_failure`): the latest node that
    /// failed with a reason, else the latest leaf that failed (kept as ids so that failing is
    /// allocation-free).
    pub failed_with_reason: Option<NodeId>,
    pub failed_leaf: Option<NodeId>,
    /// Somebody sees every transition: an observer, or the inspector while it records
    /// (`Hooks::transitions`). Kept by [`TreeState::watch_changed`]; the tick path reads only
    /// this.
    pub watched: bool,
    /// A debugger (the Groot2 server), and which nodes it hooks.
    pub inspector: Option<Box<dyn Inspector>>,
    pub hooks: Hooks,
    /// A reason given with `TickCtx::fail_with` for the FAILURE being returned.
    pub pending_reason: Option<String>,
    /// Nodes that ended in an error (`Err` from tick: a script error, a bad port value, a
    /// panic) during the last root tick.
    pub errors: Vec<Failure>,
}

impl TreeState {
    pub fn new(clock: Arc<dyn Clock>, resources: Resources) -> Self {
        TreeState {
            nodes: Vec::new(),
            subtrees: Vec::new(),
            hot: Vec::new(),
            child_ids: Vec::new(),
            blackboard: Blackboard::new(),
            clock,
            resources,
            wake_up: false,
            timers: Vec::new(),
            observers: Vec::new(),
            failed_with_reason: None,
            failed_leaf: None,
            watched: false,
            inspector: None,
            hooks: Hooks::default(),
            pending_reason: None,
            errors: Vec::new(),
        }
    }

    /// Pack the per-node data the tick loop needs (called once by the builder).
    pub fn finish(&mut self) {
        self.hot.clear();
        self.child_ids.clear();
        for n in &self.nodes {
            self.hot.push(Hot {
                status: NodeStatus::Idle,
                last: NodeStatus::Idle,
                resets_child: matches!(n.kind, NodeKind::Decorator | NodeKind::SubTree),
                leaf: n.children.is_empty()
                    && !matches!(n.kind, NodeKind::Decorator | NodeKind::SubTree),
                has_conditions: n.conditions.is_some(),
                catch_panics: n.catch_panics,
                guarded: n.conditions.is_some() || n.catch_panics,
                has_reason: n.reason.is_some(),
                first_child: self.child_ids.len() as u32,
                n_children: n.children.len() as u32,
            });
            self.child_ids.extend_from_slice(&n.children);
        }
    }

    // ----- statuses -----------------------------------------------------------------------

    #[inline]
    pub fn node_status(&self, id: NodeId) -> NodeStatus {
        self.hot[id.0 as usize].status
    }

    #[inline]
    pub fn reset_status(&mut self, id: NodeId) {
        let h = &mut self.hot[id.0 as usize];
        let prev = h.status;
        if prev != NodeStatus::Idle {
            // `last` keeps `prev` for `idle_from`.
            h.status = NodeStatus::Idle;
            if self.watched {
                self.notify(id, prev, NodeStatus::Idle, None);
            }
        }
    }

    /// Reset the nodes `child_ids[range]` to IDLE if none of them is RUNNING (nothing to halt)
    /// and nobody watches; `false` (and nothing done) otherwise. The common case of a
    /// control's `resetChildren`, without a call per child. (What each was before, for
    /// [`TreeState::idle_from`], stays in `Hot::last`.)
    #[inline]
    pub fn reset_if_none_running(&mut self, range: std::ops::Range<usize>) -> bool {
        if self.watched {
            return false;
        }
        let kids = &self.child_ids[range];
        let hot = &mut self.hot;
        if kids
            .iter()
            .any(|c| hot[c.0 as usize].status == NodeStatus::Running)
        {
            return false;
        }
        for c in kids {
            hot[c.0 as usize].status = NodeStatus::Idle;
        }
        true
    }

    #[inline]
    pub fn set_status(&mut self, id: NodeId, s: NodeStatus, reason: Option<&str>) {
        let h = &mut self.hot[id.0 as usize];
        let prev = h.status;
        h.status = s;
        h.last = s;
        if s == NodeStatus::Failure {
            if reason.is_some() {
                self.failed_with_reason = Some(id);
            } else if h.leaf {
                self.failed_leaf = Some(id);
            }
            if reason.is_some() || h.has_reason {
                self.set_reason(id, reason);
            }
        }
        if prev != s && self.watched {
            self.notify(id, prev, s, reason);
        }
    }

    /// Keep (or clear) the reason of a node's failure, in the cold node record.
    #[inline(never)]
    fn set_reason(&mut self, id: NodeId, reason: Option<&str>) {
        let i = id.0 as usize;
        self.hot[i].has_reason = reason.is_some();
        self.nodes[i].reason = reason.map(Arc::from);
    }

    /// A node returned SKIPPED: BT.CPP keeps its stored status (IDLE) and only tells the
    /// parent; `last` shows the skip, and what the node was before its reset moves aside.
    pub fn set_skipped(&mut self, id: NodeId) {
        let i = id.0 as usize;
        let last = self.hot[i].last;
        if last != NodeStatus::Skipped {
            self.nodes[i].idle_before_skip = last;
        }
        self.hot[i].last = NodeStatus::Skipped;
    }

    /// The status a node had before it was last reset to IDLE (BT.CPP's Groot2 "idle after
    /// X"); meaningful while the node is IDLE. Derived rather than stored at every reset, so
    /// that resets stay plain stores: a status other than IDLE is only ever set together with
    /// `last`, and a reset leaves `last` alone — only a skip overwrites it.
    pub fn idle_from(&self, id: NodeId) -> NodeStatus {
        let i = id.0 as usize;
        match self.hot[i].last {
            NodeStatus::Skipped => self.nodes[i].idle_before_skip,
            s => s,
        }
    }

    /// Call after observers were added or removed, or the inspector's hooks changed: keeps
    /// `watched`, and sends hooked nodes down the guarded tick path (the fast path never
    /// looks at hooks).
    pub fn watch_changed(&mut self) {
        self.watched = !self.observers.is_empty() || self.hooks.transitions;
        if std::mem::take(&mut self.hooks.changed) {
            for (i, h) in self.hot.iter_mut().enumerate() {
                let id = NodeId(i as u32);
                h.guarded =
                    h.has_conditions || h.catch_panics || self.hooks.pre(id) || self.hooks.post(id);
            }
        }
    }

    /// Tell the observers and the recording inspector (called only when `watched`).
    #[inline(never)]
    fn notify(&mut self, id: NodeId, from: NodeStatus, to: NodeStatus, reason: Option<&str>) {
        let rec = &self.nodes[id.0 as usize];
        let t = Transition {
            time: self.clock.now(),
            node: id,
            path: &rec.path,
            name: &rec.name,
            registration_id: &rec.registration_id,
            from,
            to,
            reason,
        };
        for o in self.observers.iter_mut() {
            o.on_transition(&t);
        }
        if self.hooks.transitions
            && let Some(insp) = self.inspector.as_mut()
        {
            insp.on_transition(&t);
        }
    }

    pub fn push_error(&mut self, id: NodeId, reason: &str) {
        self.errors.push(Failure {
            node: self.nodes[id.0 as usize].path.to_string(),
            reason: reason.to_string(),
        });
    }

    // ----- timers -------------------------------------------------------------------------

    pub fn add_timer(&mut self, node: NodeId, deadline: Duration) {
        match self.timers.iter_mut().find(|(n, _)| *n == node) {
            Some(t) => t.1 = deadline,
            None => self.timers.push((node, deadline)),
        }
    }

    pub fn cancel_timers(&mut self, node: NodeId) {
        if !self.timers.is_empty() {
            self.timers.retain(|(n, _)| *n != node);
        }
    }

    /// Whether a node asked to be woken up or a timer expired (and forget it).
    pub fn take_wake_up(&mut self) -> bool {
        if self.wake_up {
            self.wake_up = false;
            return true;
        }
        if self.timers.is_empty() {
            return false;
        }
        let now = self.clock.now();
        let before = self.timers.len();
        self.timers.retain(|(_, t)| *t > now);
        self.timers.len() != before
    }

    /// Sleep up to `max` on the clock, less if a timer expires first or a wake-up is pending.
    pub fn sleep_until_woken(&mut self, max: Duration) {
        if self.wake_up {
            self.wake_up = false;
            return;
        }
        let now = self.clock.now();
        let earliest = self.timers.iter().map(|(_, t)| *t).min();
        let wait = match earliest {
            Some(t) if max.is_zero() || t <= now + max => t.saturating_sub(now),
            _ => max,
        };
        if !wait.is_zero() {
            self.clock.sleep(wait);
        }
        let now = self.clock.now();
        self.timers.retain(|(_, t)| *t > now);
        self.wake_up = false;
    }

    // ----- ports --------------------------------------------------------------------------

    pub fn binding(&self, id: NodeId, port: &str) -> Option<&PortBinding> {
        let rec = &self.nodes[id.0 as usize];
        let idx = rec.port_names.iter().position(|p| *p == port)?;
        rec.ports.get(idx)
    }

    pub fn get_input_value(&self, id: NodeId, port: &str) -> Result<Value, PortError> {
        match self.binding(id, port) {
            None => Err(PortError::NotDeclared { port: port.into() }),
            Some(PortBinding::Unset) => Err(PortError::Unbound { port: port.into() }),
            Some(PortBinding::Literal { raw, value }) => {
                Ok(value.clone().unwrap_or_else(|| Value::Str(raw.clone())))
            }
            Some(PortBinding::Entry { id, key }) => {
                self.blackboard
                    .get(*id)
                    .cloned()
                    .ok_or_else(|| PortError::EntryNotSet {
                        port: port.into(),
                        key: key.to_string(),
                    })
            }
        }
    }

    pub fn get_input<T: PortValue>(&self, id: NodeId, port: &str) -> Result<T, PortError> {
        let conv = |r: Result<T, String>| {
            r.map_err(|reason| PortError::Conversion {
                port: port.into(),
                reason,
            })
        };
        match self.binding(id, port) {
            None => Err(PortError::NotDeclared { port: port.into() }),
            Some(PortBinding::Unset) => Err(PortError::Unbound { port: port.into() }),
            Some(PortBinding::Literal { raw, value }) => conv(match value {
                Some(v) => T::from_value(v),
                None => T::parse(raw),
            }),
            Some(PortBinding::Entry { id, key }) => match self.blackboard.get(*id) {
                Some(v) => conv(T::from_value(v)),
                None => Err(PortError::EntryNotSet {
                    port: port.into(),
                    key: key.to_string(),
                }),
            },
        }
    }

    pub fn set_output(&mut self, id: NodeId, port: &str, v: Value) -> Result<(), PortError> {
        match self.binding(id, port) {
            None => Err(PortError::NotDeclared { port: port.into() }),
            Some(PortBinding::Unset) => Err(PortError::Unbound { port: port.into() }),
            Some(PortBinding::Literal { raw, .. }) => Err(PortError::NotAnEntry {
                port: port.into(),
                value: raw.to_string(),
            }),
            Some(PortBinding::Entry { id, .. }) => {
                let id = *id;
                let v = match (&self.blackboard.entry(id).ty, &v) {
                    (Some(t), Value::Str(s)) if t.strongly_typed && t.name != "std::string" => {
                        t.parse(s).map_err(|reason| PortError::Conversion {
                            port: port.into(),
                            reason,
                        })?
                    }
                    _ => v,
                };
                self.blackboard.set(id, v);
                Ok(())
            }
        }
    }

    // ----- the node table -----------------------------------------------------------------

    pub fn node_path(&self, id: NodeId) -> &str {
        &self.nodes[id.0 as usize].path
    }
    pub fn node_name(&self, id: NodeId) -> &str {
        &self.nodes[id.0 as usize].name
    }
    pub fn node_scope(&self, id: NodeId) -> ScopeId {
        self.nodes[id.0 as usize].scope
    }
}
