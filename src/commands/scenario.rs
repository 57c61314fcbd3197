//! `hoist scenario show FILE`: the resolved scenario, every default filled in, in the file's
//! units; every problem of the file (exit 2) if it does not load.

use crate::cli::{ScenarioArgs, ScenarioCommand};
use crate::exit::Outcome;
use crate::scenario;

pub fn run(args: &ScenarioArgs) -> Outcome {
    match &args.what {
        ScenarioCommand::Show { file, set } => match scenario::load(file, set) {
            Ok(s) => match scenario::show::to_yaml(&s) {
                Ok(text) => {
                    print!("{text}");
                    Outcome::Success
                }
                Err(e) => {
                    eprintln!("error: {e}");
                    Outcome::BadInput
                }
            },
            Err(e) => {
                let problems = e.problems();
                for p in &problems {
                    eprintln!("{p}");
                }
                eprintln!(
                    "{} problem{}",
                    problems.len(),
                    if problems.len() == 1 { "" } else { "s" }
                );
                Outcome::BadInput
            }
        },
    }
}
