//! The sliding-push tumbling planner (paper §V, SPEC §5): the force problem against
//! hand-computed equilibria and an independent brute-force minimiser, the sequence DP against
//! exhaustive search, the paper's plates and ablations (§V-B), and the lazy kinematic check.

#[path = "tumble/common.rs"]
mod common;

#[path = "tumble/ablations.rs"]
mod ablations;
#[path = "tumble/execution.rs"]
mod execution;
#[path = "tumble/force.rs"]
mod force;
#[path = "tumble/kinematics.rs"]
mod kinematics;
#[path = "tumble/plans.rs"]
mod plans;
#[path = "tumble/sequence.rs"]
mod sequence;
