//! Carrying out a planned action through the back end, one tick at a time: gripper commands,
//! timed joint trajectories, the tumbling push (both arms on one clock), settling, and the
//! hand-over's guards — with every holding hand's force watched against the limit. Nothing here
//! blocks: [`Executor::poll`] starts what is due, checks what runs, and returns. Every skill
//! that moves an arm or a gripper goes through it.
//!
//! The invariant of the task (the loaded rope is never unheld) is enforced here, at the moment a gripper opens, from measured
//! states: an arm that holds the rope opens only if the other arm holds it too (its gripper
//! reports the rope between its fingers) or the rope carries no load.

use hoist_robot::{ArmId, Backend, GripperCommand, JointTrajectory, Joints, MotionState, Robot};
use nalgebra::Point3;

use super::error::SkillError;

/// A hand force below this (N) means the rope carries no load (the plate lies flat).
pub const UNLOADED_N: f64 = 2.0;
/// A trajectory's first waypoint may be this far from the measured joints (rad).
const START_TOLERANCE: f64 = 1e-3;

/// One step of an action.
#[derive(Clone, Debug, PartialEq)]
pub enum Step {
    /// Open `arm`'s gripper (refused if that would leave the loaded rope unheld).
    Open(ArmId),
    /// Close `arm`'s gripper on the rope; it must catch it.
    Close(ArmId),
    /// Wait (s).
    Settle(f64),
    /// `arm` must still hold the rope (after the grip has settled).
    VerifyHold(ArmId, &'static str),
    /// `arm` lets go of the rope; `keeper` must hold it before and after.
    Release { arm: ArmId, keeper: ArmId },
    /// Execute a trajectory; `pull` marks the pulling motion (distance and force are measured
    /// over it).
    Move {
        arm: ArmId,
        what: &'static str,
        trajectory: JointTrajectory,
        pull: bool,
    },
    /// The tumbling push: the pusher's fingertip and the holder's rope hand along their
    /// trajectories on one clock, the holder keeping the rope. The fingertip's and the rope
    /// hand's forces are watched as means over [`PushLimits::window_s`] (as a wrist F/T sensor's
    /// filter: one contact impulse of a rigid fingertip is not a sustained force) instead of the
    /// instantaneous hand-force check.
    Push {
        pusher: ArmId,
        holder: ArmId,
        push: JointTrajectory,
        rope: JointTrajectory,
        limits: PushLimits,
    },
}

/// The force limits of a [`Step::Push`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PushLimits {
    /// Largest mean fingertip force (N).
    pub push_n: f64,
    /// Largest mean force on the rope hand (N).
    pub hand_n: f64,
    /// The window the means are taken over (s).
    pub window_s: f64,
}

/// What a push did, measured: the largest windowed means (N) and when it ran (back-end clock, s).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PushMeasure {
    pub max_push_n: f64,
    pub max_hand_n: f64,
    pub start_s: f64,
    pub end_s: f64,
    /// Recent (time, fingertip, rope hand) force readings inside the window.
    recent: std::collections::VecDeque<(f64, f64, f64)>,
}

impl Step {
    fn arm(&self) -> Option<ArmId> {
        match self {
            Step::Open(a) | Step::Close(a) | Step::VerifyHold(a, _) => Some(*a),
            Step::Release { arm, .. } | Step::Move { arm, .. } => Some(*arm),
            Step::Push { pusher, .. } => Some(*pusher),
            Step::Settle(_) => None,
        }
    }

    /// Every arm the step moves.
    fn arms(&self) -> Vec<ArmId> {
        match self {
            Step::Push { pusher, holder, .. } => vec![*pusher, *holder],
            other => other.arm().into_iter().collect(),
        }
    }
}

/// What a pulling motion did, measured.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PullMeasure {
    /// Grasp centre when the pull started and when it ended (m).
    pub from: Option<Point3<f64>>,
    pub to: Option<Point3<f64>>,
    /// Largest hand force of the pulling arm during the pull (N).
    pub max_force_n: f64,
    /// Back-end clock at the start and end of the pull (s).
    pub start_s: f64,
    pub end_s: f64,
}

/// Runs the steps of an action.
pub struct Executor {
    steps: Vec<Step>,
    next: usize,
    /// The step in progress, with when it started (s).
    current: Option<(Step, f64)>,
    pub force_limit_n: f64,
    /// Largest hand force of each arm while it held the rope (N).
    pub max_force_n: [f64; 2],
    pub pull: PullMeasure,
    pub push: PushMeasure,
    robot: std::sync::Arc<Robot>,
}

/// Progress of an executor.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Progress {
    Running,
    Done,
}

impl Executor {
    /// An executor of `steps` that stops them when a hand holding the rope feels more than
    /// `force_limit_n` (N; `f64::INFINITY`: no hand-force watch).
    pub fn new(robot: std::sync::Arc<Robot>, steps: Vec<Step>, force_limit_n: f64) -> Executor {
        Executor {
            steps,
            next: 0,
            current: None,
            force_limit_n,
            max_force_n: [0.0; 2],
            pull: PullMeasure::default(),
            push: PushMeasure::default(),
            robot,
        }
    }

    /// The steps not yet finished (for messages).
    pub fn remaining(&self) -> usize {
        self.steps.len() - self.next + usize::from(self.current.is_some())
    }

    /// Advance: check the running step, start the following ones that are due.
    pub fn poll(&mut self, be: &mut dyn Backend) -> Result<Progress, SkillError> {
        self.watch_forces(be)?;
        loop {
            if let Some((step, started)) = self.current.take()
                && !self.finished(be, &step, started)?
            {
                self.current = Some((step, started));
                return Ok(Progress::Running);
            }
            let Some(step) = self.steps.get(self.next).cloned() else {
                return Ok(Progress::Done);
            };
            self.next += 1;
            let now = be.now_s();
            self.start(be, &step)?;
            self.current = Some((step, now));
        }
    }

    /// Stop every arm this action moves; grippers keep their state.
    pub fn halt(&mut self, be: &mut dyn Backend) {
        let mut arms: Vec<ArmId> = self.steps.iter().flat_map(Step::arms).collect();
        arms.dedup();
        for arm in ArmId::BOTH {
            if arms.contains(&arm) {
                let _ = be.halt(arm);
            }
        }
        self.current = None;
        self.next = self.steps.len();
    }

    fn watch_forces(&mut self, be: &mut dyn Backend) -> Result<(), SkillError> {
        if let Some((Step::Push { .. }, _)) = &self.current {
            return self.watch_push(be);
        }
        if self.force_limit_n.is_infinite() {
            // No limit to hold (a plain joint motion): the hands are not read at all, so a
            // gripper that stops answering does not fail a motion that does not use it.
            return Ok(());
        }
        for arm in ArmId::BOTH {
            if !be.gripper_state(arm)?.object_detected {
                continue;
            }
            let f = be.wrench(arm)?.force.norm();
            let i = arm.index();
            self.max_force_n[i] = self.max_force_n[i].max(f);
            if let Some((
                Step::Move {
                    arm: a, pull: true, ..
                },
                _,
            )) = &self.current
                && *a == arm
            {
                self.pull.max_force_n = self.pull.max_force_n.max(f);
            }
            if f > self.force_limit_n {
                let during = match &self.current {
                    Some((Step::Move { what, .. }, _)) => *what,
                    _ => "while holding the rope",
                };
                self.halt(be);
                return Err(SkillError::ForceLimit {
                    arm,
                    force_n: f,
                    limit_n: self.force_limit_n,
                    during,
                });
            }
        }
        Ok(())
    }

    /// The push's forces: windowed means of the fingertip's and the rope hand's wrist forces
    /// against their limits, and the rope still in the holder's hand.
    fn watch_push(&mut self, be: &mut dyn Backend) -> Result<(), SkillError> {
        let Some((
            Step::Push {
                pusher,
                holder,
                limits,
                ..
            },
            _,
        )) = &self.current
        else {
            return Ok(());
        };
        let (pusher, holder, limits) = (*pusher, *holder, *limits);
        self.sample_push(be, pusher, holder, limits)
    }

    /// One reading of the push's forces into the window, checked against the limits.
    fn sample_push(
        &mut self,
        be: &mut dyn Backend,
        pusher: ArmId,
        holder: ArmId,
        limits: PushLimits,
    ) -> Result<(), SkillError> {
        let push_f = be.wrench(pusher)?.force.norm();
        let hand_f = be.wrench(holder)?.force.norm();
        let now = be.now_s();
        let m = &mut self.push;
        m.recent.push_back((now, push_f, hand_f));
        while m
            .recent
            .front()
            .is_some_and(|r| r.0 < now - limits.window_s)
        {
            m.recent.pop_front();
        }
        let n = m.recent.len() as f64;
        let push_f = m.recent.iter().map(|r| r.1).sum::<f64>() / n;
        let hand_f = m.recent.iter().map(|r| r.2).sum::<f64>() / n;
        m.max_push_n = m.max_push_n.max(push_f);
        m.max_hand_n = m.max_hand_n.max(hand_f);
        if push_f > limits.push_n {
            self.halt(be);
            return Err(SkillError::PushForceLimit {
                arm: pusher,
                force_n: push_f,
                limit_n: limits.push_n,
            });
        }
        if hand_f > limits.hand_n {
            self.halt(be);
            return Err(SkillError::ForceLimit {
                arm: holder,
                force_n: hand_f,
                limit_n: limits.hand_n,
                during: "while pushing",
            });
        }
        if !be.gripper_state(holder)?.object_detected {
            self.halt(be);
            return Err(SkillError::LostRope {
                arm: holder,
                during: "during the push",
            });
        }
        Ok(())
    }

    /// Start `trajectory` on `arm` from where the arm is: its first waypoint must be within
    /// [`START_TOLERANCE`] of the measured joints, and is replaced by them.
    fn execute_from_here(
        be: &mut dyn Backend,
        arm: ArmId,
        what: &'static str,
        trajectory: &JointTrajectory,
    ) -> Result<(), SkillError> {
        let q = be.joint_state(arm)?.q;
        let mut traj = trajectory.clone();
        let first = traj
            .points
            .first_mut()
            .ok_or_else(|| SkillError::Input(format!("the {what} has no waypoints")))?;
        if !close_to(&first.q, &q) {
            return Err(SkillError::MotionFailed {
                arm,
                what,
                reason: format!(
                    "the arm is not where the plan starts (joints {q:.3?}, plan {:.3?})",
                    first.q
                ),
            });
        }
        first.q = q;
        be.execute(arm, traj)?;
        Ok(())
    }

    fn tcp(&self, be: &mut dyn Backend, arm: ArmId) -> Result<Point3<f64>, SkillError> {
        let q = be.joint_state(arm)?.q;
        Ok(Point3::from(
            self.robot.tcp_pose(arm, &q).translation.vector,
        ))
    }

    fn start(&mut self, be: &mut dyn Backend, step: &Step) -> Result<(), SkillError> {
        match step {
            Step::Open(arm) => {
                may_open(be, *arm)?;
                be.gripper(*arm, GripperCommand::open())?;
            }
            Step::Close(arm) => be.gripper(*arm, GripperCommand::close())?,
            Step::Settle(_) | Step::VerifyHold(..) => {}
            Step::Release { arm, keeper } => {
                if !be.gripper_state(*keeper)?.object_detected {
                    return Err(SkillError::LostRope {
                        arm: *keeper,
                        during: "before the hand-over",
                    });
                }
                be.gripper(*arm, GripperCommand::open())?;
            }
            Step::Move {
                arm,
                trajectory,
                pull,
                what,
            } => {
                if *pull {
                    // Checked here first so a refused start measures nothing.
                    let q = be.joint_state(*arm)?.q;
                    if trajectory
                        .points
                        .first()
                        .is_some_and(|p| close_to(&p.q, &q))
                    {
                        self.pull.from = Some(self.tcp(be, *arm)?);
                        self.pull.start_s = be.now_s();
                    }
                }
                Self::execute_from_here(be, *arm, what, trajectory)?;
            }
            Step::Push {
                pusher,
                holder,
                push,
                rope,
                limits,
            } => {
                Self::execute_from_here(be, *pusher, "push", push)?;
                Self::execute_from_here(be, *holder, "rope profile of the push", rope)?;
                self.push.start_s = be.now_s();
                self.push.recent.clear();
                // The window starts with the forces as the push starts.
                self.sample_push(be, *pusher, *holder, *limits)?;
            }
        }
        Ok(())
    }

    fn finished(
        &mut self,
        be: &mut dyn Backend,
        step: &Step,
        started: f64,
    ) -> Result<bool, SkillError> {
        Ok(match step {
            Step::Open(arm) => !be.gripper_state(*arm)?.moving,
            Step::Close(arm) => {
                let g = be.gripper_state(*arm)?;
                if g.moving {
                    false
                } else if g.object_detected {
                    true
                } else {
                    return Err(SkillError::MissedRope {
                        arm: *arm,
                        width_mm: g.width_m * 1e3,
                    });
                }
            }
            Step::Settle(s) => be.now_s() - started >= *s,
            Step::VerifyHold(arm, during) => {
                if be.gripper_state(*arm)?.object_detected {
                    true
                } else {
                    return Err(SkillError::LostRope { arm: *arm, during });
                }
            }
            Step::Release { arm, keeper } => {
                if be.gripper_state(*arm)?.moving {
                    false
                } else if be.gripper_state(*keeper)?.object_detected {
                    true
                } else {
                    return Err(SkillError::LostRope {
                        arm: *keeper,
                        during: "during the hand-over",
                    });
                }
            }
            Step::Move {
                arm, what, pull, ..
            } => match be.motion_state(*arm)? {
                MotionState::Running { .. } | MotionState::Idle => {
                    if *pull && !be.gripper_state(*arm)?.object_detected {
                        self.halt(be);
                        return Err(SkillError::LostRope {
                            arm: *arm,
                            during: "during the pull",
                        });
                    }
                    false
                }
                MotionState::Succeeded => {
                    if *pull {
                        self.pull.to = Some(self.tcp(be, *arm)?);
                        self.pull.end_s = be.now_s();
                    }
                    true
                }
                MotionState::Halted => {
                    return Err(SkillError::MotionFailed {
                        arm: *arm,
                        what,
                        reason: "halted".into(),
                    });
                }
                MotionState::Failed { reason } => {
                    if *pull {
                        self.pull.to = Some(self.tcp(be, *arm)?);
                        self.pull.end_s = be.now_s();
                    }
                    return Err(SkillError::MotionFailed {
                        arm: *arm,
                        what,
                        reason,
                    });
                }
            },
            Step::Push { pusher, holder, .. } => {
                let mut done = true;
                for (arm, what) in [(*pusher, "push"), (*holder, "rope profile of the push")] {
                    match be.motion_state(arm)? {
                        MotionState::Running { .. } | MotionState::Idle => done = false,
                        MotionState::Succeeded => {}
                        MotionState::Halted => {
                            return Err(SkillError::MotionFailed {
                                arm,
                                what,
                                reason: "halted".into(),
                            });
                        }
                        MotionState::Failed { reason } => {
                            self.halt(be);
                            return Err(SkillError::MotionFailed { arm, what, reason });
                        }
                    }
                }
                if done {
                    self.push.end_s = be.now_s();
                }
                done
            }
        })
    }
}

fn close_to(a: &Joints, b: &Joints) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| (x - y).abs() <= START_TOLERANCE)
}

/// The invariant, checked on measured states: `arm` may open only if it does not hold the
/// rope, the other arm holds it too, or the rope carries no load.
pub fn may_open(be: &mut dyn Backend, arm: ArmId) -> Result<(), SkillError> {
    if !be.gripper_state(arm)?.object_detected || be.gripper_state(arm.other())?.object_detected {
        return Ok(());
    }
    let force_n = be.wrench(arm)?.force.norm();
    if force_n < UNLOADED_N {
        Ok(())
    } else {
        Err(SkillError::OnlyHolder { arm, force_n })
    }
}
