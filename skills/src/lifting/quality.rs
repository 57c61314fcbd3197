//! The goal quality of the paper's §IV-B: f_length, f_load, f_grasps and Q = ωᵀf.

use nalgebra::Point3;

use crate::records::Quality;
use crate::support::Weights;

impl Quality {
    pub fn new(length: f64, load: f64, grasps: f64, w: &Weights) -> Quality {
        Quality {
            length,
            load,
            grasps,
            // paper eq. (J): Q = ωᵀ f
            total: w.length() * length + w.load() * load + w.grasps() * grasps,
        }
    }
}

/// l_i: the distance from the guide sheave to the goal (measured from the guide
/// sheave, where the pulled rope leaves it; the paper measures from the upper pin).
pub fn rope_length(guide: &Point3<f64>, goal: &Point3<f64>) -> f64 {
    (goal - guide).norm()
}

/// f_length = (l_i − l_min) / (l_max − l_min) (paper eq. f_length); 1 when every goal is as far.
pub fn f_length(l: f64, l_min: f64, l_max: f64) -> f64 {
    if l_max - l_min < 1e-12 {
        1.0
    } else {
        ((l - l_min) / (l_max - l_min)).clamp(0.0, 1.0)
    }
}

/// f_load = cos θ_i (paper eq. f_FT), θ_i the rope's tilt from vertical on its way from the guide
/// sheave down to the goal. 0 for a goal not below the sheave.
pub fn f_load(guide: &Point3<f64>, goal: &Point3<f64>) -> f64 {
    let d = goal - guide;
    let n = d.norm();
    if n < 1e-12 { 0.0 } else { (-d.z / n).max(0.0) }
}

/// f_grasps = n_goal / n_init (paper eq. f_manip); 0 when nothing can be grasped at the start.
pub fn f_grasps(n_goal: usize, n_init: usize) -> f64 {
    if n_init == 0 {
        0.0
    } else {
        (n_goal as f64 / n_init as f64).min(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn qualities_follow_the_paper() {
        let guide = Point3::new(0.25, 0.0, 2.5);
        // Straight below: no tilt, f_load = 1.
        assert!((f_load(&guide, &Point3::new(0.25, 0.0, 1.5)) - 1.0).abs() < 1e-12);
        // 45° off vertical.
        let q = f_load(&guide, &Point3::new(1.25, 0.0, 1.5));
        assert!((q - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
        assert_eq!(f_length(1.2, 1.0, 1.4), 0.5);
        assert_eq!(f_length(1.0, 1.0, 1.0), 1.0);
        assert_eq!(f_grasps(6, 12), 0.5);
        assert_eq!(f_grasps(3, 0), 0.0);
        let w = Weights([1.0, 0.0, 2.0]);
        assert_eq!(Quality::new(0.5, 0.9, 0.25, &w).total, 1.0);
    }
}
