//! What every skill node shares: the run's [`SkillContext`] (back end, robot model, plate,
//! obstacles, seed, log), the typed port values ([`ArmPort`], [`JointsDeg`], …), seeds,
//! reading the measured state ([`Measured`]), the one [`Executor`] that carries motions and
//! gripper commands out (and holds the rule of when a gripper may open), and [`SkillError`].
//!
//! Nothing here knows a phase of the task: the lifting and tumbling planners build on it.

pub mod context;
pub mod error;
pub mod executor;
pub mod joint_motion;
pub mod measure;
pub mod moving;
pub mod plate;
pub mod plate_knowledge;
pub mod ports;
pub mod seeds;
pub mod weights;

use std::sync::{Arc, MutexGuard};

use hoist_engine::{NodeError, TickCtx};
use hoist_robot::Backend;

use crate::records::SkillLog;

pub use context::SkillContext;
pub use error::SkillError;
pub use executor::{Executor, Progress, Step, UNLOADED_N, may_open};
pub use measure::{Measured, measure, scene};
pub use plate::{ComPosition, HookCorner, InvalidPlate, PlateModel};
pub use plate_knowledge::PlateKnowledge;
pub use ports::{ArmPort, GripperAction, JointsDeg};
pub use seeds::Seeds;
pub use weights::Weights;

/// The context every skill needs, fetched when the node runs (so trees validate, and `hoist
/// nodes` lists the skills, without a robot).
pub fn skill_context(t: &TickCtx<'_>) -> Result<Arc<SkillContext>, NodeError> {
    t.resource::<SkillContext>().ok_or_else(|| {
        t.fail("this skill needs a robot back end: run the tree with `hoist run` (the simulator or --backend ur3e)")
    })
}

/// The back end, locked. A panic in another thread while it held the lock does not make the
/// back end unusable: its state is still the robot's, so the poisoned guard is taken over.
pub fn lock_backend(ctx: &SkillContext) -> MutexGuard<'_, dyn Backend + 'static> {
    ctx.backend.lock().unwrap_or_else(|e| e.into_inner())
}

/// A frame of the camera, as [`SkillError::Camera`] when there is none.
pub fn camera_frame(ctx: &SkillContext) -> Result<hoist_robot::PointCloud, SkillError> {
    lock_backend(ctx).point_cloud().map_err(SkillError::Camera)
}

/// The skill log, locked (a poisoned lock is taken over as [`lock_backend`] does: the records
/// written so far are still right).
pub fn lock_log(ctx: &SkillContext) -> MutexGuard<'_, SkillLog> {
    ctx.log.lock().unwrap_or_else(|e| e.into_inner())
}

/// Run `f` on the locked back end.
pub fn with_backend<T>(
    ctx: &SkillContext,
    f: impl FnOnce(&mut dyn Backend) -> Result<T, SkillError>,
) -> Result<T, SkillError> {
    f(&mut *lock_backend(ctx))
}

/// A node failure from a skill error.
pub fn fail(e: impl std::fmt::Display) -> NodeError {
    NodeError::new(e.to_string())
}
