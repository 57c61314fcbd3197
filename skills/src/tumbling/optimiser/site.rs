//! Where the tumbling plane is in the world: the plate's pivot edge and the upper pulley pin.

use nalgebra::{
    Isometry3, Matrix3, Point3, Rotation3, Translation3, UnitQuaternion, Vector2, Vector3,
};
use serde::{Deserialize, Serialize};

use super::error::TumbleError;
use super::pose::PlatePose;

/// The world placement of a tumble: the plane's origin and axes, and the pin.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TumbleSite {
    /// The middle of the first (pivot) edge, on the table top (m, world).
    pub pivot: Point3<f64>,
    /// Horizontal unit vector, perpendicular to the pivot edge, from the pivot edge toward the
    /// hooked edge of the plate lying flat: the plane's `a` axis.
    pub toward_hook: Vector3<f64>,
    /// The upper pulley block's pin (m, world); the rope pulls the hook toward its projection
    /// into the plane.
    pub pin: Point3<f64>,
}

impl TumbleSite {
    /// A site from the pivot edge's middle, the horizontal direction toward the hooked edge
    /// (normalised here) and the pin. Fails if the direction is not horizontal or the pin is not
    /// above the table.
    pub fn new(
        pivot: Point3<f64>,
        toward_hook: Vector3<f64>,
        pin: Point3<f64>,
    ) -> Result<Self, TumbleError> {
        let finite = pivot
            .coords
            .iter()
            .chain(toward_hook.iter())
            .chain(pin.coords.iter());
        if !finite.into_iter().all(|x| x.is_finite()) {
            return Err(TumbleError::InvalidSite {
                reason: "pivot, direction and pin must be finite".into(),
            });
        }
        let norm = toward_hook.norm();
        if norm < 1e-9 || toward_hook.z.abs() > 1e-6 * norm {
            return Err(TumbleError::InvalidSite {
                reason: format!(
                    "toward_hook {:?} must be a non-zero horizontal vector (z = 0)",
                    toward_hook.as_slice()
                ),
            });
        }
        if pin.z <= pivot.z {
            return Err(TumbleError::InvalidSite {
                reason: format!(
                    "the pulley pin (z = {:.3} m) must be above the table (z = {:.3} m)",
                    pin.z, pivot.z
                ),
            });
        }
        Ok(TumbleSite {
            pivot,
            toward_hook: toward_hook / norm,
            pin,
        })
    }

    /// The default layout's site: pivot edge parallel to world x, the plate lying
    /// toward −y with its hooked edge of a plate `h` long directly under the pin, on a table
    /// top at `table_z`.
    pub fn hooked_edge_under_pin(
        pin: Point3<f64>,
        table_z: f64,
        h: f64,
    ) -> Result<Self, TumbleError> {
        TumbleSite::new(Point3::new(pin.x, pin.y + h, table_z), -Vector3::y(), pin)
    }

    /// A plane point (m) in the world.
    pub fn to_world(&self, plane: &Vector2<f64>) -> Point3<f64> {
        self.pivot + self.toward_hook * plane.x + Vector3::z() * plane.y
    }

    /// A plane direction in the world.
    pub fn dir_to_world(&self, plane: &Vector2<f64>) -> Vector3<f64> {
        self.toward_hook * plane.x + Vector3::z() * plane.y
    }

    /// A world point projected into the plane (m).
    pub fn to_plane(&self, world: &Point3<f64>) -> Vector2<f64> {
        let d = world - self.pivot;
        Vector2::new(d.dot(&self.toward_hook), d.z)
    }

    /// The pin in plane coordinates.
    pub fn pin_plane(&self) -> Vector2<f64> {
        self.to_plane(&self.pin)
    }

    /// World ← plate body frame at a pose: origin at the middle of the first edge, x along `u`
    /// (pivot toward hooked edge), y along `v` (across the thickness, from the pushing face),
    /// z = x × y along the edge. The plate occupies `[0, h] × [0, w] × [−l/2, l/2]` in it.
    pub fn plate_pose(&self, pose: &PlatePose) -> Isometry3<f64> {
        let x = self.dir_to_world(&pose.face_tangent());
        let y = self.dir_to_world(&pose.face_normal_in());
        let z = x.cross(&y);
        let rotation = Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[x, y, z]));
        let origin = self.to_world(&pose.first_edge());
        Isometry3::from_parts(
            Translation3::from(origin.coords),
            UnitQuaternion::from_rotation_matrix(&rotation),
        )
    }
}
