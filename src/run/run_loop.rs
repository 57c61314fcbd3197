//! [`run`]: tick the tree; while it is RUNNING let time pass on the back end and check the back
//! end's health; halt the tree with the back end's reason when it reports a fault, or when the
//! time limit is reached; then measure and report.

use std::fs::File;
use std::io::BufWriter;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use hoist_engine::{Clock, NodeStatus, Shared, TraceWriter, Tree, status_view};
use hoist_robot::ArmId;

use super::assembly::Assembly;
use super::clock::BackendClock;
use super::error::RunError;
use super::planner_keys::write_planner_keys;
use super::progress::{Progress, running_node};
use super::session::{Session, World};
use super::watch::RunWatcher;
use crate::report::{FailureReport, PlateReport, Report, RunInfo, Status, Summary, read_log};

/// What a run writes and shows.
#[derive(Clone, Debug)]
pub struct RunOptions {
    pub tree: PathBuf,
    /// Write the transition trace (JSON lines) here.
    pub trace: Option<PathBuf>,
    /// No progress line or tree view.
    pub quiet: bool,
}

/// A finished run: its report and the tree as it ended (for `expect: nodes:` checks).
pub struct RunOutcome {
    pub report: Report,
    pub tree: Tree,
}

fn write_error(path: &std::path::Path, source: std::io::Error) -> RunError {
    RunError::Write {
        path: path.to_owned(),
        source,
    }
}

/// Build the tree and run it on the session's back end. The trace is written whatever the
/// outcome (empty when the tree does not load); the report is returned for the caller to
/// print and write. The `watchers` (the recorder, `--monitor`, ...) are told where the run is.
pub fn run(
    session: &Session,
    assembly: &Assembly,
    clock: &Arc<BackendClock>,
    opts: &RunOptions,
    watchers: &mut [&mut dyn RunWatcher],
) -> Result<RunOutcome, RunError> {
    let wall = Instant::now();
    let mut tree = match assembly.build(&opts.tree) {
        Ok(t) => t,
        Err(d) => {
            if let Some(p) = &opts.trace {
                File::create(p).map_err(|e| write_error(p, e))?;
            }
            return Err(RunError::Load(d));
        }
    };
    // A trace that cannot be written costs the run its trace, not its report: the problem is
    // a warning in the report.
    let mut trace_warnings = Vec::new();
    let mut trace = None;
    if let Some(p) = &opts.trace {
        match File::create(p) {
            Ok(f) => {
                let w = Shared::new(TraceWriter::new(BufWriter::new(f)));
                tree.add_observer(Box::new(w.clone()));
                trace = Some(w);
            }
            Err(e) => trace_warnings.push(format!("trace {}: {e}", p.display())),
        }
    }

    let mut meter = Meter::start(session);
    let start_s = clock.now_s();
    let mut stop: Option<FailureReport> = write_planner_keys(&mut tree, &session.planner)
        .err()
        .map(|reason| FailureReport {
            node: String::new(),
            reason,
        });
    let mut progress = Progress::new(opts.quiet);
    let mut ticks = 0u64;
    let mut status = NodeStatus::Idle;
    let period = Duration::from_secs_f64(session.tick_s);
    for w in watchers.iter_mut() {
        w.started(session, &mut tree, start_s);
    }
    while stop.is_none() {
        for w in watchers.iter_mut() {
            w.before_tick(session, clock.now_s());
        }
        status = tree.tick_once();
        ticks += 1;
        meter.sample(session);
        for w in watchers.iter_mut() {
            w.after_tick(session, &tree, clock.now_s());
        }
        if status != NodeStatus::Running {
            break;
        }
        // Let time pass (woken early by a node's timer); a tree whose timer is already due
        // would otherwise hold the world still.
        let before = clock.now();
        tree.sleep(period);
        if clock.now() == before {
            clock.sleep(period);
        }
        let fault = match clock.take_error() {
            Some(e) => Some(e.to_string()),
            None => session
                .backend
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .check()
                .err()
                .map(|e| e.to_string()),
        };
        let elapsed = clock.now_s() - start_s;
        let reason = fault.or_else(|| {
            session
                .time_limit_s
                .filter(|limit| elapsed > *limit)
                .map(|limit| {
                    format!(
                        "time limit: the tree was still running after {limit} s of simulated time (sim.time_limit_s)"
                    )
                })
        });
        if let Some(reason) = reason {
            let node = running_node(&tree).unwrap_or_default();
            tree.halt();
            stop = Some(FailureReport { node, reason });
            status = NodeStatus::Failure;
            break;
        }
        progress.update(&tree, elapsed, || meter.tilt_now(session));
        progress.actions(&lock(&session.context.log).pulls);
    }
    progress.finish();
    let watched: Vec<Result<(), String>> = watchers
        .iter_mut()
        .map(|w| w.finished(session, &tree, clock.now_s()))
        .collect();
    if !opts.quiet && std::io::IsTerminal::is_terminal(&std::io::stderr()) {
        eprint!("{}", status_view(&tree));
    }

    let failure = stop.or_else(|| {
        (status == NodeStatus::Failure).then(|| {
            tree.last_failure()
                .map(|f| FailureReport {
                    node: f.node.clone(),
                    reason: f.reason.clone(),
                })
                .unwrap_or_else(|| FailureReport {
                    node: tree
                        .nodes()
                        .next()
                        .map(|n| n.path.to_string())
                        .unwrap_or_default(),
                    reason: "the tree returned FAILURE".into(),
                })
        })
    });
    let mut records = read_log(&lock(&session.context.log));
    records
        .warnings
        .extend(watched.into_iter().filter_map(Result::err));
    let mut summary = Summary::from_records(&records.pulls, records.tumble.as_ref());
    summary.sim_time_s = clock.now_s() - start_s;
    summary.wall_time_s = wall.elapsed().as_secs_f64();
    let (plate, events) = meter.finish(session, &records.plate_tilts, &records.pulls, &mut summary);
    let report = Report {
        status: if failure.is_some() {
            Status::Failure
        } else {
            Status::Success
        },
        failure,
        plate,
        pulls: records.pulls,
        tumble: records.tumble,
        summary,
        run: RunInfo {
            tree: opts.tree.display().to_string(),
            scenario: session.scenario_name.clone(),
            backend: Some(session.backend_name()),
            seed: Some(session.planner.seed),
            ticks,
        },
        events,
        warnings: records.warnings,
        blackboard: tree.blackboard().root_json(),
    };
    let mut report = report;
    if let Some(w) = trace.and_then(|t| t.take()) {
        let p = opts.trace.clone().unwrap_or_default();
        if let Err(e) = w.finish() {
            trace_warnings.push(format!("trace {}: {e}", p.display()));
        }
    }
    report.warnings.extend(trace_warnings);
    Ok(RunOutcome { report, tree })
}

/// What the run measures beyond the skills' records.
struct Meter {
    initial_tilt_deg: Option<f64>,
    /// Largest wrist force seen (robot), N.
    max_wrist_n: Option<f64>,
}

impl Meter {
    fn start(session: &Session) -> Meter {
        Meter {
            initial_tilt_deg: match &session.world {
                World::Sim(sim) => Some(lock(sim).ground_truth().tilt_deg),
                World::Robot => None,
            },
            max_wrist_n: None,
        }
    }

    /// Per tick: the real robot's wrist forces (the simulator keeps its own maxima per step).
    fn sample(&mut self, session: &Session) {
        if let World::Robot = session.world {
            let mut b = session.backend.lock().unwrap_or_else(|e| e.into_inner());
            for arm in ArmId::BOTH {
                if let Ok(w) = b.wrench(arm) {
                    let f = w.force.norm();
                    self.max_wrist_n = Some(self.max_wrist_n.map_or(f, |m| m.max(f)));
                }
            }
        }
    }

    fn tilt_now(&self, session: &Session) -> Option<f64> {
        match &session.world {
            World::Sim(sim) => Some(lock(sim).ground_truth().tilt_deg),
            World::Robot => None,
        }
    }

    /// The plate section and the events; fills the measured summary fields.
    fn finish(
        &self,
        session: &Session,
        detected: &[f64],
        pulls: &[crate::report::PullRecord],
        summary: &mut Summary,
    ) -> (PlateReport, Vec<serde_json::Value>) {
        match &session.world {
            World::Sim(sim) => {
                let sim = lock(sim);
                let gt = sim.ground_truth();
                let stats = sim.stats();
                summary.max_hand_force_n =
                    Some(stats.max_hand_force_n[0].max(stats.max_hand_force_n[1]));
                summary.rope_drops = Some(sim.rope_drops() as u32);
                let events = sim
                    .events()
                    .iter()
                    .filter_map(|e| serde_json::to_value(e).ok())
                    .collect();
                (
                    PlateReport {
                        initial_tilt_deg: self.initial_tilt_deg,
                        final_tilt_deg: Some(gt.tilt_deg),
                        flipped: Some(gt.flipped),
                    },
                    events,
                )
            }
            World::Robot => {
                summary.max_hand_force_n = self.max_wrist_n;
                // The robot knows the plate only from DetectPlate: its records, else the
                // tilts the pulls recorded.
                let initial = detected
                    .first()
                    .copied()
                    .or_else(|| pulls.first().map(|p| p.tilt_before_deg));
                let last = detected
                    .last()
                    .copied()
                    .or_else(|| pulls.iter().rev().find_map(|p| p.tilt_after_deg));
                (
                    PlateReport {
                        initial_tilt_deg: initial,
                        final_tilt_deg: last,
                        flipped: last.map(|t| (t - 180.0).abs() <= 5.0),
                    },
                    Vec::new(),
                )
            }
        }
    }
}

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}
