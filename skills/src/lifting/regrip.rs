//! Regrip's plan (paper §IV-D): when no init-goal pair works, the arm takes hold of the rope at
//! an initial pulling pose, nearest first, without pulling.

use hoist_robot::ArmId;
use hoist_robot::ik::joint_distance_sq;

use super::action::{ActionInput, ActionPlan, Tally, open_width, push_approach, scene_with};
use super::motion::plan_approach;
use crate::support::{SkillError, Step};

/// Plan a regrip of `arm`.
pub(super) fn plan_regrip(inp: &ActionInput<'_>, arm: ArmId) -> Result<ActionPlan, SkillError> {
    let m = inp.measured;
    let i = arm.index();
    let s = &inp.settings;
    let sc = scene_with(inp, arm, open_width(inp, arm), inp.tilt);
    let grasps = &inp.ctx.grasps;
    let mut cands = inp.pairs.init.candidates.clone();
    cands.sort_by(|a, b| {
        joint_distance_sq(&a.q, &m.q[i]).total_cmp(&joint_distance_sq(&b.q, &m.q[i]))
    });
    let mut tally = Tally::default();
    for (k, c) in cands.iter().take(s.max_tries).enumerate() {
        let Some(g) = grasps.get(c.grasp) else {
            continue;
        };
        let tcp = inp.pairs.init.pose * g.element_t_tcp;
        match plan_approach(
            &sc,
            arm,
            &m.q[i],
            &tcp,
            c.ik_branch(),
            &c.q,
            &s.motion,
            inp.seed.wrapping_add(k as u64),
        ) {
            Ok(a) => {
                let mut steps = Vec::new();
                if m.holds[i] || m.width[i] < open_width(inp, arm) - 1e-3 {
                    steps.push(Step::Open(arm));
                }
                push_approach(&mut steps, &sc, arm, &a, s)?;
                steps.push(Step::Close(arm));
                steps.push(Step::Settle(s.settle_s));
                steps.push(Step::VerifyHold(arm, "after closing"));
                let mut p = ActionPlan::empty();
                p.steps = steps;
                p.passed_over = tally.summary();
                return Ok(p);
            }
            Err(f) => tally.add(f),
        }
    }
    Err(SkillError::NoPlan {
        arm,
        what: "no approach to the initial pulling pose",
        summary: tally.summary(),
    })
}
