//! The run report (SPEC §7): what a run did and what the world measured, as JSON (`--report`)
//! and as the console table of the paper's Table III.
//!
//! `plate` and the simulator's numbers in `summary` are measured (the simulator's ground truth,
//! or the last DetectPlate on the real robot) — never taken from what the planner believed.
//! `pulls` and `tumble` are the records the skills append to [`hoist_skills::records::SkillLog`],
//! read leniently ([`from_log`]).

mod document;
pub mod from_log;
mod records;
mod summary;
pub mod table;

pub use document::{FailureReport, PlateReport, Report, RunInfo, Status};
pub use from_log::{LogRecords, read_log};
pub use records::{
    PlanningTimes, PullKind, PullRecord, Quality, TumblePoint, TumbleRecord, Vector,
};
pub use summary::{PerArm, Summary};
