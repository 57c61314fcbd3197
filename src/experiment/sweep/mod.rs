//! `hoist experiment sweep` and `hoist experiment merge`: the flip on many worlds drawn from a
//! documented distribution around the paper's plates (docs/sweep.md).
//!
//! A sweep draws world k of N from its own random stream of `--seed` ([`distribution`]), writes
//! it as a scenario file ([`world`]), runs it as its own `hoist run` process over `--jobs`
//! threads ([`exec`]), and reads its report into a result ([`outcome`]). `--shard I/N` runs the
//! worlds whose index is I modulo N and writes the partial result `shard.json`; `merge` puts
//! shards together. An unsharded sweep is the one shard 0/1, so both end in `write_results`:
//! `summary.json` and `summary.md` (success rate with its Wilson interval, outcome counts, the
//! failure taxonomy, rope drops, invariant violations, clean failures, success per parameter —
//! [`summary`]), `plots/success_<parameter>.svg`, `failures/<id>.yaml` (each failure's
//! scenario, first line how it ended) and `timing.json` (wall times: the only part that is not
//! reproducible, kept out of the summary so that merged shards equal the unsharded sweep).
//! Nothing here plans or simulates: the worlds' runs do.

pub mod distribution;
pub mod exec;
pub mod outcome;
pub mod shard;
pub mod stats;
pub mod summary;
pub mod world;

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::experiment::ExperimentError;
use crate::plots;
use crate::scenario;
pub use distribution::Distribution;
pub use exec::Launcher;
use outcome::{OutcomeClass, RunResult};
pub use shard::Shard;
use summary::{SweepHeader, SweepSummary};
use world::{BasePlate, World};

/// Everything `hoist experiment sweep` was asked for.
#[derive(Clone, Debug)]
pub struct SweepConfig {
    pub out: PathBuf,
    pub n: u64,
    pub seed: u64,
    pub shard: Shard,
    pub distribution: Distribution,
    /// `--set` assignments for every world's scenario.
    pub overrides: Vec<String>,
    /// The base plates' scenario files, in the order of `distribution.plates`.
    pub plate_files: Vec<PathBuf>,
    pub launcher: Launcher,
    pub jobs: usize,
    /// No progress bar and no per-world lines.
    pub quiet: bool,
}

/// A world's wall time (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunTime {
    pub id: String,
    pub wall_s: f64,
}

/// Wall-clock facts of a shard (not reproducible).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardTiming {
    pub shard: Shard,
    pub jobs: usize,
    pub wall_s: f64,
    pub runs: Vec<RunTime>,
}

/// One world's entry in `shard.json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldResult {
    pub world: World,
    pub result: RunResult,
}

/// The partial result of one shard (`shard.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardFile {
    pub sweep: SweepHeader,
    pub shard: Shard,
    pub results: Vec<WorldResult>,
    pub timing: ShardTiming,
}

/// What a finished sweep (or merge) wrote.
pub struct SweepOutput {
    pub summary: Option<SweepSummary>,
    pub shard_file: Option<ShardFile>,
    pub files: Vec<PathBuf>,
    pub wall_s: f64,
}

fn io_error(path: &Path, e: std::io::Error) -> ExperimentError {
    ExperimentError(format!("cannot write {}: {e}", path.display()))
}

fn write(path: &Path, text: &str, files: &mut Vec<PathBuf>) -> Result<(), ExperimentError> {
    std::fs::write(path, text).map_err(|e| io_error(path, e))?;
    files.push(path.to_owned());
    Ok(())
}

fn write_json(
    path: &Path,
    value: &impl Serialize,
    files: &mut Vec<PathBuf>,
) -> Result<(), ExperimentError> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| ExperimentError(format!("cannot serialise {}: {e}", path.display())))?;
    write(path, &(text + "\n"), files)
}

fn create_dir(path: &Path) -> Result<(), ExperimentError> {
    std::fs::create_dir_all(path)
        .map_err(|e| ExperimentError(format!("cannot create {}: {e}", path.display())))
}

/// The sweep's identity, as its shards and summary record it.
pub fn header(config: &SweepConfig) -> SweepHeader {
    SweepHeader {
        seed: config.seed,
        n: config.n,
        tree: config.launcher.tree.display().to_string(),
        distribution: config.distribution.clone(),
        overrides: config.overrides.clone(),
        hoist_version: env!("CARGO_PKG_VERSION").to_owned(),
    }
}

/// The base plates, loaded and checked; every problem at once.
fn base_plates(config: &SweepConfig) -> Result<Vec<BasePlate>, ExperimentError> {
    let mut problems = Vec::new();
    let mut plates = Vec::new();
    for (name, path) in config.distribution.plates.iter().zip(&config.plate_files) {
        if let Err(e) = scenario::load(path, &[]) {
            problems.push(e.to_string());
            continue;
        }
        let parsed = std::fs::read_to_string(path)
            .map_err(|e| e.to_string())
            .and_then(|t| serde_saphyr::from_str(&t).map_err(|e| e.to_string()));
        match parsed {
            Ok(file) => plates.push(BasePlate {
                name: name.clone(),
                file,
            }),
            Err(e) => problems.push(format!("{}: {e}", path.display())),
        }
    }
    if problems.is_empty() {
        Ok(plates)
    } else {
        Err(ExperimentError(problems.join("\n")))
    }
}

/// Where world `w` comes from, for the comment heading its files.
fn origin(h: &SweepHeader, w: &World) -> String {
    format!(
        "world {} of `hoist experiment sweep --n {} --seed {}` (base plate {})",
        w.index, h.n, h.seed, w.plate
    )
}

/// The shard's worlds, drawn and checked as scenarios (a world that does not load is bad
/// input of the distribution or of `--set`).
pub fn worlds(config: &SweepConfig) -> Result<Vec<World>, ExperimentError> {
    let bases = base_plates(config)?;
    let mut problems = Vec::new();
    let mut out = Vec::new();
    for i in (0..config.n).filter(|i| config.shard.contains(*i)) {
        let draw = config.distribution.sample(config.seed, i);
        let made = World::new(i, &bases[draw.plate], draw, &config.overrides).and_then(|w| {
            scenario::load_str(
                &w.scenario_yaml,
                Path::new(&format!("world {}", w.id)),
                Path::new("."),
                &[],
            )
            .map(|_| w)
            .map_err(|e| e.to_string())
        });
        match made {
            Ok(w) => out.push(w),
            Err(e) => problems.push(format!("world {i}: {e}")),
        }
    }
    if problems.is_empty() {
        Ok(out)
    } else {
        problems.truncate(10);
        Err(ExperimentError(problems.join("\n")))
    }
}

fn progress_bar(n: usize, quiet: bool) -> Option<ProgressBar> {
    (!quiet && std::io::stderr().is_terminal()).then(|| {
        let bar = ProgressBar::with_draw_target(Some(n as u64), ProgressDrawTarget::stderr());
        bar.set_style(
            ProgressStyle::with_template(
                "{bar:30.cyan/blue} {pos}/{len} worlds [{elapsed_precise} < {eta_precise}] {msg}",
            )
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    })
}

/// Run one shard of the sweep: every world's file, report and log in `out`, its reproducer
/// if it failed, and `shard.json`; for the whole sweep (shard 0/1) also the summary.
pub fn run_sweep(config: &SweepConfig) -> Result<SweepOutput, ExperimentError> {
    let began = Instant::now();
    let worlds = worlds(config)?;
    let h = header(config);
    let out = &config.out;
    for d in ["worlds", "runs"] {
        create_dir(&out.join(d))?;
    }
    let mut files = Vec::new();
    for w in &worlds {
        let p = out.join("worlds").join(format!("{}.yaml", w.id));
        write(&p, &w.file_text(&origin(&h, w)), &mut files)?;
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(config.jobs.max(1))
        .build()
        .map_err(|e| ExperimentError(format!("cannot start {} threads: {e}", config.jobs)))?;
    let bar = progress_bar(worlds.len(), config.quiet);
    let total = worlds.len();
    let done = std::sync::atomic::AtomicUsize::new(0);
    let ran: Vec<(RunResult, f64)> = pool.install(|| {
        worlds
            .par_iter()
            .map(|w| {
                let scenario = out.join("worlds").join(format!("{}.yaml", w.id));
                let report = out.join("runs").join(format!("{}.json", w.id));
                let log = out.join("runs").join(format!("{}.log", w.id));
                let r = config.launcher.run(&scenario, &report, &log);
                let result = RunResult::from_run(r.exit, r.report.as_ref());
                let line = match result.outcome {
                    OutcomeClass::Succeeded => format!("{}: succeeded", w.id),
                    _ => format!("{}: {}", w.id, result.ended()),
                };
                let line = format!("{} ({:.1} s)", line.lines().next().unwrap_or(""), r.wall_s);
                let k = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                match &bar {
                    Some(b) => {
                        b.println(line);
                        b.inc(1);
                    }
                    None if !config.quiet => eprintln!("[{k}/{total}] {line}"),
                    None => {}
                }
                (result, r.wall_s)
            })
            .collect()
    });
    if let Some(b) = bar {
        b.finish_and_clear();
    }
    let timing = ShardTiming {
        shard: config.shard,
        jobs: config.jobs,
        wall_s: began.elapsed().as_secs_f64(),
        runs: worlds
            .iter()
            .zip(&ran)
            .map(|(w, (_, s))| RunTime {
                id: w.id.clone(),
                wall_s: *s,
            })
            .collect(),
    };
    let shard_file = ShardFile {
        sweep: h,
        shard: config.shard,
        results: worlds
            .into_iter()
            .zip(ran)
            .map(|(world, (result, _))| WorldResult { world, result })
            .collect(),
        timing,
    };
    write_reproducers(out, &shard_file.sweep, &shard_file.results, &mut files)?;
    write_json(&out.join("shard.json"), &shard_file, &mut files)?;
    let summary = if config.shard.count == 1 {
        let s = write_results(out, std::slice::from_ref(&shard_file), &mut files)?;
        Some(s)
    } else {
        None
    };
    Ok(SweepOutput {
        summary,
        shard_file: Some(shard_file),
        files,
        wall_s: began.elapsed().as_secs_f64(),
    })
}

/// `failures/<id>.yaml` for every world that failed or crashed.
fn write_reproducers(
    out: &Path,
    h: &SweepHeader,
    results: &[WorldResult],
    files: &mut Vec<PathBuf>,
) -> Result<(), ExperimentError> {
    let failed: Vec<&WorldResult> = results
        .iter()
        .filter(|r| {
            matches!(
                r.result.outcome,
                OutcomeClass::Failed | OutcomeClass::Crashed
            )
        })
        .collect();
    if failed.is_empty() {
        return Ok(());
    }
    create_dir(&out.join("failures"))?;
    for r in failed {
        let p = out.join("failures").join(format!("{}.yaml", r.world.id));
        let text = r
            .world
            .reproducer_text(&r.result.ended(), &origin(h, &r.world), &h.tree);
        write(&p, &text, files)?;
    }
    Ok(())
}

/// The summary, its Markdown, the plots and the timing of the whole sweep made of `shards`.
fn write_results(
    out: &Path,
    shards: &[ShardFile],
    files: &mut Vec<PathBuf>,
) -> Result<SweepSummary, ExperimentError> {
    let header = shards
        .first()
        .map(|s| s.sweep.clone())
        .ok_or_else(|| ExperimentError("no shard to summarise".into()))?;
    let mut results: Vec<&WorldResult> = shards.iter().flat_map(|s| &s.results).collect();
    results.sort_by_key(|r| r.world.index);
    let pairs: Vec<(World, RunResult)> = results
        .iter()
        .map(|r| (r.world.clone(), r.result.clone()))
        .collect();
    let summary = SweepSummary::new(header, &pairs);
    write_json(&out.join("summary.json"), &summary, files)?;
    write(&out.join("summary.md"), &summary.markdown(), files)?;
    create_dir(&out.join("plots"))?;
    for p in &summary.parameters {
        let path = out.join("plots").join(format!("success_{}.svg", p.name));
        let title = format!(
            "success against {} ({} worlds, seed {})",
            p.name, summary.worlds, summary.sweep.seed
        );
        plots::success_svg(p, &title)
            .and_then(|svg| plots::write_svg(&svg, &path))
            .map_err(|e| ExperimentError(format!("{}: {e}", path.display())))?;
        files.push(path);
    }
    let mut runs: Vec<&RunTime> = shards.iter().flat_map(|s| &s.timing.runs).collect();
    runs.sort_by(|a, b| a.id.cmp(&b.id));
    let walls: Vec<f64> = runs.iter().map(|r| r.wall_s).collect();
    let timing = serde_json::json!({
        "shards": shards.iter().map(|s| serde_json::json!({
            "shard": s.shard, "jobs": s.timing.jobs, "wall_s": s.timing.wall_s
        })).collect::<Vec<_>>(),
        "run_wall_s": {
            "total": walls.iter().sum::<f64>(),
            "mean": if walls.is_empty() { 0.0 } else { walls.iter().sum::<f64>() / walls.len() as f64 },
            "max": walls.iter().copied().fold(0.0, f64::max),
        },
        "runs": runs,
    });
    write_json(&out.join("timing.json"), &timing, files)?;
    Ok(summary)
}

fn read_shard(dir: &Path) -> Result<ShardFile, String> {
    let path = dir.join("shard.json");
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| {
        format!(
            "{}:{}:{}: not a sweep shard: {e}",
            path.display(),
            e.line(),
            e.column()
        )
    })
}

/// Combine the shards in `dirs` into the sweep's results in `out`. The shards must be of one
/// sweep (same seed, size, tree, distribution and overrides) and together cover it once.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<SweepOutput, ExperimentError> {
    let began = Instant::now();
    let mut problems = Vec::new();
    let mut shards = Vec::new();
    for d in dirs {
        match read_shard(d) {
            Ok(s) => shards.push((d, s)),
            Err(e) => problems.push(e),
        }
    }
    if let Some((first_dir, first)) = shards.first() {
        for (d, s) in &shards[1..] {
            if s.sweep != first.sweep {
                problems.push(format!(
                    "{} is a shard of another sweep than {} (seed, size, tree, distribution or \
                     --set differ)",
                    d.display(),
                    first_dir.display()
                ));
            }
            if s.shard.count != first.shard.count {
                problems.push(format!(
                    "{} is shard {} but {} is shard {}: the counts differ",
                    d.display(),
                    s.shard,
                    first_dir.display(),
                    first.shard
                ));
            }
        }
        let mut seen = std::collections::BTreeMap::new();
        for (d, s) in &shards {
            if let Some(other) = seen.insert(s.shard.index, *d) {
                problems.push(format!(
                    "shard {} is given twice: {} and {}",
                    s.shard,
                    other.display(),
                    d.display()
                ));
            }
        }
        let count = first.shard.count;
        let missing: Vec<String> = (0..count)
            .filter(|i| !seen.contains_key(i))
            .map(|i| format!("{i}/{count}"))
            .collect();
        if !missing.is_empty() {
            problems.push(format!("missing shards: {}", missing.join(", ")));
        }
    } else if problems.is_empty() {
        problems.push("no shard directories given".into());
    }
    if !problems.is_empty() {
        return Err(ExperimentError(problems.join("\n")));
    }
    create_dir(out)?;
    let shards: Vec<ShardFile> = shards.into_iter().map(|(_, s)| s).collect();
    let mut files = Vec::new();
    for s in &shards {
        write_reproducers(out, &s.sweep, &s.results, &mut files)?;
    }
    let summary = write_results(out, &shards, &mut files)?;
    Ok(SweepOutput {
        summary: Some(summary),
        shard_file: None,
        files,
        wall_s: began.elapsed().as_secs_f64(),
    })
}
