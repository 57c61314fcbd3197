//! Errors of scenario files: every problem names the file (or the `--set` it came from), the
//! line and column, and the key path. The CLI exits with status 2 on any of them.

use thiserror::Error;

/// Why a scenario could not be loaded.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// A `--set KEY=VALUE` that cannot be put into the document.
    #[error("--set {assignment}: {message}")]
    Override { assignment: String, message: String },
    /// Every problem of the file (unreadable, malformed, wrong types, unknown or missing keys,
    /// values out of range), in file order.
    #[error("{0}")]
    Invalid(hoist_config::Problems),
}

impl ScenarioError {
    /// The problems, one per line (an override error is one problem).
    pub fn problems(&self) -> Vec<String> {
        match self {
            ScenarioError::Invalid(p) => p.iter().map(ToString::to_string).collect(),
            other => vec![other.to_string()],
        }
    }
}
