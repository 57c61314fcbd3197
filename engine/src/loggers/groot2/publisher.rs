//! [`Groot2Publisher`], the tree's side of the server: an [`Inspector`] that refreshes the
//! server's snapshot when a request waits for it, runs the client's hooks, and records
//! transitions while the client asks it to.

use std::collections::HashMap;
use std::hash::{BuildHasher, Hasher};
use std::io;
use std::sync::atomic::Ordering;
use std::sync::{Arc, Condvar, Mutex};
use std::time::Duration;

use tokio::sync::mpsc::UnboundedSender;

use super::protocol::{Mode, PROTOCOL_ID, Position, RequestHeader, RequestType, buffer_code};
use super::server::{self, Server, Setup};
use super::shared::{MAX_RECORDED, Shared, State};
use crate::inspector::TreeView;
use crate::inspector::{Hooks, Inspector};
use crate::loggers::blackboard_json::all_blackboards;
use crate::loggers::tree_xml::{instance_nodes, tree_xml};
use crate::node_id::NodeId;
use crate::observer::Transition;
use crate::registry::Registry;
use crate::status::NodeStatus;
use crate::tree::Tree;

/// Where and how to serve.
pub struct Groot2Options {
    pub host: String,
    /// The REP socket's port (the PUB socket is on the next one); 0 picks a free pair.
    pub port: u16,
    /// Without a request for this long the client counts as gone and every hook is disabled
    /// (BT.CPP's default: 5 s).
    pub max_heartbeat_delay: Duration,
    /// Where problems with clients are reported, each kind once (default: stderr).
    pub warn: Box<dyn Fn(&str) + Send + Sync>,
}

impl Default for Groot2Options {
    fn default() -> Self {
        Groot2Options {
            host: "127.0.0.1".into(),
            port: 1667,
            max_heartbeat_delay: Duration::from_millis(5000),
            warn: Box::new(|m| eprintln!("warning: groot2: {m}")),
        }
    }
}

/// Serves a tree to Groot2 (BT.CPP's `Groot2Publisher`). Start it, then give it to the tree
/// with [`Tree::set_inspector`]; the server stops when the tree drops it.
///
/// ```no_run
/// # use hoist_engine::*;
/// # use hoist_engine::loggers::groot2::{Groot2Publisher, Groot2Options};
/// # fn f(mut tree: Tree, registry: &Registry) -> std::io::Result<()> {
/// let groot = Groot2Publisher::start(&tree, registry, Groot2Options::default())?;
/// eprintln!("Groot2: connect to port {}", groot.port());
/// tree.set_inspector(Box::new(groot));
/// tree.tick_while_running(std::time::Duration::from_millis(10));
/// # Ok(()) }
/// ```
pub struct Groot2Publisher {
    shared: Arc<Shared>,
    publish: Option<UnboundedSender<Vec<Vec<u8>>>>,
    server: Option<Server>,
    /// STATUS order: every subtree instance's nodes, with their uids.
    order: Vec<(u16, NodeId)>,
    by_uid: HashMap<u16, NodeId>,
    /// uid of each node, by index.
    uids: Vec<u16>,
    hooks_seen: u64,
    recording: bool,
    /// The tree clock when recording began.
    record_origin: Duration,
    first_poll: bool,
}

/// A random id for this server's tree (UUID version 4 bits, as BT.CPP's).
fn tree_uuid() -> [u8; 16] {
    let mut out = [0u8; 16];
    for half in out.chunks_mut(8) {
        // RandomState is seeded from the OS; a tree id needs no more than that.
        let h = std::collections::hash_map::RandomState::new()
            .build_hasher()
            .finish();
        half.copy_from_slice(&h.to_le_bytes());
    }
    out[8] = (out[8] & 0xBF) | 0x80;
    out[6] = (out[6] & 0x4F) | 0x40;
    out
}

impl Groot2Publisher {
    /// Bind the sockets (an error if a port is in use) and start serving `tree`, with the
    /// models of `registry` in its FULLTREE reply.
    pub fn start(tree: &Tree, registry: &Registry, opts: Groot2Options) -> io::Result<Self> {
        let mut order = Vec::new();
        for inst in tree.subtrees() {
            order.extend(
                instance_nodes(tree, inst)
                    .into_iter()
                    .map(|n| (tree.uid(n), n)),
            );
        }
        let by_uid: HashMap<u16, NodeId> = order.iter().copied().collect();
        let shared = Arc::new(Shared {
            state: Mutex::new(State::default()),
            cv: Condvar::new(),
            wanted: Default::default(),
            uids: by_uid.keys().copied().collect(),
            warn: opts.warn,
        });
        let (tx, rx) = tokio::sync::mpsc::unbounded_channel();
        let server = server::spawn(Setup {
            shared: shared.clone(),
            tree_xml: tree_xml(tree, registry),
            tree_id: tree_uuid(),
            host: opts.host,
            port: opts.port,
            max_heartbeat_delay: opts.max_heartbeat_delay,
            publish: rx,
        })?;
        Ok(Groot2Publisher {
            shared,
            publish: Some(tx),
            server: Some(server),
            order,
            by_uid,
            uids: tree.nodes().map(|n| tree.uid(n.id)).collect(),
            hooks_seen: u64::MAX,
            recording: false,
            record_origin: Duration::ZERO,
            first_poll: true,
        })
    }

    /// The REP socket's port (PUB is the next one).
    pub fn port(&self) -> u16 {
        self.server.as_ref().map_or(0, |s| s.port)
    }

    fn refresh(&mut self, tree: &TreeView<'_>, st: &mut State) {
        st.status.clear();
        for &(uid, id) in &self.order {
            st.status.extend_from_slice(&uid.to_le_bytes());
            st.status
                .push(buffer_code(tree.status(id), tree.idle_from(id)));
        }
        st.blackboards = all_blackboards(tree);
        st.generation += 1;
    }

    /// Bring the tree's hook flags and the recording in line with the client's wishes.
    fn sync(&mut self, tree: &TreeView<'_>, st: &State, hooks: &mut Hooks) {
        if st.hooks_generation != self.hooks_seen {
            self.hooks_seen = st.hooks_generation;
            hooks.clear();
            for ((pos, uid), _) in st.hooks.iter().filter(|(_, s)| s.hook.enabled) {
                if let Some(&id) = self.by_uid.get(uid) {
                    hooks.set(id, *pos == Position::Post, true);
                }
            }
        }
        if st.recording != self.recording {
            self.recording = st.recording;
            hooks.transitions = st.recording;
            self.record_origin = tree.now();
        }
    }

    fn run_hook(
        &mut self,
        tree: &TreeView<'_>,
        node: NodeId,
        pos: Position,
        hooks: &mut Hooks,
    ) -> NodeStatus {
        let uid = tree.uid(node);
        let key = (pos, uid);
        let shared = self.shared.clone();
        let mut st = shared.lock();
        let Some(slot) = st.hooks.get(&key).filter(|s| s.hook.enabled) else {
            return NodeStatus::Skipped;
        };
        let mode = slot.hook.mode;
        if let Some(tx) = &self.publish {
            let header = RequestHeader {
                protocol: PROTOCOL_ID,
                kind: RequestType::BreakpointReached.byte(),
                unique_id: uid as u32,
            };
            let _ = tx.send(vec![header.encode().to_vec(), uid.to_string().into_bytes()]);
        }
        if mode == Mode::Breakpoint {
            // Held: answer requests from here until the client releases the node.
            self.refresh(tree, &mut st);
            shared.cv.notify_all();
            loop {
                match st.hooks.get_mut(&key) {
                    Some(s) if !s.hook.enabled => break,
                    Some(s) if s.ready => {
                        s.ready = false;
                        break;
                    }
                    Some(_) => {}
                    None => break,
                }
                if shared.wanted.swap(false, Ordering::AcqRel) {
                    self.refresh(tree, &mut st);
                    shared.cv.notify_all();
                }
                st = shared
                    .cv
                    .wait_timeout(st, Duration::from_millis(10))
                    .unwrap_or_else(|e| e.into_inner())
                    .0;
            }
        }
        let result = match st.hooks.get(&key) {
            Some(s) if s.hook.enabled => {
                let (desired, once) = (s.hook.desired_status, s.hook.once);
                if once {
                    st.hooks.remove(&key);
                    st.hooks_generation += 1;
                }
                desired
            }
            _ => NodeStatus::Skipped,
        };
        self.sync(tree, &st, hooks);
        result
    }
}

impl Inspector for Groot2Publisher {
    fn poll(&mut self, tree: &TreeView<'_>, hooks: &mut Hooks) {
        if !self.first_poll && !self.shared.wanted.swap(false, Ordering::AcqRel) {
            return;
        }
        self.first_poll = false;
        let shared = self.shared.clone();
        let mut st = shared.lock();
        self.refresh(tree, &mut st);
        self.sync(tree, &st, hooks);
        shared.cv.notify_all();
    }

    fn pre_tick(&mut self, tree: &TreeView<'_>, node: NodeId, hooks: &mut Hooks) -> NodeStatus {
        self.run_hook(tree, node, Position::Pre, hooks)
    }

    fn post_tick(
        &mut self,
        tree: &TreeView<'_>,
        node: NodeId,
        _: NodeStatus,
        hooks: &mut Hooks,
    ) -> NodeStatus {
        self.run_hook(tree, node, Position::Post, hooks)
    }

    fn on_transition(&mut self, t: &Transition<'_>) {
        let mut st = self.shared.lock();
        if !st.recording {
            return;
        }
        let usec = t.time.saturating_sub(self.record_origin).as_micros() as u64;
        st.transitions.push_back((
            usec,
            self.uids[t.node.0 as usize],
            super::protocol::status_code(t.to),
        ));
        while st.transitions.len() > MAX_RECORDED {
            st.transitions.pop_front();
        }
    }
}

impl Drop for Groot2Publisher {
    fn drop(&mut self) {
        // Closing the channel stops the server thread; dropping `server` joins it.
        self.publish = None;
        self.server = None;
    }
}
