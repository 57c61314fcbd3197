//! One module per `hoist` subcommand.

mod bench;
pub mod common;
mod convert;
mod draw;
mod experiment;
mod ik;
pub mod junit;
mod nodes;
mod replay;
mod run;
mod scenario;
mod schema;
pub mod shell;
mod sweep;
pub mod test;
pub mod tick;
mod ur3e;
pub mod validate;

use crate::cli::Command;
use crate::exit::Outcome;

/// Run one parsed command.
pub fn dispatch(command: Command) -> Outcome {
    match command {
        Command::Run(a) => run::run(&a),
        Command::Validate(a) => validate::run(&a),
        Command::Tick(a) => tick::run(&a),
        Command::Nodes(a) => nodes::run(&a),
        Command::Convert(a) => convert::run(&a),
        Command::Draw(a) => draw::run(&a),
        Command::Replay(a) => replay::run(&a),
        Command::Test(a) => test::run(&a),
        Command::Bench(a) => bench::run(&a),
        Command::Ik(args) => ik::run(&args),
        Command::Experiment(a) => experiment::run(&a),
        Command::Ur3e(args) => ur3e::run(args),
        Command::Scenario(a) => scenario::run(&a),
        Command::Schema(a) => schema::run(&a),
        Command::Completions(a) => shell::run_completions(&a),
        Command::Man(a) => shell::run_man(&a),
    }
}
