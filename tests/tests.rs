//! Integration tests of the root package, compiled into one binary (one module per area).

mod bt_differential;
mod cli_conventions;
mod docs;
mod engine_cli;
mod experiment;
mod hardening;
mod hostile_inputs;
mod lift;
mod outputs;
mod plugins;
mod record;
mod run_sim;
mod run_ur3e;
mod scenario_runner;
mod support;
mod sweep;
mod tree_files;
mod validation;
mod watch;
mod web_monitor;
