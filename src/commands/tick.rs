//! `hoist tick TREE [--ticks N]`: tick a tree with no robot, print statuses and the root
//! blackboard.
//!
//! The tree runs on a virtual clock: after each RUNNING tick it sleeps 10 ms of virtual time
//! (woken early by timers), as BT.CPP's `Tree::sleep(10ms)`. Output is deterministic.
//!
//! `--groot` serves the tree to Groot2 while it ticks (`--period-ms` paces the ticks on the
//! wall clock too, `--serve-s` keeps serving after the last one); `--btlog` writes its
//! transitions as a `.btlog` file.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use hoist_engine::{
    Diagnostics, Failure, ManualClock, NodeStatus, Registry, SubstitutionRules, Tree, TreeBuilder,
    TreeFiles,
};

use crate::cli::TickArgs;
use crate::commands::common;
use crate::exit::Outcome;

/// Virtual time between ticks.
pub const TICK_PERIOD: Duration = Duration::from_millis(10);

/// The result of ticking a tree.
#[derive(Debug, Clone)]
pub struct TickRun {
    pub statuses: Vec<NodeStatus>,
    pub blackboard: serde_json::Map<String, serde_json::Value>,
    /// Errors (1-based tick number, node and error) — what BT.CPP would have thrown.
    pub errors: Vec<(usize, Failure)>,
}

/// Build a tree on a virtual clock (its includes inside its directory).
pub fn build(
    registry: &Registry,
    path: &Path,
    rules: Option<SubstitutionRules>,
) -> Result<Tree, Diagnostics> {
    build_allowing(registry, path, rules, &[])
}

/// [`build`], the includes allowed under `allowed` too (`--allow-path`).
pub fn build_allowing(
    registry: &Registry,
    path: &Path,
    rules: Option<SubstitutionRules>,
    allowed: &[PathBuf],
) -> Result<Tree, Diagnostics> {
    let files = TreeFiles::load_allowing(path, allowed)?;
    let mut b = TreeBuilder::new(registry).clock(Arc::new(ManualClock::new()));
    if let Some(r) = rules {
        b = b.substitutions(r);
    }
    b.build(&files)
}

/// `tick_once` until the root is not RUNNING, at most `max_ticks` times.
pub fn tick(tree: &mut Tree, max_ticks: u64) -> TickRun {
    tick_paced(tree, max_ticks, TICK_PERIOD, false)
}

/// [`tick`] with `period` of the tree's clock between ticks; with `wall`, the same time passes
/// on the wall clock too, while the tree keeps answering a debugger.
pub fn tick_paced(tree: &mut Tree, max_ticks: u64, period: Duration, wall: bool) -> TickRun {
    let mut statuses = Vec::new();
    let mut errors = Vec::new();
    for i in 0..max_ticks {
        let s = tree.tick_once();
        statuses.push(s);
        errors.extend(
            tree.last_tick_errors()
                .iter()
                .map(|f| (i as usize + 1, f.clone())),
        );
        if s != NodeStatus::Running {
            break;
        }
        let before = tree.clock().now();
        tree.sleep(period);
        if wall {
            let passed = tree.clock().now().saturating_sub(before);
            crate::monitor::serve_for(tree, passed);
        }
    }
    TickRun {
        statuses,
        blackboard: tree.blackboard().root_json(),
        errors,
    }
}

/// `{"statuses": [...], "blackboard": {...}}` with Python's separators.
pub fn format(run: &TickRun) -> String {
    let statuses: Vec<String> = run
        .statuses
        .iter()
        .map(|s| format!("\"{}\"", s.as_str()))
        .collect();
    let bb: Vec<String> = run
        .blackboard
        .iter()
        .map(|(k, v)| format!("{}: {}", serde_json::Value::from(k.as_str()), v))
        .collect();
    format!(
        "{{\"statuses\": [{}], \"blackboard\": {{{}}}}}",
        statuses.join(", "),
        bb.join(", ")
    )
}

pub fn run(args: &TickArgs) -> Outcome {
    let registry = match common::registry(&args.plugins) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    let mut tree = match build_allowing(&registry, &args.tree, None, &args.plugins.allow_paths) {
        Ok(t) => t,
        Err(d) => {
            common::print_diagnostics(&d);
            return Outcome::BadInput;
        }
    };
    let btlog = match &args.btlog {
        Some(p) => match crate::monitor::open_btlog(p, &mut tree, &registry) {
            Ok(w) => Some((w, p)),
            Err(e) => {
                eprintln!("error: {e}");
                return Outcome::BadInput;
            }
        },
        None => None,
    };
    if let Some(at) = &args.groot {
        crate::monitor::attach_groot(&mut tree, &registry, at);
    }
    if !args.serve_s.is_finite() || args.serve_s < 0.0 {
        eprintln!("error: --serve-s must be a number of seconds ≥ 0");
        return Outcome::BadInput;
    }
    let result = match args.period_ms {
        Some(ms) => tick_paced(&mut tree, args.ticks, Duration::from_millis(ms), true),
        None => tick(&mut tree, args.ticks),
    };
    for (t, f) in &result.errors {
        eprintln!("tick {t}: {}: {}", f.node, f.reason);
    }
    println!("{}", format(&result));
    let mut outcome = match result.statuses.last() {
        Some(NodeStatus::Failure) => Outcome::TaskFailure,
        _ => Outcome::Success,
    };
    if let Some((w, p)) = btlog
        && let Err(e) = crate::monitor::finish_btlog(w, p)
    {
        eprintln!("error: {e}");
        outcome = Outcome::BadInput;
    }
    if args.serve_s > 0.0 {
        use std::io::Write;
        let _ = std::io::stdout().flush();
        crate::monitor::serve_for(&mut tree, Duration::from_secs_f64(args.serve_s));
    }
    outcome
}
