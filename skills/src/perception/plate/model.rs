//! The plate as a box turning about its pivot edge, fitted to the plate's points: a 1-D
//! registration over the tilt that refines the tilt read from one face with every point the
//! camera sees on the plate.
//!
//! A face's normal is only as good as the face is seen: between about 65° and 85° the default
//! camera sees the large faces edge-on and only the hooked edge's face (the plate's thickness
//! wide) is left, whose normal is off by degrees. The box model uses that face's position
//! instead, at the plate's height from the pivot, and the side faces' outlines.
//!
//! The pivot edge is an input, not fitted: near vertical a slide of the pivot across the table
//! and a change of tilt move the hooked edge the same way, so they cannot be told apart from
//! that edge alone. A pivot off by δ turns into a tilt error of about δ·sin α / h (1 cm gives
//! 1.1° on the 500 mm plywood board standing vertical); take it from the plate's detection
//! while it lay flat.

use nalgebra::{Point3, Rotation3, Unit, Vector3};
use serde::{Deserialize, Serialize};

/// The plate's size and where its pivot edge is. Lengths in m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateBox {
    /// Midpoint of the pivot edge, on the table.
    pub pivot: Point3<f64>,
    /// From the pivot edge to the hooked edge.
    pub h: f64,
    /// Along the pivot edge.
    pub l: f64,
    /// Thickness.
    pub w: f64,
}

/// A tilt found by fitting the box.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModelFit {
    /// Rotation about the pivot axis from lying flat (rad).
    pub tilt: f64,
    /// Points within the inlier distance of the box's surface.
    pub explained: usize,
    /// Mean truncated squared distance of the points from the box's surface (m²).
    pub cost: f64,
}

/// Distance beyond which a point costs the same however far it is (m): clutter and outliers.
const TRUNCATION: f64 = 0.015;
/// Coarse search step over the tilt (rad).
const GRID_STEP: f64 = std::f64::consts::PI / 180.0;

impl PlateBox {
    pub(crate) fn validate(&self) -> Result<(), &'static str> {
        if !self.pivot.coords.iter().all(|c| c.is_finite()) {
            return Err("model.pivot must be finite");
        }
        let ok = |v: f64| v.is_finite() && v > 0.0;
        if !(ok(self.h) && ok(self.l) && ok(self.w)) {
            return Err("model.h, model.l and model.w must be positive lengths");
        }
        Ok(())
    }

    /// World ← box: rotation and centre for `tilt` about `axis`. Body axes while flat:
    /// x = −axis along the pivot edge, y = axis × z from the hooked edge to the pivot edge,
    /// z up. Up to vertical the plate rests on its lower pivot-side edge at the pivot; past it,
    /// on the upper one, a thickness further.
    pub(crate) fn pose(
        &self,
        axis: &Unit<Vector3<f64>>,
        tilt: f64,
    ) -> (Rotation3<f64>, Point3<f64>) {
        let a = axis.into_inner();
        let y0 = a.cross(&Vector3::z()).normalize();
        // Columns −a, y0 and (−a) × y0, which is z for a horizontal axis.
        let flat = Rotation3::from_basis_unchecked(&[-a, y0, (-a).cross(&y0).normalize()]);
        let rot = Rotation3::from_axis_angle(axis, tilt) * flat;
        let (edge, slide) = if tilt <= std::f64::consts::FRAC_PI_2 {
            (Vector3::new(0.0, 0.5 * self.h, -0.5 * self.w), 0.0)
        } else {
            (Vector3::new(0.0, 0.5 * self.h, 0.5 * self.w), self.w)
        };
        (rot, self.pivot + y0 * slide - rot * edge)
    }

    /// Truncated squared distances of `pts` from the box's surface, summed, and how many lie
    /// within `tau` of it.
    fn cost(
        &self,
        pts: &[[f64; 3]],
        axis: &Unit<Vector3<f64>>,
        tilt: f64,
        tau: f64,
    ) -> (f64, usize) {
        let (rot, c) = self.pose(axis, tilt);
        let m = rot.matrix();
        // Rows of the box ← world rotation (the transpose), as plain numbers.
        let r: [[f64; 3]; 3] = std::array::from_fn(|i| [m[(0, i)], m[(1, i)], m[(2, i)]]);
        let half = [0.5 * self.l, 0.5 * self.h, 0.5 * self.w];
        let (c, cap) = ([c.x, c.y, c.z], TRUNCATION * TRUNCATION);
        let (mut sum, mut near) = (0.0, 0usize);
        for p in pts {
            let v = [p[0] - c[0], p[1] - c[1], p[2] - c[2]];
            let mut out2 = 0.0;
            let mut inside = f64::NEG_INFINITY;
            for k in 0..3 {
                let q = r[k][0] * v[0] + r[k][1] * v[1] + r[k][2] * v[2];
                let d = q.abs() - half[k];
                if d > 0.0 {
                    out2 += d * d;
                }
                inside = inside.max(d);
            }
            let d2 = if out2 > 0.0 { out2 } else { inside * inside };
            sum += d2.min(cap);
            if d2 < tau * tau {
                near += 1;
            }
        }
        (sum, near)
    }

    /// The tilt in `window` (rad) that fits `pts` best: a 1° grid, then a golden-section
    /// search around the best grid point.
    pub(crate) fn fit(
        &self,
        pts: &[[f64; 3]],
        axis: &Unit<Vector3<f64>>,
        window: (f64, f64),
        tau: f64,
    ) -> ModelFit {
        let f = |tilt: f64| self.cost(pts, axis, tilt, tau).0;
        let steps = ((window.1 - window.0) / GRID_STEP).ceil().max(1.0) as usize;
        let grid: Vec<(f64, f64)> = (0..=steps)
            .map(|i| window.0 + (window.1 - window.0) * i as f64 / steps as f64)
            .map(|t| (t, f(t)))
            .collect();
        let coarse = grid
            .iter()
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map_or(window.0, |g| g.0);
        let tilt = golden(f, coarse - GRID_STEP, coarse + GRID_STEP);
        let (sum, explained) = self.cost(pts, axis, tilt, tau);
        ModelFit {
            tilt,
            explained,
            cost: sum / pts.len().max(1) as f64,
        }
    }
}

/// Minimum of a unimodal `f` on [lo, hi] by golden-section search, to 1e-5 of the interval.
fn golden(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (hi - g * (hi - lo), lo + g * (hi - lo));
    let (mut f1, mut f2) = (f(x1), f(x2));
    let tol = 1e-5 * (hi - lo).abs();
    while (hi - lo).abs() > tol {
        if f1 < f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - g * (hi - lo);
            f1 = f(x1);
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + g * (hi - lo);
            f2 = f(x2);
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model() -> PlateBox {
        PlateBox {
            pivot: Point3::new(0.58, 0.365, 1.094),
            h: 0.5,
            l: 0.4,
            w: 0.044,
        }
    }

    #[test]
    fn pose_rests_on_the_pivot_edge() {
        let m = model();
        let axis = -Vector3::x_axis();
        for deg in [0.0, 30.0, 89.0, 91.0, 150.0, 180.0] {
            let (rot, c) = m.pose(&axis, f64::to_radians(deg));
            let corner = |y: f64, z: f64| c + rot * Vector3::new(0.0, y, z);
            let lowest = [-1.0, 1.0]
                .iter()
                .flat_map(|&sy| [-1.0, 1.0].map(|sz| corner(sy * 0.25, sz * 0.022).z))
                .fold(f64::INFINITY, f64::min);
            assert!(
                (lowest - 1.094).abs() < 1e-9,
                "{deg}: lowest corner at {lowest}"
            );
        }
        // Flat: the box lies towards −y from the pivot, its top at the plate's thickness.
        let (_, c) = m.pose(&axis, 0.0);
        assert!((c - Point3::new(0.58, 0.115, 1.116)).norm() < 1e-12);
        // Lifting by 30° raises the hooked edge to h sin 30°.
        let (rot, c) = m.pose(&axis, 30f64.to_radians());
        let hook = c + rot * Vector3::new(0.0, -0.25, -0.022);
        assert!((hook.z - 1.094 - 0.25).abs() < 1e-9);
    }

    #[test]
    fn fits_points_on_its_own_surface() {
        let m = model();
        let axis = -Vector3::x_axis();
        let truth = 77f64.to_radians();
        let (rot, c) = m.pose(&axis, truth);
        // Points on the hooked edge's face only: the hardest view.
        let pts: Vec<[f64; 3]> = (0..40)
            .flat_map(|i| (0..4).map(move |j| (i, j)))
            .map(|(i, j)| {
                let q = Vector3::new(-0.19 + 0.01 * i as f64, -0.25, -0.02 + 0.013 * j as f64);
                let p = c + rot * q;
                [p.x, p.y, p.z]
            })
            .collect();
        let fit = m.fit(&pts, &axis, (60f64.to_radians(), 95f64.to_radians()), 0.006);
        assert!(
            (fit.tilt - truth).abs() < 0.1f64.to_radians(),
            "{}",
            fit.tilt.to_degrees()
        );
        assert_eq!(fit.explained, pts.len());
    }

    #[test]
    fn golden_finds_a_parabola_minimum() {
        let x = golden(|x| (x - 0.3).powi(2), -1.0, 1.0);
        assert!((x - 0.3).abs() < 1e-4);
    }
}
