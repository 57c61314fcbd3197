//! The force table: every candidate's force problems at every instant, in the states each
//! instant needs, and the explanation when no candidate of an instant works.
//!
//! Instants are independent, so they are spread over `settings.threads` workers, each with its
//! own clarabel solvers (built in its thread: clarabel's solvers are not `Send`). The solvers
//! start every solve afresh, so the table does not depend on how the instants were shared out.
//!
//! Candidates that no sequence can pass through because of the speed constraint alone (too far
//! from every candidate of the instant before or after; for the plywood board, everything more
//! than v_max·Δt / sin Δα ≈ 344 mm up the face) are skipped: the DP could never use them.
//! Only if every other candidate of an instant fails are they solved too, so that the failure
//! is reported for what it is (no force balance, or the speed constraint).

use std::thread;

use nalgebra::Vector2;

use super::error::{Infeasibility, TumbleError};
use super::force::{ForceFailure, ForceSolver, ForceState, RopeState, Scene};
use super::plan::RopeAction;
use super::pose::PlatePose;
use super::settings::TumbleSettings;
use super::site::TumbleSite;
use crate::support::PlateModel;

/// The solved states of one candidate at one instant.
#[derive(Clone, Debug)]
pub(crate) struct Solved {
    pub held: ForceState,
    pub loosened: Option<ForceState>,
}

impl Solved {
    /// The instant's cost with this candidate: the sum over its states.
    pub fn cost(&self) -> f64 {
        self.held.cost + self.loosened.as_ref().map_or(0.0, |l| l.cost)
    }
}

/// One candidate's force problems: solved, failed in a state, or skipped as unreachable.
pub(crate) type Entry = Option<Result<Solved, (RopeState, ForceFailure)>>;

/// What one instant needs and what its candidates gave.
pub(crate) struct InstantTable {
    pub pose: PlatePose,
    pub scene: Scene,
    pub rope: RopeAction,
    pub entries: Vec<Entry>,
}

impl InstantTable {
    /// The solved candidate `j`, if it was solved and works.
    pub fn solved(&self, j: usize) -> Option<&Solved> {
        self.entries[j].as_ref().and_then(|e| e.as_ref().ok())
    }
}

/// Which candidates lie on some sequence that keeps every step within `max_step` (m):
/// reachable from the first instant and able to reach the last. Everything, without a limit.
pub(crate) fn on_some_chain(
    positions: &[Vec<Vector2<f64>>],
    max_step: Option<f64>,
) -> Vec<Vec<bool>> {
    let all = positions.iter().map(|p| vec![true; p.len()]).collect();
    let Some(max) = max_step else {
        return all;
    };
    let near = |a: &Vector2<f64>, b: &Vector2<f64>| (a - b).norm() <= max * (1.0 + 1e-9) + 1e-12;
    let sweep = |order: &mut dyn Iterator<Item = (usize, usize)>, marks: &mut Vec<Vec<bool>>| {
        for (from, to) in order {
            let next: Vec<bool> = positions[to]
                .iter()
                .map(|q| {
                    positions[from]
                        .iter()
                        .zip(&marks[from])
                        .any(|(p, &ok)| ok && near(p, q))
                })
                .collect();
            for (mark, ok) in marks[to].iter_mut().zip(next) {
                *mark &= ok;
            }
        }
    };
    let mut marks: Vec<Vec<bool>> = all;
    let n = positions.len();
    sweep(&mut (1..n).map(|i| (i - 1, i)), &mut marks);
    sweep(&mut (1..n).rev().map(|i| (i, i - 1)), &mut marks);
    marks
}

/// Everything a worker needs to fill instants' tables.
#[derive(Clone, Copy)]
struct Job<'a> {
    settings: &'a TumbleSettings,
    plate: &'a PlateModel,
    site: &'a TumbleSite,
    faces: &'a [f64],
    tilts: &'a [f64],
    /// `[instant][candidate]`: worth solving (see [`on_some_chain`]).
    wanted: &'a [Vec<bool>],
}

/// Every instant's table, in order, and how many clarabel runs the extra workers made (the
/// primary solver counts its own). On failure, the error of the earliest failing instant.
pub(crate) fn instant_tables(
    primary: &mut ForceSolver,
    settings: &TumbleSettings,
    plate: &PlateModel,
    site: &TumbleSite,
    faces: &[f64],
    tilts: &[f64],
    wanted: &[Vec<bool>],
) -> Result<(Vec<InstantTable>, usize), TumbleError> {
    let job = Job {
        settings,
        plate,
        site,
        faces,
        tilts,
        wanted,
    };
    let workers = settings.worker_count().clamp(1, tilts.len());
    // Worker w takes instants w, w + W, … : loosening instants (two states) are spread out.
    let share = |forces: &mut ForceSolver, w: usize| {
        (w..tilts.len())
            .step_by(workers)
            .map(|step| (step, job.table(forces, step)))
            .collect::<Vec<_>>()
    };
    let mut results: Vec<(usize, Result<InstantTable, TumbleError>)> = Vec::new();
    let mut extra_runs = 0;
    thread::scope(|scope| {
        let helpers: Vec<_> = (1..workers)
            .map(|w| {
                scope.spawn(move || {
                    let mut forces = ForceSolver::new(
                        settings.weights,
                        settings.push_force_max,
                        settings.push_normal_min,
                    )?;
                    let tables = share(&mut forces, w);
                    Ok::<_, TumbleError>((tables, forces.solver_runs()))
                })
            })
            .collect();
        results.extend(share(primary, 0));
        for helper in helpers {
            match helper.join() {
                Ok(Ok((tables, runs))) => {
                    results.extend(tables);
                    extra_runs += runs;
                }
                // A solver that cannot even be built fails every instant alike.
                Ok(Err(e)) => results.push((0, Err(e))),
                Err(panic) => std::panic::resume_unwind(panic),
            }
        }
    });
    results.sort_by_key(|(step, _)| *step);
    let tables = results
        .into_iter()
        .map(|(_, table)| table)
        .collect::<Result<Vec<_>, _>>()?;
    Ok((tables, extra_runs))
}

impl Job<'_> {
    /// The force problems of every candidate at instant `step`, in the states it needs.
    fn table(&self, forces: &mut ForceSolver, step: usize) -> Result<InstantTable, TumbleError> {
        let tilt = self.tilts[step];
        let pose = PlatePose::new(self.plate, tilt);
        let scene = Scene::new(
            self.plate,
            &pose,
            &self.site.pin_plane(),
            self.settings.gravity,
        )
        .map_err(|_| TumbleError::DegenerateRope {
            step,
            tilt_deg: tilt.to_degrees(),
        })?;
        // Loosen only where the push alone can hold the plate (module docs), never at the end.
        let last = step + 1 == self.tilts.len();
        let rope = if !last && pose.com_setback(self.plate) > self.settings.balance_margin {
            RopeAction::HoldThenLoosen
        } else {
            RopeAction::HoldOnly
        };
        let solve = |forces: &mut ForceSolver, u: f64| match rope {
            RopeAction::HoldThenLoosen => {
                forces.solve_pair(&scene, u).map(|(held, loose)| Solved {
                    held,
                    loosened: Some(loose),
                })
            }
            RopeAction::HoldOnly => forces
                .solve_scene(&scene, u, RopeState::Held)
                .map(|held| Solved {
                    held,
                    loosened: None,
                })
                .map_err(|e| (RopeState::Held, e)),
        };
        let wanted = &self.wanted[step];
        let mut entries: Vec<Entry> = self
            .faces
            .iter()
            .zip(wanted)
            .map(|(&u, &want)| want.then(|| solve(forces, u)))
            .collect();
        let works = |entries: &[Entry]| entries.iter().any(|e| matches!(e, Some(Ok(_))));
        if !works(&entries) {
            // Solve the skipped ones too: the instant's failure must be told as it is.
            for (entry, &u) in entries.iter_mut().zip(self.faces) {
                if entry.is_none() {
                    *entry = Some(solve(forces, u));
                }
            }
            if !works(&entries) {
                let solved: Vec<_> = entries.into_iter().flatten().collect();
                return Err(self.explain(forces, step, &scene, &solved));
            }
        }
        Ok(InstantTable {
            pose,
            scene,
            rope,
            entries,
        })
    }

    /// Why no candidate of instant `step` works: the state that failed, and whether a stronger
    /// push would do (the least push needed), nothing on the face can, or friction is short.
    fn explain(
        &self,
        forces: &mut ForceSolver,
        step: usize,
        scene: &Scene,
        solved: &[Result<Solved, (RopeState, ForceFailure)>],
    ) -> TumbleError {
        let failures = solved.iter().filter_map(|s| s.as_ref().err());
        // The loosened state is solved first; it is the culprit only if the held state works
        // somewhere.
        let loosened_failed = failures.clone().any(|(s, _)| *s == RopeState::Loosened);
        let held_works = loosened_failed
            && self
                .faces
                .iter()
                .any(|&u| forces.solve_scene(scene, u, RopeState::Held).is_ok());
        let state = if held_works {
            RopeState::Loosened
        } else {
            RopeState::Held
        };
        let numerical = failures.clone().find_map(|(_, e)| match e {
            ForceFailure::Numerical { status } => Some(status.clone()),
            _ => None,
        });
        let least = self
            .faces
            .iter()
            .filter_map(|&u| forces.least_push(scene, u, state).map(|f| (f, u)))
            .min_by(|a, b| a.0.total_cmp(&b.0));
        // Gravity turning the plate forward with the rope pulling forward too: a push on the
        // face only adds to it (module docs), so no force can balance it.
        let all_forward = scene.com_setback() < 0.0 && scene.rope_lever() >= 0.0;
        let limit_n = self.settings.push_force_max;
        let reason = match (least, numerical) {
            _ if state == RopeState::Held && all_forward => Infeasibility::NothingHoldsBack {
                beyond_mm: -scene.com_setback() * 1e3,
            },
            (Some((needed_n, u)), _) if needed_n > limit_n => Infeasibility::PushLimit {
                needed_n,
                limit_n,
                at_mm: u * 1e3,
            },
            (_, Some(status)) => Infeasibility::Numerical { status },
            _ => Infeasibility::NoEquilibrium {
                mu_table: self.plate.mu_table,
                mu_finger: self.plate.mu_finger,
            },
        };
        TumbleError::NoFeasiblePoint {
            step,
            tilt_deg: scene.pose_tilt().to_degrees(),
            state,
            reason,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `on_some_chain` marks exactly the candidates that some speed-admissible sequence visits,
    /// checked by enumerating every sequence of small instances.
    #[test]
    fn chains_match_enumeration() {
        // A deterministic pseudo-random walk of candidate positions.
        let mut state = 12345u64;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200 {
            let (n, m) = (2 + (next() * 3.0) as usize, 2 + (next() * 3.0) as usize);
            let positions: Vec<Vec<Vector2<f64>>> = (0..n)
                .map(|_| (0..m).map(|_| Vector2::new(next(), next()) * 0.1).collect())
                .collect();
            let max = 0.02 + 0.06 * next();
            let marks = on_some_chain(&positions, Some(max));
            let mut expected = vec![vec![false; m]; n];
            for code in 0..m.pow(n as u32) {
                let seq: Vec<usize> = (0..n).map(|i| code / m.pow(i as u32) % m).collect();
                let admissible = seq
                    .windows(2)
                    .enumerate()
                    .all(|(i, w)| (positions[i + 1][w[1]] - positions[i][w[0]]).norm() <= max);
                if admissible {
                    for (i, &j) in seq.iter().enumerate() {
                        expected[i][j] = true;
                    }
                }
            }
            assert_eq!(marks, expected);
        }
        let positions = vec![vec![Vector2::zeros(); 3]; 2];
        assert_eq!(on_some_chain(&positions, None), vec![vec![true; 3]; 2]);
    }
}
