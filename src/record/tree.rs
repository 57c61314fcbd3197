//! The tree's node statuses as a state time line: one lane per node under `tree/`, nested as the
//! tree is, each named with its place in the tree so the lanes keep the tree's order; and every transition as a line of the text log `tree_log`.
//!
//! A lane keeps a node's last result (SUCCESS, FAILURE) until the node runs again: the engine
//! resets finished nodes to IDLE when their parent finishes, which would leave no visible
//! trace of a short result. A node halted while running shows HALTED.

use std::sync::Arc;

use super::rr::{
    EntityPath, EntityPathPart, StateChange, StateConfiguration, TextLog, TextLogLevel,
};
use hoist_engine::{NodeStatus, Observer, Transition, Tree};

use super::stream::Stream;

/// Where the node lanes live.
pub const TREE: &str = "tree";
/// Where every transition is written as text.
pub const TREE_LOG: &str = "tree_log";

const STATES: [(&str, u32); 5] = [
    ("RUNNING", 0xF2C744FF),
    ("SUCCESS", 0x4CAF50FF),
    ("FAILURE", 0xEF5350FF),
    ("SKIPPED", 0x9E9E9EFF),
    ("HALTED", 0x8E7CC3FF),
];

/// The entity of each node (indexed by `NodeId`): `tree/<i>_<path>/...`, `i` the node's
/// preorder position (zero-padded), so siblings sort in tree order.
pub fn node_entities(tree: &Tree) -> Vec<EntityPath> {
    let nodes: Vec<_> = tree.nodes().collect();
    let width = nodes.len().to_string().len();
    let mut out: Vec<Option<EntityPath>> = vec![None; nodes.len()];
    // Node ids are preorder positions: a parent comes before its children.
    for n in &nodes {
        let i = n.id.0 as usize;
        let part = EntityPathPart::new(format!("{i:0width$}_{}", n.path));
        let parent = n
            .parent
            .and_then(|p| out.get(p.0 as usize).cloned().flatten())
            .unwrap_or_else(|| EntityPath::from(TREE));
        out[i] = Some(parent.join(&EntityPath::new(vec![part])));
    }
    out.into_iter()
        .map(|p| p.unwrap_or_else(|| EntityPath::from(TREE)))
        .collect()
}

/// The engine observer that writes the lanes and the log.
pub struct TreeTimeline {
    stream: Arc<Stream>,
    entities: Vec<EntityPath>,
}

impl TreeTimeline {
    /// Lanes for `tree`'s nodes, with their colours (static).
    pub fn new(stream: Arc<Stream>, tree: &Tree) -> TreeTimeline {
        let entities = node_entities(tree);
        let config = StateConfiguration::new()
            .with_values(STATES.map(|(s, _)| s))
            .with_colors(STATES.map(|(_, c)| c));
        for e in &entities {
            stream.log_static(e.clone(), &config);
        }
        TreeTimeline { stream, entities }
    }
}

impl Observer for TreeTimeline {
    fn on_transition(&mut self, t: &Transition<'_>) {
        let time_s = t.time.as_secs_f64();
        let state = match (t.from, t.to) {
            (NodeStatus::Running, NodeStatus::Idle) => Some("HALTED"),
            (_, NodeStatus::Idle) => None,
            (_, to) => Some(to.as_str()),
        };
        if let (Some(state), Some(entity)) = (state, self.entities.get(t.node.0 as usize)) {
            self.stream
                .log_at(time_s, entity.clone(), &StateChange::single(state));
        }
        let mut line = format!("{}: {} -> {}", t.path, t.from, t.to);
        if let Some(r) = t.reason {
            line.push_str(&format!(" ({r})"));
        }
        let level = if t.to == NodeStatus::Failure {
            TextLogLevel::ERROR
        } else {
            TextLogLevel::INFO
        };
        self.stream
            .log_at(time_s, TREE_LOG, &TextLog::new(line).with_level(level));
    }
}
