//! Watching a tree: a hook on every status transition, a JSON-lines trace writer and an
//! in-memory log for tests. (The console view of a tree's statuses is
//! `status_view`, in `tree.rs`.)

use std::io::Write;
use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::node_id::NodeId;
use crate::status::NodeStatus;

/// One status change of one node.
#[derive(Clone, Debug)]
pub struct Transition<'a> {
    /// Time on the tree's clock.
    pub time: Duration,
    pub node: NodeId,
    pub path: &'a str,
    pub name: &'a str,
    pub registration_id: &'a str,
    pub from: NodeStatus,
    pub to: NodeStatus,
    /// Why the node failed, when it says.
    pub reason: Option<&'a str>,
}

impl Transition<'_> {
    /// The JSON object written to a trace line.
    pub fn to_json(&self) -> serde_json::Value {
        let mut m = serde_json::Map::new();
        m.insert("time_s".into(), serde_json::json!(self.time.as_secs_f64()));
        m.insert("node".into(), serde_json::json!(self.path));
        m.insert("id".into(), serde_json::json!(self.registration_id));
        m.insert("from".into(), serde_json::json!(self.from.as_str()));
        m.insert("to".into(), serde_json::json!(self.to.as_str()));
        if let Some(r) = self.reason {
            m.insert("reason".into(), serde_json::json!(r));
        }
        serde_json::Value::Object(m)
    }
}

/// Receives every transition of a tree it is added to (`Tree::add_observer`).
pub trait Observer: Send {
    fn on_transition(&mut self, t: &Transition<'_>);
}

/// Writes one JSON object per transition: `{"time_s":..,"node":..,"id":..,"from":..,"to":..,
/// "reason":..}`. Write errors are kept and reported by [`TraceWriter::finish`].
pub struct TraceWriter<W: Write + Send> {
    out: W,
    error: Option<std::io::Error>,
}

impl<W: Write + Send> TraceWriter<W> {
    pub fn new(out: W) -> Self {
        TraceWriter { out, error: None }
    }

    /// Flush and return the first write error, if any.
    pub fn finish(mut self) -> std::io::Result<W> {
        if let Some(e) = self.error.take() {
            return Err(e);
        }
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write + Send> Observer for TraceWriter<W> {
    fn on_transition(&mut self, t: &Transition<'_>) {
        if self.error.is_some() {
            return;
        }
        if let Err(e) = writeln!(self.out, "{}", t.to_json()) {
            self.error = Some(e);
        }
    }
}

/// An observer the host keeps a handle on while the tree owns it: clone it, give one clone to
/// the tree, and [`take`](Self::take) the observer back after the run (to finish a writer and
/// see its errors).
pub struct Shared<O>(Arc<Mutex<Option<O>>>);

impl<O> Clone for Shared<O> {
    fn clone(&self) -> Self {
        Shared(self.0.clone())
    }
}

impl<O: Observer> Shared<O> {
    pub fn new(o: O) -> Self {
        Shared(Arc::new(Mutex::new(Some(o))))
    }

    /// The observer, which no longer sees transitions.
    pub fn take(&self) -> Option<O> {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).take()
    }
}

impl<O: Observer> Observer for Shared<O> {
    fn on_transition(&mut self, t: &Transition<'_>) {
        if let Some(o) = self.0.lock().unwrap_or_else(|e| e.into_inner()).as_mut() {
            o.on_transition(t);
        }
    }
}

/// An owned transition, as kept by [`TransitionLog`].
#[derive(Clone, Debug, PartialEq)]
pub struct Recorded {
    pub time: Duration,
    pub path: String,
    pub from: NodeStatus,
    pub to: NodeStatus,
    pub reason: Option<String>,
}

/// Keeps every transition in memory; clone the handle to read it while the tree owns the
/// observer.
#[derive(Clone, Default)]
pub struct TransitionLog {
    pub entries: Arc<Mutex<Vec<Recorded>>>,
}

impl TransitionLog {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn take(&self) -> Vec<Recorded> {
        std::mem::take(&mut *self.entries.lock().unwrap_or_else(|e| e.into_inner()))
    }

    /// `path:FROM->TO` strings, handy in assertions.
    pub fn lines(&self) -> Vec<String> {
        self.entries
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .iter()
            .map(|r| format!("{}:{}->{}", r.path, r.from, r.to))
            .collect()
    }
}

impl Observer for TransitionLog {
    fn on_transition(&mut self, t: &Transition<'_>) {
        self.entries
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(Recorded {
                time: t.time,
                path: t.path.to_string(),
                from: t.from,
                to: t.to,
                reason: t.reason.map(str::to_string),
            });
    }
}
