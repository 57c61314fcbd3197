//! What a long run shows while it runs (stderr only, so stdout stays clean for results): a
//! progress line — back-end time, plate tilt, the node at work — and now and then the
//! engine's view of the tree with each node's status — and a line per pulling action as it
//! finishes (arm, rope pulled, hand force, tilt before). Shown only on a terminal, never with
//! `--quiet`.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use hoist_engine::{NodeStatus, Tree, status_view};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// How often the tree view is printed.
const VIEW_EVERY: Duration = Duration::from_secs(10);
/// How often the progress line is refreshed.
const LINE_EVERY: Duration = Duration::from_millis(100);

pub struct Progress {
    bar: Option<ProgressBar>,
    /// Pulling actions already printed.
    shown: usize,
    last_line: Instant,
    last_view: Instant,
}

/// The path of the deepest RUNNING node (the one at work), if any.
pub fn running_node(tree: &Tree) -> Option<String> {
    tree.nodes()
        .filter(|n| n.status == NodeStatus::Running)
        .last()
        .map(|n| n.path.to_string())
}

impl Progress {
    pub fn new(quiet: bool) -> Progress {
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let bar = ProgressBar::with_draw_target(None, ProgressDrawTarget::stderr());
            bar.set_style(
                ProgressStyle::with_template("{spinner} [{elapsed_precise}] {msg}")
                    .unwrap_or_else(|_| ProgressStyle::default_spinner()),
            );
            bar
        });
        let now = Instant::now();
        Progress {
            bar,
            shown: 0,
            last_line: now,
            last_view: now,
        }
    }

    /// Print the pulling actions recorded since the last call, one line each.
    pub fn actions(&mut self, pulls: &[hoist_skills::records::PullRecord]) {
        let Some(bar) = &self.bar else { return };
        for (k, p) in pulls.iter().enumerate().skip(self.shown) {
            bar.println(format!(
                "action {}: {} {:?} {:.1} mm, {:.2} N, tilt {:.1}° before, planned in {:.0} ms",
                k + 1,
                p.arm,
                p.kind,
                p.distance_mm,
                p.force_n,
                p.tilt_before_deg,
                p.planning_s.total() * 1e3
            ));
        }
        self.shown = self.shown.max(pulls.len());
    }

    /// Refresh the line (rate-limited); `tilt_deg` when something measures it.
    pub fn update(&mut self, tree: &Tree, time_s: f64, tilt_deg: impl FnOnce() -> Option<f64>) {
        let Some(bar) = &self.bar else { return };
        if self.last_line.elapsed() < LINE_EVERY {
            return;
        }
        self.last_line = Instant::now();
        let tilt = tilt_deg().map_or_else(String::new, |t| format!("  tilt {t:6.1}°"));
        let node = running_node(tree).unwrap_or_default();
        bar.set_message(format!("t = {time_s:8.1} s{tilt}  {node}"));
        bar.tick();
        if self.last_view.elapsed() >= VIEW_EVERY {
            self.last_view = Instant::now();
            bar.suspend(|| eprintln!("{}", status_view(tree)));
        }
    }

    pub fn finish(self) {
        if let Some(bar) = self.bar {
            bar.finish_and_clear();
        }
    }
}
