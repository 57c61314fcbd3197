//! TumblePush — the sliding push (paper §V): plan the optimal push from the
//! measured tilt, then push with one arm along it while the other holds the rope in s_i and
//! loosens it in s_i′, taking rope in or paying it out as the hook moves.
//!
//! Why this file is longer than a node usually is: the push is a sequence of phases
//! (hand-overs, approach, push, retreat, and again per stretch) whose hand-offs are the node's
//! own; what the phases plan is in [`crate::tumbling::push_plan`].

use std::sync::Arc;

use hoist_engine::{NodeError, PortDef, PortError, TickCtx, TickResult};
use hoist_robot::{ArmId, Backend, GripperCommand, JointTrajectory};
use nalgebra::{Point3, Vector3};

use crate::records::{PushSegment, TumbleRecord};
use crate::support::Seeds;
use crate::support::SkillContext;
use crate::support::executor::{PushLimits, PushMeasure};
use crate::support::moving::{Moving, MovingSkill};
use crate::support::{ArmPort, Weights};
use crate::support::{Executor, Measured, SkillError, Step, measure, scene};
use crate::tumbling::cartesian::{Order, back_off, timed};
use crate::tumbling::optimiser::{TumblePlan, TumbleSettings};
use crate::tumbling::push::holder_reach;
use crate::tumbling::push_plan::{PlannedPush, RopeNeed, plan_approach, plan_push};
use crate::tumbling::rope_hands::{HandSettings, OPEN_WIDTH, Then, take_over};
use crate::tumbling::tilt::measure_tilt;

/// Most hand-overs before each stretch of the push.
const MAX_HAND_OVERS: usize = 3;
/// Most stretches of one push.
const MAX_SEGMENTS: usize = 4;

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
    crate::support::lock_backend(ctx)
}

impl Run {
    /// The holder is whichever arm holds the rope; if both do, the arm that does not push.
    fn holder_now(&self, m: &Measured) -> Result<ArmId, SkillError> {
        match (
            m.holds[self.pusher.index()],
            m.holds[self.pusher.other().index()],
        ) {
            (_, true) => Ok(self.pusher.other()),
            (true, false) => Ok(self.pusher),
            (false, false) => Err(SkillError::NoHolder),
        }
    }

    /// Plan from the measured state: hand-overs first if needed, else the approach and the push.
    fn plan_next(&mut self) -> Result<Planned, SkillError> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx)?;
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
            return self.release_pusher(&sc, &m);
        }
        let full = plan_push(
            &self.ctx,
            &sc,
            &m,
            self.pusher,
            &self.settings,
            self.start_tilt,
        )?;
        if ctx.viz.is_attached() {
            ctx.viz.push_plan(&full.plan.view(self.pusher));
        }
        let need = RopeNeed::new(&full);
        let holder_q = m.q[self.holder.index()];
        let (mut rope, short) = holder_reach(&sc, self.holder, &holder_q, &guide, &full.profile);
        let stop = need.stop_within(&rope);
        let whole = full.whole.clone();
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
        let rope_traj =
            timed(&rope, 1.0).map_err(|e| SkillError::from(e).during("the rope hand"))?;
        let first = push[0].1;
        let press = plan.instants[0].press_direction;
        let (transfer, press_in) = plan_approach(
            &sc,
            self.pusher,
            &first,
            &press,
            &m.q[self.pusher.index()],
            self.seed,
        )?;
        self.ready = Some(Ready {
            plan,
            whole,
            push: push_traj,
            rope: rope_traj,
            taken,
        });
        lock(&ctx).gripper(self.pusher, GripperCommand::close())?;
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

    /// Both hold the rope: the pusher lets go (the holder keeps it) and backs off.
    fn release_pusher(
        &self,
        sc: &hoist_robot::PlanningScene,
        m: &Measured,
    ) -> Result<Planned, SkillError> {
        let ctx = &self.ctx;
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
        Ok((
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
        ))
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
    ) -> Result<Planned, SkillError> {
        if self.hand_overs >= MAX_HAND_OVERS {
            return Err(SkillError::NoArrangement(MAX_HAND_OVERS));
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
        let mut last = SkillError::NoHolder;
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
            None => Err(last.during("hand-over before the push")),
        }
    }

    /// The push of the planned stretch, once the fingertip is on the face: its record opened,
    /// both arms' trajectories handed to the executor as one [`Step::Push`].
    fn push_phase(&mut self) -> Result<Planned, SkillError> {
        let Ready {
            plan,
            whole,
            push,
            rope,
            taken,
        } = self
            .ready
            .take()
            .ok_or_else(|| SkillError::Input("no push planned".into()))?;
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

    fn retreat(&mut self) -> Result<Planned, SkillError> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx)?;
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
        .map_err(|e| e.during("the fingertip cannot back off the plate"))?;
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
    fn next_stretch(&mut self) -> Result<Option<Planned>, SkillError> {
        let Some((end, _, true)) = self.stretch else {
            return Ok(None);
        };
        let stretches = self.record.as_ref().map_or(0, |r| r.segments.len());
        if stretches >= MAX_SEGMENTS {
            return Err(SkillError::PushUnfinished {
                stretches: MAX_SEGMENTS,
                tilt_deg: end.to_degrees(),
            });
        }
        let tilt = measure_tilt(&self.ctx, end, self.seed.wrapping_add(stretches as u64))
            .map_err(|e| e.during("after a stretch of the push"))?;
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
    fn after(&mut self, done: Phase) -> Result<Option<Planned>, SkillError> {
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
/// Ports: `tilt_deg` (in), `pushing_arm` (in, `hoist::Arm`, default left), `tumble_weights` (in,
/// default the root's `{@tumble_weights}`), `v_max_mm_s`, `gamma_deg`,
/// `push_force_max_n`, `hand_force_max_n`, `tilt_step_deg`, `face_samples` (in), `end_tilt_deg`
/// (out: the last planned tilt).
///
/// ```xml
/// <TumblePush tilt_deg="{@tilt_deg}" pushing_arm="left" v_max_mm_s="{@v_max_mm_s}" gamma_deg="{@gamma_deg}"/>
/// ```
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
            Err(e) => Err(t.fail_with(e.to_string())),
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
        match run.after(run.phase)? {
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

/// A push ready to start once the fingertip is on the face: this stretch's plan, the whole
/// plan it is part of, both arms' trajectories and the rope the holder takes in (m).
struct Ready {
    plan: TumblePlan,
    whole: TumblePlan,
    push: JointTrajectory,
    rope: JointTrajectory,
    taken: f64,
}
