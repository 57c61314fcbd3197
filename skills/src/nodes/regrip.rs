//! Regrip — take hold of the rope at the initial pulling pose without pulling (paper §IV-D).

use hoist_engine::PortDef;

use crate::lifting::Mode;
use crate::lifting::running::{Lifting, LiftingKind, Running, common_ports};
use crate::records::{PullKind, PullRecord};
use crate::support::moving::Moving;
use crate::support::{ArmPort, Executor, lock_log};

/// Regrip: when no init-goal pair works, `arm` opens, moves to the initial pulling pose of
/// `pairs` (RRT-Connect to a pre-grasp pose, then straight onto the rope) and closes; it does not
/// pull, and the other arm keeps holding the rope, so that it can let go and grasp higher in its
/// own turn (the paper's plywood board: the left arm regrips while the right arm pulls again).
///
/// "Open" is only what the invariant allows: an arm holding the loaded rope alone does not open —
/// Regrip then fails at once, and the rope stays in its hand (its next chance is a hand-over to
/// the other arm). When the rope carries no load (the plate flat) it may open.
///
/// - RUNNING while the arm moves; SUCCESS when it holds the rope at the initial pulling pose (a
///   `regrip` record in the skill log).
/// - FAILURE: the arm is the only one holding the loaded rope, no initial grasp can be
///   approached (the grasp point is invalidated), the gripper missed the rope, or a motion
///   failed.
/// - Halt: stops the arm; the gripper keeps what it holds.
///
/// Ports: `arm` (in, `hoist::Arm`: left | right, checked when the tree loads); `pairs`, `memory`, `hand_force_max_n` as Pull.
///
/// ```xml
/// <Regrip arm="{arm}" pairs="{pairs}" memory="{memory}"/>
/// ```
pub type Regrip = Moving<Lifting<RegripAction>>;

/// Regrip's ports: the arm, then what every lifting action reads.
pub fn ports() -> Vec<PortDef> {
    let mut p = vec![PortDef::input::<ArmPort>("arm").doc("the arm that regrips: left or right")];
    p.extend(common_ports());
    p
}

/// What makes a lifting action a regrip: it records a grasp without a pull.
pub struct RegripAction;

impl LiftingKind for RegripAction {
    const ID: &'static str = "Regrip";
    const ARM_PORT: &'static str = "arm";
    const MODE: Mode = Mode::Regrip;

    fn done(r: &mut Running, exec: &Executor) {
        let pairs = &r.inputs.pairs;
        let c = pairs.init.center();
        let mut planning = pairs.planning_s;
        planning.motion += r.plan.motion_s;
        let rec = PullRecord {
            arm: r.arm,
            kind: PullKind::Regrip,
            distance_mm: 0.0,
            force_n: exec.max_force_n[r.arm.index()],
            tilt_before_deg: pairs.tilt_deg,
            tilt_after_deg: None,
            predicted_tilt_deg: None,
            goal_mm: [c.x * 1e3, c.y * 1e3, c.z * 1e3],
            q: None,
            planning_s: planning,
            start_s: r.started_s,
            end_s: r.now_s(),
            moved_other_arm: false,
        };
        lock_log(&r.ctx).pulls.push(rec);
    }
}
