//! ReturnRope — lowering the tumbled plate (paper §V, Fig. 14(b)): both arms, hand
//! over hand, move the rope along straight lines toward the guide sheave until the plate lies
//! flat on the table; its tilt is re-measured by the camera after every stroke.

use std::sync::Arc;

use hoist_engine::{NodeError, PortDef, TickCtx, TickResult};
use hoist_robot::ArmId;
use nalgebra::{Point3, Vector3};

use crate::records::{ReturnRecord, TumbleRecord};
use crate::support::SkillContext;
use crate::support::moving::{Moving, MovingSkill};
use crate::support::{Executor, Seeds, SkillError, UNLOADED_N, measure, scene};
use crate::tumbling::rope_hands::{HandSettings, TakeOver, stroke, take_over, then_stroke};
use crate::tumbling::tilt::measure_tilt;

/// A measured tilt this close to 180° (deg) with an unloaded rope: the plate lies flipped.
const FLAT_TOLERANCE_DEG: f64 = 3.0;

/// ReturnRope: after TumblePush, pays the rope out hand over hand — the holding arm moves its
/// grasp along the straight line toward the guide sheave (the plate goes down), the other arm
/// takes the rope over below it, the first lets go and backs off — until the camera sees the
/// plate flat (within 3° of 180°) and the rope carries no load.
///
/// - RUNNING while the arms move; SUCCESS when the plate lies flat: `final_tilt_deg` holds the
///   measured tilt, the return is added to the skill log's `tumble` record.
/// - FAILURE: no gripper holds the rope, neither a stroke nor a hand-over plans, a hand force
///   above `hand_force_max_n`, the rope slipped, or `max_strokes` strokes did not lower it.
///
/// Ports: `tilt_deg` (in, the tilt after the push, a hint for the camera), `hand_force_max_n`
/// (in), `stroke_speed_mm_s` (in), `max_strokes` (in), `final_tilt_deg` (out).
pub type ReturnRope = Moving<ReturnAction>;

/// The return being carried out, one executor per round.
pub struct ReturnAction(Run);

struct Run {
    ctx: Arc<SkillContext>,
    hands: HandSettings,
    hand_max: f64,
    max_strokes: usize,
    tilt: f64,
    record: ReturnRecord,
    seed: u64,
}

/// ReturnRope's ports.
pub fn ports() -> Vec<PortDef> {
    vec![
        PortDef::input::<f64>("tilt_deg")
            .default("100")
            .doc("the plate's tilt after the push (deg): where the camera looks for it first"),
        PortDef::input::<f64>("hand_force_max_n")
            .default("30")
            .doc("a hand force above this aborts the return (N)"),
        PortDef::input::<f64>("stroke_speed_mm_s")
            .default("60")
            .doc("hand speed along the rope (mm/s)"),
        PortDef::input::<i64>("max_strokes")
            .default("30")
            .doc("most strokes before giving up"),
        PortDef::output::<f64>("final_tilt_deg").doc("the measured tilt at the end (deg)"),
    ]
}

impl Run {
    /// Measure, then plan the next round (stroke and hand-over); `Ok(None)` when flat.
    fn next_round(&mut self) -> Result<Option<Executor>, SkillError> {
        let ctx = self.ctx.clone();
        self.seed = self.seed.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let tilt = measure_tilt(&ctx, self.tilt, self.seed)?;
        self.tilt = tilt;
        self.record.measured_tilts_deg.push(tilt.to_degrees());
        let m = measure(&ctx)?;
        let load = m.force[0].max(m.force[1]);
        if (tilt.to_degrees() - 180.0).abs() <= FLAT_TOLERANCE_DEG && load < UNLOADED_N {
            return Ok(None);
        }
        if self.record.strokes >= self.max_strokes {
            return Err(SkillError::NotLowered {
                tilt_deg: tilt.to_degrees(),
                strokes: self.record.strokes,
            });
        }
        let holder = match (m.holds[0], m.holds[1]) {
            (_, true) => ArmId::Right,
            (true, false) => ArmId::Left,
            (false, false) => return Err(SkillError::NoHolder),
        };
        let guide = ctx.robot.layout().guide_sheave;
        let sc = scene(&ctx, &m, tilt);
        let mut steps = Vec::new();
        let mut after = sc.clone();
        match stroke(&sc, holder, &guide, true, &self.hands) {
            Ok(s) => {
                after.set_joints(holder, s.end_q);
                self.record.rope_returned_mm += s.length * 1e3;
                self.record.strokes += 1;
                steps.push(s.step);
            }
            Err(e) => {
                tracing::debug!(target: "hoist_skills", "ReturnRope: {e}; handing over first")
            }
        }
        let hand = Point3::from(
            ctx.robot
                .tcp_pose(holder, after.joints(holder))
                .translation
                .vector,
        );
        // The taker grasps the tail below the holder: of the heights that plan, the one that
        // leaves it the longest stroke, so the grasps do not creep down the arms' reach.
        let mut last = SkillError::NoHolder;
        let mut best: Option<(f64, TakeOver)> = None;
        let then = then_stroke(guide, true, self.hands, holder.other());
        for d in [0.40, 0.35, 0.30, 0.25, 0.20, 0.15] {
            let point = hand - Vector3::z() * d;
            match take_over(
                &after,
                holder.other(),
                &point,
                &Vector3::z(),
                &self.hands,
                Some(&then),
            ) {
                Ok(t) if best.as_ref().is_none_or(|(_, b)| t.score > b.score) => {
                    best = Some((d, t));
                }
                Ok(_) => {}
                Err(e) => last = e,
            }
            if best
                .as_ref()
                .is_some_and(|(_, b)| b.score >= self.hands.max_stroke - 1e-6)
            {
                break;
            }
        }
        let taken = best.is_some();
        if let Some((d, t)) = best {
            tracing::debug!(
                target: "hoist_skills",
                "ReturnRope: tilt {:.1}°, the {holder} arm's hand at ({:.0}, {:.0}, {:.0}) mm; the {} \
                 arm takes the rope over {:.0} mm below it, leaving a {:.0} mm stroke",
                tilt.to_degrees(),
                hand.x * 1e3,
                hand.y * 1e3,
                hand.z * 1e3,
                holder.other(),
                d * 1e3,
                t.score * 1e3
            );
            steps.extend(t.steps);
        }
        if !taken && steps.is_empty() {
            return Err(SkillError::RopeStuck {
                arm: holder,
                take_over: Box::new(last),
            });
        }
        Ok(Some(Executor::new(ctx.robot.clone(), steps, self.hand_max)))
    }

    fn finish(&mut self) {
        self.record.end_s = crate::support::lock_backend(&self.ctx).now_s();
        let mut log = crate::support::lock_log(&self.ctx);
        if let Some(v) = log.tumble.take() {
            match serde_json::from_value::<TumbleRecord>(v.clone()) {
                Ok(mut t) => {
                    t.return_rope = Some(self.record.clone());
                    log.tumble = serde_json::to_value(&t).ok().or(Some(v));
                }
                Err(_) => log.tumble = Some(v),
            }
        }
    }
}

impl MovingSkill for ReturnAction {
    const ID: &'static str = "ReturnRope";

    fn start(
        t: &mut TickCtx<'_>,
        ctx: Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult> {
        let seed = seeds.next_seed();
        let speed: f64 = t
            .get_input("stroke_speed_mm_s")
            .map_err(|e| Err(e.into()))?;
        if !(speed > 0.0 && speed <= 250.0) {
            return Err(Err(NodeError::new(format!(
                "port `stroke_speed_mm_s`: {speed} is not in (0, 250] mm/s"
            ))));
        }
        let read = |t: &mut TickCtx<'_>| -> Result<(i64, f64, f64), NodeError> {
            Ok((
                t.get_input("max_strokes")?,
                t.get_input("tilt_deg")?,
                t.get_input("hand_force_max_n")?,
            ))
        };
        let (max_strokes, tilt, hand_max) = read(t).map_err(Err)?;
        let start_s = crate::support::lock_backend(&ctx).now_s();
        // The first round is planned when this empty executor reports done.
        let idle = Executor::new(ctx.robot.clone(), Vec::new(), hand_max);
        let run = Run {
            ctx,
            hands: HandSettings {
                stroke_speed: speed * 1e-3,
                seed,
                ..HandSettings::default()
            },
            hand_max,
            max_strokes: usize::try_from(max_strokes).unwrap_or(0),
            tilt: tilt.to_radians(),
            record: ReturnRecord {
                start_s,
                ..ReturnRecord::default()
            },
            seed,
        };
        Ok((ReturnAction(run), idle))
    }

    fn context(&self) -> &SkillContext {
        &self.0.ctx
    }

    fn polled(&mut self, exec: &Executor) {
        let r = &mut self.0.record;
        r.max_hand_force_n = r
            .max_hand_force_n
            .max(exec.max_force_n[0])
            .max(exec.max_force_n[1]);
    }

    fn next(
        &mut self,
        t: &mut TickCtx<'_>,
        _done: Executor,
    ) -> Result<Option<Executor>, SkillError> {
        let run = &mut self.0;
        if let Some(exec) = run.next_round()? {
            return Ok(Some(exec));
        }
        run.finish();
        tracing::info!(
            target: "hoist_skills",
            strokes = run.record.strokes,
            rope_mm = run.record.rope_returned_mm,
            tilt_deg = run.tilt.to_degrees(),
            "rope returned"
        );
        t.set_output("final_tilt_deg", run.tilt.to_degrees())
            .map_err(|e| SkillError::Input(e.to_string()))?;
        Ok(None)
    }

    fn failed(
        &mut self,
        _t: &mut TickCtx<'_>,
        _exec: Option<&Executor>,
        _e: &SkillError,
    ) -> Result<(), NodeError> {
        self.0.finish();
        Ok(())
    }

    fn halted(&mut self, _exec: &Executor) {
        self.0.finish();
    }
}
