//! The built-in nodes of BehaviorTree.CPP 4, one per file, and the one table that registers
//! them.

pub mod actions;
pub mod controls;
pub mod decorators;

use crate::build_context::BuildContext;
use crate::error::NodeError;
use crate::leaf::{ConditionAdapter, StatefulAdapter, SyncAdapter};
use crate::node::Node;
use crate::node_kind::NodeKind;
use crate::port::{PortDef, ScriptCode};
use crate::registry::{ChildCount, Registry};
use crate::status::NodeStatus;
use crate::value::{Queue, Value};

use actions::{
    always_failure::AlwaysFailure, always_success::AlwaysSuccess, script::Script,
    script_condition::ScriptCondition, set_blackboard::SetBlackboard, sleep::Sleep,
    unset_blackboard::UnsetBlackboard, was_entry_updated::WasEntryUpdated,
};
use controls::{
    fallback::Fallback, if_then_else::IfThenElse, parallel::Parallel, parallel_all::ParallelAll,
    reactive_fallback::ReactiveFallback, reactive_sequence::ReactiveSequence, sequence::Sequence,
    sequence_with_memory::SequenceWithMemory, switch::Switch, try_catch::TryCatch,
    while_do_else::WhileDoElse,
};
use decorators::{
    delay::Delay, entry_updated::EntryUpdated, force_failure::ForceFailure,
    force_success::ForceSuccess, inverter::Inverter,
    keep_running_until_failure::KeepRunningUntilFailure, loop_queue::LoopQueue,
    precondition::Precondition, repeat::Repeat, retry_until_successful::RetryUntilSuccessful,
    run_once::RunOnce, subtree::SubTreeNode, timeout::Timeout,
};

type Make = fn(&mut BuildContext<'_>) -> Result<Box<dyn Node>, NodeError>;

/// One row of the registration table.
pub struct Builtin {
    pub id: &'static str,
    pub kind: NodeKind,
    pub children: ChildCount,
    pub ports: fn() -> Vec<PortDef>,
    pub make: Make,
    pub long_running: bool,
    /// One line for node models; the full contract is the type's doc comment.
    pub doc: &'static str,
}

fn none() -> Vec<PortDef> {
    Vec::new()
}

fn boxed<N: Node>(n: N) -> Result<Box<dyn Node>, NodeError> {
    Ok(Box::new(n))
}

fn script_of(b: &BuildContext<'_>, port: &str) -> Result<crate::script::CompiledScript, NodeError> {
    b.script(port)
        .ok_or_else(|| NodeError::new(format!("port \"{port}\" needs a script (it is empty)")))
}

/// A key port (`entry="{x}"` or `entry="x"`) resolved to its entry at build time.
fn key_entry(
    b: &mut BuildContext<'_>,
    port: &str,
) -> Result<crate::blackboard::EntryId, NodeError> {
    if let Some(id) = b.port_entry(port) {
        return Ok(id);
    }
    match b.literal(port).map(str::to_string) {
        Some(k) => Ok(b.entry(&k)),
        None => Err(NodeError::new(format!("port \"{port}\" is not set"))),
    }
}

fn switch_ports(n: usize) -> Vec<PortDef> {
    let mut p = vec![
        PortDef::input::<String>("variable")
            .optional()
            .doc("the value to switch on"),
    ];
    for key in &controls::switch::CASE_KEYS[..n] {
        p.push(
            PortDef::input::<String>(key)
                .optional()
                .doc("a value to compare with"),
        );
    }
    p
}

fn loop_ports<T: crate::value::QueueElement>() -> Vec<PortDef> {
    vec![
        PortDef::inout::<Queue<T>>("queue")
            .doc("the elements to loop over (`1;2;3` or a queue on the blackboard)"),
        PortDef::input::<NodeStatus>("if_empty")
            .default("SUCCESS")
            .doc("status to return if the queue is empty: SUCCESS, FAILURE, SKIPPED"),
        PortDef::output::<T>("value").doc("the element popped from the queue"),
    ]
}

macro_rules! switch_row {
    ($id:literal, $n:literal) => {
        Builtin {
            id: $id,
            kind: NodeKind::Control,
            children: ChildCount::Exactly($n + 1),
            ports: || switch_ports($n),
            make: |b| boxed(Switch::new($n, b.enums().clone())),
            long_running: false,
            doc: "ticks the child of the first case equal to `variable`, else the last child",
        }
    };
}

macro_rules! loop_row {
    ($id:literal, $t:ty) => {
        Builtin {
            id: $id,
            kind: NodeKind::Decorator,
            children: ChildCount::Exactly(1),
            ports: loop_ports::<$t>,
            make: |b| {
                let literal = b.literal("queue").map(str::to_string);
                LoopQueue::<$t>::new(literal.as_deref())
                    .map_err(NodeError::new)
                    .and_then(boxed)
            },
            long_running: false,
            doc: "pops each element of `queue` into `value` and ticks the child for it",
        }
    };
}

/// Every built-in node: the one place that maps XML tags to node types.
pub static BUILTINS: &[Builtin] = &[
    // ----- controls
    Builtin {
        id: "Sequence",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(Sequence::new(false)),
        long_running: false,
        doc: "ticks children in order until one fails; restarts from the first after a failure",
    },
    Builtin {
        id: "AsyncSequence",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(Sequence::new(true)),
        long_running: false,
        doc: "a Sequence that yields (RUNNING + wake-up) after each child that succeeds at once",
    },
    Builtin {
        id: "SequenceWithMemory",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(SequenceWithMemory::default()),
        long_running: false,
        doc: "a Sequence that resumes at the child that failed instead of starting over",
    },
    Builtin {
        id: "ReactiveSequence",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(ReactiveSequence),
        long_running: false,
        doc: "ticks all children from the first every tick; a running child halts the others",
    },
    Builtin {
        id: "Fallback",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(Fallback::new(false)),
        long_running: false,
        doc: "ticks children in order until one succeeds",
    },
    Builtin {
        id: "AsyncFallback",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(Fallback::new(true)),
        long_running: false,
        doc: "a Fallback that yields (RUNNING + wake-up) after each child that fails at once",
    },
    Builtin {
        id: "ReactiveFallback",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: none,
        make: |_| boxed(ReactiveFallback),
        long_running: false,
        doc: "ticks all children from the first every tick until one succeeds",
    },
    Builtin {
        id: "Parallel",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: || {
            vec![
                PortDef::input::<i32>("success_count")
                    .default("-1")
                    .doc("number of children that must succeed (negative: relative to the count)"),
                PortDef::input::<i32>("failure_count")
                    .default("1")
                    .doc("number of children that make it fail (negative: relative to the count)"),
            ]
        },
        make: |_| boxed(Parallel::default()),
        long_running: false,
        doc: "ticks all children each tick until success_count succeed or failure_count fail",
    },
    Builtin {
        id: "ParallelAll",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(1),
        ports: || {
            vec![
                PortDef::input::<i32>("max_failures").default("1").doc(
                    "failures from which the result is FAILURE (negative: relative to the count)",
                ),
            ]
        },
        make: |_| boxed(ParallelAll::default()),
        long_running: false,
        doc: "ticks all children until every one has finished; FAILURE if max_failures failed",
    },
    Builtin {
        id: "IfThenElse",
        kind: NodeKind::Control,
        children: ChildCount::Between(2, 3),
        ports: none,
        make: |_| boxed(IfThenElse::default()),
        long_running: false,
        doc: "if the first child succeeds tick the second, else the third",
    },
    Builtin {
        id: "WhileDoElse",
        kind: NodeKind::Control,
        children: ChildCount::Between(2, 3),
        ports: none,
        make: |_| boxed(WhileDoElse),
        long_running: false,
        doc: "a reactive IfThenElse: the condition is re-checked every tick",
    },
    switch_row!("Switch2", 2),
    switch_row!("Switch3", 3),
    switch_row!("Switch4", 4),
    switch_row!("Switch5", 5),
    switch_row!("Switch6", 6),
    Builtin {
        id: "TryCatch",
        kind: NodeKind::Control,
        children: ChildCount::AtLeast(2),
        ports: || {
            vec![
                PortDef::input::<bool>("catch_on_halt")
                    .default("false")
                    .doc("also run the catch child when halted while the try block runs"),
            ]
        },
        make: |_| boxed(TryCatch::default()),
        long_running: false,
        doc: "runs all but the last child as a Sequence; on failure runs the last one and fails",
    },
    // ----- decorators
    Builtin {
        id: "Inverter",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: none,
        make: |_| boxed(Inverter),
        long_running: false,
        doc: "swaps the child's SUCCESS and FAILURE",
    },
    Builtin {
        id: "ForceSuccess",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: none,
        make: |_| boxed(ForceSuccess),
        long_running: false,
        doc: "SUCCESS whenever the child finishes",
    },
    Builtin {
        id: "ForceFailure",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: none,
        make: |_| boxed(ForceFailure),
        long_running: false,
        doc: "FAILURE whenever the child finishes",
    },
    Builtin {
        id: "Repeat",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![
                PortDef::input::<i32>("num_cycles")
                    .doc("repeat a successful child this many times; -1 for ever"),
            ]
        },
        make: |_| boxed(Repeat::default()),
        long_running: false,
        doc: "ticks the child until it has succeeded num_cycles times; fails when it fails",
    },
    Builtin {
        id: "RetryUntilSuccessful",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![
                PortDef::input::<i32>("num_attempts")
                    .doc("try a failing child this many times; -1 for ever"),
            ]
        },
        make: |_| boxed(RetryUntilSuccessful::default()),
        long_running: false,
        doc: "ticks the child until it succeeds, at most num_attempts times",
    },
    Builtin {
        id: "KeepRunningUntilFailure",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: none,
        make: |_| boxed(KeepRunningUntilFailure),
        long_running: false,
        doc: "RUNNING while the child succeeds; FAILURE when it fails",
    },
    Builtin {
        id: "Timeout",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![
                PortDef::input::<u32>("msec")
                    .doc("after this many milliseconds, halt the child if it is still running"),
            ]
        },
        make: |_| boxed(Timeout::default()),
        long_running: false,
        doc: "halts the child and fails if it runs longer than msec",
    },
    Builtin {
        id: "Delay",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![
                PortDef::input::<u32>("delay_msec")
                    .doc("tick the child after this many milliseconds"),
            ]
        },
        make: |_| boxed(Delay::default()),
        long_running: false,
        doc: "waits delay_msec, then ticks the child",
    },
    Builtin {
        id: "RunOnce",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![PortDef::input::<bool>("then_skip").default("true").doc(
                "if true, skip after the first execution, otherwise return the status the child returned once",
            )]
        },
        make: |_| boxed(RunOnce::default()),
        long_running: false,
        doc: "ticks the child until it finishes once; then SKIPPED or that status",
    },
    Builtin {
        id: "Precondition",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || {
            vec![
                PortDef::input::<ScriptCode>("if").doc("condition (a script)"),
                PortDef::input::<NodeStatus>("else")
                    .default("FAILURE")
                    .doc("status to return if the condition is false"),
            ]
        },
        make: |b| boxed(Precondition::new(script_of(b, "if")?)),
        long_running: false,
        doc: "ticks the child only if the script `if` is true, else returns `else`",
    },
    Builtin {
        id: "SubTree",
        kind: NodeKind::SubTree,
        children: ChildCount::None,
        ports: || {
            vec![
                PortDef::input::<bool>("_autoremap")
                    .default("false")
                    .doc("if true, all the ports with the same name will be remapped"),
            ]
        },
        make: |b| Ok(SubTreeNode::boxed(b.id())),
        long_running: false,
        doc: "runs another tree in its own blackboard scope, with port remapping",
    },
    loop_row!("LoopInt", i32),
    loop_row!("LoopDouble", f64),
    loop_row!("LoopString", String),
    loop_row!("LoopBool", bool),
    Builtin {
        id: "SkipUnlessUpdated",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || vec![PortDef::input::<Value>("entry").doc("entry to check")],
        make: |b| {
            boxed(EntryUpdated::new(
                key_entry(b, "entry")?,
                NodeStatus::Skipped,
            ))
        },
        long_running: false,
        doc: "ticks the child only if `entry` was written since last time, else SKIPPED",
    },
    Builtin {
        id: "WaitValueUpdate",
        kind: NodeKind::Decorator,
        children: ChildCount::Exactly(1),
        ports: || vec![PortDef::input::<Value>("entry").doc("entry to check")],
        make: |b| {
            boxed(EntryUpdated::new(
                key_entry(b, "entry")?,
                NodeStatus::Running,
            ))
        },
        long_running: false,
        doc: "RUNNING until `entry` is written, then ticks the child",
    },
    // ----- actions and conditions
    Builtin {
        id: "AlwaysSuccess",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: none,
        make: |_| Ok(Box::new(SyncAdapter(AlwaysSuccess))),
        long_running: false,
        doc: "returns SUCCESS",
    },
    Builtin {
        id: "AlwaysFailure",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: none,
        make: |_| Ok(Box::new(SyncAdapter(AlwaysFailure))),
        long_running: false,
        doc: "returns FAILURE",
    },
    Builtin {
        id: "Script",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: || {
            vec![PortDef::input::<ScriptCode>("code").doc("piece of code that can be parsed")]
        },
        make: |b| {
            Ok(Box::new(SyncAdapter(Script {
                script: b.script("code"),
            })))
        },
        long_running: false,
        doc: "runs a script and returns SUCCESS",
    },
    Builtin {
        id: "ScriptCondition",
        kind: NodeKind::Condition,
        children: ChildCount::None,
        ports: || {
            vec![
                PortDef::input::<ScriptCode>("code")
                    .doc("piece of code that can be parsed; must return false or true"),
            ]
        },
        make: |b| {
            Ok(Box::new(ConditionAdapter(ScriptCondition {
                script: script_of(b, "code")?,
            })))
        },
        long_running: false,
        doc: "SUCCESS if the script is true, else FAILURE",
    },
    Builtin {
        id: "SetBlackboard",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: || {
            vec![
                PortDef::input::<Value>("value").doc("value to be written into the output_key"),
                PortDef::inout::<String>("output_key")
                    .doc("name of the blackboard entry where the value should be written"),
            ]
        },
        make: |b| {
            let fixed = b.literal("output_key").map(str::to_string);
            let fixed_key = fixed.map(|k| b.entry(&k));
            Ok(Box::new(SyncAdapter(SetBlackboard { fixed_key })))
        },
        long_running: false,
        doc: "writes `value` into the entry named by `output_key`",
    },
    Builtin {
        id: "UnsetBlackboard",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: || vec![PortDef::input::<String>("key").doc("key of the entry to remove")],
        make: |b| {
            let fixed = b.literal("key").map(str::to_string);
            let fixed_key = fixed.map(|k| b.entry(&k));
            Ok(Box::new(SyncAdapter(UnsetBlackboard { fixed_key })))
        },
        long_running: false,
        doc: "removes an entry from the blackboard",
    },
    Builtin {
        id: "Sleep",
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: || vec![PortDef::input::<u32>("msec").doc("how long to wait, in milliseconds")],
        make: |_| Ok(Box::new(StatefulAdapter(Sleep::default()))),
        long_running: true,
        doc: "RUNNING for msec milliseconds (tree clock), then SUCCESS",
    },
    Builtin {
        id: "WasEntryUpdated",
        // BT.CPP's EntryUpdatedAction is a SyncActionNode: an Action in its models.
        kind: NodeKind::Action,
        children: ChildCount::None,
        ports: || vec![PortDef::input::<Value>("entry").doc("entry to check")],
        make: |b| {
            Ok(Box::new(ConditionAdapter(WasEntryUpdated {
                entry: key_entry(b, "entry")?,
                seen: 0,
            })))
        },
        long_running: false,
        doc: "SUCCESS if `entry` was written since this node last looked",
    },
];

impl Registry {
    /// A registry with every built-in node of BT.CPP 4 (the rows of [`BUILTINS`]).
    pub fn new() -> Self {
        let mut r = Self::empty();
        r.set_source("built-in");
        register_builtins(&mut r);
        r.set_source("host");
        r
    }
}

impl Default for Registry {
    fn default() -> Self {
        Self::new()
    }
}

/// Register every row of [`BUILTINS`].
pub fn register_builtins(r: &mut Registry) {
    for b in BUILTINS {
        let make = b.make;
        let m = r
            .register_node(b.id, b.kind, (b.ports)(), make)
            .expect("built-in IDs are unique");
        m.children = b.children;
        m.long_running = b.long_running;
        m.description = b.doc.to_string();
    }
}
