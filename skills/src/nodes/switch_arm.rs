//! SwitchArm — hand the rope over to an arm, at its initial pulling pose.

use hoist_engine::{NodeError, PortDef, TickCtx, TickResult};

use crate::lifting::Mode;
use crate::lifting::running::{Running, common_ports, start_node, write_memory};
use crate::support::moving::{Moving, MovingSkill};
use crate::support::{ArmPort, Executor, Seeds, SkillContext, SkillError};

/// SwitchArm: makes `to` the only arm holding the rope, at the initial pulling pose of the first
/// of `pairs` whose approach and pull both plan (the pull shortened by `prediction`). The hand
/// that holds the load keeps it until `to` has closed on the rope and its grip has settled
/// (object detected); then it lets go, `to` must still hold, and it retreats to a pose clear of
/// the plate at its predicted tilt. If `to` already holds the rope alone, nothing moves.
///
/// - RUNNING while the arms move; SUCCESS when `to` holds the rope alone (the memory records the
///   planning time for the pull that follows).
/// - FAILURE: no pair can be reached and pulled (its initial grasp point is invalidated), the
///   gripper missed the rope, a grip was lost, a motion failed, or a hand force passed
///   `hand_force_max_n`. The hand that held the load still holds it in every case.
/// - Halt: stops both arms; grippers keep what they hold.
///
/// Ports: `to` (in, `hoist::Arm`: left | right, checked when the tree loads); `pairs`, `prediction`, `memory`, `hand_force_max_n`,
/// `pull_speed_mm_s`, `check_hand_over` as Pull.
///
/// ```xml
/// <SwitchArm to="{arm}" pairs="{pairs}" prediction="{prediction}" memory="{memory}"/>
/// ```
pub type SwitchArm = Moving<SwitchAction>;

/// SwitchArm's ports: the arm, then what every lifting action reads.
pub fn ports() -> Vec<PortDef> {
    let mut p =
        vec![PortDef::input::<ArmPort>("to").doc("the arm that takes the rope: left or right")];
    p.extend(common_ports());
    p
}

/// A hand-over being carried out.
pub struct SwitchAction(Running);

impl MovingSkill for SwitchAction {
    const ID: &'static str = "SwitchArm";

    fn start(
        t: &mut TickCtx<'_>,
        ctx: std::sync::Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult> {
        start_node(t, ctx, seeds, "to", Mode::HandOver).map(|(r, exec)| (SwitchAction(r), exec))
    }

    fn context(&self) -> &SkillContext {
        &self.0.ctx
    }

    fn next(
        &mut self,
        t: &mut TickCtx<'_>,
        done: Executor,
    ) -> Result<Option<Executor>, SkillError> {
        let r = &mut self.0;
        let _ = done;
        if let Some(mem) = r.inputs.memory.as_mut() {
            let p = &mut mem.prepared[r.arm.index()];
            p.add(&r.inputs.pairs.planning_s);
            p.motion += r.plan.motion_s;
        }
        write_memory(t, r.inputs.memory.take()).map_err(|e| SkillError::Input(e.to_string()))?;
        Ok(None)
    }

    fn failed(
        &mut self,
        t: &mut TickCtx<'_>,
        _exec: Option<&Executor>,
        e: &SkillError,
    ) -> Result<(), NodeError> {
        write_memory(t, self.0.memory_after_failure(e))
    }
}
