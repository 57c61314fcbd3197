//! [`PlanningScene`]: both arms, the robot frame, the table, the plate and the obstacles, with
//! collision checks and clearance queries for one arm's configuration.
//!
//! Broad phase: every shape of the moving arm gets a world AABB (parry computes it exactly for
//! each primitive); only pairs whose AABBs overlap (loosened by the margin) reach parry's
//! narrow phase. The static world's AABBs are computed when it changes, the other arm's when
//! its joints are set.
//!
//! Not checked: a link against its nearest ancestor with shapes (they touch at the joint), the
//! gripper's parts against each other (the closed pads touch), each arm's base against the
//! frame it is bolted to, and the rope (the skills grasp it).

use std::sync::Arc;

use nalgebra::{Isometry3, Vector3};
use parry3d_f64::bounding_volume::{Aabb, BoundingVolume};
use parry3d_f64::math::Pose;
use parry3d_f64::query;
use parry3d_f64::shape::{Shape, SharedShape};

use super::body::{Body, BodyKind, Clearance, Collision};
use super::convert::{parry_shape, to_parry};
use crate::arm::{ArmId, Joints};
use crate::error::Name;
use crate::model::ArmModel;
use crate::robot::Robot;

/// Most collision shapes one arm may have.
const MAX_ARM_SHAPES: usize = 48;

/// A box in the world: the plate, an obstacle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneBox {
    /// World ← box centre.
    pub pose: Isometry3<f64>,
    /// Half extents along the box's own axes (m).
    pub half_extents: Vector3<f64>,
}

impl SceneBox {
    /// An axis-aligned box from its centre and full size (m).
    pub fn axis_aligned(center: Vector3<f64>, size: Vector3<f64>) -> SceneBox {
        SceneBox {
            pose: Isometry3::translation(center.x, center.y, center.z),
            half_extents: size / 2.0,
        }
    }
}

/// One collision shape of an arm, placed in its link.
#[derive(Clone)]
pub(crate) struct ArmShape {
    link: usize,
    /// Link ← parry shape.
    local: Isometry3<f64>,
    shape: SharedShape,
    /// What its world AABB is computed from.
    extent: Extent,
}

/// A shape's extent in its parry frame, for exact AABBs without parry's support-map search
/// (which dominated the check's cost for cylinders).
#[derive(Clone, Copy)]
enum Extent {
    Box(Vector3<f64>),
    /// Radius, half length, and the axis in the parry frame.
    Round(f64, f64, Vector3<f64>, bool),
    Ball(f64),
}

impl Extent {
    fn of(p: &crate::model::Primitive) -> Extent {
        use crate::model::Primitive as P;
        match *p {
            P::Box { half_extents } => Extent::Box(half_extents),
            // parry's cylinder lies along its y axis; its capsule here along z.
            P::Cylinder {
                radius,
                half_length,
            } => Extent::Round(radius, half_length, Vector3::y(), false),
            P::Capsule {
                radius,
                half_length,
            } => Extent::Round(radius, half_length, Vector3::z(), true),
            P::Sphere { radius } => Extent::Ball(radius),
        }
    }

    /// World AABB of the shape at world ← shape `pose`, loosened by `margin`.
    fn aabb(&self, pose: &Isometry3<f64>, margin: f64) -> Aabb {
        let r = pose.rotation.to_rotation_matrix();
        let m = r.matrix();
        let half: Vector3<f64> = match *self {
            Extent::Box(h) => Vector3::from_fn(|i, _| {
                m[(i, 0)].abs() * h.x + m[(i, 1)].abs() * h.y + m[(i, 2)].abs() * h.z
            }),
            Extent::Round(radius, hl, axis, capsule) => {
                let a = m * axis;
                Vector3::from_fn(|i, _| {
                    let disc = if capsule {
                        radius
                    } else {
                        radius * (1.0 - a[i] * a[i]).max(0.0).sqrt()
                    };
                    a[i].abs() * hl + disc
                })
            }
            Extent::Ball(radius) => Vector3::repeat(radius),
        };
        let c = pose.translation.vector;
        let lo = c - half - Vector3::repeat(margin);
        let hi = c + half + Vector3::repeat(margin);
        Aabb::new(
            parry3d_f64::math::Vector::new(lo.x, lo.y, lo.z),
            parry3d_f64::math::Vector::new(hi.x, hi.y, hi.z),
        )
    }
}

/// An arm's shapes and which of their pairs can collide with each other.
#[derive(Clone)]
pub(crate) struct ArmGeometry {
    shapes: Vec<ArmShape>,
    names: Vec<Name>,
    /// Shape index pairs checked for self-collision.
    self_pairs: Vec<(usize, usize)>,
    /// Per shape: whether it belongs to the base link (bolted to the frame).
    on_base: Vec<bool>,
}

/// Both arms' collision geometry (computed once per [`Robot`]).
pub(crate) fn arm_geometry(robot: &Robot) -> [ArmGeometry; 2] {
    [
        ArmGeometry::new(robot.arm(ArmId::Left)),
        ArmGeometry::new(robot.arm(ArmId::Right)),
    ]
}

impl std::fmt::Debug for ArmGeometry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ArmGeometry")
            .field("shapes", &self.shapes.len())
            .field("self_pairs", &self.self_pairs.len())
            .finish()
    }
}

impl ArmGeometry {
    fn new(model: &ArmModel) -> ArmGeometry {
        let links = model.links();
        let mut shapes = Vec::new();
        for (i, link) in links.iter().enumerate() {
            for s in &link.shapes {
                let (shape, fix) = parry_shape(&s.primitive);
                shapes.push(ArmShape {
                    link: i,
                    local: s.local * fix,
                    shape,
                    extent: Extent::of(&s.primitive),
                });
            }
        }
        // Nearest ancestor that has shapes: a link touches it at their joint.
        let shaped_parent = |mut i: usize| loop {
            match links[i].parent {
                None => return None,
                Some(p) if !links[p].shapes.is_empty() => return Some(p),
                Some(p) => i = p,
            }
        };
        let f = model.frames();
        let in_gripper = |mut i: usize| loop {
            if i == f.gripper {
                return true;
            }
            match links[i].parent {
                None => return false,
                Some(p) => i = p,
            }
        };
        let mut self_pairs = Vec::new();
        for a in 0..shapes.len() {
            for b in a + 1..shapes.len() {
                let (la, lb) = (shapes[a].link, shapes[b].link);
                let adjacent =
                    la == lb || shaped_parent(la) == Some(lb) || shaped_parent(lb) == Some(la);
                let within_gripper = in_gripper(la) && in_gripper(lb);
                if !(adjacent || within_gripper) {
                    self_pairs.push((a, b));
                }
            }
        }
        Self::drop_invariant_pairs(model, &shapes, &mut self_pairs);
        ArmGeometry {
            on_base: shapes.iter().map(|s| s.link == f.base).collect(),
            names: links.iter().map(|l| Name::from(l.name.as_str())).collect(),
            shapes,
            self_pairs,
        }
    }
}

impl ArmGeometry {
    /// Drop the pairs whose distance does not depend on the joints (such as the base and the
    /// shoulder-lift housing, both coaxial with joint 1): checking them tells nothing, and the
    /// constant distance would mask every other in clearance queries. Found by sampling
    /// (seeded, so the pair list is the same every run).
    fn drop_invariant_pairs(
        model: &ArmModel,
        shapes: &[ArmShape],
        pairs: &mut Vec<(usize, usize)>,
    ) {
        use rand::{RngExt, SeedableRng};
        const SAMPLES: usize = 24;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let angle = model
            .gripper()
            .angle_for_width(model.gripper().max_width() / 2.0);
        let mut lo = vec![f64::INFINITY; pairs.len()];
        let mut hi = vec![f64::NEG_INFINITY; pairs.len()];
        for _ in 0..SAMPLES {
            let q: Joints = std::array::from_fn(|j| {
                let [a, b] = crate::ur3e::JOINT_LIMITS[j];
                rng.random_range(a..b)
            });
            let links = model.link_poses(&Isometry3::identity(), &q, angle);
            let poses: Vec<Pose> = shapes
                .iter()
                .map(|s| to_parry(&(links[s.link] * s.local)))
                .collect();
            for (k, &(a, b)) in pairs.iter().enumerate() {
                let d = query::distance(
                    &poses[a],
                    shapes[a].shape.as_ref(),
                    &poses[b],
                    shapes[b].shape.as_ref(),
                )
                .map_or(0.0, |d| d.distance);
                lo[k] = lo[k].min(d);
                hi[k] = hi[k].max(d);
            }
        }
        let mut k = 0;
        pairs.retain(|_| {
            k += 1;
            hi[k - 1] - lo[k - 1] > 1e-5
        });
    }
}

/// World poses and AABBs of an arm's shapes at one configuration.
#[derive(Clone, Copy)]
struct Placement {
    poses: [Pose; MAX_ARM_SHAPES],
    aabbs: [Aabb; MAX_ARM_SHAPES],
    /// The union of all AABBs.
    all: Aabb,
    len: usize,
}

/// A static body of the world.
#[derive(Clone)]
struct EnvObject {
    body: Body,
    shape: SharedShape,
    pose: Pose,
    aabb: Aabb,
}

impl EnvObject {
    fn cuboid(body: Body, b: &SceneBox) -> EnvObject {
        let h = b.half_extents;
        let shape = SharedShape::cuboid(h.x, h.y, h.z);
        let pose = to_parry(&b.pose);
        EnvObject {
            aabb: shape.compute_aabb(&pose),
            body,
            shape,
            pose,
        }
    }
}

/// The world as the planner sees it: the robot (both arms, at their current joints), its
/// frame, the table, the plate and obstacles. Checks ask whether one arm at a configuration
/// collides with anything, and report what.
#[derive(Clone)]
pub struct PlanningScene {
    robot: Arc<Robot>,
    geometry: Arc<[ArmGeometry; 2]>,
    /// Frame and table: fixed for the scene's life.
    fixed: Vec<EnvObject>,
    plate: Option<(SceneBox, EnvObject)>,
    obstacles: Vec<(SceneBox, EnvObject)>,
    joints: [Joints; 2],
    widths: [f64; 2],
    angles: [f64; 2],
    placed: [Placement; 2],
    margin: f64,
}

impl PlanningScene {
    /// A scene with the robot's frame and the layout's table, no plate, no obstacles, both arms
    /// at the layout's home configuration with the grippers open.
    pub fn new(robot: Arc<Robot>) -> PlanningScene {
        let layout = robot.layout();
        let t = &layout.table;
        let table = SceneBox::axis_aligned(
            Vector3::new(
                (t.x[0] + t.x[1]) / 2.0,
                (t.y[0] + t.y[1]) / 2.0,
                t.top_z - t.thickness / 2.0,
            ),
            Vector3::new(t.x[1] - t.x[0], t.y[1] - t.y[0], t.thickness),
        );
        let mut fixed = vec![EnvObject::cuboid(Body::Table, &table)];
        for s in robot.frame_shapes() {
            let (shape, fix) = parry_shape(&s.primitive);
            let pose = to_parry(&(s.local * fix));
            fixed.push(EnvObject {
                body: Body::Frame,
                aabb: shape.compute_aabb(&pose),
                shape,
                pose,
            });
        }
        let geometry = robot.collision_geometry().clone();
        let widths = ArmId::BOTH.map(|a| robot.arm(a).gripper().max_width());
        let angles = ArmId::BOTH.map(|a| robot.arm(a).gripper().angle_for_width(widths[a.index()]));
        let joints = layout.home;
        let mut scene = PlanningScene {
            placed: [Self::empty_placement(); 2],
            robot,
            geometry,
            fixed,
            plate: None,
            obstacles: Vec::new(),
            joints,
            widths,
            angles,
            margin: 0.0,
        };
        for arm in ArmId::BOTH {
            scene.placed[arm.index()] = scene.place(arm, &joints[arm.index()], angles[arm.index()]);
        }
        scene
    }

    fn empty_placement() -> Placement {
        Placement {
            poses: [Pose::IDENTITY; MAX_ARM_SHAPES],
            aabbs: [Aabb::new_invalid(); MAX_ARM_SHAPES],
            all: Aabb::new_invalid(),
            len: 0,
        }
    }

    /// The robot this scene was built for.
    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// Current joints of `arm` (what the other arm is checked against).
    pub fn joints(&self, arm: ArmId) -> &Joints {
        &self.joints[arm.index()]
    }

    /// Set where `arm` is; checks of the other arm see it there.
    pub fn set_joints(&mut self, arm: ArmId, q: Joints) {
        let i = arm.index();
        self.joints[i] = q;
        self.placed[i] = self.place(arm, &q, self.angles[i]);
    }

    /// Current gripper opening of `arm` (m).
    pub fn gripper_width(&self, arm: ArmId) -> f64 {
        self.widths[arm.index()]
    }

    /// Set `arm`'s gripper opening (m), used for its own checks and as the other arm.
    pub fn set_gripper_width(&mut self, arm: ArmId, width_m: f64) {
        let i = arm.index();
        self.widths[i] = width_m;
        self.angles[i] = self.robot.arm(arm).gripper().angle_for_width(width_m);
        self.placed[i] = self.place(arm, &self.joints[i], self.angles[i]);
    }

    /// The plate, if there is one.
    pub fn plate(&self) -> Option<&SceneBox> {
        self.plate.as_ref().map(|(b, _)| b)
    }

    /// Put the plate at a pose (or remove it).
    pub fn set_plate(&mut self, plate: Option<SceneBox>) {
        self.plate = plate.map(|b| (b, EnvObject::cuboid(Body::Plate, &b)));
    }

    /// The obstacles, in the order reported by [`Body::Obstacle`].
    pub fn obstacles(&self) -> impl Iterator<Item = &SceneBox> {
        self.obstacles.iter().map(|(b, _)| b)
    }

    /// Replace the obstacles.
    pub fn set_obstacles(&mut self, obstacles: Vec<SceneBox>) {
        self.obstacles = obstacles
            .into_iter()
            .enumerate()
            .map(|(index, b)| (b, EnvObject::cuboid(Body::Obstacle { index }, &b)))
            .collect();
    }

    /// Safety margin (m): bodies closer than this count as colliding. Default 0.
    pub fn margin(&self) -> f64 {
        self.margin
    }

    /// Set the safety margin (m); negative values count as 0.
    pub fn set_margin(&mut self, margin_m: f64) {
        self.margin = margin_m.max(0.0);
    }

    /// `Ok` if `arm` at `q` (with its current gripper opening) touches nothing: not itself, not
    /// the other arm at its current joints, not the frame, table, plate or obstacles. Otherwise
    /// the first collision found.
    pub fn check(&self, arm: ArmId, q: &Joints) -> Result<(), Collision> {
        let mine = self.place(arm, q, self.angles[arm.index()]);
        let mut found = Vec::new();
        self.scan(
            arm,
            &mine,
            &self.placed[arm.other().index()],
            false,
            &mut found,
        );
        found.pop().map_or(Ok(()), Err)
    }

    /// As [`PlanningScene::check`] but leaving the other arm out: for motions planned while
    /// the other arm will be elsewhere.
    pub fn check_without_other_arm(&self, arm: ArmId, q: &Joints) -> Result<(), Collision> {
        let mine = self.place(arm, q, self.angles[arm.index()]);
        let mut found = Vec::new();
        self.scan_static(arm, &mine, false, &mut found);
        if found.is_empty() {
            self.scan_self(arm, &mine, false, &mut found);
        }
        found.pop().map_or(Ok(()), Err)
    }

    /// Whether `arm` at `q` collides with anything (as [`PlanningScene::check`]).
    pub fn collides(&self, arm: ArmId, q: &Joints) -> bool {
        self.check(arm, q).is_err()
    }

    /// Every collision of `arm` at `q`, one per (link, body) pair.
    pub fn collisions(&self, arm: ArmId, q: &Joints) -> Vec<Collision> {
        let mine = self.place(arm, q, self.angles[arm.index()]);
        let mut found = Vec::new();
        self.scan(
            arm,
            &mine,
            &self.placed[arm.other().index()],
            true,
            &mut found,
        );
        found.dedup();
        found
    }

    /// `Ok` if both arms at `q_left`, `q_right` touch nothing (each other included).
    pub fn check_both(&self, q_left: &Joints, q_right: &Joints) -> Result<(), Collision> {
        let l = self.place(ArmId::Left, q_left, self.angles[0]);
        let r = self.place(ArmId::Right, q_right, self.angles[1]);
        let mut found = Vec::new();
        self.scan(ArmId::Left, &l, &r, false, &mut found);
        if found.is_empty() {
            self.scan_static(ArmId::Right, &r, false, &mut found);
            self.scan_self(ArmId::Right, &r, false, &mut found);
        }
        found.pop().map_or(Ok(()), Err)
    }

    /// Distance from `arm` at `q` to the nearest body it could hit (0 when touching), itself
    /// and the other arm included.
    pub fn clearance(&self, arm: ArmId, q: &Joints) -> Clearance {
        self.clearance_filtered(arm, q, &|_| true)
    }

    /// Distance from `arm` at `q` to the nearest body of one of `kinds` (infinite if there is
    /// none, e.g. no plate).
    pub fn clearance_to(&self, arm: ArmId, q: &Joints, kinds: &[BodyKind]) -> Clearance {
        self.clearance_filtered(arm, q, &|k| kinds.contains(&k))
    }

    fn clearance_filtered(
        &self,
        arm: ArmId,
        q: &Joints,
        wanted: &dyn Fn(BodyKind) -> bool,
    ) -> Clearance {
        let i = arm.index();
        let geo = &self.geometry[i];
        let mine = self.place(arm, q, self.angles[i]);
        let other = &self.placed[arm.other().index()];
        let other_geo = &self.geometry[arm.other().index()];
        let mut best = Clearance {
            distance: f64::INFINITY,
            link: geo.names[0].clone(),
            other: Body::Table,
        };
        let mut consider =
            |a: usize, p2: &Pose, s2: &dyn Shape, aabb2: &Aabb, body: &dyn Fn() -> Body| {
                if aabb_distance(&mine.aabbs[a], aabb2) >= best.distance {
                    return;
                }
                let d = query::distance(&mine.poses[a], geo.shapes[a].shape.as_ref(), p2, s2)
                    .map_or(0.0, |d| d.distance);
                if d < best.distance {
                    best = Clearance {
                        distance: d,
                        link: geo.names[geo.shapes[a].link].clone(),
                        other: body(),
                    };
                }
            };
        for a in 0..mine.len {
            for env in self.environment() {
                if (geo.on_base[a] && env.body == Body::Frame) || !wanted(env.body.kind()) {
                    continue;
                }
                consider(a, &env.pose, env.shape.as_ref(), &env.aabb, &|| {
                    env.body.clone()
                });
            }
            for b in 0..other.len {
                if other_geo.on_base[b] || !wanted(BodyKind::OtherArm) {
                    continue;
                }
                let name = &other_geo.names[other_geo.shapes[b].link];
                consider(
                    a,
                    &other.poses[b],
                    other_geo.shapes[b].shape.as_ref(),
                    &other.aabbs[b],
                    &|| Body::OtherArm {
                        arm: arm.other(),
                        link: name.clone(),
                    },
                );
            }
        }
        for &(a, b) in geo
            .self_pairs
            .iter()
            .filter(|_| wanted(BodyKind::SelfCollision))
        {
            let name = &geo.names[geo.shapes[b].link];
            consider(
                a,
                &mine.poses[b],
                geo.shapes[b].shape.as_ref(),
                &mine.aabbs[b],
                &|| Body::SelfLink { link: name.clone() },
            );
        }
        best
    }

    fn environment(&self) -> impl Iterator<Item = &EnvObject> {
        self.fixed
            .iter()
            .chain(self.plate.as_ref().map(|(_, o)| o))
            .chain(self.obstacles.iter().map(|(_, o)| o))
    }

    /// World poses and AABBs of `arm`'s shapes at `q` and gripper angle `angle`.
    fn place(&self, arm: ArmId, q: &Joints, angle: f64) -> Placement {
        let geo = &self.geometry[arm.index()];
        let links = self
            .robot
            .arm(arm)
            .link_poses(self.robot.base(arm), q, angle);
        let mut p = Self::empty_placement();
        p.len = geo.shapes.len();
        for (k, s) in geo.shapes.iter().enumerate() {
            let world = links[s.link] * s.local;
            let pose = to_parry(&world);
            let aabb = s.extent.aabb(&world, self.margin);
            p.all.merge(&aabb);
            p.poses[k] = pose;
            p.aabbs[k] = aabb;
        }
        p
    }

    fn touches(&self, p1: &Pose, s1: &dyn Shape, p2: &Pose, s2: &dyn Shape) -> bool {
        if self.margin == 0.0 {
            // An unsupported pair cannot happen with primitives; count it as a hit to be safe.
            query::intersection_test(p1, s1, p2, s2).map_or(true, |r| r.intersecting)
        } else {
            query::distance(p1, s1, p2, s2).map_or(true, |d| d.distance < self.margin)
        }
    }

    fn scan(
        &self,
        arm: ArmId,
        mine: &Placement,
        other: &Placement,
        all: bool,
        out: &mut Vec<Collision>,
    ) {
        self.scan_static(arm, mine, all, out);
        if !all && !out.is_empty() {
            return;
        }
        self.scan_other(arm, mine, other, all, out);
        if !all && !out.is_empty() {
            return;
        }
        self.scan_self(arm, mine, all, out);
    }

    fn scan_static(&self, arm: ArmId, mine: &Placement, all: bool, out: &mut Vec<Collision>) {
        let geo = &self.geometry[arm.index()];
        for env in self.environment() {
            if !mine.all.intersects(&env.aabb) {
                continue;
            }
            for a in 0..mine.len {
                if (geo.on_base[a] && env.body == Body::Frame)
                    || !mine.aabbs[a].intersects(&env.aabb)
                {
                    continue;
                }
                if self.touches(
                    &mine.poses[a],
                    geo.shapes[a].shape.as_ref(),
                    &env.pose,
                    env.shape.as_ref(),
                ) {
                    out.push(Collision {
                        arm,
                        link: geo.names[geo.shapes[a].link].clone(),
                        other: env.body.clone(),
                    });
                    if !all {
                        return;
                    }
                }
            }
        }
    }

    fn scan_other(
        &self,
        arm: ArmId,
        mine: &Placement,
        other: &Placement,
        all: bool,
        out: &mut Vec<Collision>,
    ) {
        if !mine.all.intersects(&other.all) {
            return;
        }
        let geo = &self.geometry[arm.index()];
        let ogeo = &self.geometry[arm.other().index()];
        for a in 0..mine.len {
            if !mine.aabbs[a].intersects(&other.all) {
                continue;
            }
            for b in 0..other.len {
                if !mine.aabbs[a].intersects(&other.aabbs[b]) {
                    continue;
                }
                if self.touches(
                    &mine.poses[a],
                    geo.shapes[a].shape.as_ref(),
                    &other.poses[b],
                    ogeo.shapes[b].shape.as_ref(),
                ) {
                    out.push(Collision {
                        arm,
                        link: geo.names[geo.shapes[a].link].clone(),
                        other: Body::OtherArm {
                            arm: arm.other(),
                            link: ogeo.names[ogeo.shapes[b].link].clone(),
                        },
                    });
                    if !all {
                        return;
                    }
                }
            }
        }
    }

    fn scan_self(&self, arm: ArmId, mine: &Placement, all: bool, out: &mut Vec<Collision>) {
        let geo = &self.geometry[arm.index()];
        for &(a, b) in &geo.self_pairs {
            if !mine.aabbs[a].intersects(&mine.aabbs[b]) {
                continue;
            }
            if self.touches(
                &mine.poses[a],
                geo.shapes[a].shape.as_ref(),
                &mine.poses[b],
                geo.shapes[b].shape.as_ref(),
            ) {
                out.push(Collision {
                    arm,
                    link: geo.names[geo.shapes[a].link].clone(),
                    other: Body::SelfLink {
                        link: geo.names[geo.shapes[b].link].clone(),
                    },
                });
                if !all {
                    return;
                }
            }
        }
    }
}

/// Lower bound of the distance between two AABBs (0 when they overlap).
fn aabb_distance(a: &Aabb, b: &Aabb) -> f64 {
    let gap = (a.mins - b.maxs)
        .max(b.mins - a.maxs)
        .max(parry3d_f64::math::Vector::ZERO);
    gap.length()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Primitive;
    use nalgebra::{Translation3, UnitQuaternion};

    #[test]
    fn analytic_aabbs_match_parry() {
        let prims = [
            Primitive::Box {
                half_extents: Vector3::new(0.1, 0.02, 0.3),
            },
            Primitive::Cylinder {
                radius: 0.04,
                half_length: 0.1,
            },
            Primitive::Capsule {
                radius: 0.03,
                half_length: 0.08,
            },
            Primitive::Sphere { radius: 0.05 },
        ];
        let poses = [
            Isometry3::from_parts(
                Translation3::new(0.1, -0.2, 1.3),
                UnitQuaternion::from_euler_angles(0.3, -1.1, 2.0),
            ),
            Isometry3::from_parts(
                Translation3::new(0.0, 0.5, 0.2),
                UnitQuaternion::from_euler_angles(1.57, 0.0, 0.7),
            ),
        ];
        for p in &prims {
            let (shape, fix) = parry_shape(p);
            for pose in &poses {
                let world = pose * fix;
                let ours = Extent::of(p).aabb(&world, 0.0);
                let theirs = shape.compute_aabb(&to_parry(&world));
                for (a, b) in [(ours.mins, theirs.mins), (ours.maxs, theirs.maxs)] {
                    assert!((a - b).length() < 1e-5, "{a:?} vs {b:?}");
                }
            }
        }
    }
}
