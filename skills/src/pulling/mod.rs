//! The pulling planner (paper §IV) behind DetectRope … SwitchArm: the initial grasp point, goal
//! sampling per arm, the qualities f_length, f_load, f_grasps and Q, the tilt prediction, the
//! motions of an action with the "Yes²" retry, the hand-over, and the executor that carries an
//! action out through the back end without blocking the tree.

pub use action::{ActionInput, ActionPlan, ActionSettings, Mode, plan_action};
pub use error::PullingError;
pub use exec::{Executor, Progress, Step, UNLOADED_N, may_open};
pub use goal_region::GoalRegion;
pub use init_goal::{
    GraspConfig, InitGoalPair, InitGoalPairs, InitialGrasp, PlanningTimes, ScoringStats,
    SharedGraspPlan, SkippedElements, goal_element,
};
pub use memory::{Invalidated, LiftMemory, PullStep};
pub use motion::{MotionFailure, MotionSettings};
pub use prediction::{TiltModel, TiltPrediction, geometric_tilt};
pub use quality::{Quality, f_grasps, f_length, f_load, rope_length};
pub use scoring::{Exclusions, Held, ScoreSettings, initial_grasp, score_goals};
pub use weights::Weights;
pub use world::{Measured, measure, scene};

mod action;
mod error;
mod exec;
mod goal_region;
mod init_goal;
mod memory;
mod motion;
pub mod node_support;
mod plate_pose;
mod prediction;
mod quality;
pub mod running;
mod scoring;
mod weights;
mod world;
