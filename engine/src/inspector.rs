//! A debugger's hold on a running tree, from its tick thread: BT.CPP's pre- and post-tick
//! callbacks (a breakpoint that holds a node, a hook that replaces its result) and fixed points
//! to look at statuses and the blackboard without locking the tick path.
//!
//! The Groot2 server ([`crate::loggers::groot2`]) is one. A tree has at most one
//! ([`Tree::set_inspector`](crate::Tree::set_inspector)). A hooked node takes the tick's
//! guarded path, as a node with conditions does: with no inspector, or none hooking a node,
//! the common tick path is unchanged and a root tick costs one more branch.

use std::time::Duration;

use crate::blackboard::Blackboard;
use crate::node_id::NodeId;
use crate::observer::Transition;
use crate::state::{SubtreeInstance, TreeState};
use crate::status::NodeStatus;

/// Called by the tree it is set on, always from the tick thread.
pub trait Inspector: Send {
    /// Before and after every root tick, and when the host calls [`Tree::inspect`](crate::Tree::inspect) (between
    /// ticks, or while the tree is not ticked): read what it needs from `tree`, change which
    /// nodes are hooked. Should return at once when nothing was asked for.
    fn poll(&mut self, tree: &TreeView<'_>, hooks: &mut Hooks);

    /// A node with a pre-tick hook is about to tick (its status is IDLE or RUNNING and no
    /// precondition decided it): SUCCESS or FAILURE is used instead of ticking it, anything
    /// else ticks it. May block (a breakpoint).
    fn pre_tick(&mut self, tree: &TreeView<'_>, node: NodeId, hooks: &mut Hooks) -> NodeStatus;

    /// A node with a post-tick hook returned `status` (after its post-conditions): SUCCESS or
    /// FAILURE replaces it, anything else keeps it. May block.
    fn post_tick(
        &mut self,
        tree: &TreeView<'_>,
        node: NodeId,
        status: NodeStatus,
        hooks: &mut Hooks,
    ) -> NodeStatus;

    /// Every status transition, while [`Hooks::transitions`] is set.
    fn on_transition(&mut self, _t: &Transition<'_>) {}
}

/// Which nodes an inspector hooks, kept in the tree so the tick path reads plain fields.
#[derive(Clone, Debug, Default)]
pub struct Hooks {
    pre: Vec<bool>,
    post: Vec<bool>,
    /// A node was hooked or unhooked since the tree last looked (it then re-marks which nodes
    /// take the guarded tick path).
    pub(crate) changed: bool,
    /// Send every transition to [`Inspector::on_transition`].
    pub transitions: bool,
}

impl Hooks {
    pub(crate) fn new(nodes: usize) -> Self {
        Hooks {
            pre: vec![false; nodes],
            post: vec![false; nodes],
            changed: true,
            transitions: false,
        }
    }

    /// Hook (or unhook) a node before its tick (`post == false`) or after it.
    pub fn set(&mut self, node: NodeId, post: bool, on: bool) {
        let v = if post { &mut self.post } else { &mut self.pre };
        if let Some(b) = v.get_mut(node.0 as usize)
            && *b != on
        {
            *b = on;
            self.changed = true;
        }
    }

    /// Unhook every node.
    pub fn clear(&mut self) {
        if self.pre.iter().chain(&self.post).any(|&b| b) {
            self.pre.fill(false);
            self.post.fill(false);
            self.changed = true;
        }
    }

    /// Whether `node` has a pre-tick hook.
    #[inline]
    pub fn pre(&self, node: NodeId) -> bool {
        self.pre.get(node.0 as usize).copied().unwrap_or(false)
    }

    /// Whether `node` has a post-tick hook.
    #[inline]
    pub fn post(&self, node: NodeId) -> bool {
        self.post.get(node.0 as usize).copied().unwrap_or(false)
    }
}

/// What an inspector may read of the tree it is set on.
pub struct TreeView<'a> {
    pub(crate) state: &'a TreeState,
}

impl TreeView<'_> {
    pub fn node_count(&self) -> usize {
        self.state.nodes.len()
    }
    pub fn status(&self, id: NodeId) -> NodeStatus {
        self.state.hot[id.0 as usize].status
    }
    /// The status a node was in before it was last reset to IDLE (IDLE if never).
    pub fn idle_from(&self, id: NodeId) -> NodeStatus {
        self.state.idle_from(id)
    }
    /// The last status a node returned (SKIPPED included).
    pub fn last(&self, id: NodeId) -> NodeStatus {
        self.state.hot[id.0 as usize].last
    }
    /// BT.CPP's uid of a node.
    pub fn uid(&self, id: NodeId) -> u16 {
        self.state.nodes[id.0 as usize].uid
    }
    pub fn path(&self, id: NodeId) -> &str {
        &self.state.nodes[id.0 as usize].path
    }
    /// The reason of the node's last failure, if it gave one.
    pub fn reason(&self, id: NodeId) -> Option<&str> {
        self.state.nodes[id.0 as usize].reason.as_deref()
    }
    pub fn blackboard(&self) -> &Blackboard {
        &self.state.blackboard
    }
    pub fn subtrees(&self) -> &[SubtreeInstance] {
        &self.state.subtrees
    }
    /// The tree clock's time.
    pub fn now(&self) -> Duration {
        self.state.clock.now()
    }
}

/// Let the inspector look at the tree.
pub(crate) fn poll(state: &mut TreeState) {
    if let Some(mut insp) = state.inspector.take() {
        let mut hooks = std::mem::take(&mut state.hooks);
        insp.poll(&TreeView { state }, &mut hooks);
        state.hooks = hooks;
        state.inspector = Some(insp);
        state.watch_changed();
    }
}

/// Run a hooked node's pre-tick hook (`post` = None) or post-tick hook (the status it
/// returned).
#[cold]
pub(crate) fn run_hook(state: &mut TreeState, id: NodeId, post: Option<NodeStatus>) -> NodeStatus {
    let Some(mut insp) = state.inspector.take() else {
        return NodeStatus::Skipped;
    };
    let mut hooks = std::mem::take(&mut state.hooks);
    let view = TreeView { state };
    let s = match post {
        None => insp.pre_tick(&view, id, &mut hooks),
        Some(status) => insp.post_tick(&view, id, status, &mut hooks),
    };
    state.hooks = hooks;
    state.inspector = Some(insp);
    state.watch_changed();
    s
}
