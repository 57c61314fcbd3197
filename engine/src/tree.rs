//! A built tree and its tick loop (BT.CPP's `Tree` and `TreeNode::executeTick`).
//!
//! Nodes live in one flat table in depth-first order; children are indices; every port is
//! bound at build time to a literal or a blackboard entry. A tick does no string lookup and
//! no allocation unless a node itself asks for one.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::Duration;

use crate::blackboard::{Blackboard, EntryId, ScopeId};
use crate::clock::Clock;
use crate::error::{NodeError, PortError, TreeError};
use crate::node::{Node, NodeId, NodeKind, TickCtx};
use crate::observer::{Observer, Transition};
use crate::registry::NodeManifest;
use crate::resources::Resources;
use crate::script::CompiledScript;
use crate::status::NodeStatus;
use crate::value::{PortValue, Value};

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

/// Pre-conditions in BT.CPP's evaluation order, and post-conditions.
pub(crate) const PRE_NAMES: [&str; 4] = ["_failureIf", "_successIf", "_skipIf", "_while"];
pub(crate) const POST_NAMES: [&str; 4] = ["_onHalted", "_onFailure", "_onSuccess", "_post"];

#[derive(Clone, Debug, Default)]
pub(crate) struct Conditions {
    pub pre: [Option<CompiledScript>; 4],
    pub post: [Option<CompiledScript>; 4],
}

/// What the tick loop reads for every node, packed together (the rest is in `NodeRecord`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Hot {
    pub status: NodeStatus,
    pub last: NodeStatus,
    /// Decorator or SubTree: a finished child is reset after the tick.
    pub resets_child: bool,
    pub has_conditions: bool,
    pub catch_panics: bool,
    pub first_child: u32,
    pub n_children: u32,
}

pub(crate) struct NodeRecord {
    pub kind: NodeKind,
    pub manifest: Arc<NodeManifest>,
    pub name: Arc<str>,
    pub path: Arc<str>,
    pub parent: Option<NodeId>,
    pub children: Box<[NodeId]>,
    pub ports: Box<[PortBinding]>,
    pub scope: ScopeId,
    pub conditions: Option<Box<Conditions>>,
    pub catch_panics: bool,
    pub depth: u16,
    /// The reason of the node's last failure.
    pub reason: Option<Arc<str>>,
}

/// Why a run failed: the node and its reason.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize)]
pub struct Failure {
    pub node: String,
    pub reason: String,
}

/// A read-only view of one node, for consoles and tests.
#[derive(Clone, Debug)]
pub struct NodeView<'a> {
    pub id: NodeId,
    pub path: &'a str,
    pub name: &'a str,
    pub registration_id: &'a str,
    pub kind: NodeKind,
    pub status: NodeStatus,
    pub last: NodeStatus,
    pub depth: usize,
    pub parent: Option<NodeId>,
    pub long_running: bool,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum TickOption {
    ExactlyOnce,
    OnceUnlessWokenUp,
    WhileRunning,
}

/// A built behaviour tree.
pub struct Tree {
    pub(crate) nodes: Vec<NodeRecord>,
    /// Built by [`Tree::finish`] from `nodes`.
    hot: Vec<Hot>,
    child_ids: Vec<NodeId>,
    pub(crate) behaviors: Vec<Option<Box<dyn Node>>>,
    pub(crate) blackboard: Blackboard,
    pub(crate) clock: Arc<dyn Clock>,
    pub(crate) resources: Resources,
    pub(crate) wake_up: bool,
    timers: Vec<(NodeId, Duration)>,
    observers: Vec<Box<dyn Observer>>,
    /// The failure that explains the last tick: the node, and whether it gave a reason
    /// (kept as an id so that failing is allocation-free; see `last_failure`).
    failure: Option<(NodeId, bool)>,
    failure_view: std::cell::OnceCell<Option<Failure>>,
    /// A reason given with `TickCtx::fail_with` for the FAILURE being returned.
    pub(crate) pending_reason: Option<String>,
    /// Nodes that ended in an error (`Err` from tick: a script error, a bad port value, a
    /// panic) during the last root tick.
    errors: Vec<Failure>,
}

pub(crate) fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    let msg = p
        .downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "unknown panic payload".to_string());
    format!("panicked: {msg}")
}

impl Tree {
    pub(crate) fn new(clock: Arc<dyn Clock>, resources: Resources) -> Self {
        Tree {
            nodes: Vec::new(),
            hot: Vec::new(),
            child_ids: Vec::new(),
            behaviors: Vec::new(),
            blackboard: Blackboard::new(),
            clock,
            resources,
            wake_up: false,
            timers: Vec::new(),
            observers: Vec::new(),
            failure: None,
            failure_view: std::cell::OnceCell::new(),
            pending_reason: None,
            errors: Vec::new(),
        }
    }

    const ROOT: NodeId = NodeId(0);

    /// Pack the per-node data the tick loop needs (called once by the builder).
    pub(crate) fn finish(&mut self) {
        self.hot.clear();
        self.child_ids.clear();
        for n in &self.nodes {
            self.hot.push(Hot {
                status: NodeStatus::Idle,
                last: NodeStatus::Idle,
                resets_child: matches!(n.kind, NodeKind::Decorator | NodeKind::SubTree),
                has_conditions: n.conditions.is_some(),
                catch_panics: n.catch_panics,
                first_child: self.child_ids.len() as u32,
                n_children: n.children.len() as u32,
            });
            self.child_ids.extend_from_slice(&n.children);
        }
    }

    // ----- ticking ------------------------------------------------------------------------

    /// Tick the root once; if a node asked to be woken up (or a timer expired) and the tree is
    /// still RUNNING, tick again right away (BT.CPP's `tickOnce`).
    pub fn tick_once(&mut self) -> NodeStatus {
        self.tick_root(TickOption::OnceUnlessWokenUp, Duration::ZERO)
    }

    /// Tick the root exactly once (BT.CPP's `tickExactlyOnce`).
    pub fn tick_exactly_once(&mut self) -> NodeStatus {
        self.tick_root(TickOption::ExactlyOnce, Duration::ZERO)
    }

    /// Tick until the root is not RUNNING, sleeping `sleep` on the tree's clock between ticks
    /// (woken early by timers and wake-up requests).
    pub fn tick_while_running(&mut self, sleep: Duration) -> NodeStatus {
        self.tick_root(TickOption::WhileRunning, sleep)
    }

    /// Immediate re-ticks one `tick_once` may do. BT.CPP has no bound, so a tree that asks to
    /// be woken up on every tick (`<Repeat num_cycles="-1">` over a synchronous child) never
    /// returns from its `tickOnce`; here `tick_once` returns RUNNING after this many.
    pub const MAX_WAKE_UP_RETICKS: u32 = 10_000;

    fn tick_root(&mut self, opt: TickOption, sleep: Duration) -> NodeStatus {
        if self.nodes.is_empty() {
            return NodeStatus::Failure;
        }
        let mut status = NodeStatus::Idle;
        while status == NodeStatus::Idle
            || (opt == TickOption::WhileRunning && status == NodeStatus::Running)
        {
            status = self.tick_root_node();
            let mut reticks = 0;
            while opt != TickOption::ExactlyOnce
                && status == NodeStatus::Running
                && reticks < Self::MAX_WAKE_UP_RETICKS
                && self.take_wake_up()
            {
                status = self.tick_root_node();
                reticks += 1;
            }
            if status.is_completed() {
                self.reset_status(Self::ROOT);
            }
            if status == NodeStatus::Running && opt == TickOption::WhileRunning {
                self.sleep_until_woken(sleep);
            }
        }
        status
    }

    fn tick_root_node(&mut self) -> NodeStatus {
        self.failure = None;
        self.failure_view = std::cell::OnceCell::new();
        self.errors.clear();
        match catch_unwind(AssertUnwindSafe(|| self.execute_tick(Self::ROOT))) {
            Ok(s) => s,
            Err(p) => {
                // A built-in node panicked (a bug): report it, never take the host down.
                let reason = panic_message(p);
                self.set_status(Self::ROOT, NodeStatus::Failure, Some(reason));
                NodeStatus::Failure
            }
        }
    }

    fn take_wake_up(&mut self) -> bool {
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

    fn sleep_until_woken(&mut self, max: Duration) {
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

    /// Halt the whole tree (every RUNNING node gets `halt`).
    pub fn halt(&mut self) {
        if !self.nodes.is_empty() {
            self.halt_and_reset(Self::ROOT);
        }
    }

    /// Tick one node with its pre- and post-conditions (BT.CPP's `executeTick`).
    pub(crate) fn execute_tick(&mut self, id: NodeId) -> NodeStatus {
        let i = id.0 as usize;
        let mut reason: Option<String> = None;
        let hot = self.hot[i];
        let pre = if hot.has_conditions {
            self.check_pre_conditions(id)
        } else {
            Ok(None)
        };
        let mut status = match pre {
            Ok(Some(s)) => s,
            Err(e) => {
                self.push_error(id, &e);
                reason = Some(e);
                NodeStatus::Failure
            }
            Ok(None) => match self.behaviors[i].take() {
                None => {
                    reason = Some("the node was ticked while it was ticking".into());
                    NodeStatus::Failure
                }
                Some(mut behavior) => {
                    let result = if hot.catch_panics {
                        let mut ctx = TickCtx {
                            tree: self,
                            node: id,
                        };
                        catch_unwind(AssertUnwindSafe(|| behavior.tick(&mut ctx)))
                            .unwrap_or_else(|p| Err(NodeError::new(panic_message(p))))
                    } else {
                        behavior.tick(&mut TickCtx {
                            tree: self,
                            node: id,
                        })
                    };
                    self.behaviors[i] = Some(behavior);
                    let pending = self.pending_reason.take();
                    match result {
                        Ok(NodeStatus::Idle) => {
                            self.push_error(id, "the node returned IDLE");
                            reason = Some("the node returned IDLE".into());
                            NodeStatus::Failure
                        }
                        Ok(NodeStatus::Failure) => {
                            reason = pending;
                            NodeStatus::Failure
                        }
                        Ok(s) => s,
                        Err(e) => {
                            self.push_error(id, &e.reason);
                            reason = Some(e.reason);
                            NodeStatus::Failure
                        }
                    }
                }
            },
        };
        if status.is_completed()
            && hot.has_conditions
            && let Err(e) = self.run_post_conditions(id, status)
        {
            status = NodeStatus::Failure;
            reason = Some(e);
        }
        if status == NodeStatus::Skipped {
            // BT.CPP keeps the stored status (IDLE) and only tells the parent.
            self.hot[i].last = NodeStatus::Skipped;
        } else {
            self.set_status(id, status, reason);
        }
        if hot.resets_child
            && hot.n_children > 0
            && let child = self.child_ids[hot.first_child as usize]
            && self.hot[child.0 as usize].status.is_completed()
        {
            self.reset_status(child);
        }
        status
    }

    fn push_error(&mut self, id: NodeId, reason: &str) {
        self.errors.push(Failure {
            node: self.nodes[id.0 as usize].path.to_string(),
            reason: reason.to_string(),
        });
    }

    /// Nodes that ended in an error during the last root tick (BT.CPP would have thrown an
    /// exception out of the tick for these; here the node fails with the error as reason).
    pub fn last_tick_errors(&self) -> &[Failure] {
        &self.errors
    }

    /// Sleep up to `max` on the tree's clock, woken early by a node's timer or wake-up request
    /// (BT.CPP's `Tree::sleep`).
    pub fn sleep(&mut self, max: Duration) {
        self.sleep_until_woken(max);
    }

    fn check_pre_conditions(&mut self, id: NodeId) -> Result<Option<NodeStatus>, String> {
        let i = id.0 as usize;
        let status = self.hot[i].status;
        let mut halt = false;
        {
            let Some(conds) = self.nodes[i].conditions.as_deref() else {
                return Ok(None);
            };
            for (k, script) in conds.pre.iter().enumerate() {
                let Some(script) = script else { continue };
                if status == NodeStatus::Idle || status == NodeStatus::Skipped {
                    let v = script.eval_bool(&mut self.blackboard)?;
                    match (k, v) {
                        (0, true) => return Ok(Some(NodeStatus::Failure)),
                        (1, true) => return Ok(Some(NodeStatus::Success)),
                        (2, true) => return Ok(Some(NodeStatus::Skipped)),
                        (3, false) => return Ok(Some(NodeStatus::Skipped)),
                        _ => {}
                    }
                } else if status == NodeStatus::Running
                    && k == 3
                    && !script.eval_bool(&mut self.blackboard)?
                {
                    halt = true;
                    break;
                }
            }
        }
        if halt {
            self.halt_node(id);
            return Ok(Some(NodeStatus::Skipped));
        }
        Ok(None)
    }

    fn run_post_conditions(&mut self, id: NodeId, status: NodeStatus) -> Result<(), String> {
        let Some(conds) = self.nodes[id.0 as usize].conditions.as_deref() else {
            return Ok(());
        };
        let which = if status == NodeStatus::Success { 2 } else { 1 };
        for k in [which, 3] {
            if let Some(s) = &conds.post[k] {
                s.eval(&mut self.blackboard)?;
            }
        }
        Ok(())
    }

    /// Call the node's `halt`, cancel its timers, reset it to IDLE and run `_onHalted`.
    pub(crate) fn halt_node(&mut self, id: NodeId) {
        let i = id.0 as usize;
        if let Some(mut behavior) = self.behaviors[i].take() {
            let mut ctx = TickCtx {
                tree: self,
                node: id,
            };
            if ctx.tree.hot[i].catch_panics {
                let _ = catch_unwind(AssertUnwindSafe(|| behavior.halt(&mut ctx)));
            } else {
                behavior.halt(&mut ctx);
            }
            self.behaviors[i] = Some(behavior);
        }
        self.cancel_timers(id);
        self.reset_status(id);
        if let Some(s) = self.nodes[i]
            .conditions
            .as_deref()
            .and_then(|c| c.post[0].as_ref())
        {
            // An error in _onHalted has nowhere to go but the trace of the next failure.
            let _ = s.eval(&mut self.blackboard);
        }
    }

    /// BT.CPP's `haltChild`: halt if RUNNING, then reset to IDLE.
    pub(crate) fn halt_and_reset(&mut self, id: NodeId) {
        if self.hot[id.0 as usize].status == NodeStatus::Running {
            self.halt_node(id);
        }
        self.reset_status(id);
    }

    pub(crate) fn reset_status(&mut self, id: NodeId) {
        let i = id.0 as usize;
        let prev = self.hot[i].status;
        if prev != NodeStatus::Idle {
            self.hot[i].status = NodeStatus::Idle;
            self.notify(id, prev, NodeStatus::Idle, None);
        }
    }

    pub(crate) fn set_status(&mut self, id: NodeId, s: NodeStatus, reason: Option<String>) {
        let i = id.0 as usize;
        let prev = self.hot[i].status;
        self.hot[i].status = s;
        self.hot[i].last = s;
        if s == NodeStatus::Failure {
            self.record_failure(id, reason.as_deref());
            self.nodes[i].reason = reason.as_deref().map(Arc::from);
        }
        if prev != s {
            self.notify(id, prev, s, reason.as_deref());
        }
    }

    #[inline]
    fn record_failure(&mut self, id: NodeId, reason: Option<&str>) {
        let has_reason = self.failure.is_some_and(|(_, r)| r);
        if reason.is_some() {
            self.failure = Some((id, true));
        } else if !has_reason {
            let hot = &self.hot[id.0 as usize];
            if hot.n_children == 0 && !hot.resets_child {
                self.failure = Some((id, false));
            }
        }
    }

    #[inline]
    fn notify(&mut self, id: NodeId, from: NodeStatus, to: NodeStatus, reason: Option<&str>) {
        if self.observers.is_empty() {
            return;
        }
        let rec = &self.nodes[id.0 as usize];
        let t = Transition {
            time: self.clock.now(),
            node: id,
            path: &rec.path,
            name: &rec.name,
            registration_id: &rec.manifest.id,
            from,
            to,
            reason,
        };
        for o in self.observers.iter_mut() {
            o.on_transition(&t);
        }
    }

    pub(crate) fn add_timer(&mut self, node: NodeId, deadline: Duration) {
        match self.timers.iter_mut().find(|(n, _)| *n == node) {
            Some(t) => t.1 = deadline,
            None => self.timers.push((node, deadline)),
        }
    }

    pub(crate) fn cancel_timers(&mut self, node: NodeId) {
        if !self.timers.is_empty() {
            self.timers.retain(|(n, _)| *n != node);
        }
    }

    // ----- ports --------------------------------------------------------------------------

    pub(crate) fn binding(&self, id: NodeId, port: &str) -> Option<&PortBinding> {
        let rec = &self.nodes[id.0 as usize];
        let idx = rec.manifest.ports.iter().position(|p| p.name == port)?;
        rec.ports.get(idx)
    }

    pub(crate) fn get_input_value(&self, id: NodeId, port: &str) -> Result<Value, PortError> {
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

    pub(crate) fn get_input<T: PortValue>(&self, id: NodeId, port: &str) -> Result<T, PortError> {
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

    pub(crate) fn set_output(&mut self, id: NodeId, port: &str, v: Value) -> Result<(), PortError> {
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

    // ----- queries ------------------------------------------------------------------------

    pub(crate) fn node_status(&self, id: NodeId) -> NodeStatus {
        self.hot[id.0 as usize].status
    }
    pub(crate) fn node_path(&self, id: NodeId) -> &str {
        &self.nodes[id.0 as usize].path
    }
    pub(crate) fn node_name(&self, id: NodeId) -> &str {
        &self.nodes[id.0 as usize].name
    }
    pub(crate) fn node_scope(&self, id: NodeId) -> ScopeId {
        self.nodes[id.0 as usize].scope
    }
    pub(crate) fn children(&self, id: NodeId) -> &[NodeId] {
        let h = &self.hot[id.0 as usize];
        &self.child_ids[h.first_child as usize..(h.first_child + h.n_children) as usize]
    }

    /// Status of the root node.
    pub fn root_status(&self) -> NodeStatus {
        self.hot.first().map(|n| n.status).unwrap_or_default()
    }

    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Every node in depth-first order.
    pub fn nodes(&self) -> impl Iterator<Item = NodeView<'_>> {
        self.nodes.iter().enumerate().map(|(i, n)| NodeView {
            id: NodeId(i as u32),
            path: &n.path,
            name: &n.name,
            registration_id: &n.manifest.id,
            kind: n.kind,
            status: self.hot[i].status,
            last: self.hot[i].last,
            depth: n.depth as usize,
            parent: n.parent,
            long_running: n.manifest.long_running,
        })
    }

    /// Find one node by full path, by name, or by registration ID (in that order; a name or ID
    /// must be unique).
    pub fn find(&self, query: &str) -> Result<NodeId, TreeError> {
        if let Some(i) = self.nodes.iter().position(|n| &*n.path == query) {
            return Ok(NodeId(i as u32));
        }
        for by_id in [false, true] {
            let hits: Vec<usize> = (0..self.nodes.len())
                .filter(|&i| {
                    let n = &self.nodes[i];
                    if by_id {
                        n.manifest.id == query
                    } else {
                        &*n.name == query
                    }
                })
                .collect();
            match hits.len() {
                0 => continue,
                1 => return Ok(NodeId(hits[0] as u32)),
                _ => {
                    return Err(TreeError::Ambiguous {
                        query: query.into(),
                        paths: hits
                            .iter()
                            .map(|&i| self.nodes[i].path.to_string())
                            .collect(),
                    });
                }
            }
        }
        Err(TreeError::NoSuchNode {
            query: query.into(),
        })
    }

    /// Current status of a node (see [`find`](Self::find)).
    pub fn status_of(&self, query: &str) -> Result<NodeStatus, TreeError> {
        Ok(self.node_status(self.find(query)?))
    }

    /// The last status a node returned (stays SUCCESS/FAILURE/SKIPPED after the tree resets
    /// it to IDLE) — what scenario expectations check.
    pub fn last_status_of(&self, query: &str) -> Result<NodeStatus, TreeError> {
        Ok(self.hot[self.find(query)?.0 as usize].last)
    }

    /// The reason of a node's last failure, if it gave one.
    pub fn failure_reason_of(&self, id: NodeId) -> Option<&str> {
        self.nodes[id.0 as usize].reason.as_deref()
    }

    /// Why the last tick failed: the failing node with a reason (the latest one), else the
    /// last leaf that returned FAILURE.
    pub fn last_failure(&self) -> Option<&Failure> {
        self.failure_view
            .get_or_init(|| {
                let (id, _) = self.failure?;
                let rec = &self.nodes[id.0 as usize];
                Some(Failure {
                    node: rec.path.to_string(),
                    reason: rec
                        .reason
                        .as_deref()
                        .map(str::to_string)
                        .unwrap_or_else(|| format!("{} returned FAILURE", rec.manifest.id)),
                })
            })
            .as_ref()
    }

    // ----- blackboard and host --------------------------------------------------------------

    pub fn blackboard(&self) -> &Blackboard {
        &self.blackboard
    }

    pub fn blackboard_mut(&mut self) -> &mut Blackboard {
        &mut self.blackboard
    }

    /// Read a root blackboard entry.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.blackboard.get_root(key)
    }

    /// Write a root blackboard entry (a string converts to the entry's declared type).
    pub fn set(&mut self, key: &str, value: impl PortValue) -> Result<(), TreeError> {
        self.blackboard
            .set_root(key, value.into_value())
            .map_err(|reason| TreeError::Blackboard {
                key: key.into(),
                reason,
            })
    }

    /// Subscribe to every status transition.
    pub fn add_observer(&mut self, o: Box<dyn Observer>) {
        self.observers.push(o);
    }

    /// Remove all observers (flushing is up to them).
    pub fn clear_observers(&mut self) -> Vec<Box<dyn Observer>> {
        std::mem::take(&mut self.observers)
    }

    pub fn clock(&self) -> &Arc<dyn Clock> {
        &self.clock
    }

    pub fn resources(&self) -> &Resources {
        &self.resources
    }
}

impl std::fmt::Debug for Tree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Tree({} nodes)", self.nodes.len())
    }
}
