//! The planner behind ScoreGoals (paper §IV-A/B): the initial grasp point from the top of the
//! detected rope, goal samples in the arm's region, their qualities f_length, f_load, f_grasps,
//! and the init-goal pairs ranked by Q = ωᵀf.
//!
//! **Ranking without scoring every sample in full.** f_length and f_load cost a few
//! nanoseconds; f_grasps costs one IK call and collision check per initial grasp (~0.1 ms per
//! goal). Goals are therefore taken in order of the best Q they could reach (f_grasps = 1) and
//! their shared grasps are computed in parallel batches, until the `max_pairs`-th best exact Q
//! beats every remaining bound: the ranked pairs are exactly those of scoring all samples
//! (normalisation of f_length included: l_min and l_max are over all pulling samples).

use hoist_robot::{
    ArmId, GraspSet, InitGrasps, Joints, PlanningScene, RopeModel, init_grasps,
    shared_grasps_for_goals,
};
use nalgebra::{Isometry3, Point3};
use rayon::prelude::*;

use super::goal_region::GoalRegion;
use super::init_goal::{
    GraspConfig, InitGoalPair, InitialGrasp, ScoringStats, SharedGraspPlan, SkippedElements,
    goal_element,
};
use super::quality::{f_grasps, f_length, f_load, rope_length};
use crate::records::Quality;
use crate::support::SkillError;
use crate::support::Weights;

/// Farthest a UR3e's grasp centre gets from its shoulder (m): the links' lengths added up
/// (a2 + a3 + d4 + d5 + d6 + the 140 mm TCP), so nothing reachable is passed over.
const MAX_REACH_M: f64 = 0.91;
/// Goals whose shared grasps are computed at once (one parallel batch).
const BATCH: usize = 24;

/// Settings of [`score_goals`].
#[derive(Clone, Debug, PartialEq)]
pub struct ScoreSettings {
    pub weights: Weights,
    /// Goal samples (≥ 300 by default).
    pub samples: usize,
    /// Seed of the goal sampling.
    pub seed: u64,
    /// Goals that pull less than this (m) are not pulls.
    pub min_pull_m: f64,
    /// Ranked pairs returned.
    pub max_pairs: usize,
    pub region: GoalRegion,
}

/// What the arm holds, when it holds the rope alone: the pull must start from there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Held {
    /// The arm's current joints.
    pub q: Joints,
}

/// Where not to start: points invalidated by earlier failures and the other arm's grip.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Exclusions {
    /// Invalidated grasp points of this arm (m).
    pub invalid: Vec<Point3<f64>>,
    /// Elements closer than this to an invalidated point are passed over (m).
    pub radius_m: f64,
    /// The other arm's grasp centre, when it holds the rope: start above it.
    pub other_grip: Option<Point3<f64>>,
    /// A grasp counts only if the pre-grasp pose this far back along its approach axis has a
    /// collision-free IK solution in the same branch (m; 0: no check).
    pub approach_m: f64,
}

/// The initial grasp point for `arm` on `rope` (paper §IV-A): the first element from the top
/// that is not excluded and has annotated grasps with collision-free IK in `scene`; or, when
/// the arm holds the rope alone (`held`), the element in its hand with the held grasp.
///
/// Fails with [`SkillError::RopeExhausted`] when no element qualifies (the paper's final
/// failure) and [`SkillError::NotInHand`] when a held rope is not where the hand is.
// The scene, the rope, the arm's state and what to exclude are independent inputs.
#[allow(clippy::too_many_arguments)]
pub fn initial_grasp(
    scene: &PlanningScene,
    arm: ArmId,
    grasps: &GraspSet,
    rope: &RopeModel,
    guide: &Point3<f64>,
    seed_q: &Joints,
    held: Option<Held>,
    exclude: &Exclusions,
) -> Result<(InitialGrasp, InitGrasps), SkillError> {
    let robot = scene.robot();
    if rope.is_empty() {
        return Err(SkillError::RopeExhausted {
            arm,
            elements: 0,
            skipped: SkippedElements::default(),
        });
    }
    if let Some(h) = held {
        let tcp = robot.tcp_pose(arm, &h.q);
        let c = tcp.translation.vector;
        let (k, d) = rope
            .elements
            .iter()
            .enumerate()
            .map(|(k, e)| (k, (e.center().coords - c).norm()))
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .expect("rope is not empty");
        if d > 0.04 {
            return Err(SkillError::NotInHand {
                arm,
                distance_mm: d * 1e3,
            });
        }
        let pose = rope.elements[k].pose;
        let init = init_grasps(scene, arm, grasps, &pose, &h.q);
        let held_config = held_grasp(robot, arm, grasps, &pose, &h.q);
        return Ok((
            InitialGrasp {
                element: k,
                pose,
                l_init_m: rope_length(guide, &rope.elements[k].center()),
                held: true,
                n_init: init.n_init().max(1),
                candidates: vec![held_config],
                skipped: SkippedElements::default(),
            },
            init,
        ));
    }
    let shoulder = robot.base(arm) * Point3::new(0.0, 0.0, hoist_robot::ur3e::DH.d1);
    // Arc length along the rope to the other arm's grip: start above it.
    let other_limit = exclude.other_grip.and_then(|g| {
        rope.elements
            .iter()
            .enumerate()
            .map(|(k, e)| (k, (e.center() - g).norm()))
            .filter(|(_, d)| *d < 0.05)
            .map(|(k, _)| k)
            .min()
    });
    let mut skipped = SkippedElements::default();
    for (k, e) in rope.elements.iter().enumerate() {
        let c = e.center();
        if other_limit.is_some_and(|lim| k + 2 >= lim) {
            skipped.below_other_grip = rope.len() - k;
            break;
        }
        if exclude
            .invalid
            .iter()
            .any(|p| (p - c).norm() < exclude.radius_m)
        {
            skipped.invalidated += 1;
            continue;
        }
        if (c - shoulder).norm() > MAX_REACH_M {
            skipped.out_of_reach += 1;
            continue;
        }
        let mut init = init_grasps(scene, arm, grasps, &e.pose, seed_q);
        if exclude.approach_m > 0.0 {
            init.candidates
                .retain(|c| approachable(scene, arm, grasps, &e.pose, c, exclude.approach_m));
        }
        if init.n_init() == 0 {
            skipped.no_grasp += 1;
            continue;
        }
        let candidates = init
            .candidates
            .iter()
            .map(|c| GraspConfig {
                grasp: c.grasp,
                branch: c.branch.index() as u8,
                q: c.q,
            })
            .collect();
        return Ok((
            InitialGrasp {
                element: k,
                pose: e.pose,
                l_init_m: rope_length(guide, &c),
                held: false,
                n_init: init.n_init(),
                candidates,
                skipped,
            },
            init,
        ));
    }
    Err(SkillError::RopeExhausted {
        arm,
        elements: rope.len(),
        skipped,
    })
}

/// Whether the pre-grasp pose of candidate `c` at element `pose` is reachable in `c`'s branch and
/// collision-free: the straight approach onto the rope can start there.
fn approachable(
    scene: &PlanningScene,
    arm: ArmId,
    grasps: &GraspSet,
    pose: &Isometry3<f64>,
    c: &hoist_robot::GraspCandidate,
    approach_m: f64,
) -> bool {
    let Some(g) = grasps.get(c.grasp) else {
        return false;
    };
    let pre = super::motion::pre_grasp(&(pose * g.element_t_tcp), approach_m);
    let sols = scene
        .robot()
        .ik_tcp_branches(arm, &pre, 1 << c.branch.index());
    sols.branch(c.branch).is_some_and(|s| {
        let q = hoist_robot::ik::wrap_near(&s.q, &c.q);
        scene.check(arm, &q).is_ok()
    })
}

/// The annotated grasp nearest to how `arm` at `q` holds the element at `pose`, with `q` itself
/// and the IK branch `q` lies in.
pub(crate) fn held_grasp(
    robot: &hoist_robot::Robot,
    arm: ArmId,
    grasps: &GraspSet,
    pose: &Isometry3<f64>,
    q: &Joints,
) -> GraspConfig {
    let tcp = robot.tcp_pose(arm, q);
    let rel = pose.inv_mul(&tcp);
    // The rope may sit anywhere along the pads: compare orientations, and positions across the
    // rope only.
    let cost = |g: &hoist_robot::Grasp| {
        let d = g.element_t_tcp.translation.vector - rel.translation.vector;
        g.element_t_tcp.rotation.angle_to(&rel.rotation) + 5.0 * d.xy().norm()
    };
    let g = grasps
        .iter()
        .min_by(|a, b| cost(a).total_cmp(&cost(b)))
        .expect("a grasp set is never empty");
    let sols = robot.ik_tcp(arm, &tcp);
    let branch = sols
        .iter()
        .min_by(|a, b| {
            hoist_robot::ik::joint_distance_sq(&hoist_robot::ik::wrap_near(&a.q, q), q).total_cmp(
                &hoist_robot::ik::joint_distance_sq(&hoist_robot::ik::wrap_near(&b.q, q), q),
            )
        })
        .map_or(0, |s| s.branch.index() as u8);
    GraspConfig {
        grasp: g.id,
        branch,
        q: *q,
    }
}

/// One sampled goal on its way through the ranking.
struct Sample {
    goal: Point3<f64>,
    l: f64,
    f_length: f64,
    f_load: f64,
    bound: f64,
}

/// Goal samples in `settings.region` scored against `initial` (paper §IV-B); the pairs ranked
/// by Q, best first, at most `max_pairs`. `init` is the full evaluation of the initial element
/// (n_init and the candidates shared grasps are sought for).
pub fn score_goals(
    scene: &PlanningScene,
    arm: ArmId,
    grasps: &GraspSet,
    guide: &Point3<f64>,
    initial: &InitialGrasp,
    init: &InitGrasps,
    settings: &ScoreSettings,
) -> (Vec<InitGoalPair>, ScoringStats) {
    let w = &settings.weights;
    // A pull must end with room to leave: RRT-Connect cannot start from a pose closer to an
    // obstacle than half its edge resolution (it checks each step with that much clearance).
    let mut goal_scene = scene.clone();
    goal_scene.set_margin(scene.margin() + super::motion::PULL_END_CLEARANCE_M);
    let scene = &goal_scene;
    let goals = settings.region.sample(settings.samples, settings.seed);
    let mut stats = ScoringStats {
        sampled: goals.len(),
        ..ScoringStats::default()
    };
    let mut samples: Vec<Sample> = goals
        .into_iter()
        .filter_map(|goal| {
            let l = rope_length(guide, &goal);
            (goal.z < guide.z && l - initial.l_init_m >= settings.min_pull_m).then(|| Sample {
                goal,
                l,
                f_length: 0.0,
                f_load: f_load(guide, &goal),
                bound: 0.0,
            })
        })
        .collect();
    stats.pulling = samples.len();
    if samples.is_empty() {
        return (Vec::new(), stats);
    }
    let (l_min, l_max) = samples
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), s| {
            (a.min(s.l), b.max(s.l))
        });
    for s in &mut samples {
        s.f_length = f_length(s.l, l_min, l_max);
        s.bound = w.length() * s.f_length + w.load() * s.f_load + w.grasps();
    }
    samples.sort_by(|a, b| b.bound.total_cmp(&a.bound));

    let held = initial.held.then(|| initial.candidates[0]);
    let robot = scene.robot();
    let mut pairs: Vec<InitGoalPair> = Vec::new();
    let mut next = 0;
    while next < samples.len() {
        if pairs.len() >= settings.max_pairs
            && pairs[settings.max_pairs - 1].quality.total >= samples[next].bound
        {
            break;
        }
        let batch = &samples[next..(next + BATCH).min(samples.len())];
        next += batch.len();
        stats.evaluated += batch.len();
        let frames: Vec<Isometry3<f64>> =
            batch.iter().map(|s| goal_element(&s.goal, guide)).collect();
        let shared = shared_grasps_for_goals(scene, init, grasps, &frames);
        // The held grasp at each goal (its own branch, collision-free), computed in parallel.
        let held_goal: Vec<Option<Joints>> = match held {
            Some(h) => frames
                .par_iter()
                .map(|f| {
                    let g = grasps.get(h.grasp)?;
                    let sols = robot.ik_tcp_branches(arm, &(f * g.element_t_tcp), 1 << h.branch);
                    let s = sols.branch(h.ik_branch())?;
                    let q = hoist_robot::ik::wrap_near(&s.q, &h.q);
                    scene.check(arm, &q).is_ok().then_some(q)
                })
                .collect(),
            None => vec![None; batch.len()],
        };
        for ((s, sh), hg) in batch.iter().zip(&shared).zip(held_goal) {
            let plans: Vec<SharedGraspPlan> = match (held, hg) {
                (Some(h), Some(q_goal)) => vec![SharedGraspPlan {
                    grasp: h.grasp,
                    branch: h.branch,
                    q_init: h.q,
                    q_goal,
                }],
                (Some(_), None) => Vec::new(),
                (None, _) => sh
                    .shared
                    .iter()
                    .map(|g| SharedGraspPlan {
                        grasp: g.grasp,
                        branch: g.branch.index() as u8,
                        q_init: g.q_init,
                        q_goal: g.q_goal,
                    })
                    .collect(),
            };
            if plans.is_empty() {
                continue;
            }
            stats.feasible += 1;
            let n_goal = sh.n_goal();
            let quality = Quality::new(s.f_length, s.f_load, f_grasps(n_goal, initial.n_init), w);
            pairs.push(InitGoalPair {
                goal: s.goal,
                l_goal_m: s.l,
                pull_m: s.l - initial.l_init_m,
                theta_deg: s.f_load.clamp(-1.0, 1.0).acos().to_degrees(),
                n_goal,
                quality,
                grasps: plans,
            });
        }
        pairs.sort_by(|a, b| b.quality.total.total_cmp(&a.quality.total));
    }
    pairs.truncate(settings.max_pairs);
    (pairs, stats)
}
