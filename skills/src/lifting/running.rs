//! What SwitchArm, Pull and Regrip share as behaviour-tree nodes: reading their common ports,
//! planning on start, remembering failures — the whole node, [`Lifting`], but for what each
//! records ([`LiftingKind`]). Polling and halting are [`crate::support::moving`]'s.

use std::marker::PhantomData;
use std::sync::Arc;

use hoist_engine::{NodeError, PortDef, PortError, TickCtx, TickResult};
use hoist_robot::ArmId;

use super::action::{ActionInput, ActionPlan, ActionSettings, Mode, plan_action};
use super::init_goal::InitGoalPairs;
use super::memory::LiftMemory;
use super::prediction::TiltPrediction;
use crate::support::SkillContext;
use crate::support::moving::MovingSkill;
use crate::support::{ArmPort, Executor, Seeds, SkillError, lock_backend, measure};

/// The ports every action node has besides its arm.
pub fn common_ports() -> Vec<PortDef> {
    vec![
        PortDef::input::<InitGoalPairs>("pairs").doc("ScoreGoals' ranked init-goal pairs for the arm"),
        PortDef::input::<TiltPrediction>("prediction")
            .optional()
            .doc("PredictAngle's prediction: pulls are shortened to stay below the threshold"),
        PortDef::inout::<LiftMemory>("memory")
            .optional()
            .doc("the lift's memory: pulls made, invalidated grasp points"),
        PortDef::input::<f64>("hand_force_max_n")
            .default("30")
            .doc("a hand force above this aborts the action (N)"),
        PortDef::input::<f64>("pull_speed_mm_s")
            .default("100")
            .doc("hand speed of the pull (mm/s)"),
        PortDef::input::<bool>("check_hand_over")
            .default("true")
            .doc("pass over pulls after which the other arm cannot take the rope (not the last pull)"),
    ]
}

/// Inputs read on start.
pub struct Inputs {
    pub pairs: Arc<InitGoalPairs>,
    pub prediction: Option<TiltPrediction>,
    pub memory: Option<LiftMemory>,
    pub force_limit_n: f64,
    pub settings: ActionSettings,
}

fn opt<T: hoist_engine::PortValue>(t: &TickCtx<'_>, port: &str) -> Result<Option<T>, NodeError> {
    match t.get_input_opt::<T>(port) {
        Ok(v) => Ok(v),
        Err(PortError::EntryNotSet { .. }) => Ok(None),
        Err(e) => Err(e.into()),
    }
}

impl Inputs {
    pub fn read(t: &TickCtx<'_>, ctx: &SkillContext) -> Result<Inputs, NodeError> {
        let mut settings = ActionSettings::new(ctx);
        settings.motion.pull_speed_m_s = t.get_input::<f64>("pull_speed_mm_s")? * 1e-3;
        settings.check_hand_over = t.get_input("check_hand_over")?;
        Ok(Inputs {
            pairs: t.get_input_arc::<InitGoalPairs>("pairs")?,
            prediction: opt(t, "prediction")?,
            // An unset memory is an empty one: the first action of a lift starts it.
            memory: Some(opt::<LiftMemory>(t, "memory")?.unwrap_or_default()),
            force_limit_n: t.get_input("hand_force_max_n")?,
            settings,
        })
    }
}

/// An action being carried out.
pub struct Running {
    pub ctx: Arc<SkillContext>,
    pub arm: ArmId,
    pub inputs: Inputs,
    pub plan: ActionPlan,
    /// Back-end clock at the start (s).
    pub started_s: f64,
}

/// Why an action could not start, with the memory as the failure left it.
pub type StartFailure = (SkillError, Option<LiftMemory>);

/// Plan `mode` for `arm` and start it. On a planning failure the initial grasp point is
/// invalidated in `memory` (paper §IV-D) and the error returned.
pub fn start(
    ctx: Arc<SkillContext>,
    arm: ArmId,
    mode: Mode,
    mut inputs: Inputs,
    seeds: &mut Seeds,
) -> Result<(Running, Executor), Box<StartFailure>> {
    let m = match measure(&ctx) {
        Ok(m) => m,
        Err(e) => return Err(Box::new((e.into(), None))),
    };
    let tilt = inputs.pairs.tilt_deg.to_radians();
    let planned = {
        let inp = ActionInput {
            ctx: &ctx,
            measured: &m,
            tilt,
            pairs: &inputs.pairs,
            prediction: inputs.prediction.as_ref(),
            settings: &inputs.settings,
            seed: seeds.next_seed(),
        };
        plan_action(&inp, arm, mode)
    };
    match planned {
        Ok(plan) => {
            tracing::info!(
                %arm,
                ?mode,
                steps = plan.steps.len(),
                pair = ?plan.pair,
                pull_mm = plan.pull_m * 1e3,
                moved_other = plan.moved_other,
                passed_over = %plan.passed_over,
                "action planned in {:.1} ms",
                plan.motion_s * 1e3
            );
            let exec = Executor::new(ctx.robot.clone(), plan.steps.clone(), inputs.force_limit_n);
            Ok((
                Running {
                    started_s: m.now_s,
                    ctx,
                    arm,
                    inputs,
                    plan,
                },
                exec,
            ))
        }
        Err(e) => {
            let memory = inputs.memory.take().map(|mut mem| {
                if matches!(e, SkillError::NoPlan { .. }) {
                    mem.invalidate(arm, inputs.pairs.init.center(), inputs.pairs.tilt_deg);
                }
                mem
            });
            Err(Box::new((e, memory)))
        }
    }
}

impl Running {
    /// The memory after a failure of this action: a grasp point where the gripper missed the
    /// rope is invalidated.
    pub fn memory_after_failure(&mut self, e: &SkillError) -> Option<LiftMemory> {
        let mut mem = self.inputs.memory.clone()?;
        if matches!(
            e,
            SkillError::MissedRope { .. } | SkillError::LostRope { .. }
        ) {
            mem.invalidate(
                self.arm,
                self.inputs.pairs.init.center(),
                self.inputs.pairs.tilt_deg,
            );
        }
        Some(mem)
    }

    /// Back-end clock now (s).
    pub fn now_s(&self) -> f64 {
        lock_backend(&self.ctx).now_s()
    }
}

/// Write `memory` back when the node has the port connected.
pub fn write_memory(t: &mut TickCtx<'_>, memory: Option<LiftMemory>) -> Result<(), NodeError> {
    if let Some(m) = memory
        && t.port_entry("memory").is_some()
    {
        t.set_output("memory", m)?;
    }
    Ok(())
}

/// The start Pull, Regrip and SwitchArm share: the arm named by the port `arm_port`, the common
/// inputs, then the action's plan. `Err(result)` is what the node returns when it cannot start:
/// the planner's failure (the memory it updated written back, the reason as FAILURE) or a port
/// error.
pub fn start_node(
    t: &mut TickCtx<'_>,
    ctx: Arc<SkillContext>,
    seeds: &mut Seeds,
    arm_port: &str,
    mode: Mode,
) -> Result<(Running, Executor), TickResult> {
    let arm = t
        .get_input::<ArmPort>(arm_port)
        .map_err(|e| Err(e.into()))?
        .0;
    let inputs = Inputs::read(t, &ctx).map_err(Err)?;
    start(ctx, arm, mode, inputs, seeds).map_err(|failed| {
        let (e, memory) = *failed;
        write_memory(t, memory)?;
        t.fail_with(e.to_string())
    })
}

/// What sets Pull, Regrip and SwitchArm apart: the port that names the arm, the mode the action
/// is planned in, and what is recorded when it ends. The rest of the node is [`Lifting`]'s.
pub trait LiftingKind: Send + 'static {
    /// The node's ID, for messages.
    const ID: &'static str;
    /// The input port that names the arm.
    const ARM_PORT: &'static str;
    /// How the action is planned.
    const MODE: Mode;

    /// The action's motion ran to its end: record it (memory, skill log).
    fn done(r: &mut Running, exec: &Executor);

    /// The action stopped part-way (a failure with a motion under way, or a halt): record what
    /// was done.
    fn stopped(_r: &mut Running, _exec: &Executor) {}
}

/// A lifting action of kind `K` being carried out.
pub struct Lifting<K>(Running, PhantomData<fn() -> K>);

impl<K: LiftingKind> MovingSkill for Lifting<K> {
    const ID: &'static str = K::ID;

    fn start(
        t: &mut TickCtx<'_>,
        ctx: Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult> {
        start_node(t, ctx, seeds, K::ARM_PORT, K::MODE)
            .map(|(r, exec)| (Lifting(r, PhantomData), exec))
    }

    fn context(&self) -> &SkillContext {
        &self.0.ctx
    }

    fn next(
        &mut self,
        t: &mut TickCtx<'_>,
        done: Executor,
    ) -> Result<Option<Executor>, SkillError> {
        K::done(&mut self.0, &done);
        write_memory(t, self.0.inputs.memory.take())
            .map_err(|e| SkillError::Input(e.to_string()))?;
        Ok(None)
    }

    fn failed(
        &mut self,
        t: &mut TickCtx<'_>,
        exec: Option<&Executor>,
        e: &SkillError,
    ) -> Result<(), NodeError> {
        if let Some(exec) = exec {
            K::stopped(&mut self.0, exec);
        }
        write_memory(t, self.0.memory_after_failure(e))
    }

    fn halted(&mut self, exec: &Executor) {
        K::stopped(&mut self.0, exec);
    }
}
