//! Why a run could not start or could not produce its files.

use std::path::PathBuf;

use hoist_engine::Diagnostics;

/// Why the back end or the skill context could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    /// The simulated world is impossible (bad input).
    #[error("{0}")]
    Sim(#[from] hoist_sim::SimError),
    /// The robot model or the grasp data did not load.
    #[error("{0}")]
    Model(String),
    /// The robot file is malformed (bad input).
    #[error("{0}")]
    RobotFile(hoist_ur3e::Ur3eError),
    /// The controllers could not be reached or failed their pre-flight checks.
    #[error("{0}")]
    Connect(hoist_ur3e::Ur3eError),
}

impl SetupError {
    /// Whether the cause is the user's input (exit 2) rather than the world (exit 1).
    pub fn is_bad_input(&self) -> bool {
        !matches!(self, SetupError::Connect(_))
    }
}

/// Why a run produced no result, or not all of its files.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The tree did not load.
    #[error("{0}")]
    Load(Diagnostics),
    #[error("cannot write {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}
