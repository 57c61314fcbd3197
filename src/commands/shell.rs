//! `hoist completions SHELL` and `hoist man [--out DIR]`: what a shell and `man` need, from
//! the command-line definition itself (clap_complete, clap_mangen), so they cannot go stale.

use std::io::Write;

use clap::CommandFactory;

use crate::cli::{Cli, CompletionsArgs, ManArgs};
use crate::exit::Outcome;

/// The completion script for `shell`.
pub fn completions(shell: clap_complete::Shell) -> Vec<u8> {
    let mut cmd = Cli::command();
    let mut out = Vec::new();
    clap_complete::generate(shell, &mut cmd, "hoist", &mut out);
    out
}

/// The man page of `hoist` (roff), its commands listed.
pub fn man_page() -> std::io::Result<Vec<u8>> {
    let mut out = Vec::new();
    clap_mangen::Man::new(Cli::command()).render(&mut out)?;
    Ok(out)
}

pub fn run_completions(args: &CompletionsArgs) -> Outcome {
    write_stdout(&completions(args.shell))
}

pub fn run_man(args: &ManArgs) -> Outcome {
    let result = match &args.out {
        Some(dir) => std::fs::create_dir_all(dir)
            .and_then(|_| clap_mangen::generate_to(Cli::command(), dir))
            .map(|_| Vec::new())
            .map_err(|e| format!("{}: {e}", dir.display())),
        None => man_page().map_err(|e| e.to_string()),
    };
    match result {
        Ok(page) => write_stdout(&page),
        Err(e) => {
            eprintln!("error: cannot write the man page: {e}");
            Outcome::BadInput
        }
    }
}

fn write_stdout(bytes: &[u8]) -> Outcome {
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|_| out.flush()) {
        Ok(()) => Outcome::Success,
        // A closed pipe (`hoist man | head`) is not an error of ours.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Outcome::Success,
        Err(e) => {
            eprintln!("error: {e}");
            Outcome::BadInput
        }
    }
}
