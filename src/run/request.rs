//! [`execute`]: one whole run from the command line's terms, writing the report and the trace
//! on every path.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use hoist_engine::{Diagnostics, SubstitutionRules, Tree};
use hoist_ur3e::RobotFile;

use super::assembly::Assembly;
use super::clock::BackendClock;
use super::error::{RunError, SetupError};
use super::run_loop::{RunOptions, run};
use super::session::Session;
use super::watch::{Attach, RunWatcher};
use crate::cli::PluginArgs;
use crate::commands::common;
use crate::exit::Outcome;
use crate::monitor::watch::{WatchOptions, WatchRun};
use crate::report::Report;
use crate::scenario::{self, Scenario, Substitutions};

/// A recorder's attachments and the recorder (none when the run is not recorded).
type Recording = (Attach, Option<Box<dyn RunWatcher>>);

/// Which back end a run uses.
#[derive(Clone, Debug, PartialEq)]
pub enum BackendChoice {
    /// The scenario's simulated world.
    Sim,
    /// Two UR3e controllers, as the robot file says.
    Ur3e { robot_file: PathBuf },
}

/// A run as `hoist run` describes it.
#[derive(Clone, Debug)]
pub struct RunRequest {
    pub tree: PathBuf,
    /// `None`: the shipped default (the plywood board).
    pub scenario: Option<PathBuf>,
    /// `--set KEY=VALUE` (with `--seed N` as `planner.seed=N`), applied before validation.
    pub overrides: Vec<String>,
    pub backend: BackendChoice,
    pub plugins: PluginArgs,
    pub trace: Option<PathBuf>,
    pub report: Option<PathBuf>,
    /// Record the run for the rerun viewer here (needs the `rerun` feature).
    pub record: Option<PathBuf>,
    pub quiet: bool,
    /// `--groot`, `--btlog`, `--monitor`, `--pace`.
    pub watch: WatchOptions,
}

/// How a run ended: the exit code, the report (always; a failure report when the run could not
/// start), the tree if it was built, and what to tell the user on stderr.
pub struct RunResult {
    pub outcome: Outcome,
    pub report: Report,
    pub tree: Option<Tree>,
    /// Problems to print (load diagnostics, setup errors), one per line.
    pub message: Option<String>,
}

impl RunResult {
    fn refused(tree: &Path, outcome: Outcome, message: String) -> RunResult {
        RunResult {
            outcome,
            report: Report::failed_before_start(&tree.display().to_string(), message.clone()),
            tree: None,
            message: Some(message),
        }
    }
}

/// Load the scenario and run; the report (`req.report`) and the trace (`req.trace`) are written
/// whatever happens — unless they cannot be: output paths are checked before anything runs
/// (`check_outputs`), and a refused one ends the run at once (exit 2) with nothing written.
pub fn execute(req: &RunRequest) -> RunResult {
    if let Err(message) = check_outputs(req) {
        return RunResult::refused(&req.tree, Outcome::BadInput, message);
    }
    let loaded = match &req.scenario {
        Some(p) => scenario::load(p, &req.overrides),
        None => scenario::load_default(&req.overrides),
    };
    let mut result = match loaded {
        Ok(s) => execute_scenario(&s, req),
        Err(e) => RunResult::refused(&req.tree, Outcome::BadInput, e.to_string()),
    };
    finish_files(req, &mut result);
    result
}

/// Run `req.tree` in a loaded scenario (the scenario fields of `req` are not read). Writes no
/// report; the trace if asked.
pub fn execute_scenario(scenario: &Scenario, req: &RunRequest) -> RunResult {
    let tree = &req.tree;
    let (attach, mut recorder) = match open_recorder(req, scenario) {
        Ok(r) => r,
        Err(e) => return RunResult::refused(tree, Outcome::BadInput, e),
    };
    let session = match &req.backend {
        BackendChoice::Sim => Session::sim(scenario, attach),
        BackendChoice::Ur3e { robot_file } => RobotFile::load(robot_file)
            .map_err(SetupError::RobotFile)
            .and_then(|file| Session::ur3e(scenario, &file, attach)),
    };
    let session = match session {
        Ok(s) => s,
        Err(e) => {
            let outcome = if e.is_bad_input() {
                Outcome::BadInput
            } else {
                Outcome::TaskFailure
            };
            return RunResult::refused(tree, outcome, e.to_string());
        }
    };
    let registry = match common::NodeSources::from_args(&req.plugins, &scenario.plugins)
        .and_then(|s| s.registry())
    {
        Ok((registry, _loaded)) => registry,
        Err(e) => return RunResult::refused(tree, Outcome::BadInput, e.to_string()),
    };
    let rules = match scenario.substitutions.as_ref().map(load_rules).transpose() {
        Ok(r) => r,
        Err(d) => return RunResult::refused(tree, Outcome::BadInput, d.to_string()),
    };
    if let Err(e) = req.watch.check() {
        return RunResult::refused(tree, Outcome::BadInput, e);
    }
    let mut watch = req.watch.any().then(|| {
        let title = tree.display().to_string();
        WatchRun::new(req.watch.clone(), registry.clone(), title)
    });
    let clock = Arc::new(BackendClock::new(session.backend.clone()));
    let assembly = Assembly {
        registry,
        resources: session.resources(),
        clock: clock.clone(),
        rules,
        allow_paths: req.plugins.allow_paths.clone(),
    };
    let opts = RunOptions {
        tree: tree.clone(),
        trace: req.trace.clone(),
        quiet: req.quiet,
    };
    // A `&mut dyn` does not shorten its object's lifetime inside an `Option`: coerce each one.
    let mut watchers: Vec<&mut dyn RunWatcher> = Vec::new();
    if let Some(w) = recorder.as_deref_mut() {
        watchers.push(w);
    }
    if let Some(w) = watch.as_mut() {
        watchers.push(w);
    }
    match run(&session, &assembly, &clock, &opts, &mut watchers) {
        Ok(out) => RunResult {
            outcome: if out.report.succeeded() {
                Outcome::Success
            } else {
                Outcome::TaskFailure
            },
            report: out.report,
            tree: Some(out.tree),
            message: None,
        },
        Err(RunError::Load(d)) => {
            let text = d
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join("\n");
            let mut r = RunResult::refused(tree, Outcome::BadInput, text.clone());
            r.message = Some(format!(
                "{text}\n{} problem{}",
                d.len(),
                if d.len() == 1 { "" } else { "s" }
            ));
            r
        }
        Err(e) => RunResult::refused(tree, Outcome::BadInput, e.to_string()),
    }
}

/// The recorder `req.record` asks for, its file created: what it attaches to the session, and
/// the recorder to tell where the run is.
#[cfg(feature = "rerun")]
fn open_recorder(req: &RunRequest, scenario: &Scenario) -> Result<Recording, String> {
    let Some(path) = &req.record else {
        return Ok((Attach::default(), None));
    };
    let tree = req.tree.display();
    let name = match &scenario.name {
        Some(s) => format!("{tree} in {s}"),
        None => tree.to_string(),
    };
    let recorder = crate::record::Recorder::create(path, &name)?;
    Ok((recorder.attach(), Some(Box::new(recorder))))
}

/// Without the SDK there is no recorder: asking for one is bad input.
#[cfg(not(feature = "rerun"))]
fn open_recorder(req: &RunRequest, _scenario: &Scenario) -> Result<Recording, String> {
    match req.record {
        Some(_) => Err(super::RECORD_NEEDS_FEATURE.to_owned()),
        None => Ok((Attach::default(), None)),
    }
}

/// Substitution rules from a scenario: a JSON or YAML file (a regular file of bounded size, as
/// a tree file is read), or the rules inline.
fn load_rules(s: &Substitutions) -> Result<SubstitutionRules, Diagnostics> {
    match s {
        Substitutions::File(p) => {
            let yaml = matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "yml"));
            if !yaml {
                return SubstitutionRules::load(p);
            }
            let text = hoist_engine::document::read_text(p).map_err(|d| Diagnostics(vec![d]))?;
            // Read as hoist-config reads scenario files: located problems, duplicate keys
            // named, within the same limits.
            let name = p.display().to_string();
            let reading = hoist_config::Document::parse(&text, &name)
                .map(|doc| doc.read::<serde_json::Value>());
            let (value, problems) = match reading {
                Ok(r) => (r.value, r.problems),
                Err(problems) => (None, problems.0),
            };
            match value {
                Some(v) if problems.is_empty() => SubstitutionRules::from_json(&v.to_string(), p),
                _ => Err(Diagnostics(
                    problems.iter().map(|x| rules_problem(p, x)).collect(),
                )),
            }
        }
        Substitutions::Inline(v) => {
            SubstitutionRules::from_json(&v.to_string(), Path::new("scenario substitutions"))
        }
    }
}

/// A problem of a YAML substitution file as the engine reports problems of rules.
fn rules_problem(file: &Path, p: &hoist_config::Problem) -> hoist_engine::Diagnostic {
    let (line, col) = p.at.line_col.unwrap_or((1, 1));
    let n = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
    let reason = if p.key.is_empty() {
        p.message.clone()
    } else {
        format!("{}: {}", p.key, p.message)
    };
    hoist_engine::Diagnostic {
        location: hoist_engine::Location {
            file: file.to_path_buf(),
            pos: hoist_engine::Pos::new(n(line), n(col)),
        },
        node_path: None,
        problem: hoist_engine::Problem::MalformedRules { reason },
    }
}

/// The files a run writes, checked before it starts: each must be writable, none may be one of
/// the run's inputs (the tree, the scenario, the robot file, a plugin), and no two may be the
/// same file. A path that does not exist yet is created empty (so a directory that is not
/// there, or not writable, is found now and not after an hour of running).
pub fn check_outputs(req: &RunRequest) -> Result<(), String> {
    let outputs: Vec<(&str, &Path)> = [
        ("--report", req.report.as_deref()),
        ("--trace", req.trace.as_deref()),
        ("--record", req.record.as_deref()),
    ]
    .into_iter()
    .filter_map(|(flag, p)| p.map(|p| (flag, p)))
    .collect();
    let mut inputs: Vec<(String, &Path)> = vec![("the tree".into(), req.tree.as_path())];
    if let Some(s) = &req.scenario {
        inputs.push(("the scenario".into(), s));
    }
    if let BackendChoice::Ur3e { robot_file } = &req.backend {
        inputs.push(("the robot file".into(), robot_file));
    }
    for p in &req.plugins.plugins {
        inputs.push(("a plugin".into(), p));
    }
    for (i, (flag, path)) in outputs.iter().enumerate() {
        let shown = path.display();
        for (other, q) in &outputs[..i] {
            if same_file(path, q) {
                return Err(format!("{flag} {shown}: the same file as {other}"));
            }
        }
        for (what, q) in &inputs {
            if same_file(path, q) {
                return Err(format!(
                    "{flag} {shown}: is {what}, an input of this run (it would be overwritten)"
                ));
            }
        }
        if path.is_dir() {
            return Err(format!("{flag} {shown}: is a directory"));
        }
        std::fs::OpenOptions::new()
            .append(true)
            .create(true)
            .open(path)
            .map_err(|e| format!("{flag} {shown}: cannot write: {e}"))?;
    }
    Ok(())
}

/// Whether `a` and `b` name one file (resolving links and `..`; a file not there yet by its
/// folder).
fn same_file(a: &Path, b: &Path) -> bool {
    let resolve = |p: &Path| {
        p.canonicalize().ok().or_else(|| {
            let dir = match p.parent() {
                Some(d) if !d.as_os_str().is_empty() => d,
                _ => Path::new("."),
            };
            Some(dir.canonicalize().ok()?.join(p.file_name()?))
        })
    };
    match (resolve(a), resolve(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// Write the report, and an empty trace when the run failed before the tree existed.
fn finish_files(req: &RunRequest, result: &mut RunResult) {
    if result.tree.is_none()
        && let Some(p) = &req.trace
        && let Err(e) = std::fs::File::create(p)
    {
        push_message(result, format!("cannot write {}: {e}", p.display()));
    }
    let plan = result
        .report
        .tumble
        .as_mut()
        .and_then(|t| t.extra.remove("plan"));
    if let (Some(p), Some(plan)) = (&req.report, plan) {
        // The tumbling trajectory's plot next to the report (the plan itself stays out of it).
        let svg = p.with_extension("tumble.svg");
        let written = serde_json::from_value::<hoist_skills::tumbling::optimiser::TumblePlan>(plan)
            .map_err(|e| e.to_string())
            .and_then(|plan| {
                crate::plots::write_tumble_svg(&plan, &svg).map_err(|e| e.to_string())
            });
        match written {
            Ok(()) => {
                if let Some(t) = result.report.tumble.as_mut() {
                    t.extra
                        .insert("plot".into(), svg.display().to_string().into());
                }
            }
            Err(e) => push_message(result, format!("cannot write {}: {e}", svg.display())),
        }
    }
    if let Some(p) = &req.report
        && let Err(e) = result.report.write(p)
    {
        push_message(result, format!("cannot write {}: {e}", p.display()));
        result.outcome = Outcome::BadInput;
    }
}

fn push_message(result: &mut RunResult, line: String) {
    result.message = Some(match result.message.take() {
        Some(m) => format!("{m}\n{line}"),
        None => line,
    });
}
