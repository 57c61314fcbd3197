//! `hoist run TREE`: run a tree on the simulator (default: the plywood scenario) or on the real
//! robot, with a trace and a report; the run's table (the paper's Table III) on stdout at the
//! end, unless `--quiet`; the outcome line last.

use crate::cli::{BackendKind, RunArgs};
use crate::exit::Outcome;
use crate::monitor::watch::WatchOptions;
use crate::report::table;
use crate::run::{BackendChoice, RunRequest, execute};

pub fn run(args: &RunArgs) -> Outcome {
    let backend = match (args.backend, &args.robot) {
        (BackendKind::Sim, None) => BackendChoice::Sim,
        (BackendKind::Sim, Some(_)) => {
            eprintln!(
                "error: --robot is for --backend ur3e (the simulator takes its world from --scenario)"
            );
            return Outcome::BadInput;
        }
        (BackendKind::Ur3e, Some(p)) => BackendChoice::Ur3e {
            robot_file: p.clone(),
        },
        (BackendKind::Ur3e, None) => {
            eprintln!("error: --backend ur3e needs --robot FILE (see ur3e/robot.example.yaml)");
            return Outcome::BadInput;
        }
    };
    #[cfg(not(feature = "rerun"))]
    if args.record.is_some() {
        eprintln!("error: {}", crate::run::RECORD_NEEDS_FEATURE);
        return Outcome::BadInput;
    }
    let mut overrides = args.set.clone();
    if let Some(seed) = args.seed {
        overrides.push(format!("planner.seed={seed}"));
    }
    let req = RunRequest {
        tree: args.tree.clone(),
        scenario: args.scenario.clone(),
        overrides,
        backend,
        plugins: args.plugins.clone(),
        trace: args.trace.clone(),
        report: args.report.clone(),
        record: args.record.clone(),
        quiet: args.quiet,
        watch: WatchOptions {
            groot: args.groot.clone(),
            btlog: args.btlog.clone(),
            monitor: args.monitor.clone(),
            pace: args.pace,
        },
    };
    let result = execute(&req);
    if let Some(m) = &result.message {
        eprintln!("{m}");
    }
    let report = &result.report;
    for w in &report.warnings {
        eprintln!("warning: {w}");
    }
    if !args.quiet && result.tree.is_some() {
        print!("{}", table::render(report));
    }
    match &report.failure {
        None => println!("{}: success", report.run.tree),
        Some(f) if f.node.is_empty() => {
            println!("{}: failure: {}", report.run.tree, first_line(&f.reason))
        }
        Some(f) => println!("{}: failure at {}: {}", report.run.tree, f.node, f.reason),
    }
    result.outcome
}

fn first_line(s: &str) -> &str {
    s.lines().next().unwrap_or_default()
}
