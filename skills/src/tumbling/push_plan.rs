//! TumblePush's planning, from the measured state: the push ([`plan_push`]: the optimiser's plan
//! in the first pushing plane the arm reaches, the fingertip's samples slowed where a joint
//! needs it, the holder's rope profile), what the holder must follow of it ([`RopeNeed`]), and
//! the fingertip's approach to the first pushing point ([`plan_approach`]).

use hoist_robot::{
    ArmId, JointTrajectory, Joints, PlanError, PlanningScene, RrtConfig, rrt_connect_to_set,
    time_parameterize,
};
use nalgebra::{Translation3, Vector3};

use super::cartesian::{at_speed, ik_free_sorted, line_path, log_no_path, timed};
use super::optimiser::{RopeAction, TumblePlan, TumblePlanner, TumbleSettings, TumbleSite};
use super::push::{PushReach, resample, rope_profile};
use crate::support::{Measured, SkillContext, SkillError};

/// Rope given in each loosened state s_i′ (m of pulling rope).
pub const LOOSEN_M: f64 = 0.015;
/// Pushing points tried, from the tumbling plane toward the robot along the pivot edge (m).
const PUSH_OFFSETS: [f64; 3] = [0.0, 0.06, 0.10];
/// The fingertip starts this far back from the first pushing point (m), the first that plans.
const PRE_PUSH_M: [f64; 4] = [0.06, 0.045, 0.03, 0.02];
/// Poses behind the first pushing point the approach is planned to, at most.
const MAX_APPROACHES: usize = 8;
/// The approach search's iteration budget over all its goals.
const APPROACH_ITERATIONS: usize = 20_000;

/// The push from the measured state, with the pusher's reach checked against the holder
/// where it is: the plan, the pusher's samples and trajectory (slowed where a joint needs
/// it) and the holder's rope profile (time s, rope taken in m) at the same pace.
pub fn plan_push(
    ctx: &SkillContext,
    sc: &PlanningScene,
    m: &Measured,
    pusher: ArmId,
    settings: &TumbleSettings,
    start_tilt: f64,
) -> Result<PlannedPush, SkillError> {
    let k = &ctx.plate;
    let site = TumbleSite::new(k.pivot_mid, k.toward_hook, ctx.robot.layout().pulley_pin)?;
    let mut planner = TumblePlanner::new(settings.clone())?;
    // In the plane through the plate's middle if the arm reaches it, else nearer the robot; a
    // plane where the push is continuous before one where the fingertip must lift off.
    let mut attempt = None;
    let mut lifting_off = None;
    let clock = std::time::Instant::now();
    for along in PUSH_OFFSETS {
        let mut reach = PushReach::new(sc.clone(), pusher, k.clone(), m.q[pusher.index()]);
        reach.along = along;
        let result = planner.plan_checked(&k.model, &site, start_tilt, |c| reach.check(c));
        match result {
            // A push the arm cannot follow in time (near a singularity) tries the next plane.
            // A plan that lifts the fingertip off is pushed up to there; the rest is planned
            // again from the tilt measured then.
            Ok(whole) => match reach
                .push_samples(&whole.until_lift_off())
                .and_then(|push| slowed(&push))
            {
                Ok((slow, push, traj)) if whole.lift_offs.is_empty() => {
                    attempt = Some(Ok((whole, slow, push, traj)));
                    break;
                }
                Ok(pushed) => {
                    lifting_off.get_or_insert((whole, pushed));
                }
                Err(e) => attempt = Some(Err(e.during("the push"))),
            },
            Err(e) => {
                let kinematic = matches!(e, super::optimiser::TumbleError::NoSequence { .. });
                attempt = Some(Err(SkillError::from(e).during("tumbling plan")));
                if !kinematic {
                    break;
                }
            }
        }
    }
    if !matches!(attempt, Some(Ok(_)))
        && let Some((whole, (slow, push, traj))) = lifting_off
    {
        attempt = Some(Ok((whole, slow, push, traj)));
    }
    let (mut whole, slow, push, push_traj) = attempt.expect("at least one offset")?;
    // Every attempt counts: force problems, sequences and the lazy kinematic checks.
    whole.planning_s = clock.elapsed().as_secs_f64();
    let plan = whole.until_lift_off();
    let falls = f64::from(ctx.robot.layout().falls);
    let mut profile = rope_profile(&plan, falls, LOOSEN_M);
    profile.iter_mut().for_each(|p| p.0 *= slow);
    Ok(PlannedPush {
        plan,
        whole,
        slow,
        push,
        push_traj,
        profile: resample(&profile, 0.1),
    })
}

/// The fingertip's way onto the first pushing point: RRT-Connect to a pose behind it (along the
/// tool's axis or the face normal, as far back as plans), then straight onto the push's own
/// first configuration. Returns the transfer and the press-in.
pub fn plan_approach(
    sc: &PlanningScene,
    pusher: ArmId,
    first: &Joints,
    press: &Vector3<f64>,
    q_now: &Joints,
    seed: u64,
) -> Result<(JointTrajectory, JointTrajectory), SkillError> {
    // The approach: RRT-Connect to a pose behind the first pushing point, then straight on.
    let tcp = sc.robot().tcp_pose(pusher, first);
    let mut closed = sc.clone();
    closed.set_gripper_width(pusher, 0.0);
    // Behind the first point along the tool's axis or the face normal, as far as it goes.
    let tool_z = tcp.rotation * Vector3::z();
    let mut approaches = Vec::new();
    'search: for back in PRE_PUSH_M {
        for dir in [tool_z, *press] {
            let pre_pose = Translation3::from(-dir * back) * tcp;
            for pre in ik_free_sorted(&closed, pusher, &pre_pose, first) {
                let want = back - 0.004;
                let (onto, covered) =
                    line_path(&closed, pusher, &pre, &pre_pose, &dir, want, 0.005);
                if covered < want - 1e-6 {
                    continue;
                }
                // Onto the push's own first configuration, in time (the line may end on
                // another IK branch).
                let mut onto = onto;
                onto.push(*first);
                if let Ok(press_in) = timed(&at_speed(&onto, 0.005, 0.03), 1.0) {
                    approaches.push((pre, press_in));
                    if approaches.len() == MAX_APPROACHES {
                        break 'search;
                    }
                }
            }
        }
    }
    if approaches.is_empty() {
        return Err(SkillError::Unreachable {
            arm: pusher,
            what: "a pose behind the first pushing point",
        });
    }
    // One RRT-Connect to the set of poses behind the face (every IK branch found): the goal
    // tree grows from all of them, so the search ends at whichever the arm can get to. An
    // iteration budget, not a time limit: the run stays reproducible.
    let config = RrtConfig {
        seed,
        max_iterations: APPROACH_ITERATIONS,
        ..RrtConfig::default()
    };
    let goals: Vec<_> = approaches.iter().map(|a| a.0).collect();
    let (path, k) = rrt_connect_to_set(&closed, pusher, q_now, &goals, &config).map_err(|e| {
        log_no_path(&closed, pusher, q_now, &goals[0], "TumblePush approach", &e);
        SkillError::NoPath {
            arm: pusher,
            what: "the pushing face",
            reason: e,
        }
    })?;
    let press_in = approaches[k].1.clone();
    let transfer = time_parameterize(&path, 0.5)?;
    Ok((transfer, press_in))
}

/// Configurations in time: (s, q).
pub type Samples = Vec<(f64, Joints)>;

/// A planned push (see [`plan_push`]).
pub struct PlannedPush {
    /// What this push carries out: the plan up to its first lift-off.
    pub plan: TumblePlan,
    /// The plan over the whole turn, from the same start.
    pub whole: TumblePlan,
    /// The push's pace: the plan's times × this.
    pub slow: f64,
    pub push: Samples,
    pub push_traj: JointTrajectory,
    pub profile: Vec<(f64, f64)>,
}

impl PlannedPush {
    /// The time (s) of instant `k`.
    pub fn time_of(&self, k: usize) -> f64 {
        k as f64 * self.plan.settings.dt * self.slow
    }

    /// The push up to instant `k` only.
    pub fn cut(mut self, k: usize) -> Result<PlannedPush, SkillError> {
        let end = self.time_of(k) + 1e-6;
        self.plan.instants.truncate(k + 1);
        self.push.retain(|p| p.0 <= end);
        self.profile.retain(|p| p.0 <= end);
        self.push_traj =
            timed(&self.push, 1.0).map_err(|e| SkillError::from(e).during("the push"))?;
        Ok(self)
    }
}

/// What the holding arm must follow through a push: the rope profile (time s, rope taken in m)
/// and the instants the push may stop at with their times — where the rope alone holds the
/// plate (the plan's hold-only instants: gravity turns it toward the table) and the last.
pub struct RopeNeed {
    pub profile: Vec<(f64, f64)>,
    pub stops: Vec<(usize, f64)>,
}

impl RopeNeed {
    pub fn new(p: &PlannedPush) -> RopeNeed {
        let last = p.plan.instants.len() - 1;
        let stops = (1..=last)
            .filter(|&k| k == last || p.plan.instants[k].rope == RopeAction::HoldOnly)
            .map(|k| (k, p.time_of(k)))
            .collect();
        RopeNeed {
            profile: p.profile.clone(),
            stops,
        }
    }

    /// The last instant the push may stop at that a holder reaching `reached` of the profile
    /// gets to.
    pub fn stop_within(&self, reached: &[(f64, Joints)]) -> Option<usize> {
        let t = reached.last()?.0;
        self.stops
            .iter()
            .rev()
            .find(|s| s.1 <= t + 1e-6)
            .map(|s| s.0)
    }
}

/// The push timed at the plan's pace, or slowed down (×1.5, ×2, ×3) where that would drive a
/// joint past its speed limit — near a singularity a small step of the tool is a large one of
/// the elbow. Tumbling is quasi-static, so a slower push is the same push. Returns the factor,
/// the retimed samples and the trajectory.
fn slowed(push: &[(f64, Joints)]) -> Result<(f64, Samples, JointTrajectory), SkillError> {
    let mut last = PlanError::InvalidInput("an empty push".into());
    for slow in [1.0, 1.5, 2.0, 3.0] {
        let samples: Samples = push.iter().map(|&(t, q)| (t * slow, q)).collect();
        match timed(&samples, 1.0) {
            Ok(traj) => return Ok((slow, samples, traj)),
            Err(e) => last = e,
        }
    }
    Err(SkillError::TooFastSlowed(last))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PlateModel;
    use nalgebra::Point3;

    /// The stainless box's push, paced ×2, with the fingertip's samples standing in place (only
    /// their times matter here).
    fn stainless_push() -> PlannedPush {
        let plate = PlateModel::stainless();
        let site = TumbleSite::hooked_edge_under_pin(Point3::new(0.58, 0.37, 2.5), 1.094, plate.h)
            .unwrap();
        let mut planner = TumblePlanner::new(TumbleSettings::default()).unwrap();
        let plan = planner.plan(&plate, &site, 49f64.to_radians()).unwrap();
        let slow = 2.0;
        let end = (plan.instants.len() - 1) as f64 * plan.settings.dt * slow;
        let push: Samples = (0..=(end * 10.0).round() as usize)
            .map(|k| (k as f64 * 0.1, [0.0; 6]))
            .collect();
        let mut profile = rope_profile(&plan, 4.0, LOOSEN_M);
        profile.iter_mut().for_each(|p| p.0 *= slow);
        PlannedPush {
            push_traj: timed(&push, 1.0).unwrap(),
            push,
            profile: resample(&profile, 0.1),
            slow,
            whole: plan.clone(),
            plan,
        }
    }

    /// The push may stop where the rope alone holds the box — the hold-only instants between
    /// the com crossing the near edge and the upright pose, those past the tipping tilt — and
    /// at its end; a holder that follows part of the rope gets to the last such stop it reaches.
    #[test]
    fn a_push_stops_only_where_the_rope_alone_holds_the_plate() {
        let p = stainless_push();
        let need = RopeNeed::new(&p);
        let last = p.plan.instants.len() - 1;
        let tipping = PlateModel::stainless().tipping_tilt();
        let hold_only: Vec<usize> = (1..last)
            .filter(|&k| p.plan.instants[k].rope == RopeAction::HoldOnly)
            .collect();
        let stops: Vec<usize> = need.stops.iter().map(|s| s.0).collect();
        assert_eq!(stops[..stops.len() - 1], hold_only[..]);
        assert_eq!(stops.last(), Some(&last));
        let tilt = |k: usize| p.plan.instants[k].tilt;
        assert!(
            stops.iter().any(|&k| tilt(k) < std::f64::consts::FRAC_PI_2),
            "{stops:?}"
        );
        assert!(
            stops.iter().any(|&k| tilt(k) > tipping && k < last),
            "{stops:?}"
        );
        for &(k, t) in &need.stops {
            assert!((t - k as f64 * 2.0).abs() < 1e-9, "instant {k} at {t} s");
        }
        let reached = |t: f64| -> Vec<(f64, Joints)> {
            p.profile
                .iter()
                .filter(|s| s.0 <= t)
                .map(|s| (s.0, [0.0; 6]))
                .collect()
        };
        let first = stops[0];
        assert_eq!(need.stop_within(&reached(p.time_of(first) - 0.2)), None);
        assert_eq!(
            need.stop_within(&reached(p.time_of(first) + 0.05)),
            Some(first)
        );
        assert_eq!(
            need.stop_within(&reached(p.time_of(stops[1]))),
            Some(stops[1])
        );
        assert_eq!(need.stop_within(&reached(f64::INFINITY)), Some(last));
        assert_eq!(need.stop_within(&[]), None);
    }

    /// A push cut at an instant ends there: its plan, the fingertip's samples and the rope all
    /// end at that instant's time.
    #[test]
    fn a_cut_push_ends_at_its_instant() {
        let p = stainless_push();
        let k = RopeNeed::new(&p).stops[0].0;
        let end = p.time_of(k);
        let whole = p.plan.instants.len();
        let cut = p.cut(k).unwrap();
        assert_eq!(cut.plan.instants.len(), k + 1);
        assert!(k + 1 < whole);
        for (what, t) in [
            ("profile", cut.profile.last().unwrap().0),
            ("push", cut.push.last().unwrap().0),
            ("trajectory", cut.push_traj.duration_s()),
        ] {
            assert!((t - end).abs() < 1e-6, "{what} ends at {t} s, not {end} s");
        }
    }
}
