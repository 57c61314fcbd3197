//! Planning one action of an arm before anything moves: which init-goal pair and grasp, the
//! approach, the hand-over, the pull, the released arm's retreat — as the [`Step`]s an
//! [`super::exec::Executor`] carries out.
//!
//! Pairs are tried in the order ScoreGoals ranked them; for each, up to `grasps_per_pair` of its
//! shared grasps (nearest the arm's joints first). A pair fails for the first reason found and
//! the next is tried (paper §IV-D: "jump over the current init-goal pair"). When the pull is
//! blocked by the other arm, or the other arm would be hit by the plate at its predicted tilt,
//! and that arm is not holding the rope at that moment, it is moved away first and the pair is
//! planned again (the paper's "Yes²"). A pull that is not the last one (its predicted tilt stays
//! below the threshold) must leave the rope where the other arm can take it over; pairs that
//! do not are passed over unless none does.

use std::collections::BTreeMap;
use std::time::Instant;

use hoist_robot::{ArmId, Joints, PlanningScene, ik::joint_distance_sq};
use nalgebra::Point3;

use super::init_goal::{InitGoalPair, InitGoalPairs, SharedGraspPlan, goal_element};
use super::motion::{
    MotionFailure, MotionSettings, plan_approach, plan_pull, plan_retreat, retreat_targets, timed,
};
use super::prediction::TiltPrediction;
use crate::support::SkillContext;
use crate::support::{Measured, SkillError, Step, scene};

/// What the action is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Mode {
    /// Get `arm` holding the rope alone at an initial pulling pose of a pair whose pull plans
    /// (SwitchArm).
    HandOver,
    /// Pull: from the held grasp, or approach, hand over and pull (Pull).
    Pull,
    /// Hold the rope at the initial pulling pose without pulling; the other arm keeps it too
    /// (Regrip).
    Regrip,
}

/// Settings of the action planner.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionSettings {
    pub motion: MotionSettings,
    /// Wait after closing before the grip counts (s).
    pub settle_s: f64,
    /// (pair, grasp) combinations tried before giving up.
    pub max_tries: usize,
    /// Shared grasps tried per pair.
    pub grasps_per_pair: usize,
    /// Where a released arm goes, in order of preference (default: its home).
    pub retreat: [Vec<Joints>; 2],
    /// Pulls shorter than this (m) are not made.
    pub min_pull_m: f64,
    /// Check that the other arm can take the rope over after a pull that is not the last.
    pub check_hand_over: bool,
    /// The lift's tolerance below the threshold: a pull predicted to end above
    /// `threshold − tolerance` is the last one (deg).
    pub last_pull_margin_deg: f64,
}

impl ActionSettings {
    pub fn new(ctx: &SkillContext) -> ActionSettings {
        let home = ctx.robot.layout().home;
        ActionSettings {
            motion: MotionSettings::default(),
            settle_s: 0.3,
            max_tries: 24,
            grasps_per_pair: 3,
            retreat: [vec![home[0]], vec![home[1]]],
            min_pull_m: 0.005,
            check_hand_over: true,
            last_pull_margin_deg: 2.0,
        }
    }
}

/// A planned action.
#[derive(Clone, Debug, PartialEq)]
pub struct ActionPlan {
    pub steps: Vec<Step>,
    /// The pair used (index into the pairs), if any.
    pub pair: Option<usize>,
    pub grasp: Option<SharedGraspPlan>,
    /// Where the pull ends (m), shortened by the prediction.
    pub goal: Option<Point3<f64>>,
    /// Rope the pull is planned to pull (m).
    pub pull_m: f64,
    /// The tilt predicted after the pull (deg).
    pub predicted_tilt_deg: Option<f64>,
    /// Wall-clock time spent planning motions (s).
    pub motion_s: f64,
    /// The other arm is moved away before the pull (Yes²).
    pub moved_other: bool,
    /// What failed for the pairs tried before this one.
    pub passed_over: String,
}

/// Everything the planner reads.
pub struct ActionInput<'a> {
    pub ctx: &'a SkillContext,
    pub measured: &'a Measured,
    /// The plate's measured tilt (rad).
    pub tilt: f64,
    pub pairs: &'a InitGoalPairs,
    pub prediction: Option<&'a TiltPrediction>,
    pub settings: &'a ActionSettings,
    pub seed: u64,
}

/// Counts of why candidates failed, for the failure reason.
#[derive(Default)]
pub(super) struct Tally(BTreeMap<MotionFailure, usize>, usize);

impl Tally {
    pub(super) fn add(&mut self, f: MotionFailure) {
        *self.0.entry(f).or_default() += 1;
        self.1 += 1;
    }
    pub(super) fn summary(&self) -> String {
        if self.1 == 0 {
            return "nothing to try".into();
        }
        let parts: Vec<String> = self
            .0
            .iter()
            .map(|(f, n)| format!("{n} {}", f.describe()))
            .collect();
        format!("{} tried: {}", self.1, parts.join(", "))
    }
}

/// The point on the segment `from`→`to` whose distance from `guide` is `l` (bisection; the
/// distance grows along a pull's segment).
pub fn point_at_length(
    guide: &Point3<f64>,
    from: &Point3<f64>,
    to: &Point3<f64>,
    l: f64,
) -> Point3<f64> {
    let (mut lo, mut hi) = (0.0, 1.0);
    for _ in 0..50 {
        let mid = 0.5 * (lo + hi);
        if (from + (to - from) * mid - guide).norm() < l {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    from + (to - from) * (0.5 * (lo + hi))
}

/// Plan the action `mode` of `arm`.
pub fn plan_action(
    inp: &ActionInput<'_>,
    arm: ArmId,
    mode: Mode,
) -> Result<ActionPlan, SkillError> {
    let t0 = Instant::now();
    let pairs = inp.pairs;
    if pairs.arm != arm {
        return Err(SkillError::Input(format!(
            "the init-goal pairs are for the {} arm, not the {arm} arm",
            pairs.arm
        )));
    }
    let m = inp.measured;
    // What the arm holds decides the plan, not what ScoreGoals assumed: after SwitchArm the arm
    // holds the rope alone at the initial pulling pose of these pairs.
    let held = m.holds_alone(arm);
    let mut plan = match mode {
        Mode::HandOver if held => Ok(ActionPlan::empty()),
        Mode::Regrip if held && m.force[arm.index()] >= crate::support::UNLOADED_N => {
            Err(SkillError::OnlyHolder {
                arm,
                force_n: m.force[arm.index()],
            })
        }
        Mode::Regrip => super::regrip::plan_regrip(inp, arm),
        _ => plan_pairs(inp, arm, mode, held),
    }?;
    plan.motion_s = t0.elapsed().as_secs_f64();
    Ok(plan)
}

impl ActionPlan {
    pub(super) fn empty() -> ActionPlan {
        ActionPlan {
            steps: Vec::new(),
            pair: None,
            grasp: None,
            goal: None,
            pull_m: 0.0,
            predicted_tilt_deg: None,
            motion_s: 0.0,
            moved_other: false,
            passed_over: String::new(),
        }
    }
}

/// Scenes of the measured world with `arm`'s gripper at `width` and the plate at `tilt`.
pub(super) fn scene_with(
    inp: &ActionInput<'_>,
    arm: ArmId,
    width: f64,
    tilt: f64,
) -> PlanningScene {
    let mut s = scene(inp.ctx, inp.measured, tilt);
    s.set_gripper_width(arm, width);
    s
}

pub(super) fn open_width(inp: &ActionInput<'_>, arm: ArmId) -> f64 {
    inp.ctx.robot.arm(arm).gripper().max_width()
}

pub(super) fn rope_width(_inp: &ActionInput<'_>) -> f64 {
    2.0 * hoist_robot::rope::DEFAULT_RADIUS_M
}

pub(super) fn push_approach(
    steps: &mut Vec<Step>,
    sc: &PlanningScene,
    arm: ArmId,
    a: &super::motion::Approach,
    s: &ActionSettings,
) -> Result<(), SkillError> {
    let ms = &s.motion;
    let transfer = timed(sc, arm, &a.transfer, ms.speed_scale, None)
        .map_err(|e| SkillError::Input(e.to_string()))?;
    let straight = timed(
        sc,
        arm,
        &a.straight,
        ms.speed_scale,
        Some(ms.approach_speed_m_s),
    )
    .map_err(|e| SkillError::Input(e.to_string()))?;
    steps.push(Step::Move {
        arm,
        what: "transfer to the rope",
        trajectory: transfer,
        pull: false,
    });
    steps.push(Step::Move {
        arm,
        what: "approach onto the rope",
        trajectory: straight,
        pull: false,
    });
    Ok(())
}

/// One pair with one grasp, planned in full.
struct Candidate {
    steps: Vec<Step>,
    goal: Point3<f64>,
    pull_m: f64,
    predicted: Option<f64>,
    moved_other: bool,
}

fn plan_pairs(
    inp: &ActionInput<'_>,
    arm: ArmId,
    mode: Mode,
    held: bool,
) -> Result<ActionPlan, SkillError> {
    let pairs = inp.pairs;
    let m = inp.measured;
    let i = arm.index();
    let s = &inp.settings;
    let mut tally = Tally::default();
    let mut tries = 0;
    // A pull that cannot be handed over, kept in case no other works.
    let mut fallback: Option<(usize, SharedGraspPlan, Candidate)> = None;
    // Pairs share their initial grasps: plan each approach once.
    let mut approaches: Approaches = BTreeMap::new();
    if pairs.pairs.is_empty() {
        return Err(SkillError::NoPlan {
            arm,
            what: "no init-goal pair",
            summary: format!(
                "of {} goals sampled, {} pull the rope and {} have a shared grasp",
                pairs.stats.sampled, pairs.stats.pulling, pairs.stats.feasible
            ),
        });
    }
    // Holding the rope, the arm can only pull with the grasp it has.
    let fixed = held.then(|| {
        super::scoring::held_grasp(
            &inp.ctx.robot,
            arm,
            &inp.ctx.grasps,
            &pairs.init.pose,
            &m.q[i],
        )
    });
    for (k, pair) in pairs.pairs.iter().enumerate() {
        let mut grasps = pair.grasps.clone();
        if let Some(f) = fixed {
            grasps.retain(|g| g.grasp == f.grasp);
            if grasps.is_empty() {
                tally.add(MotionFailure::NotHeldGrasp);
                continue;
            }
        }
        grasps.sort_by(|a, b| {
            joint_distance_sq(&a.q_init, &m.q[i]).total_cmp(&joint_distance_sq(&b.q_init, &m.q[i]))
        });
        for g in grasps.iter().take(s.grasps_per_pair) {
            if tries >= s.max_tries {
                break;
            }
            tries += 1;
            let have_fallback = fallback.is_some();
            let attempt = Attempt {
                number: tries as u64,
                have_fallback,
            };
            match plan_candidate(inp, arm, mode, held, pair, g, attempt, &mut approaches) {
                Ok((c, handed_over)) => {
                    if handed_over {
                        return Ok(ActionPlan {
                            steps: c.steps,
                            pair: Some(k),
                            grasp: Some(*g),
                            goal: Some(c.goal),
                            pull_m: c.pull_m,
                            predicted_tilt_deg: c.predicted,
                            motion_s: 0.0,
                            moved_other: c.moved_other,
                            passed_over: tally.summary(),
                        });
                    }
                    tally.add(MotionFailure::NoHandOver);
                    if fallback.is_none() {
                        fallback = Some((k, *g, c));
                    }
                }
                Err(f) => tally.add(f),
            }
        }
    }
    if let Some((k, g, c)) = fallback {
        return Ok(ActionPlan {
            steps: c.steps,
            pair: Some(k),
            grasp: Some(g),
            goal: Some(c.goal),
            pull_m: c.pull_m,
            predicted_tilt_deg: c.predicted,
            motion_s: 0.0,
            moved_other: c.moved_other,
            passed_over: tally.summary(),
        });
    }
    Err(SkillError::NoPlan {
        arm,
        what: match mode {
            Mode::HandOver => "no init-goal pair can be reached and pulled",
            _ => "no init-goal pair can be pulled",
        },
        summary: tally.summary(),
    })
}

/// Which try a candidate is, and whether a pull the other arm cannot take over is kept already
/// (then another such pull is not planned in full).
#[derive(Clone, Copy)]
struct Attempt {
    number: u64,
    have_fallback: bool,
}

/// Approaches planned so far, by (grasp, IK branch) of the initial pulling pose.
type Approaches = BTreeMap<(u16, u8), Result<super::motion::Approach, MotionFailure>>;

/// Plan `pair` with shared grasp `g`; the flag says whether the other arm can take the rope over
/// after the pull (always true for the last pull).
// Why one function of this length: the candidate's motions are planned in the order they run
// (cheap pull check, approach, hand-over retreat, pull, Yes² retreat, pull again), each from the
// scene the previous one leaves; split, every part would take the whole state.
#[allow(clippy::too_many_arguments)]
fn plan_candidate(
    inp: &ActionInput<'_>,
    arm: ArmId,
    mode: Mode,
    held: bool,
    pair: &InitGoalPair,
    g: &SharedGraspPlan,
    attempt: Attempt,
    approaches: &mut Approaches,
) -> Result<(Candidate, bool), MotionFailure> {
    let ctx = inp.ctx;
    let m = inp.measured;
    let s = &inp.settings;
    let ms = &s.motion;
    let i = arm.index();
    let other = arm.other();
    let o = other.index();
    let guide = inp.pairs.guide;
    let init = &inp.pairs.init;
    let grasp = ctx.grasps.get(g.grasp).ok_or(MotionFailure::PreGraspIk)?;
    let seed = inp
        .seed
        .wrapping_mul(1_000_003)
        .wrapping_add(attempt.number * 7919);

    // The pull, shortened by the prediction (paper eq. changepullinglength).
    let d = inp.prediction.map_or(pair.pull_m, |p| p.limit(pair.pull_m));
    if d < s.min_pull_m && mode == Mode::Pull {
        return Err(MotionFailure::PullWorkspace);
    }
    let goal = if d < pair.pull_m {
        point_at_length(&guide, &init.center(), &pair.goal, init.l_init_m + d)
    } else {
        pair.goal
    };
    let goal_tcp = goal_element(&goal, &guide) * grasp.element_t_tcp;
    let predicted = inp.prediction.map(|p| p.predict_deg(d));
    let tilt_later = predicted.map_or(inp.tilt, f64::to_radians).max(inp.tilt);

    let closed = rope_width(inp);
    let last = predicted
        .zip(inp.prediction)
        .is_some_and(|(p, pr)| p >= pr.threshold_deg - s.last_pull_margin_deg);
    // The pull, with the plate at its tilt now and at its predicted tilt.
    let lifted_scenes = |sc: &PlanningScene| -> Vec<PlanningScene> {
        let mut mid = sc.clone();
        mid.set_plate(Some(ctx.plate.box_at(0.5 * (inp.tilt + tilt_later))));
        let mut end = sc.clone();
        end.set_plate(Some(ctx.plate.box_at(tilt_later)));
        vec![mid, end]
    };
    // Can the other arm take the rope over where the pull leaves it? (Not needed after the last
    // pull.)
    let hands_over = |q_end: &Joints, q_other: &Joints| {
        last || !s.check_hand_over
            || super::hand_over::can_take_over(inp, other, arm, q_end, q_other, &goal, tilt_later)
    };
    // Yes²: the other arm (free by now) is in the way of the lifted plate: move it first.
    let other_hit_by_plate = |sc: &PlanningScene, q: &Joints| {
        lifted_scenes(sc).iter().any(|l| l.check(other, q).is_err())
    };
    // Before the approach's RRT, the cheap parts from the initial pulling pose it ends at, when
    // the other arm stays where it is: a pull that collides is not worth an approach, nor is
    // one the other arm could not take over when such a pull is kept already.
    if !held && !m.holds[o] {
        let mut pre = scene(ctx, m, inp.tilt);
        pre.set_joints(arm, g.q_init);
        pre.set_gripper_width(arm, closed);
        match plan_pull(&pre, &lifted_scenes(&pre), arm, &g.q_init, &goal_tcp, ms) {
            Err(MotionFailure::PullHitsOtherArm) => {}
            Err(e) => return Err(e),
            Ok(path) if attempt.have_fallback && !other_hit_by_plate(&pre, &m.q[o]) => {
                let q_end = path.last().expect("a pull has waypoints");
                if !hands_over(q_end, &m.q[o]) {
                    return Err(MotionFailure::NoHandOver);
                }
            }
            Ok(_) => {}
        }
    }

    let mut steps = Vec::new();
    // Where the pull starts, and the other arm's state once the pull starts.
    let mut q_other = m.q[o];
    let other_holds_now = m.holds[o];
    let q_start;
    if held {
        q_start = m.q[i];
    } else {
        let sc_open = scene_with(inp, arm, open_width(inp, arm), inp.tilt);
        let tcp_init = init.pose * grasp.element_t_tcp;
        let a = approaches
            .entry((g.grasp.0, g.branch))
            .or_insert_with(|| {
                plan_approach(
                    &sc_open,
                    arm,
                    &m.q[i],
                    &tcp_init,
                    hoist_robot::IkBranch::ALL[usize::from(g.branch) & 7],
                    &g.q_init,
                    ms,
                    seed,
                )
            })
            .clone()?;
        q_start = a.end();
        if m.holds[i] || m.width[i] < open_width(inp, arm) - 1e-3 {
            steps.push(Step::Open(arm));
        }
        push_approach(&mut steps, &sc_open, arm, &a, s).map_err(|_| MotionFailure::Approach)?;
        steps.push(Step::Close(arm));
        steps.push(Step::Settle(s.settle_s));
        steps.push(Step::VerifyHold(arm, "after closing, before the hand-over"));
    }
    // The arm holds at q_start. Scenes with it there, closed.
    let mut after = scene(ctx, m, inp.tilt);
    after.set_joints(arm, q_start);
    after.set_gripper_width(arm, closed);
    let mut moved_other = false;
    if other_holds_now {
        // The hand-over: the other arm lets go, then retreats clear of the lifted plate.
        after.set_gripper_width(other, open_width(inp, other));
        let mut lifted = after.clone();
        lifted.set_plate(Some(ctx.plate.box_at(tilt_later)));
        let targets = retreat_targets(&ctx.robot, other, &m.q[o], &s.retreat[o][0], 0.10);
        let path = plan_retreat(
            &[after.clone(), lifted],
            other,
            &m.q[o],
            &targets,
            ms,
            seed ^ 0x5eed,
        )?;
        let traj = timed(&after, other, &path, ms.speed_scale, None)
            .map_err(|_| MotionFailure::Retreat)?;
        steps.push(Step::Release {
            arm: other,
            keeper: arm,
        });
        steps.push(Step::Settle(s.settle_s));
        steps.push(Step::VerifyHold(arm, "after the other arm let go"));
        steps.push(Step::Move {
            arm: other,
            what: "retreat after the hand-over",
            trajectory: traj,
            pull: false,
        });
        q_other = *path.last().expect("a path ends somewhere");
        after.set_joints(other, q_other);
    }
    let mut path = match plan_pull(&after, &lifted_scenes(&after), arm, &q_start, &goal_tcp, ms) {
        Ok(p) if !other_hit_by_plate(&after, &q_other) => Ok(p),
        Ok(_) => Err(MotionFailure::PullHitsOtherArm),
        Err(e) => Err(e),
    };
    if matches!(path, Err(MotionFailure::PullHitsOtherArm)) && !other_holds_now {
        let mut at_goal = after.clone();
        at_goal.set_gripper_width(other, open_width(inp, other));
        let lifted = lifted_scenes(&at_goal);
        let mut scenes = vec![at_goal.clone()];
        scenes.extend(lifted);
        let targets = retreat_targets(&ctx.robot, other, &q_other, &s.retreat[o][0], 0.10);
        let retreat = plan_retreat(&scenes, other, &q_other, &targets, ms, seed ^ 0xa11)?;
        let traj = timed(&at_goal, other, &retreat, ms.speed_scale, None)
            .map_err(|_| MotionFailure::Retreat)?;
        steps.push(Step::Move {
            arm: other,
            what: "move away from the lifted plate (Yes²)",
            trajectory: traj,
            pull: false,
        });
        q_other = *retreat.last().expect("a path ends somewhere");
        after.set_joints(other, q_other);
        moved_other = true;
        path = plan_pull(&after, &lifted_scenes(&after), arm, &q_start, &goal_tcp, ms);
    }
    let path = path?;
    let q_end = *path.last().expect("a pull has waypoints");
    let traj = timed(&after, arm, &path, 1.0, Some(ms.pull_speed_m_s))
        .map_err(|_| MotionFailure::PullWorkspace)?;
    if mode != Mode::HandOver {
        steps.push(Step::Move {
            arm,
            what: "pull",
            trajectory: traj,
            pull: true,
        });
    }
    let handed = hands_over(&q_end, &q_other);
    Ok((
        Candidate {
            steps,
            goal,
            pull_m: d,
            predicted,
            moved_other,
        },
        handed,
    ))
}
