//! The lazy kinematic check: rejected points are excluded and the next best sequence found;
//! the check is called only along candidate optima, once per (step, point).

use std::collections::HashSet;

use hoist_skills::support::PlateModel;
use hoist_skills::tumbling::optimiser::{
    PushCandidate, SequenceBlock, TumbleError, TumblePlanner, TumbleSettings,
};

use crate::common::{base_plan, check_plan, site};

fn planner() -> TumblePlanner {
    TumblePlanner::new(TumbleSettings::default()).unwrap()
}

#[test]
fn a_rejected_point_gives_the_next_best_sequence() {
    let plate = PlateModel::acrylic();
    let best = base_plan("acrylic");
    let banned = (4, best.instants[4].candidate);
    let mut calls = Vec::new();
    let plan = planner()
        .plan_checked(
            &plate,
            &site(&plate),
            50f64.to_radians(),
            |c: &PushCandidate| {
                calls.push((c.step, c.face_u));
                (c.step, c.candidate) != banned
            },
        )
        .expect("a plan around the rejected point");
    check_plan(&plan);
    assert_eq!(plan.rejected, vec![banned]);
    assert_eq!(plan.sequence_solves, 2);
    assert_ne!(plan.instants[4].candidate, banned.1);
    // Next best: never cheaper than the optimum, and only a little dearer here.
    assert!(plan.total_cost >= best.total_cost);
    assert!(plan.total_cost < best.total_cost * 1.05);
    // Lazy: each (step, point) checked at most once, and only points of the two sequences.
    let unique: HashSet<(usize, u64)> = calls.iter().map(|&(s, u)| (s, u.to_bits())).collect();
    assert_eq!(unique.len(), calls.len(), "a point was checked twice");
    assert!(calls.len() <= 2 * plan.instants.len());
    // The check saw the candidate's own geometry.
    assert_eq!(calls[0], (0, best.instants[0].face_u));
}

/// An arm that cannot reach the upper part of the face after the first few steps: the plan
/// keeps below it, every point it uses passed the check.
#[test]
fn an_unreachable_region_is_avoided() {
    let plate = PlateModel::plywood();
    let reach = |c: &PushCandidate| c.step < 3 || c.point.z < 1.094 + 0.25;
    let mut checked = Vec::new();
    let plan = planner()
        .plan_checked(
            &plate,
            &site(&plate),
            57f64.to_radians(),
            |c: &PushCandidate| {
                checked.push(c.clone());
                reach(c)
            },
        )
        .expect("a plan below the unreachable region");
    check_plan(&plan);
    assert!(!plan.rejected.is_empty());
    assert_eq!(plan.sequence_solves, plan.rejected.len() + 1);
    for p in &plan.instants {
        assert!(
            p.step < 3 || p.point_world.z < 1.094 + 0.25,
            "step {}",
            p.step
        );
    }
    assert!(plan.total_cost > base_plan("plywood").total_cost);
    // The candidate's plate pose is the plate at that tilt: the point is on its pushing face.
    for c in &checked {
        let body = c.plate_pose.inverse_transform_point(&c.point);
        assert!(body.y.abs() < 1e-12 && (body.x - c.face_u).abs() < 1e-12);
    }
}

#[test]
fn an_instant_with_no_reachable_point_is_reported() {
    let plate = PlateModel::plywood();
    let err = planner()
        .plan_checked(
            &plate,
            &site(&plate),
            57f64.to_radians(),
            |c: &PushCandidate| c.step != 2,
        )
        .expect_err("nothing reachable at step 2");
    let TumbleError::NoSequence {
        step,
        block,
        rejected,
        ..
    } = &err
    else {
        panic!("unexpected {err}")
    };
    // Step 2's remaining points (if any) lead nowhere: the search stops at or after step 2.
    assert!(*step >= 2, "{err}");
    assert_ne!(*block, SequenceBlock::NoCandidate, "{err}");
    // Only points that became optimal were checked, not the whole face at once.
    assert!(!rejected.is_empty() && rejected.len() < 40);
    assert!(rejected.iter().all(|&(s, _)| s == 2));
    let text = err.to_string();
    assert!(
        text.contains("rejected") && text.contains("(at steps 2)"),
        "{text}"
    );
}
