//! What stays put, logged once (static): the world's axes, the table, the known obstacles, the
//! robot's stationary frame, the pulley and the guide sheave, the camera; and the shape of
//! every arm link (from the URDF's collision primitives) and of the plate, under entities whose
//! transforms [`super::state`] moves.

use super::rr::{
    Boxes3D, Capsules3D, Cylinders3D, Ellipsoids3D, EntityPath, FillMode, Pinhole, Points3D,
    Quaternion, Rgba32, ViewCoordinates,
};
use hoist_robot::{ArmId, CollisionShape, Primitive, Robot, SceneBox};
use hoist_skills::support::SkillContext;

use super::convert::{self, point, transform, vector};
use super::stream::Stream;

/// Root of the 3D scene (z up, metres).
pub const WORLD: &str = "world";

/// The entity of `arm`'s link `link`; its transform is world ← link.
pub fn link_entity(arm: ArmId, link: &str) -> EntityPath {
    EntityPath::from(format!("world/robot/{}/{link}", arm.name()))
}

pub fn arm_colour(arm: ArmId) -> Rgba32 {
    match arm {
        ArmId::Left => convert::LEFT,
        ArmId::Right => convert::RIGHT,
    }
}

/// Log a primitive at `entity` with its own pose (`shape.local`) as the entity's transform.
fn log_shape(stream: &Stream, entity: EntityPath, shape: &CollisionShape, colour: Rgba32) {
    stream.log_static(entity.clone(), &transform(&shape.local));
    match shape.primitive {
        Primitive::Box { half_extents } => stream.log_static(
            entity,
            &Boxes3D::from_half_sizes([vector(&half_extents)])
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        ),
        Primitive::Cylinder {
            radius,
            half_length,
        } => stream.log_static(
            entity,
            &Cylinders3D::from_lengths_and_radii([2.0 * half_length as f32], [radius as f32])
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        ),
        // rerun's capsules run from their origin along +z; ours are centred.
        Primitive::Capsule {
            radius,
            half_length,
        } => stream.log_static(
            entity,
            &Capsules3D::from_lengths_and_radii([2.0 * half_length as f32], [radius as f32])
                .with_translations([[0.0, 0.0, -half_length as f32]])
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        ),
        Primitive::Sphere { radius } => stream.log_static(
            entity,
            &Ellipsoids3D::from_radii([radius as f32])
                .with_colors([colour])
                .with_fill_mode(FillMode::Solid),
        ),
    }
}

fn log_boxes(stream: &Stream, entity: &str, boxes: &[SceneBox], colour: Rgba32) {
    if boxes.is_empty() {
        return;
    }
    let centres = boxes.iter().map(|b| vector(&b.pose.translation.vector));
    let quats = boxes.iter().map(|b| {
        let q = b.pose.rotation.quaternion();
        Quaternion::from_xyzw([q.i as f32, q.j as f32, q.k as f32, q.w as f32])
    });
    stream.log_static(
        entity,
        &Boxes3D::from_centers_and_half_sizes(
            centres,
            boxes.iter().map(|b| vector(&b.half_extents)),
        )
        .with_quaternions(quats)
        .with_colors([colour])
        .with_fill_mode(FillMode::Solid),
    );
}

/// The world and the robot's link shapes.
pub fn log_scene(stream: &Stream, ctx: &SkillContext) {
    stream.log_static(WORLD, &ViewCoordinates::RIGHT_HAND_Z_UP());
    let robot: &Robot = &ctx.robot;
    let layout = robot.layout();
    let t = &layout.table;
    let table = SceneBox::axis_aligned(
        nalgebra::Vector3::new(
            0.5 * (t.x[0] + t.x[1]),
            0.5 * (t.y[0] + t.y[1]),
            t.top_z - 0.5 * t.thickness,
        ),
        nalgebra::Vector3::new(t.x[1] - t.x[0], t.y[1] - t.y[0], t.thickness),
    );
    log_boxes(stream, "world/table", &[table], convert::TABLE);
    log_boxes(stream, "world/obstacles", &ctx.obstacles, convert::OBSTACLE);
    for (k, shape) in robot.frame_shapes().iter().enumerate() {
        log_shape(
            stream,
            EntityPath::from(format!("world/robot/frame/{k}")),
            shape,
            convert::FRAME,
        );
    }
    stream.log_static(
        "world/pulley",
        &Points3D::new([point(&layout.pulley_pin), point(&layout.guide_sheave)])
            .with_labels(["pulley pin", "guide sheave"])
            .with_radii([0.02_f32]),
    );
    let cam = &layout.camera;
    let focal = 0.5 * cam.height_px as f32 / (0.5 * cam.fov_y as f32).tan();
    stream.log_static("world/camera", &transform(&cam.pose()));
    stream.log_static(
        "world/camera",
        &Pinhole::from_focal_length_and_resolution(
            [focal, focal],
            [cam.width_px as f32, cam.height_px as f32],
        )
        .with_image_plane_distance(0.2),
    );
    for arm in ArmId::BOTH {
        for link in robot.arm(arm).links() {
            for (k, shape) in link.shapes.iter().enumerate() {
                let entity = link_entity(arm, &link.name).join(&EntityPath::from(k.to_string()));
                log_shape(stream, entity, shape, arm_colour(arm));
            }
        }
    }
}

/// The plate's box (half extents, m) under `world/plate`, whose transform is world ← plate.
pub fn log_plate(stream: &Stream, half: &nalgebra::Vector3<f64>) {
    stream.log_static(
        "world/plate/box",
        &Boxes3D::from_half_sizes([vector(half)])
            .with_colors([convert::PLATE])
            .with_fill_mode(FillMode::Solid),
    );
}
