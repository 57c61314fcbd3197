//! hoist-skills: the crane-pulley skills as behaviour-tree nodes — DetectRope, DetectPlate,
//! ScoreGoals, PredictAngle, Pull, Regrip, SwitchArm, TumblePush, ReturnRope — and the planners
//! behind them (goal scoring after the paper's §IV, the sliding-push optimisation of §V); plus
//! generic robot skills ([`basic`]: MoveJoints, MoveHome, Gripper, ReadWrench).
//!
//! Skills talk to the world only through [`hoist_robot::Backend`]; they never know whether it
//! is the simulator or the real robot. [`register`] adds them to a registry; the crate also
//! builds as a plugin library exporting the same registration.

pub mod basic;
pub mod context;
pub mod perception;
pub mod pulling;
pub mod register;
pub mod tumble;
pub mod tumbling;

pub mod detect_plate;
pub mod detect_rope;
pub mod predict_angle;
pub mod pull;
pub mod regrip;
pub mod return_rope;
pub mod score_goals;
pub mod switch_arm;
pub mod tumble_push;

pub use register::register;

// The same skills as a plugin: `libhoist_skills.so` (see hoist_engine's crate docs, "Plugins").
hoist_engine::export_plugin!(register);
