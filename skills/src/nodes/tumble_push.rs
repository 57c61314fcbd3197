//! TumblePush — the sliding push (paper §V): plan the optimal push from the
//! measured tilt, then push with one arm along it while the other holds the rope in s_i and
//! loosens it in s_i′, taking rope in or paying it out as the hook moves.

use std::sync::Arc;

use hoist_engine::{NodeError, PortDef, PortError, TickCtx, TickResult};
use hoist_robot::{
    ArmId, Backend, GripperCommand, JointTrajectory, Joints, RrtConfig, rrt_connect,
    time_parameterize,
};
use nalgebra::{Point3, Translation3, Vector3};

use crate::records::{PushSegment, TumbleRecord};
use crate::support::Seeds;
use crate::support::SkillContext;
use crate::support::executor::{PushLimits, PushMeasure};
use crate::support::moving::{Moving, MovingSkill};
use crate::support::{ArmPort, Weights};
use crate::support::{Executor, Measured, SkillError, Step, measure, scene};
use crate::tumbling::cartesian::{
    Order, at_speed, back_off, ik_free_sorted, line_path, log_no_path, timed,
};
use crate::tumbling::optimiser::{
    RopeAction, TumblePlan, TumblePlanner, TumbleSettings, TumbleSite,
};
use crate::tumbling::push::{PushReach, holder_reach, resample, rope_profile};
use crate::tumbling::rope_hands::{HandSettings, OPEN_WIDTH, Then, take_over};
use crate::tumbling::tilt::measure_tilt;

/// Rope given in each loosened state s_i′ (m of pulling rope).
const LOOSEN_M: f64 = 0.015;
/// Pushing points tried, from the tumbling plane toward the robot along the pivot edge (m).
const PUSH_OFFSETS: [f64; 3] = [0.0, 0.06, 0.10];
/// Most hand-overs before each stretch of the push.
const MAX_HAND_OVERS: usize = 3;
/// Most stretches of one push.
const MAX_SEGMENTS: usize = 4;
/// The fingertip starts this far back from the first pushing point (m), the first that plans.
const PRE_PUSH_M: [f64; 4] = [0.06, 0.045, 0.03, 0.02];
/// Poses behind the first pushing point the approach is planned to, at most.
const MAX_APPROACHES: usize = 4;

/// TumblePush: pushes the plate over from its measured tilt `tilt_deg`. The optimal sliding push
/// (force problems per instant with clarabel, the sequence by dynamic programming under the
/// speed and direction constraints, the pushing arm's IK checked lazily) is executed by
/// `pushing_arm` with the closed gripper's pad tips, while the other arm, holding the rope,
/// keeps it just taut at every instant (s_i), gives it `15 mm` in each loosened state (s_i′) and
/// takes rope in or pays it out as the hook moves. If the pushing arm holds the rope, or the
/// holding arm has no room to take the rope in along its line, the arms first hand the rope
/// over (the holder lets go only once the taker holds). When the rope the push needs is more than
/// any grasp can follow (a thick plate pays out more rope than an arm's stroke), the push goes in
/// stretches: each ends at an instant where the rope alone holds the plate (gravity turns it
/// toward the table, the plan's hold-only instants), the fingertip backs off, the arms re-grasp
/// and the rest is planned again from the measured tilt; a stretch ending past the tipping tilt
/// ends the push.
///
/// - RUNNING while the arms move; SUCCESS once the push is done and the fingertip has backed
///   off: the plate then rests on its far bottom edge, held by the rope. The plan and the
///   measured forces go to the skill log's `tumble` record.
/// - FAILURE: no pushing sequence (the planner's reason: too heavy, nothing holds it back, no
///   reachable point …), no approach, a force above `push_force_max_n` (fingertip) or
///   `hand_force_max_n` (rope hand), or the rope slipped.
///
/// Ports: `tilt_deg` (in), `pushing_arm` (in, default left), `v_max_mm_s`, `gamma_deg`,
/// `push_force_max_n`, `hand_force_max_n`, `tilt_step_deg`, `face_samples` (in), `end_tilt_deg`
/// (out: the last planned tilt).

/// What the executor is doing for the push.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    /// Hand-overs before the push.
    Prepare,
    /// The fingertip onto the first pushing point.
    Approach,
    /// Both arms along the plan.
    Push,
    /// The fingertip backs off.
    Retreat,
}

/// A phase with the steps that carry it out.
type Planned = (Phase, Executor);

struct Run {
    ctx: Arc<SkillContext>,
    pusher: ArmId,
    holder: ArmId,
    phase: Phase,
    settings: TumbleSettings,
    hand_max: f64,
    start_tilt: f64,
    hand_overs: usize,
    /// The rope the last plan needs that the holder's grasp could not follow: the next
    /// holder's grasp is chosen to follow as much of it as it can.
    need: Option<RopeNeed>,
    /// Planned when the arms are ready.
    ready: Option<Ready>,
    record: Option<TumbleRecord>,
    /// The stretch being pushed: its last instant's tilt (rad) and press direction, and whether
    /// more of the push follows it.
    stretch: Option<(f64, Vector3<f64>, bool)>,
    seed: u64,
}

/// The force limits apply to the mean over this window (s), as a wrist F/T sensor's filter: a
/// single contact impulse of the simulated rigid fingertip is not a sustained force.
const FORCE_WINDOW_S: f64 = 0.1;

/// TumblePush's ports.
pub fn ports() -> Vec<PortDef> {
    vec![
            PortDef::input::<f64>("tilt_deg").doc("the plate's measured tilt (deg) the push starts from"),
            PortDef::input::<ArmPort>("pushing_arm")
                .default("left")
                .doc("the arm that pushes (the other holds the rope)"),
            PortDef::input::<f64>("v_max_mm_s")
                .default("30")
                .doc("largest fingertip speed v_max (mm/s): consecutive pushing points are at most v_max·Δt apart"),
            PortDef::input::<f64>("gamma_deg")
                .default("20")
                .doc("largest turn γ of the push direction between steps (deg)"),
            PortDef::input::<f64>("push_force_max_n")
                .default("30")
                .doc("largest fingertip force, planned and measured (N)"),
            PortDef::input::<f64>("hand_force_max_n")
                .default("30")
                .doc("a rope hand force above this aborts the push (N)"),
            PortDef::input::<f64>("tilt_step_deg")
                .default("5")
                .doc("tilt between planned instants (deg)"),
            PortDef::input::<Weights>("tumble_weights")
                .default("{@tumble_weights}")
                .doc("weights k1, k2, k3 of the objective k1|F0|² + k2|F1|² + k3|T|²; default: the scenario's planner.tumble_weights (1;150;1 when the root has none)"),
            PortDef::input::<i64>("face_samples")
                .default("40")
                .doc("candidate pushing points on the face"),
            PortDef::output::<f64>("end_tilt_deg").doc("the last planned tilt (deg)"),
        ]
}

fn lock(ctx: &SkillContext) -> std::sync::MutexGuard<'_, dyn Backend + 'static> {
    crate::support::lock_backend(&ctx)
}

impl Run {
    /// The holder is whichever arm holds the rope; if both do, the arm that does not push.
    fn holder_now(&self, m: &Measured) -> Result<ArmId, String> {
        match (
            m.holds[self.pusher.index()],
            m.holds[self.pusher.other().index()],
        ) {
            (_, true) => Ok(self.pusher.other()),
            (true, false) => Ok(self.pusher),
            (false, false) => Err("no gripper holds the rope".into()),
        }
    }

    /// Plan from the measured state: hand-overs first if needed, else the approach and the push.
    fn plan_next(&mut self) -> Result<Planned, String> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx).map_err(|e| e.to_string())?;
        self.holder = self.holder_now(&m)?;
        let guide = ctx.robot.layout().guide_sheave;
        let hands = HandSettings {
            seed: self.seed,
            ..HandSettings::default()
        };
        let sc = scene(&ctx, &m, self.start_tilt);
        if self.holder == self.pusher {
            // The pusher holds alone: the other arm takes the rope over, mid-way up it. (Choosing
            // that grasp by the push's rope profile here was tried: the acrylic holder then
            // stood in the pusher's way.)
            return self.hand_over(&sc, self.pusher.other(), &guide, &hands);
        }
        if m.holds[self.pusher.index()] {
            // Both hold: the pusher lets go and backs off.
            let pose = ctx.robot.tcp_pose(self.pusher, &m.q[self.pusher.index()]);
            let mut open = sc.clone();
            open.set_gripper_width(self.pusher, OPEN_WIDTH);
            let away = back_off(
                &open,
                self.pusher,
                &[
                    pose.rotation * -Vector3::z(),
                    -Vector3::x(),
                    -Vector3::z(),
                    Vector3::z(),
                ],
                Order::AsGiven,
                (0.08, 0.05, 0.08),
            )?;
            return Ok((
                Phase::Prepare,
                Executor::new(
                    ctx.robot.clone(),
                    vec![
                        Step::Release {
                            arm: self.pusher,
                            keeper: self.holder,
                        },
                        Step::Move {
                            arm: self.pusher,
                            what: "back-off from the rope",
                            trajectory: away,
                            pull: false,
                        },
                    ],
                    self.hand_max,
                ),
            ));
        }
        let full = self.plan_push(&sc, &m)?;
        if ctx.viz.is_attached() {
            ctx.viz.push_plan(&crate::viz::PushPlanView::from_plan(
                &full.plan,
                self.pusher,
            ));
        }
        let need = RopeNeed::new(&full);
        let holder_q = m.q[self.holder.index()];
        let (mut rope, short) = holder_reach(&sc, self.holder, &holder_q, &guide, &full.profile);
        let stop = need.stop_within(&rope);
        let whole = full.plan.clone();
        let PlannedPush {
            plan,
            push,
            push_traj,
            profile,
            ..
        } = match (short, stop) {
            (None, _) => full,
            // First re-grasp for the whole push; a grasp already chosen for it pushes as far as
            // it can follow.
            (Some(e), stop)
                if (self.need.is_none() || stop.is_none()) && self.hand_overs < MAX_HAND_OVERS =>
            {
                tracing::info!(target: "hoist_skills", "TumblePush: {e}; handing the rope over first");
                self.need = Some(need);
                return self.hand_over(&sc, self.pusher, &guide, &hands);
            }
            (Some(e), Some(k)) => {
                let cut = full.cut(k)?;
                let end = cut.profile.last().map_or(0.0, |p| p.0);
                rope.retain(|p| p.0 <= end + 1e-9);
                tracing::info!(
                    target: "hoist_skills",
                    "TumblePush: {e}; pushing to {:.1}° first, where the rope alone holds the plate",
                    cut.plan.instants[k].tilt.to_degrees()
                );
                cut
            }
            (Some(e), None) => return Err(e),
        };
        let taken = profile.last().map_or(0.0, |p| p.1);
        let rope_traj = timed(&rope, 1.0).map_err(|e| format!("the rope hand: {e}"))?;
        // The approach: RRT-Connect to a pose behind the first pushing point, then straight on.
        let first = push[0].1;
        let tcp = ctx.robot.tcp_pose(self.pusher, &first);
        let press = plan.instants[0].press_direction;
        let mut closed = sc.clone();
        closed.set_gripper_width(self.pusher, 0.0);
        // Behind the first point along the tool's axis or the face normal, as far as it goes.
        let tool_z = tcp.rotation * Vector3::z();
        let mut approaches = Vec::new();
        'search: for back in PRE_PUSH_M {
            for dir in [tool_z, press] {
                let pre_pose = Translation3::from(-dir * back) * tcp;
                for pre in ik_free_sorted(&closed, self.pusher, &pre_pose, &first) {
                    let want = back - 0.004;
                    let (onto, covered) =
                        line_path(&closed, self.pusher, &pre, &pre_pose, &dir, want, 0.005);
                    if covered < want - 1e-6 {
                        continue;
                    }
                    // Onto the push's own first configuration, in time (the line may end on
                    // another IK branch).
                    let mut onto = onto;
                    onto.push(first);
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
            return Err(format!(
                "the {} arm cannot reach a pose behind the first pushing point",
                self.pusher
            ));
        }
        // RRT-Connect to the first pose behind the face it reaches, the nearest first.
        let q_now = m.q[self.pusher.index()];
        let mut found = None;
        let mut last = String::new();
        for (k, (pre, press_in)) in approaches.iter().enumerate() {
            let config = RrtConfig {
                seed: self.seed,
                // An iteration budget, not a time limit: the run stays reproducible.
                max_iterations: if k == 0 { 8000 } else { 4000 },
                ..RrtConfig::default()
            };
            match rrt_connect(&closed, self.pusher, &q_now, pre, &config) {
                Ok(path) => {
                    found = Some((path, press_in.clone()));
                    break;
                }
                Err(e) => {
                    log_no_path(&closed, self.pusher, &q_now, pre, "TumblePush approach", &e);
                    last = e.to_string();
                }
            }
        }
        let (path, press_in) = found.ok_or_else(|| {
            format!(
                "the {} arm: no path to the pushing face: {last}",
                self.pusher
            )
        })?;
        let transfer = time_parameterize(&path, 0.5).map_err(|e| e.to_string())?;
        self.ready = Some(Ready {
            plan,
            whole,
            push: push_traj,
            rope: rope_traj,
            taken,
        });
        lock(&ctx)
            .gripper(self.pusher, GripperCommand::close())
            .map_err(|e| e.to_string())?;
        Ok((
            Phase::Approach,
            Executor::new(
                ctx.robot.clone(),
                vec![
                    Step::Settle(0.7),
                    Step::Move {
                        arm: self.pusher,
                        what: "approach to the pushing face",
                        trajectory: transfer,
                        pull: false,
                    },
                    Step::Move {
                        arm: self.pusher,
                        what: "move onto the first pushing point",
                        trajectory: press_in,
                        pull: false,
                    },
                ],
                self.hand_max,
            ),
        ))
    }

    /// The push from the measured state, with the pusher's reach checked against the holder
    /// where it is: the plan, the pusher's samples and trajectory (slowed where a joint needs
    /// it) and the holder's rope profile (time s, rope taken in m) at the same pace.
    fn plan_push(
        &self,
        sc: &hoist_robot::PlanningScene,
        m: &Measured,
    ) -> Result<PlannedPush, String> {
        let ctx = &self.ctx;
        let k = &ctx.plate;
        let site = TumbleSite::new(k.pivot_mid, k.toward_hook, ctx.robot.layout().pulley_pin)
            .map_err(|e| e.to_string())?;
        let mut planner = TumblePlanner::new(self.settings.clone()).map_err(|e| e.to_string())?;
        // In the plane through the plate's middle if the arm reaches it, else nearer the robot.
        let mut attempt = None;
        let clock = std::time::Instant::now();
        for along in PUSH_OFFSETS {
            let mut reach =
                PushReach::new(sc.clone(), self.pusher, k.clone(), m.q[self.pusher.index()]);
            reach.along = along;
            let result = planner.plan_checked(&k.model, &site, self.start_tilt, |c| reach.check(c));
            match result.map_err(|e| (e.to_string(), e)) {
                // A push the arm cannot follow in time (near a singularity) tries the next plane.
                Ok(plan) => match reach.push_samples(&plan).and_then(|push| slowed(&push)) {
                    Ok((slow, push, traj)) => {
                        attempt = Some(Ok((plan, slow, push, traj)));
                        break;
                    }
                    Err(e) => attempt = Some(Err(format!("the push: {e}"))),
                },
                Err((text, e)) => {
                    let kinematic = matches!(
                        e,
                        crate::tumbling::optimiser::TumbleError::NoSequence { .. }
                    );
                    attempt = Some(Err(format!("tumbling plan: {text}")));
                    if !kinematic {
                        break;
                    }
                }
            }
        }
        let (mut plan, slow, push, push_traj) = attempt.expect("at least one offset")?;
        // Every attempt counts: force problems, sequences and the lazy kinematic checks.
        plan.planning_s = clock.elapsed().as_secs_f64();
        let falls = f64::from(ctx.robot.layout().falls);
        let mut profile = rope_profile(&plan, falls, LOOSEN_M);
        profile.iter_mut().for_each(|p| p.0 *= slow);
        Ok(PlannedPush {
            plan,
            slow,
            push,
            push_traj,
            profile: resample(&profile, 0.1),
        })
    }

    /// `taker` takes the rope over from the holder, mid-way up the loaded rope or else on the
    /// tail below. The arm that will hold it through the push takes it where it can follow the
    /// rope profile of the push (if one is known).
    fn hand_over(
        &mut self,
        sc: &hoist_robot::PlanningScene,
        taker: ArmId,
        guide: &Point3<f64>,
        hands: &HandSettings,
    ) -> Result<Planned, String> {
        if self.hand_overs >= MAX_HAND_OVERS {
            return Err(format!(
                "no arrangement of the arms after {MAX_HAND_OVERS} hand-overs"
            ));
        }
        self.hand_overs += 1;
        let holder = taker.other();
        let hand = Point3::from(
            sc.robot()
                .tcp_pose(holder, sc.joints(holder))
                .translation
                .vector,
        );
        let up = (guide - hand).normalize();
        // Positive: up the loaded rope toward the guide, mid-way first (a grasp at the top of
        // the arm's reach leaves no room to loosen); negative: down the hanging tail.
        let offsets = [
            0.20, 0.25, 0.15, 0.30, 0.10, 0.35, -0.15, -0.20, -0.25, -0.30, -0.35,
        ];
        // The arm that holds through the push follows as much of the push's rope as it can.
        let need = self.need.as_ref().filter(|_| taker != self.pusher);
        let follows = |scene: &hoist_robot::PlanningScene| {
            let need = need?;
            let (reached, _) =
                holder_reach(scene, taker, scene.joints(taker), guide, &need.profile);
            need.stop_within(&reached).map(|k| k as f64)
        };
        let then: Option<Then<'_>> = need.map(|_| &follows as Then<'_>);
        // Without a rope to follow the first grasp that plans does; with one, the grasp that
        // follows it furthest (all of it ends the search).
        let whole = need.map(|n| n.stops.last().map_or(0.0, |s| s.0 as f64));
        let mut best: Option<crate::tumbling::rope_hands::TakeOver> = None;
        let mut last = String::new();
        for d in offsets {
            let (point, axis) = if d > 0.0 {
                (hand + up * d, up)
            } else {
                (hand + Vector3::z() * d, Vector3::z())
            };
            match take_over(sc, taker, &point, &axis, hands, then) {
                Ok(t) => {
                    if best.as_ref().is_none_or(|b| t.score > b.score) {
                        best = Some(t);
                    }
                    if whole.is_none_or(|w| best.as_ref().is_some_and(|b| b.score >= w)) {
                        break;
                    }
                }
                Err(e) => last = e,
            }
        }
        match best {
            Some(t) => Ok((
                Phase::Prepare,
                Executor::new(self.ctx.robot.clone(), t.steps, self.hand_max),
            )),
            None => Err(format!("hand-over before the push: {last}")),
        }
    }

    /// The push of the planned stretch, once the fingertip is on the face: its record opened,
    /// both arms' trajectories handed to the executor as one [`Step::Push`].
    fn push_phase(&mut self) -> Result<Planned, String> {
        let Ready {
            plan,
            whole,
            push,
            rope,
            taken,
        } = self.ready.take().ok_or("no push planned")?;
        let now = lock(&self.ctx).now_s();
        let record = self.record.get_or_insert_with(|| {
            let mut r = whole.record();
            r.pushing_arm = self.pusher.to_string();
            r.holding_arm = self.holder.to_string();
            r.start_s = now;
            r
        });
        let (first, last) = (&plan.instants[0], plan.instants.last().expect("instants"));
        record.segments.push(PushSegment {
            start_tilt_deg: first.tilt.to_degrees(),
            end_tilt_deg: last.tilt.to_degrees(),
            holding_arm: self.holder.to_string(),
            rope_taken_mm: taken * 1e3,
            hand_overs: self.hand_overs,
            start_s: now,
            end_s: now,
        });
        record.rope_taken_mm += taken * 1e3;
        record.hand_overs += self.hand_overs;
        record.pushed_to_tilt_deg = last.tilt.to_degrees();
        // A stretch cut short of the tipping tilt leaves more to push.
        let more = plan.instants.len() < whole.instants.len()
            && last.tilt < self.ctx.plate.model.tipping_tilt();
        self.stretch = Some((last.tilt, last.press_direction, more));
        Ok((
            Phase::Push,
            Executor::new(
                self.ctx.robot.clone(),
                vec![Step::Push {
                    pusher: self.pusher,
                    holder: self.holder,
                    push,
                    rope,
                    limits: PushLimits {
                        push_n: self.settings.push_force_max,
                        hand_n: self.hand_max,
                        window_s: FORCE_WINDOW_S,
                    },
                }],
                self.hand_max,
            ),
        ))
    }

    /// What the push's executor measured, into the record (after it finished or failed).
    fn measured_push(&mut self, push: &PushMeasure) {
        if let Some(rec) = self.record.as_mut() {
            rec.measured_max_push_force_n = rec.measured_max_push_force_n.max(push.max_push_n);
            rec.measured_max_hand_force_n = rec.measured_max_hand_force_n.max(push.max_hand_n);
            if push.end_s > 0.0 {
                rec.end_s = push.end_s;
                if let Some(seg) = rec.segments.last_mut() {
                    seg.end_s = rec.end_s;
                }
            }
        }
    }

    fn retreat(&mut self) -> Result<Planned, String> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx).map_err(|e| e.to_string())?;
        let (end_tilt, press) = self
            .stretch
            .map_or((self.start_tilt, Vector3::zeros()), |s| (s.0, s.1));
        let mut sc = scene(&ctx, &m, end_tilt);
        sc.set_plate(None);
        let q = m.q[self.pusher.index()];
        let pose = ctx.robot.tcp_pose(self.pusher, &q);
        // Furthest first of: back along the tool, away from the face it pushed, toward the
        // robot, up — at the end of a push the wrist can be near a singularity on some.
        let dirs = [
            pose.rotation * -Vector3::z(),
            -press,
            -Vector3::x(),
            Vector3::z(),
        ];
        let away = back_off(
            &sc,
            self.pusher,
            &dirs,
            Order::FurthestFirst,
            (0.10, 0.02, 0.05),
        )
        .map_err(|e| format!("the fingertip cannot back off the plate: {e}"))?;
        Ok((
            Phase::Retreat,
            Executor::new(
                ctx.robot.clone(),
                vec![Step::Move {
                    arm: self.pusher,
                    what: "back-off from the plate",
                    trajectory: away,
                    pull: false,
                }],
                self.hand_max,
            ),
        ))
    }

    fn write_record(&mut self) {
        if let Some(rec) = &self.record
            && let Ok(v) = serde_json::to_value(rec)
        {
            crate::support::lock_log(&self.ctx).tumble = Some(v);
        }
    }

    /// After a stretch: the next one planned from the measured tilt, or `None` when the push is
    /// done (the last stretch ended past the tipping tilt, or the plate is past it).
    fn next_stretch(&mut self) -> Result<Option<Planned>, String> {
        let Some((end, _, true)) = self.stretch else {
            return Ok(None);
        };
        let stretches = self.record.as_ref().map_or(0, |r| r.segments.len());
        if stretches >= MAX_SEGMENTS {
            return Err(format!(
                "the push is not done after {MAX_SEGMENTS} stretches (at {:.1}°)",
                end.to_degrees()
            ));
        }
        let tilt = measure_tilt(&self.ctx, end, self.seed.wrapping_add(stretches as u64))
            .map_err(|e| format!("after a stretch of the push: {e}"))?;
        if tilt >= self.ctx.plate.model.tipping_tilt() {
            return Ok(None);
        }
        self.start_tilt = tilt;
        self.need = None;
        self.hand_overs = 0;
        self.stretch = None;
        self.plan_next().map(Some)
    }

    fn halt(&mut self) {
        let mut be = lock(&self.ctx);
        let _ = be.halt(ArmId::Left);
        let _ = be.halt(ArmId::Right);
    }

    /// The phase after `done` finished: the next one, or `None` when the push is over.
    fn after(&mut self, done: Phase) -> Result<Option<Planned>, String> {
        Ok(Some(match done {
            Phase::Prepare => self.plan_next()?,
            Phase::Approach => self.push_phase()?,
            Phase::Push => self.retreat()?,
            Phase::Retreat => return self.next_stretch(),
        }))
    }
}

/// TumblePush as a moving skill: plan on start, one executor per phase.
pub struct TumbleAction(Run);

pub type TumblePush = Moving<TumbleAction>;

impl MovingSkill for TumbleAction {
    const ID: &'static str = "TumblePush";

    fn start(
        t: &mut TickCtx<'_>,
        ctx: Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult> {
        let seed = seeds.next_seed();
        let read = |t: &mut TickCtx<'_>| -> Result<_, NodeError> {
            let tilt_deg: f64 = t.get_input("tilt_deg")?;
            let pusher: ArmId = t.get_input::<ArmPort>("pushing_arm")?.0;
            let samples: i64 = t.get_input("face_samples")?;
            let settings = TumbleSettings {
                v_max: t.get_input::<f64>("v_max_mm_s")? * 1e-3,
                gamma: t.get_input::<f64>("gamma_deg")?.to_radians(),
                push_force_max: t.get_input("push_force_max_n")?,
                tilt_step: t.get_input::<f64>("tilt_step_deg")?.to_radians(),
                face_samples: usize::try_from(samples).unwrap_or(0),
                weights: match t.get_input::<Weights>("tumble_weights") {
                    Ok(w) => w.0,
                    Err(PortError::EntryNotSet { .. }) => TumbleSettings::default().weights,
                    Err(e) => return Err(e.into()),
                },
                ..TumbleSettings::default()
            };
            settings
                .validate()
                .map_err(|e| NodeError::new(format!("TumblePush settings: {e}")))?;
            Ok((
                tilt_deg,
                pusher,
                settings,
                t.get_input::<f64>("hand_force_max_n")?,
            ))
        };
        let (tilt_deg, pusher, settings, hand_max) = read(t).map_err(Err)?;
        let mut run = Run {
            ctx,
            pusher,
            holder: pusher.other(),
            phase: Phase::Prepare,
            settings,
            hand_max,
            start_tilt: tilt_deg.to_radians(),
            hand_overs: 0,
            need: None,
            ready: None,
            record: None,
            stretch: None,
            seed,
        };
        match run.plan_next() {
            Ok((phase, exec)) => {
                run.phase = phase;
                Ok((TumbleAction(run), exec))
            }
            Err(e) => Err(t.fail_with(e)),
        }
    }

    fn context(&self) -> &SkillContext {
        &self.0.ctx
    }

    fn polled(&mut self, exec: &Executor) {
        if self.0.phase == Phase::Push {
            self.0.measured_push(&exec.push);
        }
    }

    fn next(
        &mut self,
        t: &mut TickCtx<'_>,
        _done: Executor,
    ) -> Result<Option<Executor>, SkillError> {
        let run = &mut self.0;
        match run.after(run.phase).map_err(SkillError::Input)? {
            Some((phase, exec)) => {
                run.phase = phase;
                Ok(Some(exec))
            }
            None => {
                run.write_record();
                let end = run.record.as_ref().map_or(0.0, |r| r.pushed_to_tilt_deg);
                if let Some(r) = &run.record {
                    tracing::info!(
                        target: "hoist_skills",
                        planning_s = r.planning_s,
                        max_push_planned_n = r.max_push_force_n,
                        max_push_measured_n = r.measured_max_push_force_n,
                        max_hand_n = r.measured_max_hand_force_n,
                        "tumbled"
                    );
                }
                t.set_output("end_tilt_deg", end)
                    .map_err(|e| SkillError::Input(e.to_string()))?;
                Ok(None)
            }
        }
    }

    fn failed(
        &mut self,
        _t: &mut TickCtx<'_>,
        _exec: Option<&Executor>,
        _e: &SkillError,
    ) -> Result<(), NodeError> {
        self.0.halt();
        self.0.write_record();
        Ok(())
    }

    fn halted(&mut self, _exec: &Executor) {
        self.0.halt();
        self.0.write_record();
    }
}

/// Configurations in time: (s, q).
type Samples = Vec<(f64, Joints)>;

/// A planned push (see `Run::plan_push`).
struct PlannedPush {
    plan: TumblePlan,
    /// The push's pace: the plan's times × this.
    slow: f64,
    push: Samples,
    push_traj: JointTrajectory,
    profile: Vec<(f64, f64)>,
}

impl PlannedPush {
    /// The time (s) of instant `k`.
    fn time_of(&self, k: usize) -> f64 {
        k as f64 * self.plan.settings.dt * self.slow
    }

    /// The push up to instant `k` only.
    fn cut(mut self, k: usize) -> Result<PlannedPush, String> {
        let end = self.time_of(k) + 1e-6;
        self.plan.instants.truncate(k + 1);
        self.push.retain(|p| p.0 <= end);
        self.profile.retain(|p| p.0 <= end);
        self.push_traj = timed(&self.push, 1.0).map_err(|e| format!("the push: {e}"))?;
        Ok(self)
    }
}

/// What the holding arm must follow through a push: the rope profile (time s, rope taken in m)
/// and the instants the push may stop at with their times — where the rope alone holds the
/// plate (the plan's hold-only instants: gravity turns it toward the table) and the last.
struct RopeNeed {
    profile: Vec<(f64, f64)>,
    stops: Vec<(usize, f64)>,
}

impl RopeNeed {
    fn new(p: &PlannedPush) -> RopeNeed {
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
    fn stop_within(&self, reached: &[(f64, Joints)]) -> Option<usize> {
        let t = reached.last()?.0;
        self.stops
            .iter()
            .rev()
            .find(|s| s.1 <= t + 1e-6)
            .map(|s| s.0)
    }
}

/// A push ready to start once the fingertip is on the face: this stretch's plan, the whole
/// plan it is part of, both arms' trajectories and the rope the holder takes in (m).
struct Ready {
    plan: TumblePlan,
    whole: TumblePlan,
    push: JointTrajectory,
    rope: JointTrajectory,
    taken: f64,
}

/// The push timed at the plan's pace, or slowed down (×1.5, ×2, ×3) where that would drive a
/// joint past its speed limit — near a singularity a small step of the tool is a large one of
/// the elbow. Tumbling is quasi-static, so a slower push is the same push. Returns the factor,
/// the retimed samples and the trajectory.
fn slowed(push: &[(f64, Joints)]) -> Result<(f64, Samples, JointTrajectory), String> {
    let mut last = String::new();
    for slow in [1.0, 1.5, 2.0, 3.0] {
        let samples: Samples = push.iter().map(|&(t, q)| (t * slow, q)).collect();
        match timed(&samples, 1.0) {
            Ok(traj) => return Ok((slow, samples, traj)),
            Err(e) => last = e,
        }
    }
    Err(format!("{last} even three times slower"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PlateModel;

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
