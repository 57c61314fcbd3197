//! The web monitor (`hoist run --monitor [HOST:]PORT`): a page that shows a run live — the tree
//! as a graph with each node's status and the reason of its last failure, the running node, the
//! blackboard, plots of the plate's tilt and the hand and push forces, the run's log lines.
//!
//! The run loop hands [`WebMonitor`] the tree after every tick; it keeps what the page needs in
//! a `Feed` (the tree's state only while a page is connected, at most every 50 ms of wall
//! time) and a small HTTP server streams it as server-sent events. The page's files are
//! embedded in the binary.

mod feed;
mod server;

use std::collections::HashMap;
use std::io;
use std::sync::Arc;
use std::time::{Duration, Instant};

use hoist_engine::Tree;
use hoist_engine::draw::{Drawing, SvgOptions, to_svg};
use hoist_engine::loggers::groot2::protocol::buffer_code;
use serde_json::json;

use super::HostPort;
use feed::Feed;
use server::WebServer;

/// How often the page is sent the tree's state and a plot sample (wall time).
const PERIOD: Duration = Duration::from_millis(50);

pub(crate) fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One point of the plots; what the back end cannot say is `None`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sample {
    pub tilt_deg: Option<f64>,
    /// Rope force on each hand (left, right), N.
    pub hand_n: [Option<f64>; 2],
    /// Force at each wrist (left, right), N: the push while the plate is tumbled.
    pub push_n: [Option<f64>; 2],
}

pub struct WebMonitor {
    feed: Arc<Feed>,
    server: Option<WebServer>,
    host: String,
    last: Option<Instant>,
    /// The failure reason last logged per node.
    reasons: HashMap<u16, String>,
}

impl WebMonitor {
    /// Serve the monitor of `tree` at `at`.
    pub fn start(at: &HostPort, tree: &Tree, title: &str) -> io::Result<WebMonitor> {
        let svg = to_svg(&Drawing::from_tree(tree), &SvgOptions { no_style: true });
        let feed = Arc::new(Feed::default());
        let server = server::start(&at.host, at.port, feed.clone(), title.to_string(), svg)?;
        Ok(WebMonitor {
            feed,
            server: Some(server),
            host: at.host.clone(),
            last: None,
            reasons: HashMap::new(),
        })
    }

    /// Where a browser finds it.
    pub fn url(&self) -> String {
        let port = self.server.as_ref().map_or(0, |s| s.port);
        format!(
            "http://{}/",
            HostPort {
                host: self.host.clone(),
                port
            }
        )
    }

    /// The tree after a tick, at `time_s` on the run's clock; `sample` is read only when due.
    pub fn observe(&mut self, tree: &Tree, time_s: f64, sample: impl FnOnce() -> Sample) {
        self.log_failures(tree, time_s);
        if self.last.is_some_and(|t| t.elapsed() < PERIOD) {
            return;
        }
        self.last = Some(Instant::now());
        self.push_sample(time_s, sample());
        if self.feed.connected() {
            self.feed.set_state(state_json(tree, time_s, None));
        }
    }

    /// A line for the page's log.
    pub fn log(&self, time_s: f64, text: &str) {
        self.feed
            .push_line(json!({"type": "log", "t": time_s, "text": text}).to_string());
    }

    /// The run is over: the last state, how it ended; pages then see the stream end.
    pub fn finish(&mut self, tree: &Tree, time_s: f64, outcome: &str, sample: Sample) {
        self.log_failures(tree, time_s);
        self.push_sample(time_s, sample);
        self.log(time_s, &format!("run over: {outcome}"));
        self.feed.set_state(state_json(tree, time_s, Some(outcome)));
        self.feed.close();
    }

    fn push_sample(&self, t: f64, s: Sample) {
        self.feed.push_sample(
            json!({"type": "sample", "t": t, "tilt_deg": s.tilt_deg, "hand_n": s.hand_n,
                   "push_n": s.push_n})
            .to_string(),
        );
    }

    fn log_failures(&mut self, tree: &Tree, time_s: f64) {
        let view = tree.view();
        for n in tree.nodes() {
            if let Some(r) = view.reason(n.id) {
                let uid = tree.uid(n.id);
                if self.reasons.get(&uid).map(String::as_str) != Some(r) {
                    self.reasons.insert(uid, r.to_string());
                    self.log(time_s, &format!("{} failed: {r}", n.path));
                }
            }
        }
    }
}

impl Drop for WebMonitor {
    fn drop(&mut self) {
        self.feed.close();
        // Give a connected page a moment to read the end, then stop serving.
        if self.feed.connected() {
            std::thread::sleep(Duration::from_millis(200));
        }
        self.server = None;
    }
}

/// The tree's state as the page reads it: status code per uid (Groot2's codes), failure
/// reasons, the running leaf, the root blackboard.
fn state_json(tree: &Tree, time_s: f64, outcome: Option<&str>) -> String {
    let view = tree.view();
    let mut status = serde_json::Map::new();
    let mut reasons = serde_json::Map::new();
    let mut running = None;
    for n in tree.nodes() {
        let uid = tree.uid(n.id).to_string();
        status.insert(
            uid.clone(),
            json!(buffer_code(n.status, view.idle_from(n.id))),
        );
        if let Some(r) = view.reason(n.id) {
            reasons.insert(uid, json!(r));
        }
        if n.status == hoist_engine::NodeStatus::Running {
            running = Some(n.path.to_string());
        }
    }
    json!({
        "type": "state", "t": time_s, "status": status, "reasons": reasons,
        "running": running, "blackboard": tree.blackboard().root_json(), "outcome": outcome,
    })
    .to_string()
}
