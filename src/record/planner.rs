//! The planners' data in the 3D scene ([`hoist_skills::viz::PlanSink`]), at the time of the
//! tick that planned: sampled goals coloured by Q (red worst to green best of the batch), the
//! chosen init-goal pair as an arrow, the planned push as the fingertip's trajectory with the
//! predicted forces as arrows (1 cm per N).

use std::sync::Arc;

use super::rr::{Arrows3D, LineStrips3D, Points3D};
use hoist_robot::ArmId;
use hoist_skills::viz::{GoalSample, InitGoalPair, PlanSink, PushPlanView};

use super::convert::{self, point, quality_colour, vector};
use super::scene::arm_colour;
use super::stream::Stream;

/// Arrow length per newton of force (m/N).
pub const FORCE_SCALE_M_PER_N: f64 = 0.01;

pub struct PlanRecorder {
    pub stream: Arc<Stream>,
}

impl PlanSink for PlanRecorder {
    fn goals(&self, arm: ArmId, goals: &[GoalSample]) {
        let (lo, hi) = goals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), g| {
                (lo.min(g.q), hi.max(g.q))
            });
        self.stream.log_now(
            format!("world/planner/goals/{}", arm.name()),
            &Points3D::new(goals.iter().map(|g| point(&g.point)))
                .with_colors(goals.iter().map(|g| quality_colour(g.q, lo, hi)))
                .with_labels(goals.iter().map(|g| format!("Q {:.3}", g.q)))
                .with_show_labels(false)
                .with_radii([0.008_f32]),
        );
    }

    fn init_goal(&self, pair: &InitGoalPair) {
        let path = format!("world/planner/init_goal/{}", pair.arm.name());
        self.stream.log_now(
            path,
            &Arrows3D::from_vectors([vector(&(pair.goal - pair.init))])
                .with_origins([point(&pair.init)])
                .with_colors([arm_colour(pair.arm)])
                .with_labels([format!("Q {:.3}", pair.q)])
                .with_radii([0.006_f32]),
        );
    }

    fn push_plan(&self, plan: &PushPlanView) {
        let trajectory: Vec<[f32; 3]> = plan.steps.iter().map(|s| point(&s.contact)).collect();
        let colour = plan.arm.map_or(convert::ROPE, arm_colour);
        self.stream.log_now(
            "world/planner/push/trajectory",
            &LineStrips3D::new([trajectory])
                .with_colors([colour])
                .with_radii([0.003_f32]),
        );
        let forces: Vec<_> = plan.steps.iter().flat_map(|s| &s.forces).collect();
        self.stream.log_now(
            "world/planner/push/forces",
            &Arrows3D::from_vectors(
                forces
                    .iter()
                    .map(|f| vector(&(f.force * FORCE_SCALE_M_PER_N))),
            )
            .with_origins(forces.iter().map(|f| point(&f.at)))
            .with_labels(
                forces
                    .iter()
                    .map(|f| format!("{} {:.1} N", f.name, f.force.norm())),
            )
            .with_show_labels(false)
            .with_radii([0.002_f32]),
        );
    }
}
