//! SwitchArm — hand the rope over to an arm, at its initial pulling pose.

use hoist_engine::PortDef;

use crate::lifting::Mode;
use crate::lifting::running::{Lifting, LiftingKind, Running, common_ports};
use crate::support::moving::Moving;
use crate::support::{ArmPort, Executor};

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
pub type SwitchArm = Moving<Lifting<SwitchAction>>;

/// SwitchArm's ports: the arm, then what every lifting action reads.
pub fn ports() -> Vec<PortDef> {
    let mut p =
        vec![PortDef::input::<ArmPort>("to").doc("the arm that takes the rope: left or right")];
    p.extend(common_ports());
    p
}

/// What makes a lifting action a hand-over: its planning counts toward the arm's next pull.
pub struct SwitchAction;

impl LiftingKind for SwitchAction {
    const ID: &'static str = "SwitchArm";
    const ARM_PORT: &'static str = "to";
    const MODE: Mode = Mode::HandOver;

    fn done(r: &mut Running, _exec: &Executor) {
        if let Some(mem) = r.inputs.memory.as_mut() {
            let p = &mut mem.prepared[r.arm.index()];
            p.add(&r.inputs.pairs.planning_s);
            p.motion += r.plan.motion_s;
        }
    }
}
