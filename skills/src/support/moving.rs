//! The start/poll/halt skeleton of every node that moves an arm or a gripper: plan on start, hand
//! the steps to the [`Executor`], poll it while RUNNING, plan the next phase when one is done,
//! stop the arms on a failure or a halt. A skill says only what is its own ([`MovingSkill`]);
//! [`Moving`] is the behaviour-tree node.

use hoist_engine::{NodeError, NodeStatus, StatefulAction, TickCtx, TickResult};

use super::{Executor, Progress, Seeds, SkillContext, SkillError, lock_backend, skill_context};

/// What a moving skill does at each turn of the skeleton.
pub trait MovingSkill: Sized + Send + 'static {
    /// The node's ID, for messages.
    const ID: &'static str;

    /// Read the ports and plan the first phase. `Err` is the node's result when it cannot start
    /// (its outputs already written): usually FAILURE with the reason.
    fn start(
        t: &mut TickCtx<'_>,
        ctx: std::sync::Arc<SkillContext>,
        seeds: &mut Seeds,
    ) -> Result<(Self, Executor), TickResult>;

    /// The skill's context (the back end the executor drives).
    fn context(&self) -> &SkillContext;

    /// After every poll of the executor, whatever it reported (to copy what it measured).
    fn polled(&mut self, _exec: &Executor) {}

    /// The executor ran every step of a phase: the next phase, or `None` when the skill is done
    /// (its outputs and records written) and the node succeeds.
    fn next(&mut self, t: &mut TickCtx<'_>, done: Executor)
    -> Result<Option<Executor>, SkillError>;

    /// A phase failed or could not be planned; the executor has stopped its arms. Write what was
    /// done (records, outputs); the node then fails with `e` as its reason. The default writes
    /// nothing (a skill with no records).
    fn failed(
        &mut self,
        _t: &mut TickCtx<'_>,
        _exec: Option<&Executor>,
        _e: &SkillError,
    ) -> Result<(), NodeError> {
        Ok(())
    }

    /// The node was halted while moving; the executor has stopped its arms.
    fn halted(&mut self, _exec: &Executor) {}
}

/// A behaviour-tree node around a [`MovingSkill`]: RUNNING while the executor works, SUCCESS
/// when the skill is done, FAILURE with the reason; a halt stops the arms the phase moves
/// (grippers keep what they hold).
pub struct Moving<S: MovingSkill> {
    seeds: Option<Seeds>,
    run: Option<(S, Executor)>,
}

impl<S: MovingSkill> Default for Moving<S> {
    fn default() -> Self {
        Moving {
            seeds: None,
            run: None,
        }
    }
}

impl<S: MovingSkill> StatefulAction for Moving<S> {
    fn on_start(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let ctx = skill_context(t)?;
        let seeds = self.seeds.get_or_insert_with(|| Seeds::new(&ctx, t.path()));
        match S::start(t, ctx, seeds) {
            Ok(run) => {
                self.run = Some(run);
                self.on_running(t)
            }
            Err(result) => result,
        }
    }

    fn on_running(&mut self, t: &mut TickCtx<'_>) -> TickResult {
        let Some((skill, mut exec)) = self.run.take() else {
            return Err(NodeError::new(format!("{} polled without a motion", S::ID)));
        };
        let mut skill = skill;
        loop {
            let progress = exec.poll(&mut *lock_backend(skill.context()));
            skill.polled(&exec);
            let outcome = match progress {
                Ok(Progress::Running) => {
                    self.run = Some((skill, exec));
                    return Ok(NodeStatus::Running);
                }
                Ok(Progress::Done) => skill.next(t, exec),
                Err(e) => {
                    exec.halt(&mut *lock_backend(skill.context()));
                    skill.failed(t, Some(&exec), &e)?;
                    return t.fail_with(e.to_string());
                }
            };
            match outcome {
                Ok(Some(next)) => exec = next,
                Ok(None) => return Ok(NodeStatus::Success),
                Err(e) => {
                    skill.failed(t, None, &e)?;
                    return t.fail_with(e.to_string());
                }
            }
        }
    }

    fn on_halted(&mut self, _t: &mut TickCtx<'_>) {
        if let Some((mut skill, mut exec)) = self.run.take() {
            exec.halt(&mut *lock_backend(skill.context()));
            skill.halted(&exec);
        }
    }
}
