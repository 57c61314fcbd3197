//! hoist: the command-line tool and the glue that builds a run — tree + scenario + back end +
//! skills + plugins — and writes its trace and report; plus the scenario-test runner.
//!
//! The behaviour-tree engine, the robot model, the skills and the back ends live in their own
//! crates; this crate only assembles them. With the `rerun` feature, `record` writes a run
//! as a rerun.io recording (`hoist run --record FILE.rrd`).

pub mod btcpp;
pub mod cli;
pub mod commands;
pub mod exit;
pub mod experiment;
pub mod monitor;
pub mod palette;
pub mod plots;
#[cfg(feature = "rerun")]
pub mod record;
pub mod report;
pub mod run;
pub mod scenario;
pub mod schema;
