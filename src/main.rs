//! `hoist`: parse the command line, run the command, map its outcome to an exit code.

use std::process::ExitCode;

use clap::Parser;
use hoist::cli::Cli;
use hoist::commands;
use hoist::exit::Outcome;

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() {
                Outcome::BadInput
            } else {
                Outcome::Success
            };
            let _ = e.print();
            return code.into();
        }
    };
    init_logging();
    commands::dispatch(cli.command).into()
}

/// Diagnostics of the skills and planners (why a plan failed, what was tried) on stderr when
/// `HOIST_LOG` is set, as a `tracing` filter: `HOIST_LOG=hoist_skills=debug hoist run ...`.
fn init_logging() {
    if let Ok(filter) = std::env::var("HOIST_LOG") {
        let _ = tracing_subscriber::fmt()
            .with_env_filter(tracing_subscriber::EnvFilter::new(filter))
            .with_writer(std::io::stderr)
            .try_init();
    }
}
