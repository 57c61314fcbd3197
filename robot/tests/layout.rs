//! The default layout's camera: it sees the rope below the guide sheave and a plate on the
//! table under the pulley pin, unoccluded by the robot at home (the simulator ray-casts from it).

use hoist_robot::collision::{parry_shape, to_parry};
use hoist_robot::{ArmId, Layout};
use nalgebra::{Point3, Vector3};
use parry3d_f64::query::Ray;

use crate::common::robot;

/// Whether the camera's image contains `p`, and nothing of the robot (frame, arms at home)
/// lies in front of it.
fn visible(layout: &Layout, p: &Point3<f64>) -> Result<(), String> {
    let cam = &layout.camera;
    let pc = cam.pose().inverse_transform_point(p);
    let tan_v = (cam.fov_y / 2.0).tan();
    let tan_h = tan_v * cam.width_px as f64 / cam.height_px as f64;
    if pc.z <= 0.0 || (pc.x / pc.z).abs() > tan_h || (pc.y / pc.z).abs() > tan_v {
        return Err(format!("{p:?} is outside the image ({pc:?})"));
    }
    let robot = robot();
    let dir = p - cam.position;
    let dist = dir.norm();
    let o = cam.position.coords;
    let d = dir / dist;
    let ray = Ray::new(
        parry3d_f64::math::Vector::new(o.x, o.y, o.z),
        parry3d_f64::math::Vector::new(d.x, d.y, d.z),
    );
    let mut shapes: Vec<(String, hoist_robot::CollisionShape)> = robot
        .frame_shapes()
        .iter()
        .map(|s| ("frame".to_string(), *s))
        .collect();
    for arm in ArmId::BOTH {
        let poses = robot.link_poses(arm, &layout.home[arm.index()], 0.085);
        for (i, link) in robot.arm(arm).links().iter().enumerate() {
            for s in &link.shapes {
                shapes.push((
                    link.name.clone(),
                    hoist_robot::CollisionShape {
                        local: poses[i] * s.local,
                        primitive: s.primitive,
                    },
                ));
            }
        }
    }
    for (name, s) in shapes {
        let (shape, fix) = parry_shape(&s.primitive);
        if let Some(t) = shape.cast_ray(&to_parry(&(s.local * fix)), &ray, dist - 0.01, true) {
            return Err(format!("{p:?} is hidden by {name} at {t:.3} m"));
        }
    }
    Ok(())
}

#[test]
fn camera_sees_the_rope_below_the_sheave() {
    let layout = Layout::default();
    let top = layout.guide_sheave;
    for k in 1..=11 {
        let p = top - Vector3::z() * (0.1 * k as f64); // 2.4 down to 1.4
        visible(&layout, &p).unwrap();
    }
}

#[test]
fn camera_sees_a_plate_on_the_table_under_the_pulley() {
    let layout = Layout::default();
    let pin = layout.pulley_pin;
    let z = layout.table.top_z + 0.044;
    for (dx, dy) in [
        (0.0, 0.0),
        (-0.2, -0.25),
        (0.2, -0.25),
        (-0.2, 0.25),
        (0.2, 0.25),
    ] {
        visible(&layout, &Point3::new(pin.x + dx, pin.y + dy, z)).unwrap();
    }
}
