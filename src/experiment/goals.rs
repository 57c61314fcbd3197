//! The goal distributions of Figs. 8–10: the goal of every pulling action of a figure's runs
//! (from the reports' `pulls`), and per arm the numbers that say what the figure shows — how far
//! the goals are from the guide sheave (f_length), how much the rope leans there (f_load) and how
//! far they are from the robot's centre line (f_grasps: the arms are most dexterous near it).

use std::fmt::Write as _;

use hoist_robot::{ArmId, Layout};
use nalgebra::{Point3, Vector3};
use serde::Serialize;

use super::design::{Design, GoalFigure, ObstacleBox, weights_label};
use super::runner::RunRecord;
use crate::report::{PerArm, PullKind};

/// One chosen goal.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Goal {
    pub run_id: String,
    pub seed: u64,
    /// The action's place in its run (1 = first).
    pub action: usize,
    pub arm: ArmId,
    pub goal_mm: [f64; 3],
    /// Q of the chosen pair, if the skill recorded it.
    pub q_total: Option<f64>,
}

/// What one arm's goals of a figure look like.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct GoalStats {
    pub goals: usize,
    pub mean_goal_mm: Option<[f64; 3]>,
    /// Mean distance from the guide sheave to the goal (mm): the l_i of f_length.
    pub mean_sheave_distance_mm: Option<f64>,
    /// Mean tilt of the rope from vertical between the guide sheave and the goal (deg): the θ_i
    /// of f_load.
    pub mean_rope_tilt_deg: Option<f64>,
    /// Mean horizontal distance from the robot's centre line (the vertical plane through the
    /// guide sheave along x) (mm).
    pub mean_centre_distance_mm: Option<f64>,
    /// Goals inside the obstacle's box grown by 50 mm (should be none: a hand there collides).
    pub near_obstacle: usize,
}

impl GoalStats {
    fn of(goals: &[&Goal], guide: Point3<f64>, obstacle: Option<&ObstacleBox>) -> GoalStats {
        let n = goals.len();
        if n == 0 {
            return GoalStats::default();
        }
        let pts: Vec<Point3<f64>> = goals
            .iter()
            .map(|g| Point3::from(Vector3::from(g.goal_mm) * 1e-3))
            .collect();
        let mean = |f: &dyn Fn(&Point3<f64>) -> f64| pts.iter().map(f).sum::<f64>() / n as f64;
        let centre = pts.iter().map(|p| p.coords).sum::<Vector3<f64>>() / n as f64 * 1e3;
        let near_obstacle = obstacle.map_or(0, |o| {
            goals
                .iter()
                .filter(|g| {
                    (0..3)
                        .all(|i| (g.goal_mm[i] - o.center_mm[i]).abs() <= o.size_mm[i] / 2.0 + 50.0)
                })
                .count()
        });
        GoalStats {
            goals: n,
            mean_goal_mm: Some([centre.x, centre.y, centre.z]),
            mean_sheave_distance_mm: Some(mean(&|p| (p - guide).norm()) * 1e3),
            mean_rope_tilt_deg: Some(mean(&|p| {
                let d = guide - p;
                (d.z / d.norm()).clamp(-1.0, 1.0).acos().to_degrees()
            })),
            mean_centre_distance_mm: Some(mean(&|p| (p.y - guide.y).abs()) * 1e3),
            near_obstacle,
        }
    }
}

/// One figure's data.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GoalDistribution {
    pub figure: String,
    pub weights: [f64; 3],
    pub plate: String,
    pub obstacle: Option<ObstacleBox>,
    pub runs: usize,
    pub reached: usize,
    pub goals: Vec<Goal>,
    pub stats: PerArm<GoalStats>,
}

impl GoalDistribution {
    pub fn title(&self) -> String {
        let obstacle = if self.obstacle.is_some() {
            ", obstacle at the centre"
        } else {
            ""
        };
        format!(
            "Fig. {}: goals with ω = {}{obstacle} ({}, {} runs)",
            self.figure,
            weights_label(self.weights),
            self.plate,
            self.runs
        )
    }

    /// `fig10b_goals_w001_obstacle`.
    pub fn file_stem(&self) -> String {
        format!(
            "fig{:0>2}_goals_{}{}",
            self.figure,
            super::design::weights_tag(self.weights),
            if self.obstacle.is_some() {
                "_obstacle"
            } else {
                ""
            }
        )
    }
}

/// The distribution of `fig` from the records.
pub fn distribution(
    design: &Design,
    fig: &GoalFigure,
    records: &[RunRecord],
    layout: &Layout,
) -> GoalDistribution {
    let specs = design.figure(fig);
    let runs: Vec<&RunRecord> = specs
        .iter()
        .filter_map(|s| records.iter().find(|r| r.spec.id == s.id))
        .collect();
    let goals: Vec<Goal> = runs
        .iter()
        .flat_map(|r| {
            r.report
                .pulls
                .iter()
                .filter(|p| p.kind == PullKind::Pull)
                .enumerate()
                .map(|(i, p)| Goal {
                    run_id: r.spec.id.clone(),
                    seed: r.spec.seed,
                    action: i + 1,
                    arm: p.arm,
                    goal_mm: p.goal_mm,
                    q_total: p.q.as_ref().map(|q| q.total),
                })
        })
        .collect();
    let obstacle = fig.obstacle.then_some(design.obstacle);
    let stats = |arm: ArmId| {
        let mine: Vec<&Goal> = goals.iter().filter(|g| g.arm == arm).collect();
        GoalStats::of(&mine, layout.guide_sheave, obstacle.as_ref())
    };
    GoalDistribution {
        figure: fig.figure.to_owned(),
        weights: fig.weights,
        plate: design.figure_plate.name.clone(),
        obstacle,
        runs: runs.len(),
        reached: runs.iter().filter(|r| r.succeeded()).count(),
        stats: PerArm {
            left: stats(ArmId::Left),
            right: stats(ArmId::Right),
        },
        goals,
    }
}

fn num(x: Option<f64>) -> String {
    x.map_or_else(|| "–".to_owned(), |v| format!("{v:.1}"))
}

/// The figures' numbers as a Markdown table.
pub fn goals_markdown(figs: &[GoalDistribution]) -> String {
    let mut s = String::from(
        "## Figs. 8–10 — where the goals go\n\nPer figure and arm: goals chosen over the runs, \
         their mean distance from the guide sheave (l, what f_length rewards), the mean tilt of \
         the rope from vertical (θ, what f_load rewards) and the mean distance from the robot's \
         centre line (what f_grasps favours, less so with the obstacle there).\n\n\
         | Figure | ω | Obstacle | Arm | Goals | Mean l (mm) | Mean θ (°) | Mean centre distance (mm) | Near obstacle |\n\
         |---|---|---|---|---|---|---|---|---|\n",
    );
    for f in figs {
        for (arm, st) in [("left", &f.stats.left), ("right", &f.stats.right)] {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {arm} | {} | {} | {} | {} | {} |",
                f.figure,
                weights_label(f.weights),
                if f.obstacle.is_some() { "yes" } else { "no" },
                st.goals,
                num(st.mean_sheave_distance_mm),
                num(st.mean_rope_tilt_deg),
                num(st.mean_centre_distance_mm),
                st.near_obstacle
            );
        }
    }
    s
}
