//! The plate's pose at a measured tilt, from what is known about it ([`PlateKnowledge`]): the box
//! for the planning scene, the hooked edge for the geometric tilt prediction.
//!
//! Conventions are the simulator's and perception's: the plate turns about its pivot edge (the
//! lower face's far edge, midpoint `pivot_mid`), the hooked edge rising; the tilt is right-handed
//! about `toward_hook × z`. Past 90° it rests on its other bottom edge, one thickness further
//! back.

use hoist_robot::SceneBox;
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use super::plate::{HookCorner, PlateModel};

/// The plate as the planner knows it, SI units.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateKnowledge {
    /// Size, mass, centre of mass, hooking corner, friction coefficients.
    pub model: PlateModel,
    /// Middle of the pivot (far) bottom edge in the world while the plate lies flat (m).
    pub pivot_mid: Point3<f64>,
    /// Horizontal unit vector from the pivot edge toward the hooked edge of the flat plate.
    pub toward_hook: Vector3<f64>,
}

impl PlateKnowledge {
    /// The axis the tilt turns about (unit, horizontal): `toward_hook × z`.
    pub fn pivot_axis(&self) -> Unit<Vector3<f64>> {
        Unit::new_normalize(self.toward_hook.cross(&Vector3::z()))
    }

    /// World ← plate-flat-frame rotation and the pivot point for `tilt` (rad).
    fn turn(&self, tilt: f64) -> (Rotation3<f64>, Point3<f64>) {
        let rot = Rotation3::from_axis_angle(&self.pivot_axis(), tilt);
        if tilt <= std::f64::consts::FRAC_PI_2 {
            (rot, self.pivot_mid)
        } else {
            // On the second bottom edge, which lay one thickness up and reached the table one
            // thickness behind the first.
            let w = self.model.w;
            let edge = self.pivot_mid + Vector3::z() * w;
            let contact = self.pivot_mid - self.toward_hook * w;
            (rot, contact - rot * (edge - self.pivot_mid))
        }
    }

    /// A point given in the flat plate's frame (`u` from the pivot edge toward the hooked edge,
    /// `v` up from the lower face, `along` the pivot edge from its midpoint) at `tilt` (rad).
    pub fn point_at(&self, tilt: f64, u: f64, v: f64, along: f64) -> Point3<f64> {
        let (rot, pivot) = self.turn(tilt);
        let along_axis = self.pivot_axis().into_inner();
        pivot + rot * (self.toward_hook * u + Vector3::z() * v + along_axis * along)
    }

    /// The plate as a box of the planning scene at `tilt` (rad).
    pub fn box_at(&self, tilt: f64) -> SceneBox {
        let m = &self.model;
        let (rot, _) = self.turn(tilt);
        let center = self.point_at(tilt, 0.5 * m.h, 0.5 * m.w, 0.0);
        // Box axes: x along the pivot edge, y toward the hook, z up (while flat).
        let flat = Rotation3::from_basis_unchecked(&[
            self.pivot_axis().into_inner(),
            self.toward_hook.normalize(),
            Vector3::z(),
        ]);
        SceneBox {
            pose: Isometry3::from_parts(
                Translation3::from(center.coords),
                UnitQuaternion::from_rotation_matrix(&(rot * flat)),
            ),
            half_extents: Vector3::new(0.5 * m.l, 0.5 * m.h, 0.5 * m.w),
        }
    }

    /// Midpoint of the hooked edge at the hooked corner (where the bridle is tied) at `tilt`.
    pub fn hook_edge_at(&self, tilt: f64) -> Point3<f64> {
        let v = match self.model.hook {
            HookCorner::TopLeft => self.model.w,
            HookCorner::TopRight => 0.0,
        };
        self.point_at(tilt, self.model.h, v, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::support::PlateModel;

    fn plywood() -> PlateKnowledge {
        PlateKnowledge {
            model: PlateModel::plywood(),
            pivot_mid: Point3::new(0.58, 0.321, 1.094),
            toward_hook: -Vector3::y(),
        }
    }

    #[test]
    fn flat_box_lies_on_the_table_toward_the_hook() {
        let p = plywood();
        let b = p.box_at(0.0);
        let c = b.pose.translation.vector;
        assert!((c - Vector3::new(0.58, 0.321 - 0.25, 1.094 + 0.022)).norm() < 1e-12);
        // Its hooked edge rises with the tilt, about −x.
        assert!((p.pivot_axis().into_inner() + Vector3::x()).norm() < 1e-12);
        let e = p.hook_edge_at(30f64.to_radians());
        assert!(e.z > 1.094 + 0.25 && e.y > 0.321 - 0.5);
        let expected_y = 0.321 - 0.5 * 30f64.to_radians().cos() + 0.044 * 30f64.to_radians().sin();
        assert!((e.y - expected_y).abs() < 1e-12);
    }

    #[test]
    fn box_corners_turn_about_the_pivot_edge() {
        let p = plywood();
        for deg in [0.0, 20.0, 57.0, 89.0] {
            let b = p.box_at(f64::to_radians(deg));
            // The lower pivot-side edge stays on the table at the pivot.
            let corner = b.pose * Point3::new(0.0, -0.25, -0.022);
            assert!((corner - p.pivot_mid).norm() < 1e-9, "{deg}°: {corner:?}");
        }
        // Past vertical it rests on the other bottom edge, a thickness behind.
        let b = p.box_at(120f64.to_radians());
        let corner = b.pose * Point3::new(0.0, -0.25, 0.022);
        assert!((corner - (p.pivot_mid + Vector3::y() * 0.044)).norm() < 1e-9);
    }
}
