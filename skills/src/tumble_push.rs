//! TumblePush — the sliding push (paper §V, SPEC §4.8 and §5): plan the optimal push from the
//! measured tilt, then push with one arm along it while the other holds the rope in s_i and
//! loosens it in s_i′, taking rope in or paying it out as the hook moves.

use std::sync::Arc;

use hoist_engine::{NodeError, NodeStatus, PortDef, StatefulAction, TickCtx, TickResult};
use hoist_robot::{
    ArmId, Backend, GripperCommand, JointTrajectory, Joints, MotionState, RrtConfig, rrt_connect,
    time_parameterize,
};
use nalgebra::{Point3, Translation3, Vector3};

use crate::context::SkillContext;
use crate::pulling::node_support::{Seeds, skill_context};
use crate::pulling::{Executor, Measured, Progress, Step, measure, scene};
use crate::tumble::{TumblePlan, TumblePlanner, TumbleRecord, TumbleSettings, TumbleSite};
use crate::tumbling::cartesian::{at_speed, ik_free_sorted, line_path, timed};
use crate::tumbling::push::{PushReach, holder_samples, resample, rope_profile};
use crate::tumbling::rope_hands::{HandSettings, OPEN_WIDTH, Then, take_over};

/// Rope given in each loosened state s_i′ (m of pulling rope).
const LOOSEN_M: f64 = 0.015;
/// Pushing points tried, from the tumbling plane toward the robot along the pivot edge (m).
const PUSH_OFFSETS: [f64; 3] = [0.0, 0.06, 0.10];
/// Most hand-overs before the push.
const MAX_HAND_OVERS: usize = 3;
/// The fingertip starts this far back from the first pushing point (m), the first that plans.
const PRE_PUSH_M: [f64; 4] = [0.06, 0.045, 0.03, 0.02];

/// TumblePush: pushes the plate over from its measured tilt `tilt_deg`. The optimal sliding push
/// (force problems per instant with clarabel, the sequence by dynamic programming under the
/// speed and direction constraints, the pushing arm's IK checked lazily) is executed by
/// `pushing_arm` with the closed gripper's pad tips, while the other arm, holding the rope,
/// keeps it just taut at every instant (s_i), gives it `15 mm` in each loosened state (s_i′) and
/// takes rope in or pays it out as the hook moves. If the pushing arm holds the rope, or the
/// holding arm has no room to take the rope in along its line, the arms first hand the rope
/// over (the holder lets go only once the taker holds).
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
#[derive(Default)]
pub struct TumblePush {
    seeds: Option<Seeds>,
    run: Option<Run>,
}

enum Phase {
    /// Hand-overs before the push.
    Prepare(Executor),
    /// The fingertip onto the first pushing point.
    Approach(Executor),
    /// Both arms along the plan.
    Push,
    /// The fingertip backs off.
    Retreat(Executor),
}

struct Run {
    ctx: Arc<SkillContext>,
    pusher: ArmId,
    holder: ArmId,
    phase: Phase,
    settings: TumbleSettings,
    hand_max: f64,
    start_tilt: f64,
    hand_overs: usize,
    /// The holder's rope profile (time s, rope taken in m) of the last plan its grasp could not
    /// follow: the next holder's grasp is chosen so that it can.
    profile: Option<Vec<(f64, f64)>>,
    /// Planned when the arms are ready: (plan, pusher's push, holder's rope).
    ready: Option<(TumblePlan, JointTrajectory, JointTrajectory, f64)>,
    record: Option<TumbleRecord>,
    seed: u64,
    /// Recent fingertip and rope-hand force readings (N), for the 0.1 s means the limits apply to.
    recent: std::collections::VecDeque<(f64, f64, f64)>,
}

/// The force limits apply to the mean over this window (s), as a wrist F/T sensor's filter: a
/// single contact impulse of the simulated rigid fingertip is not a sustained force.
const FORCE_WINDOW_S: f64 = 0.1;

impl TumblePush {
    pub fn ports() -> Vec<PortDef> {
        vec![
            PortDef::input::<f64>("tilt_deg").doc("the plate's measured tilt (deg) the push starts from"),
            PortDef::input::<String>("pushing_arm")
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
            PortDef::input::<i64>("face_samples")
                .default("40")
                .doc("candidate pushing points on the face"),
            PortDef::output::<f64>("end_tilt_deg").doc("the last planned tilt (deg)"),
        ]
    }
}

fn lock(ctx: &SkillContext) -> std::sync::MutexGuard<'_, dyn Backend + 'static> {
    ctx.backend.lock().unwrap_or_else(|e| e.into_inner())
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
    fn plan_next(&mut self) -> Result<Phase, String> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx.backend).map_err(|e| e.to_string())?;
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
            let (off, _) = line_path(
                &open,
                self.pusher,
                &m.q[self.pusher.index()],
                &pose,
                &(pose.rotation * -Vector3::z()),
                0.08,
                0.01,
            );
            let away = timed(&at_speed(&off, 0.01, 0.08), 1.0)?;
            return Ok(Phase::Prepare(Executor::new(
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
            )));
        }
        let PlannedPush {
            plan,
            push,
            push_traj,
            profile,
        } = self.plan_push(&sc, &m)?;
        if ctx.viz.is_attached() {
            ctx.viz
                .push_plan(&crate::viz::PushPlanView::from_plan(&plan, self.pusher));
        }
        let taken = profile.iter().map(|p| p.1).fold(0.0, f64::max);
        let holder_q = m.q[self.holder.index()];
        let rope = match holder_samples(&sc, self.holder, &holder_q, &guide, &profile) {
            Ok(r) => r,
            Err(e) if self.hand_overs < MAX_HAND_OVERS => {
                tracing::info!(target: "hoist_skills", "TumblePush: {e}; handing the rope over first");
                self.profile = Some(profile);
                return self.hand_over(&sc, self.pusher, &guide, &hands);
            }
            Err(e) => return Err(e),
        };
        let rope_traj = timed(&rope, 1.0).map_err(|e| format!("the rope hand: {e}"))?;
        // The approach: RRT-Connect to a pose behind the first pushing point, then straight on.
        let first = push[0].1;
        let tcp = ctx.robot.tcp_pose(self.pusher, &first);
        let press = plan.instants[0].press_direction;
        let mut closed = sc.clone();
        closed.set_gripper_width(self.pusher, 0.0);
        // Behind the first point along the tool's axis or the face normal, as far as it goes.
        let tool_z = tcp.rotation * Vector3::z();
        let mut approach = None;
        'search: for back in PRE_PUSH_M {
            for dir in [tool_z, press] {
                let pre_pose = Translation3::from(-dir * back) * tcp;
                for pre in ik_free_sorted(&closed, self.pusher, &pre_pose, &first) {
                    let want = back - 0.004;
                    let (onto, covered) =
                        line_path(&closed, self.pusher, &pre, &pre_pose, &dir, want, 0.005);
                    if covered >= want - 1e-6 {
                        approach = Some((pre, onto));
                        break 'search;
                    }
                }
            }
        }
        let (pre, mut onto) = approach.ok_or_else(|| {
            format!(
                "the {} arm cannot reach a pose behind the first pushing point",
                self.pusher
            )
        })?;
        onto.push(first);
        let config = RrtConfig {
            seed: self.seed,
            time_limit_s: Some(2.0),
            ..RrtConfig::default()
        };
        let path = rrt_connect(
            &closed,
            self.pusher,
            &m.q[self.pusher.index()],
            &pre,
            &config,
        )
        .map_err(|e| format!("the {} arm: no path to the pushing face: {e}", self.pusher))?;
        let transfer = time_parameterize(&path, 0.5).map_err(|e| e.to_string())?;
        let press_in = timed(&at_speed(&onto, 0.005, 0.03), 1.0)?;
        self.ready = Some((plan, push_traj, rope_traj, taken));
        lock(&ctx)
            .gripper(self.pusher, GripperCommand::close())
            .map_err(|e| e.to_string())?;
        Ok(Phase::Approach(Executor::new(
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
        )))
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
                    let kinematic = matches!(e, crate::tumble::TumbleError::NoSequence { .. });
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
    ) -> Result<Phase, String> {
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
        // The arm that holds through the push must follow the push's rope profile.
        let profile = self.profile.as_deref().filter(|_| taker != self.pusher);
        let follows = |scene: &hoist_robot::PlanningScene| {
            let p = profile?;
            holder_samples(scene, taker, scene.joints(taker), guide, p)
                .ok()
                .map(|_| 1.0)
        };
        let then: Option<Then<'_>> = profile.map(|_| &follows as Then<'_>);
        let mut last = String::new();
        for d in offsets {
            let (point, axis) = if d > 0.0 {
                (hand + up * d, up)
            } else {
                (hand + Vector3::z() * d, Vector3::z())
            };
            match take_over(sc, taker, &point, &axis, hands, then) {
                Ok(t) => {
                    return Ok(Phase::Prepare(Executor::new(
                        self.ctx.robot.clone(),
                        t.steps,
                        self.hand_max,
                    )));
                }
                Err(e) => last = e,
            }
        }
        Err(format!("hand-over before the push: {last}"))
    }

    fn start_push(&mut self) -> Result<(), String> {
        let (plan, push, rope, taken) = self.ready.take().ok_or("no push planned")?;
        let ctx = self.ctx.clone();
        let mut be = lock(&ctx);
        for (arm, traj) in [(self.pusher, push), (self.holder, rope)] {
            let mut traj = traj;
            let q = be.joint_state(arm).map_err(|e| e.to_string())?.q;
            if let Some(p) = traj.points.first_mut() {
                if p.q.iter().zip(&q).any(|(a, b)| (a - b).abs() > 1e-3) {
                    return Err(format!(
                        "the {arm} arm is not where the push starts (joints {q:.3?}, plan {:.3?})",
                        p.q
                    ));
                }
                p.q = q;
            }
            be.execute(arm, traj).map_err(|e| e.to_string())?;
        }
        let mut record = TumbleRecord::new(&plan);
        record.pushing_arm = self.pusher.to_string();
        record.holding_arm = self.holder.to_string();
        record.rope_taken_mm = taken * 1e3;
        record.hand_overs = self.hand_overs;
        record.start_s = be.now_s();
        self.record = Some(record);
        Ok(())
    }

    /// One poll of the push: forces watched, both motions followed.
    fn poll_push(&mut self) -> Result<bool, String> {
        let ctx = self.ctx.clone();
        let mut be = lock(&ctx);
        let rec = self.record.as_mut().ok_or("push not started")?;
        let push_f = be
            .wrench(self.pusher)
            .map_err(|e| e.to_string())?
            .force
            .norm();
        let hand_f = be
            .wrench(self.holder)
            .map_err(|e| e.to_string())?
            .force
            .norm();
        let now = be.now_s();
        self.recent.push_back((now, push_f, hand_f));
        while self
            .recent
            .front()
            .is_some_and(|r| r.0 < now - FORCE_WINDOW_S)
        {
            self.recent.pop_front();
        }
        let n = self.recent.len() as f64;
        let push_f = self.recent.iter().map(|r| r.1).sum::<f64>() / n;
        let hand_f = self.recent.iter().map(|r| r.2).sum::<f64>() / n;
        rec.measured_max_push_force_n = rec.measured_max_push_force_n.max(push_f);
        rec.measured_max_hand_force_n = rec.measured_max_hand_force_n.max(hand_f);
        let limit = rec.plan.settings.push_force_max;
        let stop = |be: &mut dyn Backend| {
            let _ = be.halt(ArmId::Left);
            let _ = be.halt(ArmId::Right);
        };
        if push_f > limit {
            stop(&mut *be);
            return Err(format!(
                "push force limit: the {} fingertip pressed {push_f:.1} N, above the {limit:.1} N limit",
                self.pusher
            ));
        }
        if hand_f > self.hand_max {
            stop(&mut *be);
            return Err(format!(
                "hand force limit: the {} hand bore {hand_f:.1} N while pushing, above the {:.1} N limit",
                self.holder, self.hand_max
            ));
        }
        if !be
            .gripper_state(self.holder)
            .map_err(|e| e.to_string())?
            .object_detected
        {
            stop(&mut *be);
            return Err(format!(
                "the rope slipped out of the {} gripper during the push",
                self.holder
            ));
        }
        let mut done = true;
        for arm in [self.pusher, self.holder] {
            match be.motion_state(arm).map_err(|e| e.to_string())? {
                MotionState::Running { .. } | MotionState::Idle => done = false,
                MotionState::Succeeded => {}
                MotionState::Halted => {
                    return Err(format!("the {arm} arm was halted during the push"));
                }
                MotionState::Failed { reason } => {
                    stop(&mut *be);
                    return Err(format!("the {arm} arm's push motion failed: {reason}"));
                }
            }
        }
        if done {
            rec.end_s = be.now_s();
        }
        Ok(done)
    }

    fn retreat(&mut self) -> Result<Phase, String> {
        let ctx = self.ctx.clone();
        let m = measure(&ctx.backend).map_err(|e| e.to_string())?;
        let end_tilt = self
            .record
            .as_ref()
            .map_or(self.start_tilt, |r| r.planned_end_tilt_deg.to_radians());
        let mut sc = scene(&ctx, &m, end_tilt);
        sc.set_plate(None);
        let q = m.q[self.pusher.index()];
        let pose = ctx.robot.tcp_pose(self.pusher, &q);
        // Whichever goes furthest of: back along the tool, away from the face it pushed, toward
        // the robot, up — at the end of a push the wrist can be near a singularity on some.
        let press = self
            .record
            .as_ref()
            .and_then(|r| r.plan.instants.last())
            .map_or(Vector3::zeros(), |p| p.press_direction);
        let off = [
            pose.rotation * -Vector3::z(),
            -press,
            -Vector3::x(),
            Vector3::z(),
        ]
        .iter()
        .filter(|d| d.norm() > 0.5)
        .map(|d| line_path(&sc, self.pusher, &q, &pose, d, 0.10, 0.01))
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .filter(|(_, covered)| *covered >= 0.02);
        let Some((off, _)) = off else {
            return Err(format!(
                "the {} fingertip cannot back off the plate",
                self.pusher
            ));
        };
        let away = timed(&at_speed(&off, 0.01, 0.05), 1.0)?;
        Ok(Phase::Retreat(Executor::new(
            ctx.robot.clone(),
            vec![Step::Move {
                arm: self.pusher,
                what: "back-off from the plate",
                trajectory: away,
                pull: false,
            }],
            self.hand_max,
        )))
    }

    fn write_record(&mut self) {
        if let Some(rec) = &self.record
            && let Ok(v) = serde_json::to_value(rec)
        {
            self.ctx
                .log
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .tumble = Some(v);
        }
    }

    /// Advance; `Ok(true)` when finished.
    fn poll(&mut self) -> Result<bool, String> {
        loop {
            let ctx = self.ctx.clone();
            match &mut self.phase {
                Phase::Prepare(exec) | Phase::Approach(exec) | Phase::Retreat(exec) => {
                    let progress = {
                        let mut be = lock(&ctx);
                        exec.poll(&mut *be).map_err(|e| e.to_string())?
                    };
                    if progress == Progress::Running {
                        return Ok(false);
                    }
                    match self.phase {
                        Phase::Prepare(_) => self.phase = self.plan_next()?,
                        Phase::Approach(_) => {
                            self.start_push()?;
                            self.phase = Phase::Push;
                        }
                        Phase::Retreat(_) => return Ok(true),
                        Phase::Push => unreachable!("matched above"),
                    }
                }
                Phase::Push => {
                    if !self.poll_push()? {
                        return Ok(false);
                    }
                    self.phase = self.retreat()?;
                }
            }
        }
    }

    fn halt(&mut self) {
        let mut be = lock(&self.ctx);
        let _ = be.halt(ArmId::Left);
        let _ = be.halt(ArmId::Right);
    }
}

impl StatefulAction for TumblePush {
    fn on_start(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let seed = self
            .seeds
            .get_or_insert_with(|| Seeds::new(&ctx, t.path()))
            .next_seed();
        let tilt_deg: f64 = t.get_input("tilt_deg")?;
        let pusher: String = t.get_input("pushing_arm")?;
        let pusher: ArmId = pusher
            .trim()
            .parse()
            .map_err(|e| NodeError::new(format!("port `pushing_arm`: {e}")))?;
        let samples: i64 = t.get_input("face_samples")?;
        let settings = TumbleSettings {
            v_max: t.get_input::<f64>("v_max_mm_s")? * 1e-3,
            gamma: t.get_input::<f64>("gamma_deg")?.to_radians(),
            push_force_max: t.get_input("push_force_max_n")?,
            tilt_step: t.get_input::<f64>("tilt_step_deg")?.to_radians(),
            face_samples: usize::try_from(samples).unwrap_or(0),
            ..TumbleSettings::default()
        };
        if let Err(e) = settings.validate() {
            return Err(NodeError::new(format!("TumblePush settings: {e}")));
        }
        let mut run = Run {
            ctx,
            pusher,
            holder: pusher.other(),
            phase: Phase::Push,
            settings,
            hand_max: t.get_input("hand_force_max_n")?,
            start_tilt: tilt_deg.to_radians(),
            hand_overs: 0,
            profile: None,
            ready: None,
            record: None,
            seed,
            recent: Default::default(),
        };
        match run.plan_next() {
            Ok(phase) => run.phase = phase,
            Err(e) => return t.fail_with(e),
        }
        self.run = Some(run);
        self.on_running(t)
    }

    fn on_running(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let Some(run) = self.run.as_mut() else {
            return Err(NodeError::new("TumblePush polled without a push"));
        };
        match run.poll() {
            Ok(false) => Ok(NodeStatus::Running),
            Ok(true) => {
                let mut run = self.run.take().expect("checked above");
                run.write_record();
                let end = run.record.as_ref().map_or(0.0, |r| r.planned_end_tilt_deg);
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
                t.set_output("end_tilt_deg", end)?;
                Ok(NodeStatus::Success)
            }
            Err(e) => {
                let mut run = self.run.take().expect("checked above");
                run.halt();
                run.write_record();
                t.fail_with(e)
            }
        }
    }

    fn on_halted(&mut self, _t: &mut TickCtx<'_>) {
        if let Some(mut run) = self.run.take() {
            run.halt();
            run.write_record();
        }
    }
}

/// Configurations in time: (s, q).
type Samples = Vec<(f64, Joints)>;

/// A planned push (see `Run::plan_push`).
struct PlannedPush {
    plan: TumblePlan,
    push: Samples,
    push_traj: JointTrajectory,
    profile: Vec<(f64, f64)>,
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
