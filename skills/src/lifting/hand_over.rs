//! Can the other arm take the rope over where a pull leaves it: a collision-free annotated grasp
//! on the straight rope from the guide sheave down to the holding hand.

use hoist_robot::{ArmId, GraspSet, Joints, PlanningScene, init_grasps};
use nalgebra::{Isometry3, Point3};

use super::action::{ActionInput, open_width, rope_width};
use crate::support::scene;

/// Whether `taker` (at `q_taker`, gripper open) has a collision-free grasp on the rope from the
/// guide sheave to `goal`, above the hand of `holder` (at `q_holder`), with the plate at `tilt`.
pub fn can_take_over(
    inp: &ActionInput<'_>,
    taker: ArmId,
    holder: ArmId,
    q_holder: &Joints,
    q_taker: &Joints,
    goal: &Point3<f64>,
    tilt: f64,
) -> bool {
    let ctx = inp.ctx;
    let mut sc = scene(ctx, inp.measured, tilt);
    sc.set_joints(holder, *q_holder);
    sc.set_gripper_width(holder, rope_width(inp));
    sc.set_joints(taker, *q_taker);
    sc.set_gripper_width(taker, open_width(inp, taker));
    can_grasp_line(&sc, taker, &ctx.grasps, &inp.pairs.guide, goal, q_taker)
}

/// Whether `arm` has a collision-free annotated grasp somewhere on the straight rope from
/// `guide` to `end` (elements every 5 cm, stopping 10 cm short of `end`'s hand).
pub fn can_grasp_line(
    sc: &PlanningScene,
    arm: ArmId,
    grasps: &GraspSet,
    guide: &Point3<f64>,
    end: &Point3<f64>,
    seed: &Joints,
) -> bool {
    let len = (end - guide).norm();
    let up = (guide - end) / len.max(1e-9);
    let shoulder = sc.robot().base(arm) * Point3::new(0.0, 0.0, hoist_robot::ur3e::DH.d1);
    let mut l = 0.3;
    while l < len - 0.10 {
        let c = guide - up * l;
        l += 0.05;
        if (c - shoulder).norm() > 0.91 {
            continue;
        }
        let frame: Isometry3<f64> = hoist_robot::element_frame(&c, &up);
        if init_grasps(sc, arm, grasps, &frame, seed).n_init() > 0 {
            return true;
        }
    }
    false
}
