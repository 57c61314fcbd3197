//! The lifting planner (paper §IV) behind DetectRope … SwitchArm: the initial grasp point, goal
//! sampling per arm, the qualities f_length, f_load, f_grasps and Q, the tilt prediction, the
//! motions of an action with the "Yes²" retry and the hand-over. The plans are carried out by
//! [`crate::support::Executor`].

pub use action::{ActionInput, ActionPlan, ActionSettings, Mode, plan_action};
pub use goal_region::GoalRegion;
pub use init_goal::{
    GraspConfig, InitGoalPair, InitGoalPairs, InitialGrasp, ScoringStats, SharedGraspPlan,
    SkippedElements, goal_element,
};
pub use memory::{Invalidated, LiftMemory, PullStep};
pub use motion::{MotionFailure, MotionSettings};
pub use prediction::{TiltModel, TiltPrediction, geometric_tilt};
pub use quality::{f_grasps, f_length, f_load, rope_length};
pub use score_request::{ScoreRequest, score_pairs};
pub use scoring::{Exclusions, Held, ScoreSettings, initial_grasp, score_goals};

mod action;
mod goal_region;
mod hand_over;
mod init_goal;
mod memory;
mod motion;
mod prediction;
mod quality;
mod regrip;
pub mod running;
mod score_request;
mod scoring;
