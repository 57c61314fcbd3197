//! Runs the experiment's simulator runs in parallel (a rayon pool of `jobs` threads; each run is
//! one independent [`execute`] of the lifting tree, seeded, so the results do not depend on the
//! order or the job count), with a progress bar on a terminal and one line per finished run
//! otherwise.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;

use super::design::{ObstacleBox, RunSpec, weights_label};
use crate::cli::PluginArgs;
use crate::exit::Outcome;
use crate::report::Report;
use crate::run::{BackendChoice, RunRequest, execute};

/// What every run shares.
#[derive(Clone, Debug)]
pub struct RunSettings {
    pub tree: PathBuf,
    /// `--set` assignments applied to every run before the run's own weights, seed and obstacle.
    pub overrides: Vec<String>,
    pub obstacle: ObstacleBox,
    pub plugins: PluginArgs,
    /// Each run's report is written here as `<id>.json`.
    pub report_dir: PathBuf,
    pub jobs: usize,
    /// No progress bar and no per-run lines.
    pub quiet: bool,
}

/// A finished run.
pub struct RunRecord {
    pub spec: RunSpec,
    pub report: Report,
    pub outcome: Outcome,
    /// Problems the run printed (load or setup errors).
    pub message: Option<String>,
    pub report_file: PathBuf,
    pub wall_s: f64,
}

impl RunRecord {
    pub fn succeeded(&self) -> bool {
        self.outcome == Outcome::Success
    }

    /// One line for the log.
    pub fn line(&self) -> String {
        let s = &self.report.summary;
        let how = match &self.report.failure {
            None => "success".to_owned(),
            Some(f) => format!(
                "failure at {}: {}",
                if f.node.is_empty() { "start" } else { &f.node },
                f.reason.lines().next().unwrap_or_default()
            ),
        };
        format!(
            "{}: {how}; actions L{} R{}; {:.1} s",
            self.spec.id, s.actions.left, s.actions.right, self.wall_s
        )
    }
}

/// The `--set` list of one run: the shared overrides, then its weights and seed, then the
/// obstacle (replacing the scenario's obstacles) if it has one.
pub fn overrides(settings: &RunSettings, spec: &RunSpec) -> Vec<String> {
    let mut o = settings.overrides.clone();
    o.push(format!("planner.weights={}", weights_label(spec.weights)));
    o.push(format!("planner.seed={}", spec.seed));
    if spec.obstacle {
        o.push(settings.obstacle.assignment());
    }
    o
}

fn run_one(settings: &RunSettings, spec: &RunSpec) -> RunRecord {
    let began = Instant::now();
    let report_file = settings.report_dir.join(format!("{}.json", spec.id));
    let req = RunRequest {
        tree: settings.tree.clone(),
        scenario: Some(spec.scenario.clone()),
        overrides: overrides(settings, spec),
        backend: BackendChoice::Sim,
        plugins: settings.plugins.clone(),
        trace: None,
        report: Some(report_file.clone()),
        record: None,
        quiet: true,
        watch: Default::default(),
    };
    let result = execute(&req);
    RunRecord {
        spec: spec.clone(),
        report: result.report,
        outcome: result.outcome,
        message: result.message,
        report_file,
        wall_s: began.elapsed().as_secs_f64(),
    }
}

fn progress_bar(n: usize, quiet: bool) -> Option<ProgressBar> {
    (!quiet && std::io::stderr().is_terminal()).then(|| {
        let bar = ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:30.cyan/blue} {pos}/{len} runs [{elapsed_precise} < {eta_precise}] {msg}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    })
}

/// Run every spec on `settings.jobs` threads; results in the order of `specs`.
pub fn run_all(settings: &RunSettings, specs: &[RunSpec]) -> Result<Vec<RunRecord>, String> {
    std::fs::create_dir_all(&settings.report_dir)
        .map_err(|e| format!("cannot create {}: {e}", settings.report_dir.display()))?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(settings.jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {} threads: {e}", settings.jobs))?;
    let bar = progress_bar(specs.len(), settings.quiet);
    let total = specs.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let records = pool.install(|| {
        specs
            .par_iter()
            .map(|spec| {
                if let Some(b) = &bar {
                    b.set_message(format!("running {}", spec.id));
                }
                let r = run_one(settings, spec);
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                match &bar {
                    Some(b) => {
                        b.println(r.line());
                        b.inc(1);
                    }
                    None if !settings.quiet => eprintln!("[{n}/{total}] {}", r.line()),
                    None => {}
                }
                r
            })
            .collect()
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    Ok(records)
}

/// The report file of `id` under `dir`, relative to `out` for links.
pub fn relative(path: &Path, out: &Path) -> String {
    path.strip_prefix(out).unwrap_or(path).display().to_string()
}
