//! The planner's output: one pushing point and the forces per instant, and the report section.

use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use serde::{Deserialize, Serialize};

use super::force::ForceState;
use super::pose::ContactEdge;
use super::pose::PlatePose;
use super::settings::TumbleSettings;
use super::site::TumbleSite;
use crate::records::{TumbleRecord, TumbleReport, TumbleReportPoint};
use crate::support::PlateModel;
use crate::viz::{ForceArrow, PushPlanView, PushStep};
use hoist_robot::ArmId;

/// What the rope-holding arm does at an instant (paper's hld/lsn sequence).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RopeAction {
    /// Hold the rope straight (s_i), then loosen it (s_i′) while the push holds the plate; the
    /// push then carries the plate to the next tilt.
    HoldThenLoosen,
    /// Keep holding (s_i only): gravity turns the plate over here, so only the rope holds it;
    /// the arm pays the rope out to the next tilt while the fingertip keeps contact.
    HoldOnly,
}

/// One time instant t_i of the push.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PushInstant {
    pub step: usize,
    /// Tilt (rad).
    pub tilt: f64,
    pub contact: ContactEdge,
    pub rope: RopeAction,
    /// Index of the chosen candidate on the face.
    pub candidate: usize,
    /// The pushing point's distance up the face from the pivot end (m).
    pub face_u: f64,
    /// The pushing point in the tumbling plane (m).
    pub point_plane: Vector2<f64>,
    /// The pushing point in the world (m).
    pub point_world: Point3<f64>,
    /// The direction the fingertip presses, the face's inward normal (world, unit).
    pub press_direction: Vector3<f64>,
    /// World ← plate body frame (see [`TumbleSite::plate_pose`]).
    pub plate_pose: Isometry3<f64>,
    /// The hook in the tumbling plane (m).
    pub hook_plane: Vector2<f64>,
    /// Distance from the hook to the upper pulley pin (m, world): the rope the holding arm must
    /// give between instants is `falls ×` its change.
    pub hook_to_pin: f64,
    /// The rope-held state s_i.
    pub held: ForceState,
    /// The loosened state s_i′, for [`RopeAction::HoldThenLoosen`] instants.
    pub loosened: Option<ForceState>,
    /// This instant's cost: the sum over its states (N²).
    pub cost: f64,
}

impl PushInstant {
    /// The largest fingertip force over this instant's states (N).
    pub fn max_push_force(&self) -> f64 {
        let loose = self.loosened.as_ref().map_or(0.0, |s| s.f1.norm());
        self.held.f1.norm().max(loose)
    }
}

/// A tumbling plan: the optimal sliding push over the whole tumble.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TumblePlan {
    pub plate: PlateModel,
    pub site: TumbleSite,
    pub settings: TumbleSettings,
    pub instants: Vec<PushInstant>,
    /// The last instant with the fingertip gone: rope and table alone hold the plate.
    pub release: ForceState,
    /// Σ instant costs (N²).
    pub total_cost: f64,
    /// Largest fingertip force over all states (N).
    pub max_push_force: f64,
    /// Wall-clock planning time (s), kinematic checks included.
    pub planning_s: f64,
    /// Force problems answered: one per (instant, candidate, state), except candidates the
    /// speed constraint keeps off every sequence (not solved).
    pub force_problems: usize,
    /// Of those, the ones that needed a clarabel run (the rest were settled by a necessary
    /// condition or by the held state's optimality test).
    pub solver_runs: usize,
    /// Sequence searches run (1 + one per kinematic rejection).
    pub sequence_solves: usize,
    /// `(step, candidate)` pairs the kinematic check rejected.
    pub rejected: Vec<(usize, usize)>,
    /// Instants after which the fingertip lifts off and lands elsewhere on the face: the rope
    /// alone holds the plate there, and no continuous sequence reaches the next instant's
    /// usable points (a push ends at the first; the rest is planned again from there).
    #[serde(default)]
    pub lift_offs: Vec<usize>,
}

impl TumblePlan {
    /// The push up to its first lift-off (the whole plan if it has none): what one stretch of
    /// fingertip contact carries out.
    pub fn until_lift_off(&self) -> TumblePlan {
        let mut part = self.clone();
        if let Some(&k) = self.lift_offs.first() {
            part.instants.truncate(k + 1);
            part.lift_offs.clear();
            part.max_push_force = part
                .instants
                .iter()
                .map(PushInstant::max_push_force)
                .fold(0.0, f64::max);
        }
        part
    }

    /// Distances between consecutive contact points (m, world).
    pub fn step_lengths(&self) -> Vec<f64> {
        self.instants
            .windows(2)
            .map(|p| (p[1].point_world - p[0].point_world).norm())
            .collect()
    }

    /// Turns of the push direction between consecutive steps (rad).
    pub fn turns(&self) -> Vec<f64> {
        let steps: Vec<Vector3<f64>> = self
            .instants
            .windows(2)
            .map(|p| p[1].point_world - p[0].point_world)
            .collect();
        steps
            .windows(2)
            .map(|d| {
                let c = d[0].normalize().dot(&d[1].normalize());
                c.clamp(-1.0, 1.0).acos()
            })
            .collect()
    }

    /// The planned part of the report's `tumble` section, from the rope-held states.
    pub fn report(&self) -> TumbleReport {
        let points = self
            .instants
            .iter()
            .map(|p| {
                let f0 = p.held.f0();
                TumbleReportPoint {
                    tilt_deg: p.tilt.to_degrees(),
                    contact_mm: (p.point_world.coords * 1e3).into(),
                    f0_n: [f0.x, f0.y],
                    f1_n: [p.held.f1.x, p.held.f1.y],
                    tension_n: p.held.tension,
                }
            })
            .collect();
        TumbleReport {
            points,
            planning_s: self.planning_s,
            max_push_force_n: self.max_push_force,
        }
    }
}

impl TumblePlan {
    /// The tumble's record, with this plan and nothing measured yet.
    pub fn record(&self) -> TumbleRecord {
        let plan = self;
        let report = plan.report();
        TumbleRecord {
            points: report.points,
            planning_s: report.planning_s,
            max_push_force_n: report.max_push_force_n,
            pushing_arm: String::new(),
            holding_arm: String::new(),
            start_tilt_deg: plan.instants.first().map_or(0.0, |p| p.tilt.to_degrees()),
            planned_end_tilt_deg: plan.instants.last().map_or(0.0, |p| p.tilt.to_degrees()),
            pushed_to_tilt_deg: 0.0,
            segments: Vec::new(),
            measured_max_push_force_n: 0.0,
            measured_max_hand_force_n: 0.0,
            rope_taken_mm: 0.0,
            hand_overs: 0,
            start_s: 0.0,
            end_s: 0.0,
            plan: serde_json::to_value(plan).unwrap_or_default(),
            return_rope: None,
        }
    }
}

impl TumblePlan {
    /// The plan as the plan sink shows it: each instant's pushing point and the rope-held state's
    /// forces (fingertip F1 there, table F0 at each bottom edge it acts on, rope T at the hook), in
    /// the world.
    pub fn view(&self, pusher: ArmId) -> PushPlanView {
        let plan = self;
        let site = &plan.site;
        let arrow = |name: &str, at: Point3<f64>, f: Vector2<f64>| ForceArrow {
            name: name.into(),
            at,
            force: site.dir_to_world(&f),
        };
        let steps = plan
            .instants
            .iter()
            .map(|i| {
                let s = &i.held;
                let pose = PlatePose::new(&plan.plate, i.tilt);
                let edges = [pose.first_edge(), pose.second_edge()];
                let mut forces = vec![
                    arrow("F1", i.point_world, s.f1),
                    arrow("T", site.to_world(&i.hook_plane), s.tension_force()),
                ];
                for (k, (edge, f)) in edges.iter().zip(s.f0_edges).enumerate() {
                    if f.norm() > 0.0 {
                        forces.push(arrow(&format!("F0_{k}"), site.to_world(edge), f));
                    }
                }
                PushStep {
                    tilt_deg: i.tilt.to_degrees(),
                    contact: i.point_world,
                    forces,
                }
            })
            .collect();
        PushPlanView {
            arm: Some(pusher),
            steps,
        }
    }
}
