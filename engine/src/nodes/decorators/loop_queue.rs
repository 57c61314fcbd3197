//! LoopInt, LoopDouble, LoopString, LoopBool.

use std::collections::VecDeque;
use std::marker::PhantomData;
use std::sync::{Arc, Mutex};

use crate::node::{Node, TickCtx, TickResult};
use crate::status::NodeStatus;
use crate::value::{Queue, QueueElement, SharedQueue, Value};

/// Pops one element of `queue` into `value` and ticks the child, once per element, until
/// the queue is empty; then returns `if_empty`. The queue is a `;`-separated literal
/// (`"1;2;3"`, copied each time the loop starts) or a blackboard entry holding a queue, which
/// is consumed in place (as BT.CPP's shared deque).
///
/// - child FAILURE → FAILURE; child SUCCESS → RUNNING (next element next tick); child
///   RUNNING → RUNNING (no pop until it finishes);
/// - queue empty when an element is needed → `if_empty` (SUCCESS by default).
///
/// Halt: halts the child. Ports: `queue` (inout, required), `if_empty` (status, default
/// SUCCESS), `value` (out).
///
/// ```xml
/// <LoopDouble queue="0.1;0.2;0.3" value="{step_m}"><Pull distance_m="{step_m}"/></LoopDouble>
/// ```
pub struct LoopQueue<T> {
    static_queue: Option<Vec<Value>>,
    current: Option<SharedQueue>,
    child_running: bool,
    _t: PhantomData<fn() -> T>,
}

impl<T: QueueElement> LoopQueue<T> {
    /// `literal`: the queue literal written in the tree, if any.
    pub fn new(literal: Option<&str>) -> Result<Self, String> {
        let static_queue = match literal {
            Some(s) => {
                let q = <Queue<T> as crate::value::PortValue>::parse(s)?;
                let items: Vec<Value> = q
                    .shared
                    .lock()
                    .unwrap_or_else(|e| e.into_inner())
                    .iter()
                    .cloned()
                    .collect();
                Some(items)
            }
            None => None,
        };
        Ok(LoopQueue {
            static_queue,
            current: None,
            child_running: false,
            _t: PhantomData,
        })
    }
}

impl<T: QueueElement> Node for LoopQueue<T> {
    fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
        let mut popped = false;
        if ctx.status() == NodeStatus::Idle {
            self.child_running = false;
            self.current = self
                .static_queue
                .as_ref()
                .map(|items| Arc::new(Mutex::new(items.iter().cloned().collect::<VecDeque<_>>())));
        }
        if !self.child_running {
            if self.static_queue.is_none() {
                match ctx.get_input_value("queue") {
                    Ok(Value::Queue(q)) => self.current = Some(q),
                    Ok(Value::Str(s)) if self.current.is_none() => {
                        let q = <Queue<T> as crate::value::PortValue>::parse(&s)
                            .map_err(|e| ctx.fail(format!("port \"queue\": {e}")))?;
                        self.current = Some(q.shared);
                    }
                    Ok(Value::Str(_)) => {}
                    Ok(other) => {
                        return Err(ctx.fail(format!(
                            "port \"queue\" holds a {}, not a queue",
                            other.type_name()
                        )));
                    }
                    Err(_) => {}
                }
            }
            let front = self
                .current
                .as_ref()
                .and_then(|q| q.lock().unwrap_or_else(|e| e.into_inner()).pop_front());
            if let Some(v) = front {
                popped = true;
                let v = T::from_value(&v).map_err(|e| ctx.fail(format!("queue element: {e}")))?;
                // BT.CPP ignores an unconnected `value` port.
                let _ = ctx.set_output("value", v);
            }
        }
        if !popped && !self.child_running {
            return Ok(ctx.get_input("if_empty")?);
        }
        if ctx.status() == NodeStatus::Idle {
            ctx.set_status(NodeStatus::Running);
        }
        let s = ctx.tick_child(0);
        self.child_running = s == NodeStatus::Running;
        if s.is_completed() {
            ctx.reset_children();
        }
        Ok(if s == NodeStatus::Failure {
            NodeStatus::Failure
        } else {
            NodeStatus::Running
        })
    }
}
