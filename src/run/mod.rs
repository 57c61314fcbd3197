//! Run assembly: what a run is made of — a back end with its skill context ([`Session`]), a
//! registry, resources, the back end's clock and optional substitution rules ([`Assembly`]) —
//! and the run loop ([`run`]) that ticks the tree, lets time pass on the back end between ticks,
//! checks the back end's health, and always produces a report ([`crate::report::Report`]).
//!
//! [`execute`] does all of it for `hoist run` and `hoist test`: scenario → back end → skill
//! context → registry → tree → loop → report and trace files, on every path (a load error, a
//! back end that will not start, a tree failure, a protective stop, the time limit).

mod assembly;
mod clock;
mod context;
mod error;
mod planner_keys;
mod progress;
mod request;
mod run_loop;
mod session;
mod watch;

pub use assembly::Assembly;
pub use clock::BackendClock;
pub use context::{plate_knowledge, plate_model, skill_context};
pub use error::{RunError, SetupError};
pub use planner_keys::{PLANNER_KEYS, planner_entries, write_planner_keys};
pub use request::{BackendChoice, RunRequest, RunResult, execute, execute_scenario};
pub use run_loop::{RunOptions, RunOutcome, run};
pub use session::{Session, World};
pub use watch::{Attach, RunWatcher};

/// Why `--record` is refused by a hoist built without the `rerun` feature.
pub const RECORD_NEEDS_FEATURE: &str = "--record needs hoist built with the `rerun` feature";
