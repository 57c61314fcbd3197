//! nalgebra (f64, SI) to rerun (f32) at one boundary, and the colours of the recording.

use super::rr::{Quaternion, Rgba32, Transform3D};
use nalgebra::{Isometry3, Point3, Vector3};

pub fn point(p: &Point3<f64>) -> [f32; 3] {
    [p.x as f32, p.y as f32, p.z as f32]
}

pub fn vector(v: &Vector3<f64>) -> [f32; 3] {
    [v.x as f32, v.y as f32, v.z as f32]
}

/// Parent ← child as a rerun transform.
pub fn transform(iso: &Isometry3<f64>) -> Transform3D {
    let q = iso.rotation.quaternion();
    Transform3D::from_translation_rotation(
        vector(&iso.translation.vector),
        Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32]),
    )
}

/// `q` in `[lo, hi]` from red (worst) through yellow to green (best); mid-yellow when the range
/// is empty.
pub fn quality_colour(q: f64, lo: f64, hi: f64) -> Rgba32 {
    let t = if hi > lo {
        ((q - lo) / (hi - lo)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    let (r, g) = if t < 0.5 {
        (1.0, 2.0 * t)
    } else {
        (2.0 * (1.0 - t), 1.0)
    };
    Rgba32::from_rgb((r * 230.0) as u8, (g * 200.0) as u8, 40)
}

pub const LEFT: Rgba32 = Rgba32::from_rgb(70, 130, 220);
pub const RIGHT: Rgba32 = Rgba32::from_rgb(230, 120, 50);
pub const FRAME: Rgba32 = Rgba32::from_rgb(150, 150, 150);
pub const TABLE: Rgba32 = Rgba32::from_rgb(160, 120, 80);
pub const PLATE: Rgba32 = Rgba32::from_rgb(200, 180, 120);
pub const ROPE: Rgba32 = Rgba32::from_rgb(240, 220, 60);
pub const OBSTACLE: Rgba32 = Rgba32::from_rgb(200, 60, 60);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quality_runs_from_red_to_green() {
        let [r, g, ..] = quality_colour(0.0, 0.0, 1.0).to_array();
        assert!(r > 200 && g == 0, "worst {r} {g}");
        let [r, g, ..] = quality_colour(1.0, 0.0, 1.0).to_array();
        assert!(r == 0 && g > 190, "best {r} {g}");
        // Out of range clamps; an empty range is the middle.
        assert_eq!(quality_colour(5.0, 0.0, 1.0), quality_colour(1.0, 0.0, 1.0));
        assert_eq!(quality_colour(0.3, 0.3, 0.3), quality_colour(0.5, 0.0, 1.0));
    }
}
