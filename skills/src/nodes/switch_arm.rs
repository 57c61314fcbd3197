//! SwitchArm — hand the rope over to an arm, at its initial pulling pose.

use hoist_engine::{NodeStatus, PortDef, StatefulAction, TickCtx, TickResult};

use crate::lifting::Mode;
use crate::lifting::running::{Running, common_ports, start_node, write_memory};
use crate::support::Progress;
use crate::support::{Seeds, fail};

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
/// Ports: `to` (in: left | right); `pairs`, `prediction`, `memory`, `hand_force_max_n`,
/// `pull_speed_mm_s`, `check_hand_over` as Pull.
///
/// ```xml
/// <SwitchArm to="{arm}" pairs="{pairs}" prediction="{prediction}" memory="{memory}"/>
/// ```
#[derive(Default)]
pub struct SwitchArm {
    seeds: Option<Seeds>,
    running: Option<Running>,
}

impl SwitchArm {
    pub fn ports() -> Vec<PortDef> {
        let mut p =
            vec![PortDef::input::<String>("to").doc("the arm that takes the rope: left or right")];
        p.extend(common_ports());
        p
    }
}

impl StatefulAction for SwitchArm {
    fn on_start(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        match start_node(t, &mut self.seeds, "to", Mode::HandOver) {
            Ok(r) => {
                self.running = Some(r);
                self.on_running(t)
            }
            Err(result) => result,
        }
    }

    fn on_running(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let Some(r) = self.running.as_mut() else {
            return Err(hoist_engine::NodeError::new(
                "SwitchArm polled without an action",
            ));
        };
        match r.poll() {
            Ok(Progress::Running) => Ok(NodeStatus::Running),
            Ok(Progress::Done) => {
                let mut r = self.running.take().expect("checked above");
                if let Some(mem) = r.inputs.memory.as_mut() {
                    let p = &mut mem.prepared[r.arm.index()];
                    p.add(&r.inputs.pairs.planning_s);
                    p.motion += r.plan.motion_s;
                }
                write_memory(t, r.inputs.memory.take())?;
                Ok(NodeStatus::Success)
            }
            Err(e) => {
                let mut r = self.running.take().expect("checked above");
                r.halt();
                write_memory(t, r.memory_after_failure(&e))?;
                Err(fail(e))
            }
        }
    }

    fn on_halted(&mut self, _t: &mut TickCtx<'_>) {
        if let Some(mut r) = self.running.take() {
            r.halt();
        }
    }
}
