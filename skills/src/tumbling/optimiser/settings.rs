//! Every parameter of the tumbling planner, with its default.

use serde::{Deserialize, Serialize};

use super::error::TumbleError;

/// Planner parameters, SI units (angles in rad). `Default` gives the paper's values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TumbleSettings {
    /// Tilt between consecutive instants (default 5°).
    pub tilt_step: f64,
    /// How far past the tipping tilt the push goes (default 10°; with the centre com the last
    /// instant is the first at or beyond 90° + atan(w/h) + 10°).
    pub overshoot: f64,
    /// Time between instants, Δt (default 1 s).
    pub dt: f64,
    /// Candidate pushing points on the face (default 40).
    pub face_samples: usize,
    /// Candidates keep this far from both ends of the face (default 10 mm): a fingertip cannot
    /// press on a corner.
    pub face_margin: f64,
    /// Objective weights [k1 on |F0|², k2 on |F1|², k3 on |T|²] (default [1, 150, 1], as in the
    /// authors' code).
    pub weights: [f64; 3],
    /// Largest fingertip force |F1| (default 30 N).
    pub push_force_max: f64,
    /// Least fingertip normal force (default 1 N): the paper's strict |F1| > 0 — the fingertip
    /// stays on the face.
    pub push_normal_min: f64,
    /// Largest fingertip speed v_max; consecutive contact points are at most v_max·Δt apart in
    /// the world (default 30 mm/s).
    pub v_max: f64,
    /// Largest turn γ of the push direction between steps (default 20°).
    pub gamma: f64,
    /// Enforce the speed constraint (paper eq. opsspeed); off only for the paper's ablations.
    pub enforce_speed: bool,
    /// Enforce the direction constraint (paper eq. oppushdir); off only for the ablations.
    pub enforce_direction: bool,
    /// A centre of mass less than this far (m, horizontally) behind the contact edge counts as
    /// tipping: the rope is not loosened there (default 1 mm).
    pub balance_margin: f64,
    /// Gravitational acceleration (default 9.81 m/s²).
    pub gravity: f64,
    /// Worker threads for the force problems; 0 (default) takes one per available core, at
    /// most 4. Plans do not depend on it.
    pub threads: usize,
}

impl Default for TumbleSettings {
    fn default() -> Self {
        TumbleSettings {
            tilt_step: 5f64.to_radians(),
            overshoot: 10f64.to_radians(),
            dt: 1.0,
            face_samples: 40,
            face_margin: 0.010,
            weights: [1.0, 150.0, 1.0],
            push_force_max: 30.0,
            push_normal_min: 1.0,
            v_max: 0.030,
            gamma: 20f64.to_radians(),
            enforce_speed: true,
            enforce_direction: true,
            balance_margin: 0.001,
            gravity: 9.81,
            threads: 0,
        }
    }
}

impl TumbleSettings {
    /// Checks every field; names the first that is out of range.
    pub fn validate(&self) -> Result<(), TumbleError> {
        let check = |field: &'static str, value: f64, ok: bool, expected: &'static str| {
            if ok && value.is_finite() {
                Ok(())
            } else {
                Err(TumbleError::InvalidSetting {
                    field,
                    value,
                    expected,
                })
            }
        };
        let step = self.tilt_step;
        check(
            "tilt_step",
            step,
            step > 0.0 && step <= 0.5,
            "in (0, 0.5] rad",
        )?;
        check(
            "overshoot",
            self.overshoot,
            self.overshoot >= 0.0,
            "≥ 0 rad",
        )?;
        check("dt", self.dt, self.dt > 0.0, "> 0 s")?;
        let samples = self.face_samples as f64;
        check(
            "face_samples",
            samples,
            self.face_samples >= 2,
            "at least 2",
        )?;
        check(
            "face_margin",
            self.face_margin,
            self.face_margin >= 0.0,
            "≥ 0 m",
        )?;
        for (field, k) in [
            ("weights[0]", self.weights[0]),
            ("weights[1]", self.weights[1]),
            ("weights[2]", self.weights[2]),
        ] {
            // Strictly positive keeps each force problem strictly convex (a unique optimum).
            check(field, k, k > 0.0, "> 0")?;
        }
        let max = self.push_force_max;
        check("push_force_max", max, max > 0.0, "> 0 N")?;
        let min = self.push_normal_min;
        check(
            "push_normal_min",
            min,
            min > 0.0 && min < max,
            "in (0, push_force_max) N",
        )?;
        check("v_max", self.v_max, self.v_max > 0.0, "> 0 m/s")?;
        let gamma = self.gamma;
        check(
            "gamma",
            gamma,
            (0.0..=std::f64::consts::PI).contains(&gamma),
            "in [0, π] rad",
        )?;
        check(
            "balance_margin",
            self.balance_margin,
            self.balance_margin >= 0.0,
            "≥ 0 m",
        )?;
        check("gravity", self.gravity, self.gravity > 0.0, "> 0 m/s²")?;
        let threads = self.threads as f64;
        check(
            "threads",
            threads,
            self.threads <= 64,
            "at most 64 (0: automatic)",
        )?;
        Ok(())
    }

    /// The number of force-problem workers `threads` asks for.
    pub fn worker_count(&self) -> usize {
        match self.threads {
            0 => std::thread::available_parallelism().map_or(1, |n| n.get().min(4)),
            n => n,
        }
    }

    /// Largest distance between consecutive contact points (m), if the speed constraint is on.
    pub fn max_step(&self) -> Option<f64> {
        self.enforce_speed.then_some(self.v_max * self.dt)
    }

    /// Largest turn of the push direction (rad), if the direction constraint is on.
    pub fn max_turn(&self) -> Option<f64> {
        self.enforce_direction.then_some(self.gamma)
    }
}
