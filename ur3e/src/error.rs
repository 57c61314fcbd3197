//! Errors of the real UR3e back end: connections, protocols, the robot file, point clouds.

use thiserror::Error;

use hoist_robot::ArmId;

use crate::rtde::RtdeError;

/// Why connecting to, configuring or talking to a controller failed.
#[derive(Debug, Error)]
pub enum Ur3eError {
    #[error("{endpoint}: {source}")]
    Io {
        endpoint: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{endpoint}: rtde: {source}")]
    Rtde {
        endpoint: String,
        #[source]
        source: RtdeError,
    },
    #[error("{endpoint}: dashboard answered '{reply}' to '{command}'")]
    Dashboard {
        endpoint: String,
        command: String,
        reply: String,
    },
    #[error("{endpoint}: gripper: {reason}")]
    Gripper { endpoint: String, reason: String },
    #[error("{arm} arm: not ready for motion: {reason}")]
    Preflight { arm: ArmId, reason: String },
    /// Every problem of a robot file, one per line.
    #[error("{0}")]
    RobotFile(hoist_config::Problems),
    #[error("{source_name}: {reason}")]
    Cloud { source_name: String, reason: String },
}

impl Ur3eError {
    pub(crate) fn io(endpoint: impl Into<String>, source: std::io::Error) -> Ur3eError {
        Ur3eError::Io {
            endpoint: endpoint.into(),
            source,
        }
    }

    pub(crate) fn rtde(endpoint: impl Into<String>, source: RtdeError) -> Ur3eError {
        Ur3eError::Rtde {
            endpoint: endpoint.into(),
            source,
        }
    }
}
