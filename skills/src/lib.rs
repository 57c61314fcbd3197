//! hoist-skills: the crane-pulley skills as behaviour-tree nodes — DetectRope, DetectPlate,
//! ScoreGoals, PredictAngle, Pull, Regrip, SwitchArm, TumblePush, ReturnRope — and the planners
//! behind them (goal scoring after the paper's §IV, the sliding-push optimisation of §V); plus
//! generic robot skills (MoveJoints, MoveHome, Gripper, ReadWrench).
//!
//! It is not the engine (that is `hoist-engine`) nor the robot model and motion planning
//! (`hoist-robot`); it holds what is this task's own.
//!
//! # Layout
//!
//! | module | what |
//! |---|---|
//! | [`nodes`] | one skill per file, each file's doc its contract; [`nodes::SKILLS`], the one registration table |
//! | [`support`] | what every node shares: the context, typed ports, seeds, measuring, the one executor, errors |
//! | [`lifting`] | the paper's §IV: goal scoring, tilt prediction, the motions of a pulling action |
//! | [`tumbling`] | the paper's §V: the sliding push and lowering; its optimiser in [`tumbling::optimiser`] |
//! | [`perception`] | the rope and the plate fitted to a point cloud, one folder each |
//! | [`records`] | what the skills did, for the report |
//! | [`viz`] | what the planners show a recorder |
//!
//! Skills talk to the world only through [`hoist_robot::Backend`]; they never know whether it
//! is the simulator or the real robot. [`register`] adds them to a registry; the crate also
//! builds as a plugin library exporting the same registration.
//!
//! The planners show their work through [`viz::Viz`] on the skill context
//! ([`support::SkillContext::viz`]): sampled goals with their quality, the chosen init-goal
//! pair, the planned push with its forces. It is a no-op unless a sink is attached — the root
//! package attaches its rerun recorder for `hoist run --record FILE.rrd` — and this crate does
//! not know what the sink does with them.

pub mod lifting;
pub mod nodes;
pub mod perception;
pub mod records;
pub mod support;
pub mod tumbling;
pub mod viz;

pub use nodes::register;

// The same skills as a plugin: `libhoist_skills.so` (see hoist_engine's crate docs, "Plugins").
hoist_engine::export_plugin!(register);
