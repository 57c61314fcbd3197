//! The tumbling planner: force problems at every (instant, pushing point), the optimal sequence,
//! and the lazy kinematic check.

use std::time::Instant;

use nalgebra::{Isometry3, Point3, Vector2, Vector3};
use tracing::debug;

use super::error::TumbleError;
use super::force::{ForceSolver, release};
use super::plan::{PushInstant, RopeAction, TumblePlan};
use super::pose::PlatePose;
use super::sequence::{Sequence, SequenceProblem};
use super::settings::TumbleSettings;
use super::site::TumbleSite;
use super::table::{InstantTable, Solved, instant_tables, on_some_chain};
use crate::support::PlateModel;

/// A pushing point offered to the kinematic check of [`TumblePlanner::plan_checked`].
#[derive(Clone, Debug, PartialEq)]
pub struct PushCandidate {
    pub step: usize,
    /// Tilt (rad) of the plate at this instant.
    pub tilt: f64,
    /// The fingertip's contact point (m, world).
    pub point: Point3<f64>,
    /// The direction the fingertip presses: the pushing face's inward normal (world, unit).
    pub press_direction: Vector3<f64>,
    /// World ← plate body frame, for collision checks against the plate at this instant.
    pub plate_pose: Isometry3<f64>,
    /// Index of the candidate on the face (0 nearest the pivot edge).
    pub candidate: usize,
    /// Distance up the face from the pivot end (m).
    pub face_u: f64,
}

/// The outcome of the lazily checked sequence search.
struct Search {
    sequence: Sequence,
    /// Instants after which the sequence lifts the fingertip off.
    lift_offs: Vec<usize>,
    /// Sequence searches run.
    solves: usize,
    /// `(step, candidate)` pairs the check rejected.
    rejected: Vec<(usize, usize)>,
}

/// Plans sliding pushes. Holds the clarabel solvers, so reuse one planner for many plans.
pub struct TumblePlanner {
    settings: TumbleSettings,
    forces: ForceSolver,
}

impl TumblePlanner {
    pub fn new(settings: TumbleSettings) -> Result<Self, TumbleError> {
        settings.validate()?;
        let forces = ForceSolver::new(
            settings.weights,
            settings.push_force_max,
            settings.push_normal_min,
        )?;
        Ok(TumblePlanner { settings, forces })
    }

    pub fn settings(&self) -> &TumbleSettings {
        &self.settings
    }

    /// The instants' tilts (rad): from `start` in `tilt_step` steps to the first at or past the
    /// tipping tilt plus `overshoot`.
    pub fn tilts(&self, plate: &PlateModel, start: f64) -> Result<Vec<f64>, TumbleError> {
        plate.validate()?;
        let tipping = plate.tipping_tilt();
        if !(start.is_finite() && start > 0.0 && start < tipping) {
            return Err(TumbleError::StartTilt {
                start_deg: start.to_degrees(),
                tipping_deg: tipping.to_degrees(),
            });
        }
        let step = self.settings.tilt_step;
        let end = tipping + self.settings.overshoot;
        let count = ((end - start) / step - 1e-9).ceil().max(1.0) as usize;
        Ok((0..=count).map(|k| start + k as f64 * step).collect())
    }

    /// The candidate pushing points: distances up the face (m).
    pub fn candidates(&self, plate: &PlateModel) -> Result<Vec<f64>, TumbleError> {
        let margin = self.settings.face_margin;
        let span = plate.h - 2.0 * margin;
        if span <= 0.0 {
            return Err(TumbleError::InvalidSetting {
                field: "face_margin",
                value: margin,
                expected: "less than half the plate's height h",
            });
        }
        let m = self.settings.face_samples;
        Ok((0..m)
            .map(|j| margin + span * j as f64 / (m - 1) as f64)
            .collect())
    }

    /// The optimal push without a kinematic check.
    pub fn plan(
        &mut self,
        plate: &PlateModel,
        site: &TumbleSite,
        start_tilt: f64,
    ) -> Result<TumblePlan, TumbleError> {
        self.plan_checked(plate, site, start_tilt, |_| true)
    }

    /// The optimal push among those whose every pushing point passes `check` (the pushing
    /// arm's IK and collision check). `check` is called lazily, only on points of the current
    /// best sequence and at most once per (step, point); a rejected point is excluded and the
    /// next best sequence is searched.
    pub fn plan_checked(
        &mut self,
        plate: &PlateModel,
        site: &TumbleSite,
        start_tilt: f64,
        check: impl FnMut(&PushCandidate) -> bool,
    ) -> Result<TumblePlan, TumbleError> {
        let clock = Instant::now();
        let runs_before = self.forces.solver_runs();
        let site = TumbleSite::new(site.pivot, site.toward_hook, site.pin)?;
        let tilts = self.tilts(plate, start_tilt)?;
        let faces = self.candidates(plate)?;

        let positions: Vec<Vec<Vector2<f64>>> = tilts
            .iter()
            .map(|&tilt| {
                let pose = PlatePose::new(plate, tilt);
                faces
                    .iter()
                    .map(|&u| pose.to_plane(&plate.face_point(u)))
                    .collect()
            })
            .collect();
        // Candidates the speed limit alone keeps off every sequence are not worth solving.
        let wanted = on_some_chain(&positions, self.settings.max_step());
        let (tables, extra_runs) = instant_tables(
            &mut self.forces,
            &self.settings,
            plate,
            &site,
            &faces,
            &tilts,
            &wanted,
        )?;
        let last = tables.last().expect("at least two instants");
        let release =
            release(&last.scene, self.settings.weights).map_err(|reason| TumbleError::Release {
                tilt_deg: last.pose.tilt.to_degrees(),
                reason,
            })?;
        let search = self.search(plate, &site, &faces, &positions, &tables, check)?;

        let instants: Vec<PushInstant> = tables
            .iter()
            .zip(&search.sequence.points)
            .enumerate()
            .map(|(step, (table, &j))| {
                let solved = table
                    .solved(j)
                    .expect("a sequence only uses candidates with finite cost");
                let c = self.candidate(&site, &table.pose, plate, step, j, faces[j]);
                let hook_plane = table.pose.to_plane(&plate.hook_local());
                PushInstant {
                    step,
                    tilt: table.pose.tilt,
                    contact: table.pose.contact,
                    rope: table.rope,
                    candidate: j,
                    face_u: faces[j],
                    point_plane: table.pose.to_plane(&plate.face_point(faces[j])),
                    point_world: c.point,
                    press_direction: c.press_direction,
                    plate_pose: c.plate_pose,
                    hook_plane,
                    hook_to_pin: (site.pin - site.to_world(&hook_plane)).norm(),
                    held: solved.held.clone(),
                    loosened: solved.loosened.clone(),
                    cost: solved.cost(),
                }
            })
            .collect();
        let max_push_force = instants
            .iter()
            .map(PushInstant::max_push_force)
            .fold(0.0, f64::max);
        let force_problems = tables
            .iter()
            .map(|t| {
                let solved = t.entries.iter().filter(|e| e.is_some()).count();
                solved
                    * if t.rope == RopeAction::HoldThenLoosen {
                        2
                    } else {
                        1
                    }
            })
            .sum();
        let plan = TumblePlan {
            plate: plate.clone(),
            site,
            settings: self.settings.clone(),
            instants,
            release,
            total_cost: search.sequence.cost,
            max_push_force,
            planning_s: clock.elapsed().as_secs_f64(),
            force_problems,
            solver_runs: self.forces.solver_runs() - runs_before + extra_runs,
            sequence_solves: search.solves,
            rejected: search.rejected,
            lift_offs: search.lift_offs,
        };
        debug!(
            instants = plan.instants.len(),
            force_problems,
            solver_runs = plan.solver_runs,
            sequence_solves = plan.sequence_solves,
            cost = plan.total_cost,
            max_push_force_n = plan.max_push_force,
            planning_s = plan.planning_s,
            "tumbling plan"
        );
        Ok(plan)
    }

    /// The optimal sequence whose every point passes `check`: verify the current optimum point
    /// by point, exclude a failure and search again.
    fn search(
        &self,
        plate: &PlateModel,
        site: &TumbleSite,
        faces: &[f64],
        positions: &[Vec<Vector2<f64>>],
        tables: &[InstantTable],
        mut check: impl FnMut(&PushCandidate) -> bool,
    ) -> Result<Search, TumbleError> {
        let mut costs: Vec<Vec<f64>> = tables
            .iter()
            .map(|t| {
                (0..t.entries.len())
                    .map(|j| t.solved(j).map_or(f64::INFINITY, Solved::cost))
                    .collect()
            })
            .collect();
        // The fingertip may lift off where the rope alone holds the plate — never at the first
        // instant (each stretch of a push makes headway) nor into the last.
        let lift_off: Vec<bool> = (0..tables.len().saturating_sub(2))
            .map(|i| i >= 1 && tables[i].rope == RopeAction::HoldOnly)
            .collect();
        let mut verified = vec![vec![false; faces.len()]; tables.len()];
        let mut rejected = Vec::new();
        let mut solves = 0;
        'search: loop {
            solves += 1;
            let problem = SequenceProblem {
                costs: &costs,
                positions,
                max_step: self.settings.max_step(),
                max_turn: self.settings.max_turn(),
                lift_off: &lift_off,
            };
            let sequence = problem.solve().map_err(|b| TumbleError::NoSequence {
                step: b.step,
                tilt_deg: tables[b.step].pose.tilt.to_degrees(),
                block: b.block,
                rejected: rejected.clone(),
            })?;
            for (step, &j) in sequence.points.iter().enumerate() {
                if verified[step][j] {
                    continue;
                }
                if check(&self.candidate(site, &tables[step].pose, plate, step, j, faces[j])) {
                    verified[step][j] = true;
                } else {
                    costs[step][j] = f64::INFINITY;
                    rejected.push((step, j));
                    continue 'search;
                }
            }
            return Ok(Search {
                lift_offs: problem.lift_offs(&sequence.points),
                sequence,
                solves,
                rejected,
            });
        }
    }

    fn candidate(
        &self,
        site: &TumbleSite,
        pose: &PlatePose,
        plate: &PlateModel,
        step: usize,
        candidate: usize,
        u: f64,
    ) -> PushCandidate {
        PushCandidate {
            step,
            tilt: pose.tilt,
            point: site.to_world(&pose.to_plane(&plate.face_point(u))),
            press_direction: site.dir_to_world(&pose.face_normal_in()),
            plate_pose: site.plate_pose(pose),
            candidate,
            face_u: u,
        }
    }
}

/// One plan with a fresh planner (builds the solvers; prefer [`TumblePlanner`] for many plans).
pub fn plan_tumble(
    plate: &PlateModel,
    site: &TumbleSite,
    start_tilt: f64,
    settings: &TumbleSettings,
) -> Result<TumblePlan, TumbleError> {
    TumblePlanner::new(settings.clone())?.plan(plate, site, start_tilt)
}
