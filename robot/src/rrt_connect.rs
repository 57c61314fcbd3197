//! Bi-directional RRT (RRT-Connect, Kuffner & LaValle 2000) in one arm's joint space, with
//! random shortcutting; the planner of the paper's transfer motions (paper §IV-C).
//!
//! Deterministic for a seed: the random stream is ChaCha8 from [`RrtConfig::seed`], the budget
//! is counted in iterations. An optional wall-clock limit exists for interactive use; hitting it
//! makes the result depend on the machine.

use std::time::Instant;

use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::arm::{ArmId, Joints};
use crate::collision::PlanningScene;
use crate::error::PlanError;
use crate::ur3e::{JOINT_LIMITS, within_limits};

/// Settings of [`rrt_connect`].
#[derive(Clone, Debug, PartialEq)]
pub struct RrtConfig {
    /// Seed of the random stream.
    pub seed: u64,
    /// Tree extensions (both trees together) before giving up.
    pub max_iterations: usize,
    /// Longest tree edge (rad, largest joint change).
    pub step_rad: f64,
    /// Edges are checked at configurations between which no point of the arm moves more than
    /// this (m, bounded with [`crate::ArmModel::lever_arms`]); each check requires half of it as
    /// clearance (on top of the scene's margin), so the whole edge is collision-free, not only
    /// its samples. Start and goal are checked with the scene's own margin.
    pub edge_resolution_m: f64,
    /// Random shortcut attempts on the found path.
    pub shortcut_attempts: usize,
    /// Samples are drawn within the joint limits and at most this far (rad) outside the box
    /// spanned by start and goal: the UR3e's ±2π joints make the full space 32 times larger
    /// than a useful one.
    pub sample_margin_rad: f64,
    /// Optional wall-clock limit (s).
    pub time_limit_s: Option<f64>,
}

impl Default for RrtConfig {
    fn default() -> Self {
        RrtConfig {
            seed: 1,
            max_iterations: 20_000,
            step_rad: 0.35,
            edge_resolution_m: 0.02,
            shortcut_attempts: 150,
            sample_margin_rad: std::f64::consts::PI,
            time_limit_s: None,
        }
    }
}

/// A collision-free joint path from `start` to `goal` for `arm` in `scene` (the other arm stays
/// where the scene has it): waypoints joined by straight joint-space segments, start and goal
/// included, shortcut. Interior edge samples keep half of [`RrtConfig::edge_resolution_m`] of
/// clearance, so the segments between them are free too; within one resolution of an end that
/// is itself closer than that to an obstacle, at an eighth of the resolution.
pub fn rrt_connect(
    scene: &PlanningScene,
    arm: ArmId,
    start: &Joints,
    goal: &Joints,
    config: &RrtConfig,
) -> Result<Vec<Joints>, PlanError> {
    rrt_connect_to_set(scene, arm, start, std::slice::from_ref(goal), config).map(|(p, _)| p)
}

/// [`rrt_connect`] to the nearest reachable of several goals (a goal *set*: e.g. every IK branch
/// of every pose that would do): the goal tree grows from all of them at once, so one search
/// finds whichever is connected to the start, instead of one budget spent per goal. Returns the
/// path and the index of the goal it ends at. Goals outside the limits or in collision are
/// skipped; if every goal is, the first one's reason is the error.
pub fn rrt_connect_to_set(
    scene: &PlanningScene,
    arm: ArmId,
    start: &Joints,
    goals: &[Joints],
    config: &RrtConfig,
) -> Result<(Vec<Joints>, usize), PlanError> {
    if !within_limits(start, 1e-9) || start.iter().any(|v| !v.is_finite()) {
        return Err(PlanError::OutsideLimits {
            which: "start",
            q: *start,
        });
    }
    scene
        .check(arm, start)
        .map_err(PlanError::StartInCollision)?;
    let mut first_err = None;
    let mut valid = Vec::new();
    for (k, goal) in goals.iter().enumerate() {
        let err = if !within_limits(goal, 1e-9) || goal.iter().any(|v| !v.is_finite()) {
            Some(PlanError::OutsideLimits {
                which: "goal",
                q: *goal,
            })
        } else {
            scene.check(arm, goal).err().map(PlanError::GoalInCollision)
        };
        match err {
            Some(e) => {
                first_err.get_or_insert(e);
            }
            None => valid.push(k),
        }
    }
    if valid.is_empty() {
        return Err(first_err.unwrap_or(PlanError::InvalidInput("no goal given".into())));
    }
    let checker = EdgeChecker::new(scene, arm, config.edge_resolution_m);
    let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
    for &k in &valid {
        if checker.free(start, &goals[k]) {
            return Ok((vec![*start, goals[k]], k));
        }
    }
    let bounds: [[f64; 2]; 6] = std::array::from_fn(|j| {
        let [lo, hi] = JOINT_LIMITS[j];
        let (mut a, mut b) = (start[j], start[j]);
        for &k in &valid {
            a = a.min(goals[k][j]);
            b = b.max(goals[k][j]);
        }
        [
            (a - config.sample_margin_rad).max(lo),
            (b + config.sample_margin_rad).min(hi),
        ]
    });
    let began = Instant::now();
    let mut trees = [
        Tree::new(*start),
        Tree::forest(valid.iter().map(|&k| goals[k])),
    ];
    let mut a = 0; // the tree being extended toward the sample
    for iteration in 0..config.max_iterations {
        if let Some(limit) = config.time_limit_s
            && iteration % 64 == 0
            && began.elapsed().as_secs_f64() > limit
        {
            return Err(PlanError::Timeout { limit_s: limit });
        }
        let sample: Joints = std::array::from_fn(|j| rng.random_range(bounds[j][0]..=bounds[j][1]));
        let b = 1 - a;
        if let Some(new) = trees[a].extend(&sample, config.step_rad, &checker) {
            let target = trees[a].nodes[new].q;
            if let Some(reached) = trees[b].connect(&target, config.step_rad, &checker) {
                let (from_start, from_goal) = if a == 0 {
                    (new, reached)
                } else {
                    (reached, new)
                };
                let mut path = trees[0].path_to_root(from_start);
                path.reverse();
                let to_goal = trees[1].path_to_root(from_goal);
                let root = trees[1].root_of(from_goal);
                path.extend(to_goal.into_iter().skip(1));
                let path = shortcut(path, &checker, config.shortcut_attempts, &mut rng);
                return Ok((path, valid[root]));
            }
        }
        a = b;
    }
    Err(PlanError::IterationBudget {
        iterations: config.max_iterations,
    })
}

/// Whether straight joint-space segments are collision-free.
pub(crate) struct EdgeChecker<'a> {
    scene: &'a PlanningScene,
    /// The scene with half a resolution added to its margin.
    padded: PlanningScene,
    /// The scene with half a fine resolution added to its margin.
    fine_padded: PlanningScene,
    arm: ArmId,
    resolution: f64,
    levers: [f64; 6],
}

impl<'a> EdgeChecker<'a> {
    pub fn new(scene: &'a PlanningScene, arm: ArmId, resolution_m: f64) -> Self {
        let resolution = resolution_m.max(1e-4);
        let mut padded = scene.clone();
        padded.set_margin(scene.margin() + resolution / 2.0);
        let mut fine_padded = scene.clone();
        fine_padded.set_margin(scene.margin() + resolution / FINE / 2.0);
        EdgeChecker {
            scene,
            padded,
            fine_padded,
            arm,
            resolution,
            levers: *scene.robot().arm(arm).lever_arms(),
        }
    }

    /// The segment from `a` (assumed free) to `b`, `b` included: interior samples at most one
    /// resolution of motion apart, each with half a resolution of clearance; `b` itself with
    /// the scene's margin. A sample within one resolution of either end that lacks that
    /// clearance (the end itself is close to an obstacle: an arm just backed off a rope, a
    /// fingertip on the plate) has its neighbourhood certified at a finer resolution instead —
    /// else no edge could leave such a configuration.
    pub fn free(&self, a: &Joints, b: &Joints) -> bool {
        let sweep: f64 = (0..6).map(|j| (b[j] - a[j]).abs() * self.levers[j]).sum();
        let steps = ((sweep / self.resolution).ceil() as usize).max(1);
        if self.scene.collides(self.arm, b) {
            return false;
        }
        let near_end = |k: usize| {
            let x = k as f64 / steps as f64 * sweep;
            x <= self.resolution || sweep - x <= self.resolution
        };
        // Coarse-to-fine order finds a blocked segment sooner than walking it.
        let mut stride = steps.next_power_of_two();
        let mut seen = vec![false; steps + 1];
        seen[0] = true;
        while stride >= 1 {
            let mut k = stride.min(steps);
            while k <= steps {
                if !seen[k] {
                    seen[k] = true;
                    if k < steps {
                        let t = k as f64 / steps as f64;
                        let q: Joints = std::array::from_fn(|j| a[j] + (b[j] - a[j]) * t);
                        if self.padded.collides(self.arm, &q)
                            && !(near_end(k) && self.fine_free(a, b, k, steps, sweep))
                        {
                            return false;
                        }
                    }
                }
                k += stride;
            }
            stride /= 2;
        }
        true
    }

    /// The part of the segment `a`–`b` that interior sample `k` of `steps` covers (from sample
    /// `k − 1` to `k + 1`), in cells of at most a fine resolution of motion, each checked at its
    /// centre with half a fine resolution of clearance: together they cover every point.
    fn fine_free(&self, a: &Joints, b: &Joints, k: usize, steps: usize, sweep: f64) -> bool {
        let (t0, t1) = ((k - 1) as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        let fine = self.resolution / FINE;
        let cells = (((t1 - t0) * sweep / fine).ceil() as usize).max(1);
        (0..cells).all(|c| {
            let t = t0 + (t1 - t0) * (c as f64 + 0.5) / cells as f64;
            let q: Joints = std::array::from_fn(|j| a[j] + (b[j] - a[j]) * t);
            !self.fine_padded.collides(self.arm, &q)
        })
    }
}

/// Near a close end, edges are certified at the resolution divided by this.
const FINE: f64 = 8.0;

struct Node {
    q: Joints,
    /// A root is its own parent.
    parent: usize,
}

struct Tree {
    nodes: Vec<Node>,
}

impl Tree {
    fn new(root: Joints) -> Tree {
        Tree::forest([root])
    }

    /// A tree of several roots (the goal set); root `k` is node `k`.
    fn forest(roots: impl IntoIterator<Item = Joints>) -> Tree {
        Tree {
            nodes: roots
                .into_iter()
                .enumerate()
                .map(|(k, q)| Node { q, parent: k })
                .collect(),
        }
    }

    /// The root node `i` hangs from.
    fn root_of(&self, mut i: usize) -> usize {
        while self.nodes[i].parent != i {
            i = self.nodes[i].parent;
        }
        i
    }

    fn nearest(&self, q: &Joints) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, n) in self.nodes.iter().enumerate() {
            let d = crate::ik::joint_distance_sq(&n.q, q);
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    /// One step from the nearest node toward `target`; the new node, if its edge is free.
    fn extend(&mut self, target: &Joints, step: f64, checker: &EdgeChecker) -> Option<usize> {
        let near = self.nearest(target);
        let from = self.nodes[near].q;
        let (to, _) = step_toward(&from, target, step);
        if !checker.free(&from, &to) {
            return None;
        }
        self.nodes.push(Node {
            q: to,
            parent: near,
        });
        Some(self.nodes.len() - 1)
    }

    /// Steps toward `target` until it is reached (the node reaching it) or blocked (`None`).
    fn connect(&mut self, target: &Joints, step: f64, checker: &EdgeChecker) -> Option<usize> {
        let mut cur = self.nearest(target);
        loop {
            let from = self.nodes[cur].q;
            let (to, arrived) = step_toward(&from, target, step);
            if !checker.free(&from, &to) {
                return None;
            }
            self.nodes.push(Node { q: to, parent: cur });
            cur = self.nodes.len() - 1;
            if arrived {
                return Some(cur);
            }
        }
    }

    fn path_to_root(&self, mut i: usize) -> Vec<Joints> {
        let mut path = vec![self.nodes[i].q];
        while self.nodes[i].parent != i {
            i = self.nodes[i].parent;
            path.push(self.nodes[i].q);
        }
        path
    }
}

/// At most `step` (largest joint change) from `from` toward `to`; whether `to` was reached.
fn step_toward(from: &Joints, to: &Joints, step: f64) -> (Joints, bool) {
    let span = from
        .iter()
        .zip(to)
        .map(|(a, b)| (b - a).abs())
        .fold(0.0, f64::max);
    if span <= step {
        return (*to, true);
    }
    let t = step / span;
    (
        std::array::from_fn(|j| from[j] + (to[j] - from[j]) * t),
        false,
    )
}

/// Random shortcuts, then a greedy pass that skips every waypoint it can.
fn shortcut(
    mut path: Vec<Joints>,
    checker: &EdgeChecker,
    attempts: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<Joints> {
    for _ in 0..attempts {
        if path.len() < 3 {
            break;
        }
        let i = rng.random_range(0..path.len() - 2);
        let j = rng.random_range(i + 2..path.len());
        if checker.free(&path[i], &path[j]) {
            path.drain(i + 1..j);
        }
    }
    let mut out = vec![path[0]];
    let mut i = 0;
    while i < path.len() - 1 {
        let mut j = path.len() - 1;
        while j > i + 1 && !checker.free(&path[i], &path[j]) {
            j -= 1;
        }
        out.push(path[j]);
        i = j;
    }
    out
}
