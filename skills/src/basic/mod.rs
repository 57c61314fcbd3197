//! Generic robot skills — MoveJoints, MoveHome, Gripper, ReadWrench — for simple trees, bring-up
//! on the real robot and tree-level tests of the back ends. They know nothing about the crane.
//!
//! Each takes the [`SkillContext`](crate::context::SkillContext) from the tree's resources and
//! talks to the world only through its [`Backend`](hoist_robot::Backend).

mod gripper;
mod motion;
mod move_home;
mod move_joints;
pub mod ports;
mod read_wrench;

pub use gripper::Gripper;
pub use move_home::MoveHome;
pub use move_joints::MoveJoints;
pub use ports::{ArmPort, GripperAction, JointsDeg};
pub use read_wrench::ReadWrench;

use std::sync::Arc;

use hoist_engine::{DuplicateNode, NodeError, Registry, TickCtx};

use crate::context::SkillContext;

/// The run's skill context. Looked up when the node runs, not when the tree is built, so a
/// tree validates (and `hoist nodes` lists the skills) without a robot.
pub(crate) fn context(ctx: &TickCtx<'_>) -> Result<Arc<SkillContext>, NodeError> {
    ctx.resource::<SkillContext>().ok_or_else(|| {
        ctx.fail("this skill needs a robot back end: run the tree with `hoist run` (the simulator or --backend ur3e)")
    })
}

/// Register the generic skills.
pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
    move_joints::register(registry)?;
    move_home::register(registry)?;
    gripper::register(registry)?;
    read_wrench::register(registry)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_generic_skill_is_registered_with_docs_and_port_models() {
        let mut r = Registry::empty();
        register(&mut r).expect("unique IDs");
        let ids: Vec<&str> = r.manifests().map(|m| m.id.as_str()).collect();
        for id in ["MoveJoints", "MoveHome", "Gripper", "ReadWrench"] {
            assert!(ids.contains(&id), "{id} missing from {ids:?}");
        }
        for m in r.manifests() {
            assert!(!m.description.is_empty(), "{} has no doc", m.id);
            assert!(!m.ports.is_empty(), "{} has no ports", m.id);
            for p in &m.ports {
                assert!(!p.description.is_empty(), "{}.{} has no doc", m.id, p.name);
            }
            assert!(m.port("arm").is_some(), "{} takes no arm", m.id);
        }
        // Registering twice is refused, not doubled.
        assert!(register(&mut r).is_err());
    }
}
