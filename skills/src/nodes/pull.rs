//! Pull — one pulling action of an arm (paper §IV-C/D).

use hoist_engine::PortDef;
use nalgebra::Point3;

use crate::lifting::running::{Lifting, LiftingKind, Running, common_ports};
use crate::lifting::{Mode, PullStep};
use crate::records::{PullKind, PullRecord};
use crate::support::moving::Moving;
use crate::support::{ArmPort, Executor, lock_log};

/// Pull: pulls the rope with `arm` from the initial pulling pose to the goal of the first of
/// `pairs` that plans, the pull shortened by `prediction` so the plate does not pass the
/// threshold. If `arm` does not hold the rope yet it first approaches (RRT-Connect to a pre-grasp
/// pose with the gripper open, then straight onto the rope), closes, and takes the load over from
/// the other arm as SwitchArm does; holding it alone (after SwitchArm) it pulls from its grasp.
/// The pull is a straight line of the hand (per-step QP), checked against the plate now and at
/// its predicted tilt. Pairs are tried in rank order; when the pull is blocked by the other arm,
/// or that arm would be hit by the lifted plate, and it does not hold the rope, it is moved away
/// first (the paper's "Yes²"). A pull after which the other arm could not take the rope over is
/// used only if no other pull plans, unless it is the last one.
///
/// - RUNNING while the arms move; SUCCESS after the pull, with a record in the skill log
///   (distance: the growth of the rope's run from the guide sheave to the hand; force: the
///   largest wrist force during the pull) and the pull in `memory`.
/// - FAILURE: no pair plans (the initial grasp point is invalidated), a grip was lost or missed,
///   a motion failed (a partial pull is still recorded), or the hand force passed
///   `hand_force_max_n` (the arm stops and keeps holding the rope).
/// - Halt: stops the arms; grippers keep what they hold.
///
/// Ports: `arm` (in, `hoist::Arm`: left | right, checked when the tree loads); `pairs` (in, `hoist::InitGoalPairs`); `prediction` (in,
/// optional); `memory` (inout, optional); `hand_force_max_n` (in, default 30);
/// `pull_speed_mm_s` (in, default 100); `check_hand_over` (in, default true).
///
/// ```xml
/// <Pull arm="{arm}" pairs="{pairs}" prediction="{prediction}" memory="{memory}" hand_force_max_n="30"/>
/// ```
pub type Pull = Moving<Lifting<PullAction>>;

/// Pull's ports: the arm, then what every lifting action reads.
pub fn ports() -> Vec<PortDef> {
    let mut p = vec![PortDef::input::<ArmPort>("arm").doc("the arm that pulls: left or right")];
    p.extend(common_ports());
    p
}

/// What makes a lifting action a pull: it records the rope it pulled.
pub struct PullAction;

/// The record of the pull `r` carried out (completely or not).
fn record(r: &mut Running, exec: &Executor) -> Option<PullRecord> {
    let pull = exec.pull;
    let (from, to) = (pull.from?, pull.to?);
    let guide = r.inputs.pairs.guide;
    let distance = (to - guide).norm() - (from - guide).norm();
    let pairs = &r.inputs.pairs;
    let mut planning = pairs.planning_s;
    planning.motion += r.plan.motion_s;
    if let Some(mem) = r.inputs.memory.as_mut() {
        let i = r.arm.index();
        planning.add(&mem.prepared[i]);
        mem.prepared[i] = Default::default();
        mem.pulls.push(PullStep {
            arm: r.arm,
            tilt_before_deg: pairs.tilt_deg,
            distance_m: distance,
        });
    }
    let goal: Point3<f64> = to;
    let quality = r.plan.pair.map(|k| pairs.pairs[k].quality);
    r.ctx.viz.init_goal(&crate::viz::InitGoalPair {
        arm: r.arm,
        init: from,
        goal,
        q: quality.map_or(f64::NAN, |q| q.total),
    });
    Some(PullRecord {
        arm: r.arm,
        kind: PullKind::Pull,
        distance_mm: distance * 1e3,
        force_n: pull.max_force_n,
        tilt_before_deg: pairs.tilt_deg,
        tilt_after_deg: None,
        predicted_tilt_deg: r.plan.predicted_tilt_deg,
        goal_mm: [goal.x * 1e3, goal.y * 1e3, goal.z * 1e3],
        q: quality,
        planning_s: planning,
        start_s: r.started_s,
        end_s: pull.end_s,
        moved_other_arm: r.plan.moved_other,
    })
}

/// Log the record of what was pulled (completely or not).
fn log_record(r: &mut Running, exec: &Executor) {
    if let Some(rec) = record(r, exec) {
        tracing::info!(
            arm = %rec.arm,
            distance_mm = rec.distance_mm,
            force_n = rec.force_n,
            predicted_deg = ?rec.predicted_tilt_deg,
            "pulled"
        );
        lock_log(&r.ctx).pulls.push(rec);
    }
}

impl LiftingKind for PullAction {
    const ID: &'static str = "Pull";
    const ARM_PORT: &'static str = "arm";
    const MODE: Mode = Mode::Pull;

    fn done(r: &mut Running, exec: &Executor) {
        // `record` adds the pull to the memory.
        log_record(r, exec);
    }

    fn stopped(r: &mut Running, exec: &Executor) {
        log_record(r, exec);
    }
}
