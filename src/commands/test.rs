//! `hoist test [PATH]... [--jobs N]`: the tree-level scenario-test runner.
//!
//! A scenario file with an `expect:` section is a test. PATHs are files or folders (searched
//! recursively for `.yaml`/`.yml`; default `scenarios/`); in a folder, scenario files without
//! `expect:` are worlds, not tests, and are skipped — a file named explicitly must be a test.
//! Each test runs its `tree:` (default `trees/flip_plate.xml`) on the simulator with its
//! `substitutions:` and `plugins:`, in parallel over `--jobs` threads (default: the cores), and
//! its report is checked against `expect:` ([`crate::scenario::Expect::failures`]). One line per
//! test as it finishes — `PASS name (12.3 s)`, `FAIL name: reason; reason`, or `ERROR name:
//! problem` for a test that could not run (its tree does not load) — then `N passed, M failed`.
//! Exit 0 if all passed, 1 if any failed, 2 on bad input (a scenario that does not load, a
//! missing path, no test at all, a test whose tree does not load).

use std::path::{Path, PathBuf};
use std::time::Instant;

use rayon::prelude::*;

use crate::cli::{PluginArgs, ReportFormat, TestArgs};
use crate::commands::junit::{self, Case, CaseOutcome};
use crate::exit::Outcome;
use crate::run::{BackendChoice, RunRequest, execute_scenario};
use crate::scenario::{self, Scenario};

/// The tree a test runs when its scenario names none.
pub const DEFAULT_TREE: &str = "trees/flip_plate.xml";

/// One scenario test.
#[derive(Clone, Debug)]
pub struct TestCase {
    pub name: String,
    pub file: PathBuf,
    pub tree: PathBuf,
    pub scenario: Scenario,
}

/// How a test ended.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    Pass,
    /// Every expectation the run missed.
    Fail(Vec<String>),
    /// The test could not run (bad input).
    Error(String),
}

#[derive(Clone, Debug)]
pub struct TestResult {
    pub name: String,
    /// The scenario file.
    pub file: PathBuf,
    pub verdict: Verdict,
    pub wall_s: f64,
}

impl TestResult {
    /// The runner's line for this test.
    pub fn line(&self) -> String {
        match &self.verdict {
            Verdict::Pass => format!("PASS {} ({:.1} s)", self.name, self.wall_s),
            Verdict::Fail(why) => format!("FAIL {}: {}", self.name, why.join("; ")),
            Verdict::Error(why) => format!("ERROR {}: {}", self.name, why.replace('\n', "; ")),
        }
    }
}

fn scenario_files(dir: &Path, out: &mut Vec<PathBuf>) -> std::io::Result<()> {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            scenario_files(&p, out)?;
        } else if matches!(p.extension().and_then(|e| e.to_str()), Some("yaml" | "yml")) {
            out.push(p);
        }
    }
    Ok(())
}

/// The tests under `paths`, or every problem that keeps them from loading.
pub fn discover(paths: &[PathBuf]) -> Result<Vec<TestCase>, Vec<String>> {
    let mut problems = Vec::new();
    let mut cases = Vec::new();
    for path in paths {
        let (files, explicit) = if path.is_dir() {
            let mut files = Vec::new();
            if let Err(e) = scenario_files(path, &mut files) {
                problems.push(format!("{}: cannot read the folder: {e}", path.display()));
            }
            (files, false)
        } else if path.exists() || path == Path::new("-") {
            (vec![path.clone()], true)
        } else {
            problems.push(format!("{}: no such file or folder", path.display()));
            continue;
        };
        for file in files {
            match scenario::load(&file, &[]) {
                Err(e) => problems.push(e.to_string()),
                Ok(s) if s.expect.is_none() => {
                    if explicit {
                        problems.push(format!(
                            "{}: not a test: the scenario has no expect: section",
                            file.display()
                        ));
                    }
                }
                Ok(s) => cases.push(TestCase {
                    name: s.name.clone().unwrap_or_else(|| {
                        file.file_stem()
                            .map(|n| n.to_string_lossy().into_owned())
                            .unwrap_or_default()
                    }),
                    tree: s
                        .tree
                        .clone()
                        .unwrap_or_else(|| PathBuf::from(DEFAULT_TREE)),
                    file,
                    scenario: s,
                }),
            }
        }
    }
    if problems.is_empty() && cases.is_empty() {
        // "0 passed, 0 failed" with exit 0 would pass a CI job that tests nothing.
        let shown: Vec<String> = paths.iter().map(|p| p.display().to_string()).collect();
        problems.push(format!(
            "{}: no tests (a test is a scenario file with an expect: section)",
            shown.join(", ")
        ));
    }
    if problems.is_empty() {
        Ok(cases)
    } else {
        Err(problems)
    }
}

/// Run one test on the simulator and check its expectations.
pub fn run_case(case: &TestCase, plugins: &PluginArgs) -> TestResult {
    let began = Instant::now();
    let req = RunRequest {
        tree: case.tree.clone(),
        scenario: Some(case.file.clone()),
        overrides: Vec::new(),
        backend: BackendChoice::Sim,
        plugins: plugins.clone(),
        trace: None,
        report: None,
        record: None,
        quiet: true,
        watch: Default::default(),
    };
    let result = execute_scenario(&case.scenario, &req);
    let verdict = if result.outcome == Outcome::BadInput {
        Verdict::Error(result.message.unwrap_or_else(|| "bad input".into()))
    } else {
        let report = result.report.to_json();
        let tree = result.tree.as_ref();
        let status_of = |node: &str| {
            tree.and_then(|t| t.last_status_of(node).ok())
                .map(|s| s.as_str().to_ascii_lowercase())
        };
        let expect = case.scenario.expect.clone().unwrap_or_default();
        let missed = expect.failures(&report, &status_of);
        if missed.is_empty() {
            Verdict::Pass
        } else {
            Verdict::Fail(missed)
        }
    };
    TestResult {
        name: case.name.clone(),
        file: case.file.clone(),
        verdict,
        wall_s: began.elapsed().as_secs_f64(),
    }
}

/// Run the tests on `jobs` threads; `each` sees every result as it finishes.
pub fn run_all(
    cases: &[TestCase],
    jobs: usize,
    plugins: &PluginArgs,
    each: &(dyn Fn(&TestResult) + Sync),
) -> Result<Vec<TestResult>, String> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .build()
        .map_err(|e| format!("cannot start {jobs} test threads: {e}"))?;
    Ok(pool.install(|| {
        cases
            .par_iter()
            .map(|c| {
                let r = run_case(c, plugins);
                each(&r);
                r
            })
            .collect()
    }))
}

pub fn run(args: &TestArgs) -> Outcome {
    let paths = if args.paths.is_empty() {
        vec![PathBuf::from("scenarios")]
    } else {
        args.paths.clone()
    };
    let cases = match discover(&paths) {
        Ok(c) => c,
        Err(problems) => {
            for p in problems {
                eprintln!("{p}");
            }
            return Outcome::BadInput;
        }
    };
    let Some(jobs) = super::common::jobs(args.jobs) else {
        eprintln!("error: --jobs must be at least 1");
        return Outcome::BadInput;
    };
    // With a document on stdout, the progress lines go to stderr.
    let text = args.format == ReportFormat::Text;
    let each = |r: &TestResult| {
        if text {
            println!("{}", r.line())
        } else {
            eprintln!("{}", r.line())
        }
    };
    let results = match run_all(&cases, jobs, &args.plugins, &each) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    let passed = results
        .iter()
        .filter(|r| r.verdict == Verdict::Pass)
        .count();
    let errors = results
        .iter()
        .any(|r| matches!(r.verdict, Verdict::Error(_)));
    let count = format!("{passed} passed, {} failed", results.len() - passed);
    match args.format {
        ReportFormat::Text => println!("{count}"),
        ReportFormat::Json => {
            eprintln!("{count}");
            println!(
                "{}",
                serde_json::to_string_pretty(&to_json(&results)).unwrap_or_default()
            );
        }
        ReportFormat::Junit => {
            eprintln!("{count}");
            print!("{}", to_junit(&results));
        }
    }
    if errors {
        Outcome::BadInput
    } else if passed == results.len() {
        Outcome::Success
    } else {
        Outcome::TaskFailure
    }
}

fn verdict_name(v: &Verdict) -> &'static str {
    match v {
        Verdict::Pass => "pass",
        Verdict::Fail(_) => "fail",
        Verdict::Error(_) => "error",
    }
}

/// `--format json`: `{"tests": [{"name", "file", "result": "pass"|"fail"|"error",
/// "failures": [...], "wall_s"}], "passed", "failed"}`.
pub fn to_json(results: &[TestResult]) -> serde_json::Value {
    let tests: Vec<serde_json::Value> = results
        .iter()
        .map(|r| {
            let failures: Vec<String> = match &r.verdict {
                Verdict::Pass => Vec::new(),
                Verdict::Fail(why) => why.clone(),
                Verdict::Error(why) => vec![why.clone()],
            };
            serde_json::json!({
                "name": r.name,
                "file": r.file.display().to_string(),
                "result": verdict_name(&r.verdict),
                "failures": failures,
                "wall_s": r.wall_s,
            })
        })
        .collect();
    let passed = results
        .iter()
        .filter(|r| r.verdict == Verdict::Pass)
        .count();
    serde_json::json!({
        "tests": tests,
        "passed": passed,
        "failed": results.len() - passed,
    })
}

/// `--format junit`: one test case per scenario.
pub fn to_junit(results: &[TestResult]) -> String {
    let cases: Vec<Case> = results
        .iter()
        .map(|r| Case {
            name: r.name.clone(),
            classname: r.file.display().to_string(),
            time_s: r.wall_s,
            outcome: match &r.verdict {
                Verdict::Pass => CaseOutcome::Passed,
                Verdict::Fail(why) => CaseOutcome::Failed(why.join("; "), why.join("\n")),
                Verdict::Error(why) => {
                    CaseOutcome::Errored(why.lines().next().unwrap_or("").to_owned(), why.clone())
                }
            },
            output: String::new(),
        })
        .collect();
    junit::document("hoist test", &cases)
}
