//! The one boundary between hoist's nalgebra f64 poses and parry3d's glam f64 types.

use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use parry3d_f64::math::Pose;
use parry3d_f64::shape::SharedShape;

use crate::model::Primitive;

/// parry pose of a world (or any) pose.
pub fn to_parry(iso: &Isometry3<f64>) -> Pose {
    Pose::from(*iso)
}

/// A parry shape for `primitive`, and the pose of that shape in the primitive's frame: parry's
/// cylinders lie along y, hoist's (URDF's) along z.
pub fn parry_shape(primitive: &Primitive) -> (SharedShape, Isometry3<f64>) {
    let along_z = Isometry3::from_parts(
        Default::default(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::FRAC_PI_2),
    );
    match *primitive {
        Primitive::Box { half_extents: h } => {
            (SharedShape::cuboid(h.x, h.y, h.z), Isometry3::identity())
        }
        Primitive::Cylinder {
            radius,
            half_length,
        } => (SharedShape::cylinder(half_length, radius), along_z),
        Primitive::Capsule {
            radius,
            half_length,
        } => (
            SharedShape::capsule_z(half_length, radius),
            Isometry3::identity(),
        ),
        Primitive::Sphere { radius } => (SharedShape::ball(radius), Isometry3::identity()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Point3;

    #[test]
    fn cylinder_axis_is_z_after_conversion() {
        let (shape, local) = parry_shape(&Primitive::Cylinder {
            radius: 0.01,
            half_length: 0.5,
        });
        let aabb = shape.compute_aabb(&to_parry(&local));
        assert!((aabb.maxs.z - 0.5).abs() < 1e-6 && (aabb.maxs.y - 0.01).abs() < 1e-6);
        let p = to_parry(&Isometry3::translation(1.0, 2.0, 3.0));
        let moved = p * parry3d_f64::math::Vector::ZERO;
        let _ = Point3::new(moved.x, moved.y, moved.z);
        assert_eq!((moved.x, moved.y, moved.z), (1.0, 2.0, 3.0));
    }
}
