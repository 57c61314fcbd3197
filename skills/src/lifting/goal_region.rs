//! [`GoalRegion`]: where an arm's pulling goals are sampled (paper §IV-B: "since the two arms have
//! different workspaces, their goal points are sampled differently").
//!
//! The default region of an arm is a box on that arm's side of the guide sheave's vertical,
//! below it and above the table, inside what the UR3e reaches from the default mounts:
//!
//! | axis | range (default layout) | from |
//! |---|---|---|
//! | x | 0.10 … 0.50 m | guide x − 0.15 … guide x + 0.25 (in front of the frame, short of the table's far half) |
//! | y | left −0.05 … 0.45 m, right −0.45 … 0.05 m | 5 cm across the guide's vertical to 45 cm out on the arm's side |
//! | z | 1.194 … 1.694 m | table top + 0.10 … table top + 0.60 (above the flat plates, below the highest grasps) |
//!
//! Samples that the arm cannot reach, or that collide with the plate, the table or the other arm,
//! are not removed here: they get no shared grasp (f_grasps = 0) and are never paired. The
//! region's job is to put the samples where pulls can end. It was chosen from the reach maps of
//! `skills/tests/pulling_geometry.rs` (shared grasps from a rope element at z = 1.7 m).

use hoist_robot::{ArmId, Layout};
use nalgebra::Point3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// An axis-aligned box of the world (m) in which goals are sampled uniformly.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct GoalRegion {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl GoalRegion {
    /// The default region of `arm` in `layout` (module table).
    pub fn for_arm(layout: &Layout, arm: ArmId) -> GoalRegion {
        let g = layout.guide_sheave;
        let top = layout.table.top_z;
        // The arm's side: the sign of its base's y relative to the guide's vertical.
        let side = (layout.base(arm).translation.y - g.y).signum();
        let (near, far) = (-0.05, 0.45);
        let (y0, y1) = if side >= 0.0 {
            (g.y + near, g.y + far)
        } else {
            (g.y - far, g.y - near)
        };
        GoalRegion {
            min: Point3::new(g.x - 0.15, y0, top + 0.10),
            max: Point3::new(g.x + 0.25, y1, top + 0.60),
        }
    }

    /// `n` points drawn uniformly in the box from `seed`.
    pub fn sample(&self, n: usize, seed: u64) -> Vec<Point3<f64>> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| {
                Point3::new(
                    rng.random_range(self.min.x..=self.max.x),
                    rng.random_range(self.min.y..=self.max.y),
                    rng.random_range(self.min.z..=self.max.z),
                )
            })
            .collect()
    }

    pub fn contains(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] <= self.max[i])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_are_mirrored_and_sampling_is_seeded() {
        let l = Layout::default();
        let left = GoalRegion::for_arm(&l, ArmId::Left);
        let right = GoalRegion::for_arm(&l, ArmId::Right);
        assert!((left.min.y + right.max.y).abs() < 1e-12);
        assert!((left.max.y + right.min.y).abs() < 1e-12);
        assert!(left.max.z < l.guide_sheave.z && left.min.z > l.table.top_z);
        let a = left.sample(300, 7);
        assert_eq!(a, left.sample(300, 7));
        assert_ne!(a, left.sample(300, 8));
        assert!(a.iter().all(|p| left.contains(p)));
    }
}
