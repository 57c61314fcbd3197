//! [`Viz`]: where the planners show their work — the goals they sampled with their quality, the
//! init-goal pair they chose, the push they planned with its forces — for whoever watches the
//! run (the root package's rerun recorder, `hoist run --record`).
//!
//! The skills call [`Viz`] on the skill context's `viz`; with no sink attached
//! every call does nothing, so a run without a recorder pays nothing. Build costly data only
//! when [`Viz::is_attached`] says someone listens. Everything is in the world frame, SI units;
//! the sink stamps calls with the back end's time of the tick they happen in.
//!
//! This module knows nothing of rerun: a sink may draw, log or collect (the unit tests collect).

use std::fmt;
use std::sync::Arc;

use hoist_robot::ArmId;
use nalgebra::{Point3, Vector3};

/// One sampled pulling goal and its quality (the paper's Q, eq. 7: higher is better).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GoalSample {
    /// Where the grasping hand would end the pull (m, world).
    pub point: Point3<f64>,
    /// Total quality Q of the goal.
    pub q: f64,
}

/// The init-goal pair a pulling action chose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InitGoalPair {
    pub arm: ArmId,
    /// Where the hand takes hold of the rope (m, world).
    pub init: Point3<f64>,
    /// Where the pull ends (m, world).
    pub goal: Point3<f64>,
    /// Quality of the goal.
    pub q: f64,
}

/// A force acting at a point (N, world), named for the viewer ("push", "table", "rope").
#[derive(Clone, Debug, PartialEq)]
pub struct ForceArrow {
    pub name: String,
    pub at: Point3<f64>,
    pub force: Vector3<f64>,
}

/// One instant of a planned sliding push.
#[derive(Clone, Debug, PartialEq)]
pub struct PushStep {
    /// Plate tilt at this instant (deg).
    pub tilt_deg: f64,
    /// Where the pushing fingertip touches the plate (m, world).
    pub contact: Point3<f64>,
    /// The forces the planner predicts at this instant.
    pub forces: Vec<ForceArrow>,
}

/// A planned push: its instants in order; the contacts make the push trajectory.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PushPlanView {
    pub arm: Option<ArmId>,
    pub steps: Vec<PushStep>,
}

/// Receives what the planners show. Called from the skill that planned, possibly on a
/// planning thread: implementations must be cheap and must not block on the back end.
pub trait PlanSink: Send + Sync {
    /// Goals sampled for `arm`'s next pull, with their quality.
    fn goals(&self, arm: ArmId, goals: &[GoalSample]);
    /// The init-goal pair chosen for a pull.
    fn init_goal(&self, pair: &InitGoalPair);
    /// The push the tumbling planner chose.
    fn push_plan(&self, plan: &PushPlanView);
}

/// The skills' handle on an optional [`PlanSink`]: calls are forwarded when one is attached,
/// and do nothing otherwise. Cloning shares the sink.
#[derive(Clone, Default)]
pub struct Viz(Option<Arc<dyn PlanSink>>);

impl Viz {
    /// No sink: every call is a no-op.
    pub fn none() -> Viz {
        Viz(None)
    }

    /// Forward to `sink`.
    pub fn attached(sink: Arc<dyn PlanSink>) -> Viz {
        Viz(Some(sink))
    }

    /// Whether anyone listens (skip building the data when not).
    pub fn is_attached(&self) -> bool {
        self.0.is_some()
    }

    pub fn goals(&self, arm: ArmId, goals: &[GoalSample]) {
        if let Some(s) = &self.0 {
            s.goals(arm, goals);
        }
    }

    pub fn init_goal(&self, pair: &InitGoalPair) {
        if let Some(s) = &self.0 {
            s.init_goal(pair);
        }
    }

    pub fn push_plan(&self, plan: &PushPlanView) {
        if let Some(s) = &self.0 {
            s.push_plan(plan);
        }
    }
}

impl fmt::Debug for Viz {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(if self.is_attached() {
            "Viz(attached)"
        } else {
            "Viz(none)"
        })
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Mutex;

    use super::*;

    /// What a sink was told, in order.
    #[derive(Debug, PartialEq)]
    enum Call {
        Goals(ArmId, Vec<GoalSample>),
        Pair(InitGoalPair),
        Push(PushPlanView),
    }

    #[derive(Default)]
    struct Collect(Mutex<Vec<Call>>);

    impl PlanSink for Collect {
        fn goals(&self, arm: ArmId, goals: &[GoalSample]) {
            self.0
                .lock()
                .unwrap()
                .push(Call::Goals(arm, goals.to_vec()));
        }
        fn init_goal(&self, pair: &InitGoalPair) {
            self.0.lock().unwrap().push(Call::Pair(*pair));
        }
        fn push_plan(&self, plan: &PushPlanView) {
            self.0.lock().unwrap().push(Call::Push(plan.clone()));
        }
    }

    fn sample_calls(viz: &Viz) -> (Vec<GoalSample>, InitGoalPair, PushPlanView) {
        let goals = vec![
            GoalSample {
                point: Point3::new(0.4, 0.1, 0.9),
                q: 0.8,
            },
            GoalSample {
                point: Point3::new(0.5, 0.0, 0.7),
                q: 0.2,
            },
        ];
        let pair = InitGoalPair {
            arm: ArmId::Right,
            init: Point3::new(0.3, 0.0, 1.2),
            goal: goals[0].point,
            q: goals[0].q,
        };
        let push = PushPlanView {
            arm: Some(ArmId::Left),
            steps: vec![PushStep {
                tilt_deg: 95.0,
                contact: Point3::new(0.6, 0.3, 0.8),
                forces: vec![ForceArrow {
                    name: "push".into(),
                    at: Point3::new(0.6, 0.3, 0.8),
                    force: Vector3::new(0.0, -12.0, 0.0),
                }],
            }],
        };
        viz.goals(ArmId::Left, &goals);
        viz.init_goal(&pair);
        viz.push_plan(&push);
        (goals, pair, push)
    }

    #[test]
    fn an_attached_sink_gets_every_call_in_order_with_its_data() {
        let sink = Arc::new(Collect::default());
        let viz = Viz::attached(sink.clone());
        assert!(viz.is_attached());
        // A clone (another skill's copy of the context) talks to the same sink.
        let (goals, pair, push) = sample_calls(&viz.clone());
        let calls = sink.0.lock().unwrap();
        assert_eq!(
            *calls,
            vec![
                Call::Goals(ArmId::Left, goals),
                Call::Pair(pair),
                Call::Push(push)
            ]
        );
    }

    #[test]
    fn without_a_sink_calls_do_nothing_and_say_so() {
        let viz = Viz::default();
        assert!(!viz.is_attached());
        assert_eq!(format!("{viz:?}"), "Viz(none)");
        sample_calls(&viz); // must not panic, and has nowhere to go
        let sink = Arc::new(Collect::default());
        let _other = Viz::attached(sink.clone());
        sample_calls(&Viz::none());
        assert!(sink.0.lock().unwrap().is_empty());
    }
}
