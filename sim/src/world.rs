//! The rapier3d world: the fixed table and obstacles, the dynamic plate, and the kinematic arm
//! links and fingertip pads. z is up.
//!
//! Friction: every collider uses the `Multiply` combine rule and the plate's own coefficient is
//! 1, so the plate–table pair has exactly μ0 (the table's coefficient) and the plate–pad pair
//! exactly μ1 (the pads' coefficient).

use std::sync::mpsc::{Receiver, channel};

use hoist_robot::ArmId;
use nalgebra::{Isometry3, Point3, Vector3};
use rapier3d::prelude::*;

use crate::config::SimConfig;
use crate::convert;
use crate::kinematics::{ArmModel, LinkShape};
use crate::plate::PlateGeometry;

/// What a collider is, stored in its `user_data`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    Table,
    Plate,
    Obstacle(usize),
    /// The robot's stationary frame.
    Frame(usize),
    Link {
        arm: ArmId,
        index: usize,
    },
    Pad {
        arm: ArmId,
        side: usize,
    },
}

impl Tag {
    fn encode(self) -> u128 {
        match self {
            Tag::Table => 1,
            Tag::Plate => 2,
            Tag::Obstacle(i) => 1_000 + i as u128,
            Tag::Frame(i) => 50_000 + i as u128,
            Tag::Link { arm, index } => 100_000 + 1_000 * arm.index() as u128 + index as u128,
            Tag::Pad { arm, side } => 200_000 + 10 * arm.index() as u128 + side as u128,
        }
    }

    pub fn decode(v: u128) -> Option<Tag> {
        let arm = |i: u128| if i == 0 { ArmId::Left } else { ArmId::Right };
        Some(match v {
            1 => Tag::Table,
            2 => Tag::Plate,
            1_000..50_000 => Tag::Obstacle((v - 1_000) as usize),
            50_000..100_000 => Tag::Frame((v - 50_000) as usize),
            100_000..200_000 => Tag::Link {
                arm: arm((v - 100_000) / 1_000),
                index: ((v - 100_000) % 1_000) as usize,
            },
            200_000.. => Tag::Pad {
                arm: arm((v - 200_000) / 10),
                side: ((v - 200_000) % 10) as usize,
            },
            _ => return None,
        })
    }
}

/// A rapier collider for an arm shape (rapier's cylinders lie along y, the URDF's along z).
fn collider_for(shape: &LinkShape) -> ColliderBuilder {
    match *shape {
        LinkShape::Capsule { a, b, radius } => ColliderBuilder::capsule_from_endpoints(
            convert::point(&a),
            convert::point(&b),
            radius as f32,
        ),
        LinkShape::Cuboid { half } => {
            ColliderBuilder::cuboid(half.x as f32, half.y as f32, half.z as f32)
        }
        LinkShape::Cylinder {
            radius,
            half_length,
        } => ColliderBuilder::cylinder(half_length as f32, radius as f32).rotation(Vector::new(
            std::f32::consts::FRAC_PI_2,
            0.0,
            0.0,
        )),
        LinkShape::Ball { radius } => ColliderBuilder::ball(radius as f32),
    }
}

const G_STATIC: Group = Group::GROUP_1;
const G_PLATE: Group = Group::GROUP_2;

fn arm_group(arm: ArmId) -> Group {
    match arm {
        ArmId::Left => Group::GROUP_3,
        ArmId::Right => Group::GROUP_4,
    }
}

/// The physics world and the handles the simulator drives.
pub struct World {
    pub pw: PhysicsWorld,
    pub plate: RigidBodyHandle,
    pub links: [Vec<RigidBodyHandle>; 2],
    pub pads: [[RigidBodyHandle; 2]; 2],
    pub pad_colliders: [[ColliderHandle; 2]; 2],
    collector: ChannelEventCollector,
    collisions: Receiver<CollisionEvent>,
    /// Pairs within rapier's contact prediction distance (a collision event started) that have
    /// not touched yet: rapier reports a pair as colliding as soon as it is about to touch.
    near: std::collections::HashSet<(ColliderHandle, ColliderHandle)>,
    _forces: Receiver<ContactForceEvent>,
    _tears: Receiver<SoftBodyTearEvent>,
}

impl World {
    pub fn new(cfg: &SimConfig, geometry: &PlateGeometry, model: &dyn ArmModel) -> Self {
        let mut pw = PhysicsWorld {
            gravity: Vector::new(0.0, 0.0, -9.81),
            ..PhysicsWorld::default()
        };
        let ip = &mut pw.integration_parameters;
        ip.dt = cfg.physics.dt as f32;
        // Millimetre-scale contact slop: the plate is a few decimetres, tilts are read to 0.1°.
        ip.length_unit = 0.1;
        ip.friction_model = FrictionModel::Coulomb;

        let t = &cfg.layout.table;
        let table_half = Vector::new(
            0.5 * (t.x[1] - t.x[0]) as f32,
            0.5 * (t.y[1] - t.y[0]) as f32,
            0.5 * t.thickness as f32,
        );
        let table_center = Vector::new(
            0.5 * (t.x[0] + t.x[1]) as f32,
            0.5 * (t.y[0] + t.y[1]) as f32,
            (t.top_z - 0.5 * t.thickness) as f32,
        );
        let statics = InteractionGroups::new(G_STATIC, Group::ALL, InteractionTestMode::And);
        pw.insert(
            RigidBodyBuilder::fixed().translation(table_center),
            ColliderBuilder::cuboid(table_half.x, table_half.y, table_half.z)
                .friction(cfg.plate.mu_table as f32)
                .friction_combine_rule(CoefficientCombineRule::Multiply)
                .collision_groups(statics)
                .user_data(Tag::Table.encode()),
        );
        for (i, o) in cfg.obstacles.iter().enumerate() {
            let h = o.size * 0.5;
            pw.insert(
                RigidBodyBuilder::fixed().translation(convert::point(&o.center)),
                ColliderBuilder::cuboid(h.x as f32, h.y as f32, h.z as f32)
                    .friction(0.5)
                    .friction_combine_rule(CoefficientCombineRule::Multiply)
                    .collision_groups(statics)
                    .user_data(Tag::Obstacle(i).encode()),
            );
        }

        for (i, (shape, pose)) in model.frame().iter().enumerate() {
            pw.insert(
                RigidBodyBuilder::fixed().pose(convert::pose(pose)),
                collider_for(shape)
                    .collision_groups(statics)
                    .user_data(Tag::Frame(i).encode()),
            );
        }

        let p = &cfg.plate;
        let [cx, cy] = p.center.unwrap_or_else(|| p.default_center(&cfg.layout));
        let inertia = Vector::new(
            (p.mass_kg * (p.h * p.h + p.w * p.w) / 12.0) as f32,
            (p.mass_kg * (p.l * p.l + p.w * p.w) / 12.0) as f32,
            (p.mass_kg * (p.l * p.l + p.h * p.h) / 12.0) as f32,
        );
        let (plate, _) = pw.insert(
            RigidBodyBuilder::dynamic()
                .translation(Vector::new(
                    cx as f32,
                    cy as f32,
                    (t.top_z + 0.5 * p.w) as f32,
                ))
                .additional_mass_properties(MassProperties::new(
                    convert::vec(&geometry.com),
                    p.mass_kg as f32,
                    inertia,
                ))
                .can_sleep(false)
                .ccd_enabled(true),
            ColliderBuilder::cuboid(
                geometry.half.x as f32,
                geometry.half.y as f32,
                geometry.half.z as f32,
            )
            .density(0.0)
            .friction(1.0)
            .friction_combine_rule(CoefficientCombineRule::Multiply)
            .collision_groups(InteractionGroups::new(
                G_PLATE,
                Group::ALL,
                InteractionTestMode::And,
            ))
            .user_data(Tag::Plate.encode()),
        );

        let pad = model.pad_half_extents();
        let mut links: [Vec<RigidBodyHandle>; 2] = [Vec::new(), Vec::new()];
        let mut pads = [[RigidBodyHandle::invalid(); 2]; 2];
        let mut pad_colliders = [[ColliderHandle::invalid(); 2]; 2];
        for arm in ArmId::BOTH {
            let groups = InteractionGroups::new(
                arm_group(arm),
                Group::ALL ^ arm_group(arm),
                InteractionTestMode::And,
            );
            let sensing = |b: ColliderBuilder| {
                b.collision_groups(groups)
                    .active_events(ActiveEvents::COLLISION_EVENTS)
                    .active_collision_types(ActiveCollisionTypes::all())
                    .friction_combine_rule(CoefficientCombineRule::Multiply)
            };
            for (index, c) in model.colliders(arm).iter().enumerate() {
                let builder = collider_for(&c.shape);
                let (h, _) = pw.insert(
                    RigidBodyBuilder::kinematic_position_based(),
                    sensing(builder)
                        .friction(0.5)
                        .user_data(Tag::Link { arm, index }.encode()),
                );
                links[arm.index()].push(h);
            }
            for side in 0..2 {
                let (h, c) = pw.insert(
                    RigidBodyBuilder::kinematic_position_based(),
                    sensing(ColliderBuilder::cuboid(
                        pad.x as f32,
                        pad.y as f32,
                        pad.z as f32,
                    ))
                    .friction(cfg.plate.mu_finger as f32)
                    .user_data(Tag::Pad { arm, side }.encode()),
                );
                pads[arm.index()][side] = h;
                pad_colliders[arm.index()][side] = c;
            }
        }
        let (cs, collisions) = channel();
        let (fs, forces) = channel();
        let (ts, tears) = channel();
        World {
            pw,
            plate,
            links,
            pads,
            pad_colliders,
            collector: ChannelEventCollector::new(cs, fs, ts),
            collisions,
            near: Default::default(),
            _forces: forces,
            _tears: tears,
        }
    }

    /// Run collision detection without stepping and return the pairs touching now (the
    /// contacts a world starts with).
    pub fn touching_now(&mut self) -> Vec<(Tag, Tag)> {
        self.pw.detect_collisions(&(), &self.collector);
        self.drain_started()
    }

    /// The pairs that started touching — a contact point at zero distance or closer — since
    /// the last call: each once per time rapier pairs the two (until they are farther apart
    /// than its contact-prediction distance again).
    fn drain_started(&mut self) -> Vec<(Tag, Tag)> {
        while let Ok(ev) = self.collisions.try_recv() {
            match ev {
                CollisionEvent::Started(a, b, _) => {
                    self.near.insert((a, b));
                }
                CollisionEvent::Stopped(a, b, _) => {
                    self.near.remove(&(a, b));
                    self.near.remove(&(b, a));
                }
            }
        }
        let pw = &self.pw;
        let tag = |h: ColliderHandle| pw.colliders.get(h).and_then(|c| Tag::decode(c.user_data));
        let mut started = Vec::new();
        self.near.retain(|&(a, b)| {
            let touching = pw
                .narrow_phase
                .contact_pair(a, b)
                .and_then(|p| p.find_deepest_contact())
                .is_some_and(|(_, c)| c.dist <= 0.0);
            if touching && let (Some(ta), Some(tb)) = (tag(a), tag(b)) {
                started.push((ta, tb));
            }
            !touching
        });
        started
    }

    /// Place a kinematic body, teleporting it on the first call so it does not sweep the scene.
    pub fn place(&mut self, body: RigidBodyHandle, pose: &Isometry3<f64>, teleport: bool) {
        let p = convert::pose(pose);
        if let Some(b) = self.pw.bodies.get_mut(body) {
            if teleport {
                b.set_position(p, true);
            }
            b.set_next_kinematic_position(p);
        }
    }

    pub fn plate_pose(&self) -> Isometry3<f64> {
        convert::to_iso(self.pw.bodies[self.plate].position())
    }

    pub fn plate_velocity(&self) -> (Vector3<f64>, Vector3<f64>) {
        let b = &self.pw.bodies[self.plate];
        (convert::to_vec(b.linvel()), convert::to_vec(b.angvel()))
    }

    /// Velocity of the plate's material point at world `p`.
    pub fn plate_point_velocity(&self, p: &Point3<f64>) -> Vector3<f64> {
        convert::to_vec(self.pw.bodies[self.plate].velocity_at_point(convert::point(p)))
    }

    /// Replace the external forces on the plate by forces `f` at world points `at`.
    pub fn set_plate_forces(&mut self, forces: &[(Vector3<f64>, Point3<f64>)]) {
        let b = &mut self.pw.bodies[self.plate];
        b.reset_forces(true);
        b.reset_torques(true);
        for (f, at) in forces {
            b.add_force_at_point(convert::vec(f), convert::point(at), true);
        }
    }

    /// One physics step; returns the pairs of colliders that started touching.
    pub fn step(&mut self) -> Vec<(Tag, Tag)> {
        self.pw.step_with_events(&(), &self.collector);
        self.drain_started()
    }

    /// Is the plate touching the table?
    pub fn plate_on_table(&self) -> bool {
        let plate_collider = self.pw.bodies[self.plate].colliders()[0];
        self.pw
            .narrow_phase
            .contact_pairs_with(plate_collider)
            .any(|pair| {
                pair.has_any_active_contact()
                    && [pair.collider1, pair.collider2].iter().any(|&h| {
                        self.pw
                            .colliders
                            .get(h)
                            .and_then(|c| Tag::decode(c.user_data))
                            == Some(Tag::Table)
                    })
            })
    }

    /// Contact force the world exerts on a pad during the last step (N, world).
    pub fn pad_contact(&self, arm: ArmId, side: usize) -> Vector3<f64> {
        let me = self.pad_colliders[arm.index()][side];
        let dt = f64::from(self.pw.integration_parameters.dt);
        let mut force = Vector3::zeros();
        for pair in self.pw.narrow_phase.contact_pairs_with(me) {
            // Contact impulses push the pair's first collider away from the second.
            let sign = if pair.collider1 == me { -1.0 } else { 1.0 };
            for m in pair.solver_manifolds() {
                for pt in &m.points {
                    let imp = convert::to_vec(m.data.normal) * f64::from(pt.data.impulse)
                        + convert::to_vec(pt.data.warmstart_tangent_world);
                    force += sign * imp / dt;
                }
            }
        }
        force
    }

    /// World pose of a kinematic pad.
    pub fn pad_pose(&self, arm: ArmId, side: usize) -> Isometry3<f64> {
        convert::to_iso(self.pw.bodies[self.pads[arm.index()][side]].position())
    }
}
