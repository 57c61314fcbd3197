//! The run-time interface of a node and one tick: the [`Node`] trait, the [`TickCtx`] a node
//! ticks with, and BT.CPP's `executeTick` (pre- and post-conditions, status bookkeeping,
//! halting).
//!
//! They share a file because they call each other: a control's `tick` ticks its children
//! through its `TickCtx`, which runs `executeTick` on them, which calls their `tick`. Leaves
//! implement the simpler traits of [`crate::leaf`]; the host drives a whole tree through
//! [`crate::Tree`].
//!
//! Behaviours are kept in a table parallel to the node table (depth-first order, so a node's
//! descendants follow it): a node ticks with its own behaviour borrowed from the front of the
//! table and the rest — where all its children are — lent to its `TickCtx`.

use std::any::Any;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::Arc;
use std::time::Duration;

use crate::binding::PortBinding;
use crate::blackboard::{Blackboard, EntryId};
use crate::conditions::Pre;
use crate::error::{NodeError, PortError, panic_message};
use crate::node_id::NodeId;
use crate::script::CompiledScript;
use crate::state::TreeState;
use crate::status::NodeStatus;
use crate::value::{CustomPortType, PortValue, Value};

/// What a tick returns: a status, or a failure with its reason (the node becomes FAILURE and
/// the reason goes to the trace and the report).
pub type TickResult = Result<NodeStatus, NodeError>;

/// The run-time interface of every node.
pub trait Node: Send + 'static {
    /// Advance the node; called by the parent's tick.
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult;

    /// Stop a RUNNING node and its children. The engine resets the node's status to IDLE and
    /// runs its `_onHalted` script afterwards. The default halts all children.
    fn halt(&mut self, ctx: &mut TickCtx<'_>) {
        ctx.reset_children();
    }
}

/// Node `id`'s behaviour and the behaviours after it (its descendants' among them), from the
/// behaviours of the nodes `base..`.
#[inline(always)]
fn split(
    behaviors: &mut [Box<dyn Node>],
    base: u32,
    id: NodeId,
) -> (&mut Box<dyn Node>, &mut [Box<dyn Node>]) {
    behaviors[(id.0 - base) as usize..]
        .split_first_mut()
        .expect("a node ticks only its descendants")
}

/// Tick one node with its pre- and post-conditions (BT.CPP's `executeTick`); `behaviors`
/// are those of the nodes `base..`.
///
/// Inlined into every control's loop (through [`TickCtx::tick_child`]): the common case —
/// no conditions, a plain status — is a few dozen instructions around the node's `tick`.
#[inline(always)]
pub(crate) fn execute_tick(
    state: &mut TreeState,
    behaviors: &mut [Box<dyn Node>],
    base: u32,
    id: NodeId,
) -> NodeStatus {
    let h = &state.hot[id.0 as usize];
    if h.guarded {
        return execute_tick_guarded(state, behaviors, base, id);
    }
    let (first_child, n_children, resets_child) = (h.first_child, h.n_children, h.resets_child);
    let (behavior, below) = split(behaviors, base, id);
    let result = behavior.tick(&mut TickCtx {
        state,
        below,
        node: id,
        first_child,
        n_children,
    });
    match result {
        // The common case, kept short: a status, no reason.
        Ok(s @ (NodeStatus::Success | NodeStatus::Failure | NodeStatus::Running))
            if state.pending_reason.is_none() =>
        {
            state.set_status(id, s, None);
            if resets_child && n_children > 0 {
                reset_finished_child(state, first_child);
            }
            s
        }
        other => {
            let (status, reason) = outcome(state, id, other);
            finish_tick(state, id, status, reason)
        }
    }
}

/// [`execute_tick`] of a node with conditions, one whose panics must be caught, or one an
/// inspector hooks.
#[inline(never)]
fn execute_tick_guarded(
    state: &mut TreeState,
    behaviors: &mut [Box<dyn Node>],
    base: u32,
    id: NodeId,
) -> NodeStatus {
    let i = id.0 as usize;
    let hot = state.hot[i];
    let pre = if hot.has_conditions
        && let Some(c) = state.nodes[i].conditions.as_deref()
    {
        c.check_pre(hot.status, &mut state.blackboard)
    } else {
        Ok(Pre::Tick)
    };
    let (mut status, mut reason) = match pre {
        Ok(Pre::Return(s)) => (s, None),
        Ok(Pre::HaltAndSkip) => {
            halt_node(state, behaviors, base, id);
            (NodeStatus::Skipped, None)
        }
        Err(e) => {
            state.push_error(id, &e);
            (NodeStatus::Failure, Some(e))
        }
        // A pre-tick hook (a breakpoint, a replacement) may answer in the node's place.
        Ok(Pre::Tick)
            if state.hooks.pre(id)
                && !hot.status.is_completed()
                && let s = crate::inspector::run_hook(state, id, None)
                && s.is_completed() =>
        {
            (s, None)
        }
        Ok(Pre::Tick) => {
            let (behavior, below) = split(behaviors, base, id);
            let mut ctx = TickCtx {
                state,
                below,
                node: id,
                first_child: hot.first_child,
                n_children: hot.n_children,
            };
            let result = if hot.catch_panics {
                catch_unwind(AssertUnwindSafe(|| behavior.tick(&mut ctx)))
                    .unwrap_or_else(|p| Err(NodeError::new(panic_message(p))))
            } else {
                behavior.tick(&mut ctx)
            };
            outcome(state, id, result)
        }
    };
    if status.is_completed()
        && hot.has_conditions
        && let Some(c) = state.nodes[i].conditions.as_deref()
        && let Err(e) = c.run_post(status, &mut state.blackboard)
    {
        status = NodeStatus::Failure;
        reason = Some(e);
    }
    if state.hooks.post(id) {
        let s = crate::inspector::run_hook(state, id, Some(status));
        if s.is_completed() {
            status = s;
        }
    }
    finish_tick(state, id, status, reason)
}

/// The status a tick's result stands for, and the failure's reason: an error or IDLE is a
/// FAILURE (and an error of the tick); a FAILURE takes the reason given with `fail_with`.
fn outcome(state: &mut TreeState, id: NodeId, result: TickResult) -> (NodeStatus, Option<String>) {
    match result {
        Ok(NodeStatus::Failure) => (NodeStatus::Failure, state.pending_reason.take()),
        Ok(NodeStatus::Idle) => {
            state.pending_reason = None;
            state.push_error(id, "the node returned IDLE");
            (NodeStatus::Failure, Some("the node returned IDLE".into()))
        }
        Ok(s) => {
            state.pending_reason = None;
            (s, None)
        }
        Err(e) => {
            state.pending_reason = None;
            state.push_error(id, &e.reason);
            (NodeStatus::Failure, Some(e.reason))
        }
    }
}

/// Store the status the node returned and reset a decorator's finished child.
#[inline(never)]
fn finish_tick(
    state: &mut TreeState,
    id: NodeId,
    status: NodeStatus,
    reason: Option<String>,
) -> NodeStatus {
    if status == NodeStatus::Skipped {
        state.set_skipped(id);
    } else {
        state.set_status(id, status, reason.as_deref());
    }
    let h = &state.hot[id.0 as usize];
    if h.resets_child && h.n_children > 0 {
        reset_finished_child(state, h.first_child);
    }
    status
}

/// A decorator (or SubTree) resets its child — `child_ids[first_child]` — once that finished
/// (BT.CPP's `DecoratorNode::executeTick`).
#[inline]
fn reset_finished_child(state: &mut TreeState, first_child: u32) {
    let child = state.child_ids[first_child as usize];
    if state.hot[child.0 as usize].status.is_completed() {
        state.reset_status(child);
    }
}

/// Call the node's `halt`, cancel its timers, reset it to IDLE and run `_onHalted`.
#[inline(never)]
pub(crate) fn halt_node(
    state: &mut TreeState,
    behaviors: &mut [Box<dyn Node>],
    base: u32,
    id: NodeId,
) {
    let i = id.0 as usize;
    let hot = state.hot[i];
    let (behavior, below) = split(behaviors, base, id);
    let mut ctx = TickCtx {
        state,
        below,
        node: id,
        first_child: hot.first_child,
        n_children: hot.n_children,
    };
    if hot.catch_panics {
        let _ = catch_unwind(AssertUnwindSafe(|| behavior.halt(&mut ctx)));
    } else {
        behavior.halt(&mut ctx);
    }
    state.cancel_timers(id);
    state.reset_status(id);
    if hot.has_conditions
        && let Some(c) = state.nodes[i].conditions.as_deref()
    {
        c.run_on_halted(&mut state.blackboard);
    }
}

/// BT.CPP's `haltChild`: halt if RUNNING, then reset to IDLE.
#[inline]
pub(crate) fn halt_and_reset(
    state: &mut TreeState,
    behaviors: &mut [Box<dyn Node>],
    base: u32,
    id: NodeId,
) {
    if state.hot[id.0 as usize].status == NodeStatus::Running {
        halt_node(state, behaviors, base, id);
    }
    state.reset_status(id);
}

/// What a node sees while it ticks or halts: its ports, its children, the clock, the
/// resources. Created by the engine for each call.
pub struct TickCtx<'a> {
    pub(crate) state: &'a mut TreeState,
    /// The behaviours of the nodes after this one (`node + 1..`): its descendants' among them.
    below: &'a mut [Box<dyn Node>],
    node: NodeId,
    /// This node's children: `state.child_ids[first_child..][..n_children]`.
    first_child: u32,
    n_children: u32,
}

impl TickCtx<'_> {
    /// This node's id.
    pub fn node(&self) -> NodeId {
        self.node
    }

    /// This node's stored status (IDLE on the first tick, RUNNING while it runs).
    #[inline]
    pub fn status(&self) -> NodeStatus {
        self.state.node_status(self.node)
    }

    /// Set this node's status now (controls set RUNNING before ticking children, so the trace
    /// shows parents start first, as in BT.CPP).
    #[inline]
    pub fn set_status(&mut self, s: NodeStatus) {
        self.state.set_status(self.node, s, None);
    }

    pub fn path(&self) -> &str {
        self.state.node_path(self.node)
    }

    pub fn name(&self) -> &str {
        self.state.node_name(self.node)
    }

    /// Read an input port as `T`: a literal converted from text, or the value of the
    /// blackboard entry the port is connected to.
    pub fn get_input<T: PortValue>(&self, port: &str) -> Result<T, PortError> {
        self.state.get_input(self.node, port)
    }

    /// Like [`get_input`](Self::get_input), but `None` when the port is not set at all.
    pub fn get_input_opt<T: PortValue>(&self, port: &str) -> Result<Option<T>, PortError> {
        match self.state.get_input::<T>(self.node, port) {
            Ok(v) => Ok(Some(v)),
            Err(PortError::Unbound { .. }) => Ok(None),
            Err(e) => Err(e),
        }
    }

    /// The raw value behind an input port (no conversion).
    pub fn get_input_value(&self, port: &str) -> Result<Value, PortError> {
        self.state.get_input_value(self.node, port)
    }

    /// A shared custom value without cloning it.
    pub fn get_input_arc<T: CustomPortType>(&self, port: &str) -> Result<Arc<T>, PortError> {
        let v = self.state.get_input_value(self.node, port)?;
        match &v {
            Value::Custom(c) => c.downcast::<T>().ok_or_else(|| PortError::Conversion {
                port: port.to_string(),
                reason: format!("holds a {}, not a {}", c.type_name(), T::TYPE_NAME),
            }),
            other => T::from_value(other)
                .map(Arc::new)
                .map_err(|reason| PortError::Conversion {
                    port: port.to_string(),
                    reason,
                }),
        }
    }

    /// Write an output port (it must be connected to a blackboard entry).
    pub fn set_output<T: PortValue>(&mut self, port: &str, value: T) -> Result<(), PortError> {
        self.state.set_output(self.node, port, value.into_value())
    }

    /// The entry a port is connected to, if any.
    pub fn port_entry(&self, port: &str) -> Option<EntryId> {
        match self.state.binding(self.node, port)? {
            PortBinding::Entry { id, .. } => Some(*id),
            _ => None,
        }
    }

    /// The literal a port was given in the tree, if any.
    pub fn port_literal(&self, port: &str) -> Option<&str> {
        match self.state.binding(self.node, port)? {
            PortBinding::Literal { raw, .. } => Some(raw),
            _ => None,
        }
    }

    /// Read a blackboard entry directly.
    pub fn entry(&self, id: EntryId) -> Option<&Value> {
        self.state.blackboard.get(id)
    }

    /// Write a blackboard entry directly.
    pub fn set_entry(&mut self, id: EntryId, v: Value) {
        self.state.blackboard.set(id, v);
    }

    /// This node's blackboard scope.
    pub fn scope(&self) -> crate::blackboard::ScopeId {
        self.state.node_scope(self.node)
    }

    /// The entry a key names in this node's scope (resolved now; created if needed).
    pub fn resolve_entry(&mut self, key: &str) -> EntryId {
        let scope = self.state.node_scope(self.node);
        self.state.blackboard.resolve(scope, key)
    }

    pub fn blackboard(&mut self) -> &mut Blackboard {
        &mut self.state.blackboard
    }

    /// Run a bound script.
    pub fn eval(&mut self, script: &CompiledScript) -> Result<Option<Value>, NodeError> {
        script
            .eval(&mut self.state.blackboard)
            .map_err(NodeError::new)
    }

    /// Run a bound script and read its value as a boolean.
    pub fn eval_bool(&mut self, script: &CompiledScript) -> Result<bool, NodeError> {
        script
            .eval_bool(&mut self.state.blackboard)
            .map_err(NodeError::new)
    }

    /// The tree clock's time.
    pub fn now(&self) -> Duration {
        self.state.clock.now()
    }

    /// Ask the tree to tick again as soon as `deadline` passes (a timer, on the tree clock).
    pub fn wake_at(&mut self, deadline: Duration) {
        self.state.add_timer(self.node, deadline);
    }

    /// Cancel this node's timers.
    pub fn cancel_timers(&mut self) {
        self.state.cancel_timers(self.node);
    }

    /// Ask the tree to tick again right away (BT.CPP's `emitWakeUpSignal`).
    pub fn emit_wake_up(&mut self) {
        self.state.wake_up = true;
    }

    /// A host resource.
    pub fn resource<T: Any + Send + Sync>(&self) -> Option<Arc<T>> {
        self.state.resources.get::<T>()
    }

    /// An error to return from `tick` (`return Err(ctx.fail("why"))`): the node fails with
    /// this reason. Use it for errors — broken input, a fault; for an ordinary "no" use
    /// [`fail_with`](Self::fail_with).
    pub fn fail(&self, reason: impl Into<String>) -> NodeError {
        NodeError::new(reason)
    }

    /// Return FAILURE with a reason for the trace (`return ctx.fail_with("no grasp found")`).
    pub fn fail_with(&mut self, reason: impl Into<String>) -> TickResult {
        self.state.pending_reason = Some(reason.into());
        Ok(NodeStatus::Failure)
    }

    #[inline]
    pub fn children_count(&self) -> usize {
        self.n_children as usize
    }

    #[inline]
    pub fn child(&self, i: usize) -> NodeId {
        assert!(
            i < self.n_children as usize,
            "child {i} of a node with fewer children"
        );
        self.state.child_ids[self.first_child as usize + i]
    }

    #[inline]
    pub fn child_status(&self, i: usize) -> NodeStatus {
        self.state.node_status(self.child(i))
    }

    /// Tick child `i` (with its pre/post conditions) and return what it returned.
    #[inline(always)]
    pub fn tick_child(&mut self, i: usize) -> NodeStatus {
        let c = self.child(i);
        execute_tick(self.state, self.below, self.node.0 + 1, c)
    }

    /// Halt child `i` if it is RUNNING, then reset it to IDLE (BT.CPP's `haltChild`).
    #[inline]
    pub fn halt_child(&mut self, i: usize) {
        let c = self.child(i);
        halt_and_reset(self.state, self.below, self.node.0 + 1, c);
    }

    /// Halt and reset children `from..` .
    #[inline]
    pub fn halt_children_from(&mut self, from: usize) {
        let n = self.n_children as usize;
        if from >= n {
            return;
        }
        let first = self.first_child as usize;
        if n - from == 1 {
            // A decorator's child, a control's last: no loop.
            let c = self.state.child_ids[first + from];
            halt_and_reset(self.state, self.below, self.node.0 + 1, c);
        } else {
            self.halt_range(first + from..first + n);
        }
    }

    /// Halt and reset the nodes `child_ids[range]`.
    #[inline(never)]
    fn halt_range(&mut self, range: std::ops::Range<usize>) {
        if self.state.reset_if_none_running(range.clone()) {
            return;
        }
        for k in range {
            let c = self.state.child_ids[k];
            halt_and_reset(self.state, self.below, self.node.0 + 1, c);
        }
    }

    /// Halt every RUNNING child and reset all to IDLE (BT.CPP's `resetChildren`).
    #[inline]
    pub fn reset_children(&mut self) {
        self.halt_children_from(0);
    }

    /// Reset a finished child to IDLE without halting it.
    pub fn reset_child_status(&mut self, i: usize) {
        let c = self.child(i);
        self.state.reset_status(c);
    }
}
