//! `hoist experiment sweep` and `hoist experiment merge`: check the options, run
//! [`crate::experiment::sweep`], print the summary. Exit 0 when the sweep ran and wrote its files
//! (whatever its worlds did: failures are its data), 1 when a world's run crashed (ended without
//! a report, or was killed at the wall-clock bound), 2 on bad input.

use std::path::Path;

use super::experiment::plate;
use crate::cli::{MergeArgs, SweepArgs};
use crate::exit::Outcome;
use crate::experiment::sweep::summary::SweepSummary;
use crate::experiment::sweep::{
    Distribution, Launcher, Shard, SweepConfig, SweepOutput, merge as merge_shards, run_sweep,
};

/// The distribution the flags describe: the defaults, the file's keys, then `--dist`.
fn distribution(a: &SweepArgs) -> Result<Distribution, Vec<String>> {
    let base = match &a.distribution {
        Some(path) => {
            let text =
                hoist_config::read_text(path).map_err(|p| vec![format!("--distribution {p}")])?;
            Distribution::from_yaml(&text, path).map_err(|e| vec![e])?
        }
        None => Distribution::default(),
    };
    let d = base.with_assignments(&a.dist).map_err(|e| vec![e])?;
    let problems: Vec<String> = d
        .problems()
        .into_iter()
        .map(|p| format!("distribution: {p}"))
        .collect();
    if problems.is_empty() {
        Ok(d)
    } else {
        Err(problems)
    }
}

/// The config the flags describe, or every problem with them.
pub fn config(a: &SweepArgs) -> Result<SweepConfig, Vec<String>> {
    let mut problems = Vec::new();
    let d = match distribution(a) {
        Ok(d) => Some(d),
        Err(p) => {
            problems.extend(p);
            None
        }
    };
    if a.n == 0 {
        problems.push("--n must be at least 1".into());
    }
    let jobs = super::common::jobs(a.jobs).unwrap_or_else(|| {
        problems.push("--jobs must be at least 1".into());
        0
    });
    if a.timeout_s == 0 {
        problems.push("--timeout-s must be at least 1".into());
    }
    let shard = match &a.shard {
        None => Some(Shard::ALL),
        Some(s) => match Shard::parse(s, |k| std::env::var(k).ok()) {
            Ok(s) => Some(s),
            Err(e) => {
                problems.push(e);
                None
            }
        },
    };
    if !a.tree.is_file() {
        problems.push(format!("--tree {}: no such tree file", a.tree.display()));
    }
    let mut plate_files = Vec::new();
    if let Some(d) = &d {
        for p in &d.plates {
            match plate(p) {
                Ok(p) => plate_files.push(p.scenario),
                Err(e) => problems.push(format!("distribution: plates: {e}")),
            }
        }
    }
    let exe = std::env::current_exe()
        .map_err(|e| format!("cannot find the hoist executable to run the worlds: {e}"));
    let exe = match exe {
        Ok(e) => Some(e),
        Err(e) => {
            problems.push(e);
            None
        }
    };
    match (d, shard, exe) {
        (Some(distribution), Some(shard), Some(exe)) if problems.is_empty() => Ok(SweepConfig {
            out: a.out.clone(),
            n: a.n,
            seed: a.seed,
            shard,
            distribution,
            overrides: a.set.clone(),
            plate_files,
            launcher: Launcher {
                exe,
                tree: a.tree.clone(),
                plugins: a.plugins.clone(),
                timeout_s: a.timeout_s,
            },
            jobs,
            quiet: a.quiet,
        }),
        _ => Err(problems),
    }
}

fn print_summary(s: &SweepSummary) {
    println!("success: {}", s.success.describe());
    println!(
        "rejected by the feasibility check: {}",
        s.rejected.describe()
    );
    let c = &s.counts;
    println!(
        "outcomes: {} succeeded, {} failed, {} rejected, {} crashed; rope drops {}; runs with an invariant violated {}; clean failures {}",
        c["succeeded"],
        c["failed"],
        c["rejected"],
        c["crashed"],
        s.rope_drops,
        s.runs_with_violations,
        s.clean_failures.describe()
    );
    for t in &s.taxonomy {
        println!("{:4}  {}: {}", t.count, t.node, t.class);
    }
}

fn finish(result: Result<SweepOutput, crate::experiment::ExperimentError>, out: &Path) -> Outcome {
    let done = match result {
        Ok(d) => d,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    let crashed = match (&done.summary, &done.shard_file) {
        (Some(s), _) => {
            print_summary(s);
            s.counts["crashed"]
        }
        (None, Some(shard)) => {
            let results = &shard.results;
            let ok = results
                .iter()
                .filter(|r| {
                    r.result.outcome == crate::experiment::sweep::outcome::OutcomeClass::Succeeded
                })
                .count();
            println!(
                "shard {}: {ok} of {} worlds succeeded; merge the shards with `hoist experiment merge`",
                shard.shard,
                results.len()
            );
            results
                .iter()
                .filter(|r| {
                    r.result.outcome == crate::experiment::sweep::outcome::OutcomeClass::Crashed
                })
                .count() as u64
        }
        (None, None) => 0,
    };
    println!(
        "{:.1} s; {} files in {}",
        done.wall_s,
        done.files.len(),
        out.display()
    );
    if crashed == 0 {
        Outcome::Success
    } else {
        Outcome::TaskFailure
    }
}

pub fn sweep(a: &SweepArgs) -> Outcome {
    if a.show_distribution {
        return match distribution(a) {
            Ok(d) => {
                print!("{}", d.to_yaml());
                Outcome::Success
            }
            Err(problems) => {
                for p in problems {
                    eprintln!("error: {p}");
                }
                Outcome::BadInput
            }
        };
    }
    let config = match config(a) {
        Ok(c) => c,
        Err(problems) => {
            for p in problems {
                eprintln!("error: {p}");
            }
            return Outcome::BadInput;
        }
    };
    finish(run_sweep(&config), &config.out)
}

pub fn merge(a: &MergeArgs) -> Outcome {
    finish(merge_shards(&a.dirs, &a.out), &a.out)
}
