//! A built tree as the host drives it (BT.CPP's `Tree`): the tick loops, halting, queries of
//! nodes and the root blackboard, observers, and a console view of the statuses.
//!
//! The state lives in `state.rs`, one tick in `node.rs`. A tick does no string lookup and no
//! allocation unless a node itself asks for one.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::Duration;

use crate::blackboard::Blackboard;
use crate::clock::Clock;
use crate::error::{TreeError, panic_message};
use crate::inspector::{self, Hooks, Inspector, TreeView};
use crate::node::{Node, execute_tick, halt_and_reset};
use crate::node_id::NodeId;
use crate::node_kind::NodeKind;
use crate::observer::Observer;
use crate::resources::Resources;
use crate::state::TreeState;
pub use crate::state::{Failure, SubtreeInstance};
use crate::status::NodeStatus;
use crate::value::{PortValue, Value};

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
    state: TreeState,
    /// One per node, in the order of the node table.
    behaviors: Vec<Box<dyn Node>>,
    failure_view: std::cell::OnceCell<Option<Failure>>,
}

impl Tree {
    /// A tree of the builder's state and one behaviour per node (`TreeBuilder` only).
    pub(crate) fn from_parts(mut state: TreeState, behaviors: Vec<Box<dyn Node>>) -> Self {
        debug_assert_eq!(state.nodes.len(), behaviors.len());
        state.finish();
        Tree {
            state,
            behaviors,
            failure_view: std::cell::OnceCell::new(),
        }
    }

    const ROOT: NodeId = NodeId(0);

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
        if self.behaviors.is_empty() {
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
                && self.state.take_wake_up()
            {
                status = self.tick_root_node();
                reticks += 1;
            }
            if status.is_completed() {
                self.state.reset_status(Self::ROOT);
            }
            if status == NodeStatus::Running && opt == TickOption::WhileRunning {
                self.state.sleep_until_woken(sleep);
            }
        }
        status
    }

    fn tick_root_node(&mut self) -> NodeStatus {
        self.state.failed_with_reason = None;
        self.state.failed_leaf = None;
        self.failure_view = std::cell::OnceCell::new();
        self.state.errors.clear();
        if self.state.inspector.is_some() {
            inspector::poll(&mut self.state);
        }
        let status = self.tick_root_once();
        if self.state.inspector.is_some() {
            inspector::poll(&mut self.state);
        }
        status
    }

    fn tick_root_once(&mut self) -> NodeStatus {
        let Tree {
            state, behaviors, ..
        } = self;
        match catch_unwind(AssertUnwindSafe(|| {
            execute_tick(state, behaviors, 0, Self::ROOT)
        })) {
            Ok(s) => s,
            Err(p) => {
                // A built-in node panicked (a bug): report it, never take the host down.
                let reason = panic_message(p);
                self.state
                    .set_status(Self::ROOT, NodeStatus::Failure, Some(&reason));
                NodeStatus::Failure
            }
        }
    }

    /// Let the inspector look at the tree now (the tree does it before and after every root
    /// tick; a host that stops ticking but keeps a debugger connected calls it now and then).
    pub fn inspect(&mut self) {
        inspector::poll(&mut self.state);
    }

    /// Set the tree's inspector (replacing any), e.g. a Groot2 server.
    pub fn set_inspector(&mut self, insp: Box<dyn Inspector>) {
        self.state.hooks = Hooks::new(self.state.nodes.len());
        self.state.inspector = Some(insp);
        self.state.watch_changed();
        self.inspect();
    }

    /// Remove the inspector; every hook goes with it.
    pub fn take_inspector(&mut self) -> Option<Box<dyn Inspector>> {
        self.state.hooks.clear();
        self.state.hooks.transitions = false;
        self.state.watch_changed();
        self.state.hooks = Hooks::default();
        self.state.inspector.take()
    }

    /// What an inspector sees of the tree: statuses, uids, blackboards, subtree instances.
    pub fn view(&self) -> TreeView<'_> {
        TreeView { state: &self.state }
    }

    pub(crate) fn state(&self) -> &TreeState {
        &self.state
    }

    /// BT.CPP's uid of a node (what Groot2 and `.btlog` files name nodes by).
    pub fn uid(&self, id: NodeId) -> u16 {
        self.state.nodes[id.0 as usize].uid
    }

    /// The instances of `<BehaviorTree>`s the tree is made of: the main tree first.
    pub fn subtrees(&self) -> &[SubtreeInstance] {
        &self.state.subtrees
    }

    /// Halt the whole tree (every RUNNING node gets `halt`).
    pub fn halt(&mut self) {
        if !self.behaviors.is_empty() {
            halt_and_reset(&mut self.state, &mut self.behaviors, 0, Self::ROOT);
        }
    }

    /// Nodes that ended in an error during the last root tick (BT.CPP would have thrown an
    /// exception out of the tick for these; here the node fails with the error as reason).
    pub fn last_tick_errors(&self) -> &[Failure] {
        &self.state.errors
    }

    /// Sleep up to `max` on the tree's clock, woken early by a node's timer or wake-up request
    /// (BT.CPP's `Tree::sleep`).
    pub fn sleep(&mut self, max: Duration) {
        self.state.sleep_until_woken(max);
    }

    // ----- queries ------------------------------------------------------------------------

    /// Status of the root node.
    pub fn root_status(&self) -> NodeStatus {
        self.state.hot.first().map(|n| n.status).unwrap_or_default()
    }

    pub fn node_count(&self) -> usize {
        self.state.nodes.len()
    }

    /// Every node in depth-first order.
    pub fn nodes(&self) -> impl Iterator<Item = NodeView<'_>> {
        let hot = &self.state.hot;
        self.state
            .nodes
            .iter()
            .enumerate()
            .map(move |(i, n)| NodeView {
                id: NodeId(i as u32),
                path: &n.path,
                name: &n.name,
                registration_id: &n.registration_id,
                kind: n.kind,
                status: hot[i].status,
                last: hot[i].last,
                depth: n.depth as usize,
                parent: n.parent,
                long_running: n.long_running,
            })
    }

    /// Find one node by full path, by name, or by registration ID (in that order; a name or ID
    /// must be unique).
    pub fn find(&self, query: &str) -> Result<NodeId, TreeError> {
        let nodes = &self.state.nodes;
        if let Some(i) = nodes.iter().position(|n| &*n.path == query) {
            return Ok(NodeId(i as u32));
        }
        for by_id in [false, true] {
            let hits: Vec<usize> = (0..nodes.len())
                .filter(|&i| {
                    let n = &nodes[i];
                    if by_id {
                        &*n.registration_id == query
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
                        paths: hits.iter().map(|&i| nodes[i].path.to_string()).collect(),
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
        Ok(self.state.node_status(self.find(query)?))
    }

    /// The last status a node returned (stays SUCCESS/FAILURE/SKIPPED after the tree resets
    /// it to IDLE) — what scenario expectations check.
    pub fn last_status_of(&self, query: &str) -> Result<NodeStatus, TreeError> {
        Ok(self.state.hot[self.find(query)?.0 as usize].last)
    }

    /// The reason of a node's last failure, if it gave one.
    pub fn failure_reason_of(&self, id: NodeId) -> Option<&str> {
        self.state.nodes[id.0 as usize].reason.as_deref()
    }

    /// Why the last tick failed: the failing node with a reason (the latest one), else the
    /// last leaf that returned FAILURE.
    pub fn last_failure(&self) -> Option<&Failure> {
        self.failure_view
            .get_or_init(|| {
                let id = self.state.failed_with_reason.or(self.state.failed_leaf)?;
                let rec = &self.state.nodes[id.0 as usize];
                Some(Failure {
                    node: rec.path.to_string(),
                    reason: rec
                        .reason
                        .as_deref()
                        .map(str::to_string)
                        .unwrap_or_else(|| format!("{} returned FAILURE", rec.registration_id)),
                })
            })
            .as_ref()
    }

    // ----- blackboard and host --------------------------------------------------------------

    pub fn blackboard(&self) -> &Blackboard {
        &self.state.blackboard
    }

    pub fn blackboard_mut(&mut self) -> &mut Blackboard {
        &mut self.state.blackboard
    }

    /// Read a root blackboard entry.
    pub fn get(&self, key: &str) -> Option<&Value> {
        self.state.blackboard.get_root(key)
    }

    /// Write a root blackboard entry (a string converts to the entry's declared type).
    pub fn set(&mut self, key: &str, value: impl PortValue) -> Result<(), TreeError> {
        self.state
            .blackboard
            .set_root(key, value.into_value())
            .map_err(|reason| TreeError::Blackboard {
                key: key.into(),
                reason,
            })
    }

    /// Subscribe to every status transition.
    pub fn add_observer(&mut self, o: Box<dyn Observer>) {
        self.state.observers.push(o);
        self.state.watch_changed();
    }

    /// Remove all observers (flushing is up to them).
    pub fn clear_observers(&mut self) -> Vec<Box<dyn Observer>> {
        let taken = std::mem::take(&mut self.state.observers);
        self.state.watch_changed();
        taken
    }

    pub fn clock(&self) -> &Arc<dyn Clock> {
        &self.state.clock
    }

    pub fn resources(&self) -> &Resources {
        &self.state.resources
    }
}

impl std::fmt::Debug for Tree {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Tree({} nodes)", self.state.nodes.len())
    }
}

/// The tree drawn with each node's current status, one node a line:
///
/// ```text
/// [RUNNING ] Sequence "root"
/// [SUCCESS ]   AlwaysSuccess
/// [RUNNING ]   Sleep "wait" (long-running)
/// ```
pub fn status_view(tree: &Tree) -> String {
    let mut out = String::new();
    for n in tree.nodes() {
        let shown = if n.status == NodeStatus::Idle && n.last != NodeStatus::Idle {
            format!("{:<8}", n.last.as_str().to_lowercase())
        } else {
            format!("{:<8}", n.status.as_str())
        };
        let name = if n.name == n.registration_id {
            String::new()
        } else {
            format!(" \"{}\"", n.name)
        };
        let long = if n.long_running {
            " (long-running)"
        } else {
            ""
        };
        out.push_str(&format!(
            "[{shown}] {}{}{name}{long}\n",
            "  ".repeat(n.depth),
            n.registration_id
        ));
    }
    out
}
