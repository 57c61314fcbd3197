//! What the Groot2 server thread and the tick thread share: the snapshot of statuses and
//! blackboards the server answers from, the hooks, the recording.
//!
//! The tick thread never locks anything unless the server asked (`wanted`): it refreshes the
//! snapshot at its fixed points (before and after every root tick, and inside a hook while a
//! breakpoint holds it) when a request is waiting, and the server waits a little for it.

use std::collections::{HashMap, HashSet, VecDeque};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::{Duration, Instant};

use super::protocol::{Hook, Position};

/// Transitions kept while recording (BT.CPP keeps the last 1000).
pub const MAX_RECORDED: usize = 1000;

/// How long a request waits for the tick thread to refresh the snapshot before it is answered
/// from the last one (the tree is inside a long tick, or not ticked at all).
pub const REFRESH_WAIT: Duration = Duration::from_millis(50);

/// A hook and whether the client released it.
#[derive(Clone, Debug)]
pub struct HookSlot {
    pub hook: Hook,
    /// Set by BREAKPOINT_UNLOCK: the waiting node may go on.
    pub ready: bool,
}

#[derive(Debug, Default)]
pub struct State {
    /// The STATUS reply: uid (u16) and status code per node, in BT.CPP's order.
    pub status: Vec<u8>,
    /// Every subtree instance's blackboard, by name.
    pub blackboards: serde_json::Map<String, serde_json::Value>,
    /// Bumped by each refresh.
    pub generation: u64,
    pub hooks: HashMap<(Position, u16), HookSlot>,
    /// Bumped when `hooks` changes; the tick thread re-reads them.
    pub hooks_generation: u64,
    pub recording: bool,
    /// Recorded transitions: microseconds since recording began, uid, status code.
    pub transitions: VecDeque<(u64, u16, u8)>,
    /// The last request: the heartbeat.
    pub last_request: Option<Instant>,
    /// Problems already reported (each kind once).
    pub warned: HashSet<&'static str>,
}

pub struct Shared {
    pub state: Mutex<State>,
    pub cv: Condvar,
    /// Something waits for the tick thread: a fresh snapshot, new hooks, the recording.
    pub wanted: AtomicBool,
    /// uid -> is a node of this tree.
    pub uids: HashSet<u16>,
    pub warn: Box<dyn Fn(&str) + Send + Sync>,
}

impl Shared {
    pub fn lock(&self) -> MutexGuard<'_, State> {
        // A panic elsewhere must not take the server down with it.
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Ask the tick thread to come by.
    pub fn want(&self) {
        self.wanted.store(true, Ordering::Release);
    }

    /// Report a problem the first time it happens.
    pub fn warn_once(&self, st: &mut State, kind: &'static str, msg: &str) {
        if st.warned.insert(kind) {
            (self.warn)(msg);
        }
    }

    /// Wait (holding nothing) until the tick thread refreshed the snapshot or
    /// [`REFRESH_WAIT`] passed; returns the state locked.
    pub fn fresh(&self) -> MutexGuard<'_, State> {
        let mut st = self.lock();
        let seen = st.generation;
        self.want();
        let deadline = Instant::now() + REFRESH_WAIT;
        while st.generation == seen {
            let now = Instant::now();
            if now >= deadline {
                break;
            }
            st = self
                .cv
                .wait_timeout(st, deadline - now)
                .unwrap_or_else(|e| e.into_inner())
                .0;
        }
        st
    }

    /// Enable or disable every hook (the heartbeat, DISABLE_ALL_HOOKS); a disabled breakpoint
    /// lets its node go.
    pub fn enable_all(&self, st: &mut State, on: bool) {
        for slot in st.hooks.values_mut() {
            slot.hook.enabled = on;
        }
        st.hooks_generation += 1;
        self.want();
        self.cv.notify_all();
    }
}
