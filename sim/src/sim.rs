//! [`Sim`]: the simulated world on virtual time — physics, crane rope, arms, grippers, camera,
//! faults — and its ground truth for reports.

use hoist_robot::{ArmId, GripperCommand, JointTrajectory, Joints, PointCloud, Wrench};
use nalgebra::{Isometry3, Point3, Translation3, Vector3};
use parry3d::shape::{Ball, Capsule, Cuboid, Cylinder};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

use crate::arm::Arm;
use crate::camera::{FrameNoise, Scene};
use crate::config::SimConfig;
use crate::convert;
use crate::crane::{Crane, CraneParams, closest_on_polyline};
use crate::error::SimError;
use crate::events::{SimEvent, Touched};
use crate::faults::Fault;
use crate::gripper::Gripper;
use crate::hook::HookRopes;
use crate::kinematics::{ArmModel, LinkShape, RobotArms};
use crate::plate::{PlateGeometry, raw_tilt, unwrap_near};
use crate::tackle::Tackle;
use crate::world::{Tag, World};

/// A hand pose as a function of simulated time, for driving a hand without its arm.
pub type HandPath = Box<dyn Fn(f64) -> Isometry3<f64> + Send>;

/// How a hand is moved.
enum HandDrive {
    /// By the arm's joints through the arm model.
    Arm,
    /// Along a Cartesian path, the arm's links taken out of the world (tests, experiments).
    Free(HandPath),
}

/// The measured state of the world, for reports and tests. Not available to skills.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct GroundTruth {
    pub time_s: f64,
    /// Rotation of the plate about its pivot axis from flat (deg), continuous across ±180°.
    pub tilt_deg: f64,
    /// Plate body pose (centre of the box) in the world.
    pub plate_pose: Isometry3<f64>,
    /// The plate touches the table and is (nearly) still.
    pub resting: bool,
    /// Resting with a face on the table (tilt within 2° of 0° or 180°).
    pub flat: bool,
    /// Resting, rotated 180° ± 5° about the pivot axis.
    pub flipped: bool,
    /// Rope pulled over the guide since the start (m).
    pub pulled_m: f64,
    /// Load on the hook, from the falls' stretch (N).
    pub hook_tension_n: f64,
    /// Hook position (m).
    pub hook: Point3<f64>,
    /// Rope force on each hand (N), 0 when it does not hold the rope.
    pub hand_force_n: [f64; 2],
    /// Which arms hold the rope.
    pub holding: [bool; 2],
}

/// Running maxima over the run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct RunStats {
    pub max_hand_force_n: [f64; 2],
    pub max_hook_tension_n: f64,
    pub max_tilt_deg: f64,
}

/// A fault's firing state.
#[derive(Clone, Debug)]
struct FaultState {
    fault: Fault,
    fired: bool,
    /// For grasp slips: when it fires (s), once its grasp happened.
    due_s: Option<f64>,
}

/// The simulated dual-arm world. Implements [`hoist_robot::Backend`].
pub struct Sim {
    cfg: SimConfig,
    model: Box<dyn ArmModel>,
    world: World,
    geometry: PlateGeometry,
    crane: Crane,
    pub(crate) arms: [Arm; 2],
    pub(crate) grippers: [Gripper; 2],
    drives: [HandDrive; 2],
    tcp: [Isometry3<f64>; 2],
    flange: [Isometry3<f64>; 2],
    steps: u64,
    pending_s: f64,
    rng: ChaCha8Rng,
    events: Vec<SimEvent>,
    tilt: f64,
    stats: RunStats,
    faults: Vec<FaultState>,
    grasps: [u32; 2],
    pub(crate) stopped: [bool; 2],
    rope_force: [Vector3<f64>; 2],
    dropping: bool,
    frames: u64,
    pose_buf: Vec<Isometry3<f64>>,
    /// Links touching the frame at the start (their mounting): not collisions.
    mounted: Vec<(ArmId, usize)>,
    /// Joints and opening each arm's bodies were last placed at.
    placed: [Option<(Joints, f64)>; 2],
}

impl Sim {
    /// A world built from `cfg`, with the arms from the UR3e DH model.
    pub fn new(cfg: SimConfig) -> Result<Sim, SimError> {
        let robot = hoist_robot::Robot::new(cfg.layout.clone())?;
        let model = Box::new(RobotArms::new(robot));
        Sim::with_model(cfg, model)
    }

    /// A world built from `cfg` with the arms described by `model`.
    pub fn with_model(cfg: SimConfig, model: Box<dyn ArmModel>) -> Result<Sim, SimError> {
        cfg.validate()?;
        let geometry = PlateGeometry::new(&cfg.plate);
        let world = World::new(&cfg, &geometry, model.as_ref());
        let c = &cfg.crane;
        let params = CraneParams {
            hook: HookRopes {
                pin: cfg.layout.pulley_pin,
                k_falls: c.k_falls,
                k_bridle: c.k_bridle,
                bridle_len: c.bridle_len.unwrap_or(cfg.plate.l),
            },
            tackle: Tackle {
                falls: cfg.layout.falls,
                efficiency: c.efficiency,
                guide_friction: c.guide_friction,
            },
            guide: cfg.layout.guide_sheave,
            rope_ea: c.rope_ea,
            falls_min: c.falls_min,
            rope_diameter: c.rope_diameter,
            floor_z: cfg.layout.table.top_z,
        };
        let anchors = geometry.world_anchors(&world.plate_pose());
        let hanging = c.hanging.unwrap_or(
            cfg.layout.guide_sheave.z - cfg.layout.table.top_z + crate::config::DEFAULT_COILED_M,
        );
        let crane = Crane::new(params, &anchors, c.slack, hanging);
        let faults = cfg
            .faults
            .iter()
            .map(|&fault| FaultState {
                fault,
                fired: false,
                due_s: None,
            })
            .collect();
        let rng = ChaCha8Rng::seed_from_u64(cfg.seed);
        let mut sim = Sim {
            arms: [Arm::new(cfg.initial_q[0]), Arm::new(cfg.initial_q[1])],
            grippers: [Gripper::open(); 2],
            drives: [HandDrive::Arm, HandDrive::Arm],
            tcp: [Isometry3::identity(); 2],
            flange: [Isometry3::identity(); 2],
            steps: 0,
            pending_s: 0.0,
            rng,
            events: Vec::new(),
            tilt: 0.0,
            stats: RunStats::default(),
            faults,
            grasps: [0; 2],
            stopped: [false; 2],
            rope_force: [Vector3::zeros(); 2],
            dropping: false,
            frames: 0,
            pose_buf: Vec::new(),
            placed: [None; 2],
            mounted: Vec::new(),
            cfg,
            model,
            world,
            geometry,
            crane,
        };
        sim.update_kinematics(true);
        // Contacts the world starts with: links resting against the frame they are mounted on
        // are the robot's own business; anything else is recorded at t = 0.
        for (a, b) in sim.world.touching_now() {
            match (a, b) {
                (Tag::Link { arm, index }, Tag::Frame(_))
                | (Tag::Frame(_), Tag::Link { arm, index }) => {
                    sim.mounted.push((arm, index));
                }
                _ => {
                    sim.record_contact(a, b, 0.0);
                    sim.record_contact(b, a, 0.0);
                }
            }
        }
        Ok(sim)
    }

    pub fn config(&self) -> &SimConfig {
        &self.cfg
    }

    pub fn model(&self) -> &dyn ArmModel {
        self.model.as_ref()
    }

    /// Virtual time (s).
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.cfg.physics.dt
    }

    /// Let `dt_s` of virtual time pass, in whole physics steps (a remainder carries over).
    pub fn run_for(&mut self, dt_s: f64) {
        self.pending_s += dt_s.max(0.0);
        let dt = self.cfg.physics.dt;
        while self.pending_s >= dt * (1.0 - 1e-9) {
            self.pending_s -= dt;
            self.step_once();
        }
    }

    /// Drive `arm`'s hand along `path` (world TCP pose over simulated time) instead of by its
    /// joints; its links leave the world. `None` gives the hand back to the arm.
    pub fn set_free_hand(&mut self, arm: ArmId, path: Option<HandPath>) {
        let free = path.is_some();
        self.drives[arm.index()] = match path {
            Some(p) => HandDrive::Free(p),
            None => HandDrive::Arm,
        };
        for &h in &self.world.links[arm.index()] {
            let colliders: Vec<_> = self.world.pw.bodies[h].colliders().to_vec();
            for c in colliders {
                if let Some(col) = self.world.pw.colliders.get_mut(c) {
                    col.set_enabled(!free);
                }
            }
        }
        self.update_kinematics(true);
    }

    /// Start `arm`'s gripper (the Backend checks the command's ranges).
    pub fn command_gripper(&mut self, arm: ArmId, cmd: &GripperCommand) {
        let g = &mut self.grippers[arm.index()];
        let opening = cmd.width_m > g.width;
        g.command(cmd);
        if opening && self.crane.grip(arm).is_some() {
            self.crane.release(arm);
            self.push_event(SimEvent::RopeReleased {
                time_s: self.time_s(),
                arm,
                reason: "the gripper opened".into(),
            });
        }
    }

    /// Start a checked trajectory on `arm`, arming a `motion_fail` fault if one matches.
    pub fn start_trajectory(&mut self, arm: ArmId, traj: JointTrajectory) {
        let now = self.time_s();
        let duration = traj.duration_s();
        self.arms[arm.index()].start(traj, now);
        let n = self.arms[arm.index()].motions;
        for fs in &mut self.faults {
            if let Fault::MotionFail {
                arm: a,
                motion,
                at_fraction,
            } = fs.fault
                && a == arm
                && motion == n
                && !fs.fired
            {
                fs.fired = true;
                self.arms[arm.index()].fail_at = Some((
                    at_fraction * duration,
                    "injected fault: motion_fail".to_owned(),
                ));
                self.events.push(SimEvent::Fault {
                    time_s: now,
                    kind: "motion_fail".into(),
                    detail: format!("{arm} arm motion {n} stops at {:.0}%", at_fraction * 100.0),
                });
            }
        }
    }

    /// World pose of `arm`'s grasp centre.
    pub fn tcp(&self, arm: ArmId) -> Isometry3<f64> {
        self.tcp[arm.index()]
    }

    /// The pulling side of the rope: (point, material coordinate) from the guide to the end.
    pub fn pulling_rope(&self) -> Vec<(Point3<f64>, f64)> {
        self.crane.pulling_polyline(&self.hand_points())
    }

    pub fn crane(&self) -> &Crane {
        &self.crane
    }

    pub fn plate_geometry(&self) -> &PlateGeometry {
        &self.geometry
    }

    /// Everything that happened so far.
    pub fn events(&self) -> &[SimEvent] {
        &self.events
    }

    /// Number of rope drops so far.
    pub fn rope_drops(&self) -> usize {
        self.events
            .iter()
            .filter(|e| matches!(e, SimEvent::RopeDrop { .. }))
            .count()
    }

    pub fn stats(&self) -> &RunStats {
        &self.stats
    }

    /// The world as it is.
    pub fn ground_truth(&self) -> GroundTruth {
        let pose = self.world.plate_pose();
        let (v, w) = self.world.plate_velocity();
        let on_table = self.world.plate_on_table()
            && self.geometry.lowest_z(&pose) < self.cfg.layout.table.top_z + 0.003;
        let resting = on_table && v.norm() < 0.01 && w.norm() < 0.05;
        let tilt_deg = self.tilt.to_degrees();
        let off_flat = (tilt_deg.rem_euclid(180.0)).min(180.0 - tilt_deg.rem_euclid(180.0));
        let holding = ArmId::BOTH.map(|a| self.crane.grip(a).is_some());
        GroundTruth {
            time_s: self.time_s(),
            tilt_deg,
            plate_pose: pose,
            resting,
            flat: resting && off_flat < 2.0,
            flipped: resting && (tilt_deg.abs() - 180.0).abs() <= 5.0,
            pulled_m: self.crane.pulled(),
            hook_tension_n: self.crane.hook().tension,
            hook: self.crane.hook().hook,
            hand_force_n: ArmId::BOTH.map(|a| {
                if holding[a.index()] {
                    self.rope_force[a.index()].norm()
                } else {
                    0.0
                }
            }),
            holding,
        }
    }

    fn push_event(&mut self, e: SimEvent) {
        self.events.push(e);
    }

    fn hand_points(&self) -> [Point3<f64>; 2] {
        self.tcp.map(|t| Point3::from(t.translation.vector))
    }

    /// Recompute hand and link poses for the current joints and place the kinematic bodies.
    fn update_kinematics(&mut self, teleport: bool) {
        let t = self.time_s();
        for arm in ArmId::BOTH {
            let i = arm.index();
            let q: Joints = self.arms[i].q;
            let width = self.grippers[i].width;
            // An arm that has not moved keeps its bodies where they are (kinematic bodies rest).
            let placed = (q, width);
            if !teleport
                && matches!(self.drives[i], HandDrive::Arm)
                && self.placed[i] == Some(placed)
            {
                continue;
            }
            self.placed[i] = Some(placed);
            let pads = match &self.drives[i] {
                HandDrive::Arm => {
                    self.tcp[i] = self.model.tcp(arm, &q);
                    self.flange[i] = self.model.flange(arm, &q);
                    self.model.link_poses(arm, &q, width, &mut self.pose_buf);
                    for (k, pose) in self.pose_buf.iter().enumerate() {
                        if let Some(&h) = self.world.links[i].get(k) {
                            self.world.place(h, pose, teleport);
                        }
                    }
                    self.model.fingertips(arm, &q, width)
                }
                HandDrive::Free(path) => {
                    self.tcp[i] = path(t);
                    self.flange[i] = self.tcp[i] * self.model.flange_t_tcp(arm).inverse();
                    // Pads either side of the grasp centre along the closing axis (x).
                    let off = 0.5 * width + self.model.pad_half_extents().x;
                    [off, -off].map(|x| self.tcp[i] * Translation3::new(x, 0.0, 0.0))
                }
            };
            for (side, pad) in pads.iter().enumerate() {
                self.world.place(self.world.pads[i][side], pad, teleport);
            }
        }
    }

    /// Width at which `arm`'s closing fingers meet the rope, if the rope lies between them.
    fn rope_between_fingers(&self, arm: ArmId, line: &[(Point3<f64>, f64)]) -> Option<(f64, f64)> {
        let tcp = &self.tcp[arm.index()];
        let c = Point3::from(tcp.translation.vector);
        let (q, sigma, _) = closest_on_polyline(line, &c)?;
        let d = tcp.rotation.inverse() * (q - c);
        let r = 0.5 * self.cfg.crane.rope_diameter;
        let width = self.grippers[arm.index()].width;
        // In the TCP frame: between the pads along x, within a pad's width (y) and length (z).
        let pad = self.model.pad_half_extents();
        let inside = d.x.abs() <= 0.5 * width && d.y.abs() <= pad.y + r && d.z.abs() <= pad.z + r;
        // Only the pulling side can be grasped; the guide point itself is not rope below it.
        (inside && sigma > -self.crane.pulled() + 0.02)
            .then_some((self.cfg.crane.rope_diameter, sigma))
    }

    fn fire_faults(&mut self, now: f64) {
        for k in 0..self.faults.len() {
            let fs = self.faults[k].clone();
            if fs.fired {
                continue;
            }
            match fs.fault {
                Fault::GraspSlip { arm, hold_n, .. } => {
                    if fs.due_s.is_some_and(|d| now >= d) {
                        self.faults[k].fired = true;
                        let detail = format!("{arm} grip now holds {hold_n:.1} N");
                        if hold_n <= 0.0 {
                            self.lose_rope(arm, "injected fault: grasp_slip");
                        } else {
                            self.crane.set_capacity(arm, hold_n);
                        }
                        self.push_event(SimEvent::Fault {
                            time_s: now,
                            kind: "grasp_slip".into(),
                            detail,
                        });
                    }
                }
                Fault::RopeLost { arm, at_s } => {
                    if now >= at_s {
                        self.faults[k].fired = true;
                        let arms: Vec<ArmId> = match arm {
                            Some(a) => vec![a],
                            None => ArmId::BOTH.to_vec(),
                        };
                        for a in arms {
                            self.lose_rope(a, "injected fault: rope_lost");
                        }
                        self.push_event(SimEvent::Fault {
                            time_s: now,
                            kind: "rope_lost".into(),
                            detail: arm
                                .map_or("both grippers".to_owned(), |a| format!("{a} gripper")),
                        });
                    }
                }
                Fault::ProtectiveStop { arm, at_s } => {
                    if now >= at_s {
                        self.faults[k].fired = true;
                        self.stopped[arm.index()] = true;
                        self.arms[arm.index()].stop(Some("protective stop".into()));
                        self.push_event(SimEvent::Fault {
                            time_s: now,
                            kind: "protective_stop".into(),
                            detail: format!("{arm} arm"),
                        });
                    }
                }
                // Fire on their own triggers (trajectory start, camera frames).
                Fault::MotionFail { .. }
                | Fault::CameraOutliers { .. }
                | Fault::CameraNoise { .. } => {}
            }
        }
    }

    fn lose_rope(&mut self, arm: ArmId, reason: &str) {
        if self.crane.grip(arm).is_some() {
            self.crane.release(arm);
            self.grippers[arm.index()].lose_object();
            self.push_event(SimEvent::RopeReleased {
                time_s: self.time_s(),
                arm,
                reason: reason.to_owned(),
            });
        }
    }

    fn on_grasp(&mut self, arm: ArmId, now: f64) {
        self.grasps[arm.index()] += 1;
        let n = self.grasps[arm.index()];
        for fs in &mut self.faults {
            if let Fault::GraspSlip {
                arm: a,
                grasp,
                after_s,
                ..
            } = fs.fault
                && a == arm
                && grasp == n
                && !fs.fired
            {
                fs.due_s = Some(now + after_s);
            }
        }
    }

    /// One fixed physics step.
    fn step_once(&mut self) {
        let dt = self.cfg.physics.dt;
        let next = (self.steps + 1) as f64 * dt;
        self.fire_faults(next);
        for i in 0..2 {
            if !self.stopped[i] {
                self.arms[i].update(next);
            }
        }
        // Hands and links at the end of the step (kinematic targets).
        self.steps += 1;
        self.update_kinematics(false);

        // Grippers: the rope between closing fingers stops them and is held.
        let line = self.pulling_rope();
        for arm in ArmId::BOTH {
            let i = arm.index();
            let closing =
                self.grippers[i].moving && self.grippers[i].target < self.grippers[i].width;
            let contact = if closing && self.crane.grip(arm).is_none() {
                self.rope_between_fingers(arm, &line)
            } else {
                None
            };
            if self.grippers[i].step(dt, contact.map(|c| c.0))
                && let Some((_, sigma)) = contact
            {
                let capacity = 2.0 * self.cfg.crane.grip_friction * self.grippers[i].force_n;
                self.crane.attach(arm, sigma, capacity);
                self.on_grasp(arm, next);
            }
        }

        // The rope for the plate's current pose and the hands' new positions.
        let pose = self.world.plate_pose();
        let anchors = self.geometry.world_anchors(&pose);
        let load_before = self.crane.hook().tension;
        let out = self.crane.step(&anchors, &self.hand_points());
        for arm in &out.slipped {
            if !self
                .events
                .iter()
                .rev()
                .take(4)
                .any(|e| matches!(e, SimEvent::GraspSlip { arm: a, .. } if a == arm))
            {
                self.push_event(SimEvent::GraspSlip {
                    time_s: next,
                    arm: *arm,
                });
            }
        }
        for &arm in &out.lost {
            self.grippers[arm.index()].lose_object();
            self.push_event(SimEvent::RopeReleased {
                time_s: next,
                arm,
                reason: "the rope's end ran out of the gripper".into(),
            });
        }
        if out.two_blocked
            && !self
                .events
                .iter()
                .any(|e| matches!(e, SimEvent::TwoBlock { .. }))
        {
            self.push_event(SimEvent::TwoBlock { time_s: next });
        }
        if out.anchor.is_some() || load_before < 0.5 {
            self.dropping = false;
        }
        if out.unheld_run_back && !self.dropping {
            self.dropping = true;
            let reason = if self.crane.grips().is_empty() {
                "no gripper holds the loaded rope".to_owned()
            } else {
                let arms: Vec<&str> = self.crane.grips().iter().map(|g| g.arm.name()).collect();
                format!(
                    "the loaded rope slides through the {} gripper",
                    arms.join(" and ")
                )
            };
            let tilt_deg = self.tilt.to_degrees();
            self.push_event(SimEvent::RopeDrop {
                time_s: next,
                tilt_deg,
                reason,
            });
        }
        self.rope_force =
            ArmId::BOTH.map(|a| out.hand_force[a.index()].unwrap_or_else(Vector3::zeros));

        // Bridle forces (and damping along taut legs) on the plate.
        let hook = *self.crane.hook();
        let mut forces = Vec::with_capacity(2);
        for (k, anchor) in anchors.iter().enumerate() {
            if hook.leg_tension[k] > 0.0 {
                let u = hook.leg_dir[k];
                let v = self.world.plate_point_velocity(anchor);
                let damping = -self.cfg.crane.damping * v.dot(&u);
                forces.push(((hook.leg_tension[k] + damping).max(0.0) * u, *anchor));
            }
        }
        self.world.set_plate_forces(&forces);

        for (a, b) in self.world.step() {
            self.record_contact(a, b, next);
            self.record_contact(b, a, next);
        }

        let pose = self.world.plate_pose();
        self.tilt = unwrap_near(self.tilt, raw_tilt(&pose));
        let s = &mut self.stats;
        for i in 0..2 {
            s.max_hand_force_n[i] = s.max_hand_force_n[i].max(self.rope_force[i].norm());
        }
        s.max_hook_tension_n = s.max_hook_tension_n.max(out.load_n);
        s.max_tilt_deg = s.max_tilt_deg.max(self.tilt.to_degrees());
    }

    fn record_contact(&mut self, link: Tag, other: Tag, time_s: f64) {
        if let (Tag::Link { arm, index }, Tag::Frame(_)) = (link, other)
            && self.mounted.contains(&(arm, index))
        {
            return;
        }
        let (arm, name) = match link {
            Tag::Link { arm, index } => (arm, self.model.colliders(arm)[index].name.clone()),
            // A pad on the plate is the push; on anything else it is a collision.
            Tag::Pad { arm, .. } if other != Tag::Plate => (arm, "fingertip".to_owned()),
            _ => return,
        };
        let touched = match other {
            Tag::Plate => Touched::Plate,
            Tag::Table => Touched::Table,
            Tag::Obstacle(_) => Touched::Obstacle,
            Tag::Frame(_) => Touched::Frame,
            Tag::Link { arm: a, .. } | Tag::Pad { arm: a, .. } if a != arm => Touched::OtherArm,
            _ => return,
        };
        self.push_event(SimEvent::ArmContact {
            time_s,
            arm,
            link: name,
            touched,
        });
    }

    /// Wrist force/torque of `arm` about its flange: the rope's pull on a holding hand plus
    /// the contact forces on its fingertip pads.
    pub fn wrist_wrench(&self, arm: ArmId) -> Wrench {
        let i = arm.index();
        let flange = Point3::from(self.flange[i].translation.vector);
        let tcp = Point3::from(self.tcp[i].translation.vector);
        let mut force = self.rope_force[i];
        let mut torque = (tcp - flange).cross(&self.rope_force[i]);
        for side in 0..2 {
            // Applied at the pad's centre: the pads are small next to the lever arm.
            let f = self.world.pad_contact(arm, side);
            let at = Point3::from(self.world.pad_pose(arm, side).translation.vector);
            force += f;
            torque += (at - flange).cross(&f);
        }
        Wrench { force, torque }
    }

    /// One camera frame of the scene as it is now.
    pub fn capture(&mut self) -> PointCloud {
        let now = self.time_s();
        let mut noise = FrameNoise {
            noise: self.cfg.camera.noise,
            dropout: self.cfg.camera.dropout,
            outliers: 0.0,
        };
        for fs in &mut self.faults {
            match fs.fault {
                Fault::CameraOutliers {
                    fraction,
                    from_s,
                    until_s,
                } if (from_s..=until_s).contains(&now) => {
                    noise.outliers = fraction;
                    fs.fired = true;
                }
                Fault::CameraNoise {
                    noise: n,
                    from_s,
                    until_s,
                } if (from_s..=until_s).contains(&now) => {
                    noise.noise = n;
                    fs.fired = true;
                }
                _ => {}
            }
        }
        let scene = self.scene();
        let points = scene.render(&self.cfg.layout.camera, noise, &mut self.rng);
        self.frames += 1;
        PointCloud {
            points,
            stamp_s: now,
        }
    }

    /// The shapes the camera sees, at their current poses.
    pub fn scene(&self) -> Scene {
        let mut scene = Scene::default();
        let t = &self.cfg.layout.table;
        scene.push(
            Cuboid::new(parry3d::math::Vector::new(
                0.5 * (t.x[1] - t.x[0]) as f32,
                0.5 * (t.y[1] - t.y[0]) as f32,
                0.5 * t.thickness as f32,
            )),
            convert::pose(&Isometry3::translation(
                0.5 * (t.x[0] + t.x[1]),
                0.5 * (t.y[0] + t.y[1]),
                t.top_z - 0.5 * t.thickness,
            )),
        );
        for o in &self.cfg.obstacles {
            scene.push(
                Cuboid::new(convert::vec(&(o.size * 0.5))),
                convert::pose(&Isometry3::translation(o.center.x, o.center.y, o.center.z)),
            );
        }
        scene.push(
            Cuboid::new(convert::vec(&self.geometry.half)),
            convert::pose(&self.world.plate_pose()),
        );
        let r = (0.5 * self.cfg.crane.rope_diameter) as f32;
        let capsule = |scene: &mut Scene, a: &Point3<f64>, b: &Point3<f64>| {
            if (b - a).norm() > 1e-6 {
                scene.push(
                    Capsule::new(convert::point(a), convert::point(b), r),
                    parry3d::math::Pose::IDENTITY,
                );
            }
        };
        let line = self.pulling_rope();
        for w in line.windows(2) {
            capsule(&mut scene, &w[0].0, &w[1].0);
        }
        let hook = self.crane.hook().hook;
        capsule(&mut scene, &self.cfg.layout.pulley_pin, &hook);
        capsule(
            &mut scene,
            &self.cfg.layout.pulley_pin,
            &self.cfg.layout.guide_sheave,
        );
        for a in self.geometry.world_anchors(&self.world.plate_pose()) {
            capsule(&mut scene, &hook, &a);
        }
        // The lower block, above the hook.
        scene.push(
            Cuboid::new(parry3d::math::Vector::new(0.03, 0.02, 0.05)),
            convert::pose(&Isometry3::translation(hook.x, hook.y, hook.z + 0.06)),
        );
        for (shape, pose) in self.model.frame() {
            push_shape(&mut scene, &shape, &pose);
        }
        let mut poses = Vec::new();
        for arm in ArmId::BOTH {
            let i = arm.index();
            if matches!(self.drives[i], HandDrive::Arm) {
                let width = self.grippers[i].width;
                self.model
                    .link_poses(arm, &self.arms[i].q, width, &mut poses);
                for (c, pose) in self.model.colliders(arm).iter().zip(&poses) {
                    push_shape(&mut scene, &c.shape, pose);
                }
            }
            for side in 0..2 {
                let pad = self.world.pad_pose(arm, side);
                scene.push(
                    Cuboid::new(convert::vec(&self.model.pad_half_extents())),
                    convert::pose(&pad),
                );
            }
        }
        scene
    }
}

/// Add an arm or frame primitive at world `pose` to the camera's scene.
fn push_shape(scene: &mut Scene, shape: &LinkShape, pose: &Isometry3<f64>) {
    let p = convert::pose(pose);
    match *shape {
        LinkShape::Capsule { a, b, radius } => scene.push(
            Capsule::new(convert::point(&a), convert::point(&b), radius as f32),
            p,
        ),
        LinkShape::Cuboid { half } => scene.push(Cuboid::new(convert::vec(&half)), p),
        LinkShape::Cylinder {
            radius,
            half_length,
        } => {
            // parry's cylinders lie along y; the model's along z.
            let along_z = Isometry3::rotation(Vector3::x() * std::f64::consts::FRAC_PI_2);
            scene.push(
                Cylinder::new(half_length as f32, radius as f32),
                convert::pose(&(pose * along_z)),
            );
        }
        LinkShape::Ball { radius } => scene.push(Ball::new(radius as f32), p),
    }
}
