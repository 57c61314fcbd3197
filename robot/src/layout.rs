//! The world layout: where the arms, table, crane and camera are. One place for the defaults
//! (SPEC §3, after the authors' `ur3_dual` setup with UR3e arms); scenarios override fields.
//!
//! Serde: every struct takes `#[serde(default)]`, so a partial document overrides only the
//! fields it names (SI units: m, rad); unknown fields are refused. The scenario parser converts
//! the mm/deg keys of scenario files into these.

use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

use crate::arm::{ArmId, Joints};

/// The table the plate lies on: an axis-aligned box whose top face is at `top_z`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TableLayout {
    /// Height of the top face (m).
    pub top_z: f64,
    /// Extent along world x (m): [min, max].
    pub x: [f64; 2],
    /// Extent along world y (m): [min, max].
    pub y: [f64; 2],
    /// Thickness of the table top (m); only its collision shape uses it.
    pub thickness: f64,
}

/// The scene camera: a pinhole depth camera.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CameraLayout {
    /// Optical centre in the world (m).
    pub position: Point3<f64>,
    /// A world point on the optical axis (m).
    pub look_at: Point3<f64>,
    /// Vertical field of view (rad).
    pub fov_y: f64,
    /// Image width (pixels, rays).
    pub width_px: u32,
    /// Image height (pixels, rays).
    pub height_px: u32,
}

impl CameraLayout {
    /// World ← camera transform, camera looking along its +z with +y down (optical frame).
    pub fn pose(&self) -> Isometry3<f64> {
        let forward = (self.look_at - self.position).normalize();
        // Optical frame: z forward, x right, y down; "down" is as close to world −z as possible.
        let mut right = forward.cross(&Vector3::z());
        if right.norm() < 1e-9 {
            right = Vector3::x();
        }
        let right = right.normalize();
        let down = forward.cross(&right);
        let rot = nalgebra::Rotation3::from_basis_unchecked(&[right, down, forward]);
        Isometry3::from_parts(
            Translation3::from(self.position.coords),
            UnitQuaternion::from_rotation_matrix(&rot),
        )
    }
}

/// Everything about the world that is not the plate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Layout {
    /// World ← arm base (the UR controller's DH base frame), indexed by [`ArmId::index`].
    pub arm_base: [Isometry3<f64>; 2],
    /// The table the plate lies on.
    pub table: TableLayout,
    /// Where the pulling rope leaves the guide sheave and comes down to the hands (m).
    pub guide_sheave: Point3<f64>,
    /// The upper pulley block's pin, above the hook (m).
    pub pulley_pin: Point3<f64>,
    /// Rope parts between the upper and lower blocks: the hook rises by pulled length / falls.
    pub falls: u32,
    /// The scene's depth camera.
    pub camera: CameraLayout,
    /// Joint positions (rad) each arm starts at and retreats to: folded, clear of the table,
    /// the frame, the other arm and the rope.
    pub home: [Joints; 2],
}

impl Layout {
    /// World ← base of `arm`.
    pub fn base(&self, arm: ArmId) -> &Isometry3<f64> {
        &self.arm_base[arm.index()]
    }
}

impl Default for Layout {
    fn default() -> Self {
        let base = |y: f64, angle_deg: f64| {
            Isometry3::from_parts(
                Translation3::new(0.0, y, 1.6105),
                UnitQuaternion::from_axis_angle(&Vector3::x_axis(), angle_deg.to_radians()),
            )
        };
        Layout {
            arm_base: [base(0.2585, -135.0), base(-0.2585, 135.0)],
            table: TableLayout::default(),
            guide_sheave: Point3::new(0.25, 0.0, 2.5),
            // SPEC §3 has y = 0.37: 0.30 puts the pin behind the plywood's pivot edge, so the rope
            // holds it back past its balance over that edge while it is pushed over (README,
            // "Tumbling"); x stays clear of the pulling rope's side of the table.
            pulley_pin: Point3::new(0.58, 0.30, 2.5),
            falls: 4,
            camera: CameraLayout::default(),
            home: [HOME_LEFT, mirror(&HOME_LEFT)],
        }
    }
}

impl Default for TableLayout {
    fn default() -> Self {
        TableLayout {
            top_z: 1.094,
            x: [0.05, 0.85],
            y: [-0.915, 0.915],
            thickness: 0.05,
        }
    }
}

impl Default for CameraLayout {
    fn default() -> Self {
        CameraLayout {
            // In front of the robot, beyond the table, looking back at it: from the skeleton's
            // (−0.3, 0.15, 2.4) the rope's upper half was outside the image and the left arm at
            // home hid the plate (robot/tests/layout.rs checks both).
            position: Point3::new(1.8, -0.4, 2.5),
            look_at: Point3::new(0.42, 0.2, 1.6),
            fov_y: 60f64.to_radians(),
            width_px: 160,
            height_px: 120,
        }
    }
}

/// The left arm's home configuration (rad): the TCP 20 cm above the table at (0.25, 0.3, 1.3),
/// pointing down, elbow up and out (IK branch 3).
const HOME_LEFT: Joints = [2.6962, -0.6791, 1.7439, 0.0993, -0.8787, 2.1646];

/// The configuration of the other arm that mirrors `q` through the world's x–z plane (the
/// default bases are mirror images): the TCP pose is reflected, the arm's shape too. A UR arm is
/// not mirror-symmetric joint by joint; this map (found from the IK of mirrored poses) is exact
/// for the default layout: q′ = (π − q1, −π − q2, −q3, π − q4, −q5, π − q6), wrapped into
/// (−π, π] where the plain value leaves the joint limits.
pub fn mirror(q: &Joints) -> Joints {
    use std::f64::consts::PI;
    let m = [PI - q[0], -PI - q[1], -q[2], PI - q[3], -q[4], PI - q[5]];
    std::array::from_fn(|j| {
        let [lo, hi] = crate::ur3e::JOINT_LIMITS[j];
        if m[j] < lo || m[j] > hi {
            crate::ik::wrap_angle(m[j])
        } else {
            m[j]
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn camera_pose_looks_at_target() {
        let cam = Layout::default().camera;
        let pose = cam.pose();
        let axis = pose.rotation * Vector3::z();
        let expected = (cam.look_at - cam.position).normalize();
        assert!((axis - expected).norm() < 1e-12);
        // Image "down" points downward in the world.
        assert!((pose.rotation * Vector3::y()).z < 0.0);
    }

    #[test]
    fn partial_documents_override_only_their_fields() {
        let l: Layout = serde_json::from_str(
            r#"{"falls": 2, "table": {"top_z": 1.0}, "guide_sheave": [0.3, 0.1, 2.4]}"#,
        )
        .unwrap();
        let d = Layout::default();
        assert_eq!(l.falls, 2);
        assert_eq!(l.table.top_z, 1.0);
        assert_eq!(l.table.x, d.table.x);
        assert_eq!(l.guide_sheave, Point3::new(0.3, 0.1, 2.4));
        assert_eq!(l.arm_base, d.arm_base);
        assert_eq!(l.camera, d.camera);
        let err = serde_json::from_str::<Layout>(r#"{"table": {"height": 1.0}}"#).unwrap_err();
        assert!(err.to_string().contains("unknown field `height`"), "{err}");
        // Round trip.
        let back: Layout = serde_json::from_str(&serde_json::to_string(&d).unwrap()).unwrap();
        assert_eq!(back, d);
    }

    #[test]
    fn mirror_maps_the_left_home_onto_the_mirrored_pose() {
        let q = HOME_LEFT;
        let m = mirror(&q);
        assert!(crate::ur3e::within_limits(&m, 0.0));
        let l = Layout::default();
        let left = l.base(ArmId::Left) * crate::fk::flange_pose(&q);
        let right = l.base(ArmId::Right) * crate::fk::flange_pose(&m);
        let (pl, pr) = (left.translation.vector, right.translation.vector);
        assert!(
            (pl.x - pr.x).abs() < 1e-9 && (pl.y + pr.y).abs() < 1e-9 && (pl.z - pr.z).abs() < 1e-9
        );
    }

    #[test]
    fn default_arms_are_mirrored() {
        let l = Layout::default();
        let (a, b) = (l.base(ArmId::Left), l.base(ArmId::Right));
        assert!((a.translation.y + b.translation.y).abs() < 1e-12);
        assert!((a.rotation.angle() - b.rotation.angle()).abs() < 1e-12);
    }
}
