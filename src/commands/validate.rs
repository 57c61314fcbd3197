//! `hoist validate TREE... [--btcpp] [--models FILE.xml] [--format text|json|junit]`: load and
//! check trees; every problem with FILE:LINE:COL. `--btcpp` adds the portability warnings of
//! [`crate::btcpp`]; `--models` checks against a Groot2 palette ([`crate::palette`]) instead
//! of the registered skills and plugins.
//!
//! `--format json` prints `{"files": [{"file", "ok", "problems": [{"file", "line", "col",
//! "node_path", "message"}], "warnings": [...]}], "problems": N, "warnings": M}`; `--format
//! junit` one test case per tree file (a failure lists its problems; warnings go to
//! `<system-out>`). Exit 2 if any file has a problem; warnings alone exit 0.

use std::path::Path;
use std::time::Instant;

use hoist_engine::{Diagnostic, Registry, TreeBuilder, TreeFiles};
use serde_json::json;

use crate::btcpp::{self, Warning};
use crate::cli::{ReportFormat, ValidateArgs};
use crate::commands::common;
use crate::commands::junit::{self, Case, CaseOutcome};
use crate::exit::Outcome;
use crate::palette;

/// What validation found in one tree file.
pub struct FileResult {
    pub file: String,
    pub problems: Vec<Diagnostic>,
    pub warnings: Vec<Warning>,
    pub time_s: f64,
}

/// Validate one tree file against `registry`; with `btcpp`, add the portability warnings.
pub fn validate_file(
    registry: &Registry,
    path: &Path,
    btcpp: bool,
    allowed: &[std::path::PathBuf],
) -> FileResult {
    let began = Instant::now();
    let (problems, warnings) = match TreeFiles::load_allowing(path, allowed) {
        Ok(files) => {
            let warnings = if btcpp {
                btcpp::check(&files)
            } else {
                Vec::new()
            };
            (TreeBuilder::new(registry).validate(&files).0, warnings)
        }
        Err(d) => (d.0, Vec::new()),
    };
    FileResult {
        file: path.display().to_string(),
        problems,
        warnings,
        time_s: began.elapsed().as_secs_f64(),
    }
}

fn problem_json(d: &Diagnostic) -> serde_json::Value {
    json!({
        "file": d.location.file.display().to_string(),
        "line": d.location.pos.line,
        "col": d.location.pos.col,
        "node_path": d.node_path,
        "message": d.problem.to_string(),
        "text": d.to_string(),
    })
}

/// The `--format json` document.
pub fn to_json(results: &[FileResult]) -> serde_json::Value {
    let files: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            json!({
                "file": r.file,
                "ok": r.problems.is_empty(),
                "problems": r.problems.iter().map(problem_json).collect::<Vec<_>>(),
                "warnings": r.warnings,
            })
        })
        .collect();
    json!({
        "files": files,
        "problems": results.iter().map(|r| r.problems.len()).sum::<usize>(),
        "warnings": results.iter().map(|r| r.warnings.len()).sum::<usize>(),
    })
}

/// The `--format junit` document.
pub fn to_junit(results: &[FileResult]) -> String {
    let cases: Vec<Case> = results
        .iter()
        .map(|r| {
            let lines = |v: Vec<String>| v.join("\n");
            let warnings = lines(r.warnings.iter().map(ToString::to_string).collect());
            let outcome = if r.problems.is_empty() {
                CaseOutcome::Passed
            } else {
                let n = r.problems.len();
                CaseOutcome::Failed(
                    format!("{n} problem{}", if n == 1 { "" } else { "s" }),
                    lines(r.problems.iter().map(ToString::to_string).collect()),
                )
            };
            Case {
                name: r.file.clone(),
                classname: "hoist validate".into(),
                time_s: r.time_s,
                outcome,
                output: warnings,
            }
        })
        .collect();
    junit::document("hoist validate", &cases)
}

pub fn run(args: &ValidateArgs) -> Outcome {
    let registry = match &args.models {
        Some(models) => palette::registry(models).map_err(|e| e.to_string()),
        None => common::registry(&args.plugins).map_err(|e| format!("error: {e}")),
    };
    let registry = match registry {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            return Outcome::BadInput;
        }
    };
    let results: Vec<FileResult> = args
        .trees
        .iter()
        .map(|p| validate_file(&registry, p, args.btcpp, &args.plugins.allow_paths))
        .collect();
    let bad = results.iter().any(|r| !r.problems.is_empty());
    match args.format {
        ReportFormat::Text => {
            for r in &results {
                for w in &r.warnings {
                    eprintln!("{w}");
                }
                if r.problems.is_empty() {
                    let n = r.warnings.len();
                    match n {
                        0 => println!("{}: ok", r.file),
                        _ => println!(
                            "{}: ok, {n} BT.CPP warning{}",
                            r.file,
                            if n == 1 { "" } else { "s" }
                        ),
                    }
                } else {
                    common::print_diagnostics(&hoist_engine::Diagnostics(r.problems.clone()));
                }
            }
        }
        ReportFormat::Json => println!(
            "{}",
            serde_json::to_string_pretty(&to_json(&results)).unwrap_or_default()
        ),
        ReportFormat::Junit => print!("{}", to_junit(&results)),
    }
    if bad {
        Outcome::BadInput
    } else {
        Outcome::Success
    }
}
