//! The pushing arm along a tumbling plan, and the holding arm's rope along the same clock.
//!
//! The fingertip is the closed 2F-85's pad tips. A candidate pushing point is reachable when
//! some tool orientation within [`MAX_TILT_DEG`] of the face's inward normal puts the deepest
//! pad-tip corner on the point (pressed [`PRESS_DEPTH`] into the face) with collision-free IK:
//! only the pads may touch the plate. Along the chosen sequence the orientation is kept in the
//! plate's frame and the configuration nearest to the previous instant's is taken, so the arm
//! does not switch IK branch while it pushes.

use std::collections::HashMap;

use hoist_robot::ik::{joint_distance_sq, wrap_near};
use hoist_robot::ur3e::within_limits;
use hoist_robot::{ArmId, Body, Joints, PlanningScene, Robot};
use nalgebra::{
    Isometry3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector2, Vector3,
};

use super::cartesian::{MAX_SAMPLE_JUMP, ik_near};
use crate::support::{PlateKnowledge, SkillError};
use crate::tumbling::optimiser::{PlatePose, PushCandidate, RopeAction, TumblePlan};

/// How far the pad tip is commanded into the face (m): it keeps contact in the simulator's
/// contact model and on a real, slightly compliant plate.
pub const PRESS_DEPTH: f64 = 0.0005;
/// In the rope-held-only instants the rope, not the push, places the plate: the fingertip trails
/// this far (m) behind the face so that it does not fight the rope.
pub const TRAIL: f64 = 0.003;
/// The reach check keeps the tip this far (m) short of the face.
const CHECK_GAP: f64 = 0.001;
/// Largest angle (deg) between the tool's approach axis and the face's inward normal.
pub const MAX_TILT_DEG: f64 = 65.0;
/// Largest joint change (rad) between the configurations of two consecutive instants.
const MAX_KEY_CHANGE: f64 = 0.6;
/// Sub-steps of the push trajectory per planned instant.
pub const SUBSTEPS: usize = 10;

/// The pad-tip corners of the closed gripper in the TCP frame (m).
#[derive(Clone, Debug)]
pub struct Fingertip {
    corners: Vec<Vector3<f64>>,
}

impl Fingertip {
    pub fn new(robot: &Robot, arm: ArmId) -> Fingertip {
        let q = robot.layout().home[arm.index()];
        let tcp = robot.tcp_pose(arm, &q);
        let mut corners = Vec::new();
        if let Some(hoist_robot::Primitive::Box { half_extents: h }) =
            robot.fingertip_shape(arm).map(|s| s.primitive)
        {
            for pad in robot.fingertip_poses(arm, &q, 0.0) {
                for sx in [-1.0, 1.0] {
                    for sy in [-1.0, 1.0] {
                        let c = pad * Point3::new(sx * h.x, sy * h.y, h.z);
                        corners.push((tcp.inverse() * c).coords);
                    }
                }
            }
        }
        if corners.is_empty() {
            corners.push(Vector3::new(0.0, 0.0, 0.02));
        }
        Fingertip { corners }
    }

    /// The TCP pose with orientation `rot` whose deepest tip corner along `press` lies `depth`
    /// beyond `contact`.
    pub fn tcp_for(
        &self,
        rot: &UnitQuaternion<f64>,
        contact: &Point3<f64>,
        press: &Vector3<f64>,
        depth: f64,
    ) -> Isometry3<f64> {
        let deepest = self
            .corners
            .iter()
            .map(|c| rot * c)
            .max_by(|a, b| a.dot(press).total_cmp(&b.dot(press)))
            .expect("corners");
        let origin = contact + press * depth - deepest;
        Isometry3::from_parts(Translation3::from(origin.coords), *rot)
    }
}

/// Tool orientations to try for a press direction: the approach along it, then tilted about the
/// pivot-edge axis and the face tangent up to [`MAX_TILT_DEG`], each with 12 rolls.
pub fn orientations(press: &Vector3<f64>, edge: &Vector3<f64>) -> Vec<UnitQuaternion<f64>> {
    let mut out = Vec::new();
    let tangent = press.cross(edge).normalize();
    for tilt in [0.0f64, 20.0, 35.0, 50.0, MAX_TILT_DEG] {
        let axes: &[Vector3<f64>] = if tilt == 0.0 {
            &[Vector3::x()]
        } else {
            &[*edge, -edge, tangent, -tangent]
        };
        for axis in axes {
            let z =
                Rotation3::from_axis_angle(&Unit::new_normalize(*axis), tilt.to_radians()) * press;
            let x0 = z
                .cross(edge)
                .try_normalize(1e-6)
                .unwrap_or_else(|| z.cross(&Vector3::z()).normalize());
            for k in 0..12 {
                let roll = Rotation3::from_axis_angle(
                    &Unit::new_normalize(z),
                    k as f64 * 30f64.to_radians(),
                );
                let x = roll * x0;
                let y = z.cross(&x);
                out.push(UnitQuaternion::from_rotation_matrix(
                    &Rotation3::from_basis_unchecked(&[x, y, z]),
                ));
            }
        }
    }
    out
}

/// One reachable pushing configuration.
#[derive(Clone, Copy, Debug)]
pub struct PushPose {
    pub q: Joints,
    /// Tool orientation in the plate's body frame.
    pub in_plate: UnitQuaternion<f64>,
}

/// The pushing arm's kinematic check, for [`crate::tumbling::optimiser::TumblePlanner::plan_checked`].
pub struct PushReach {
    pub arm: ArmId,
    scene: PlanningScene,
    plate: PlateKnowledge,
    tip: Fingertip,
    seed: Joints,
    /// The pushing points are this far (m) from the tumbling plane along the pivot edge, toward
    /// the robot: the plane through the plate's middle may be out of the arm's reach.
    pub along: f64,
    /// Configurations found per (step, candidate).
    pub found: HashMap<(usize, usize), Vec<PushPose>>,
}

impl PushReach {
    /// `scene` has the other arm where it is; the pushing arm's gripper is set closed.
    pub fn new(mut scene: PlanningScene, arm: ArmId, plate: PlateKnowledge, seed: Joints) -> Self {
        scene.set_gripper_width(arm, 0.0);
        let tip = Fingertip::new(scene.robot(), arm);
        PushReach {
            arm,
            scene,
            plate,
            tip,
            seed,
            along: 0.0,
            found: HashMap::new(),
        }
    }

    fn set_plate(&mut self, tilt: f64) {
        self.scene.set_plate(Some(self.plate.box_at(tilt)));
    }

    /// The offset from the tumbling plane along the pivot edge `edge`, toward the robot (−x).
    fn offset(&self, edge: &Vector3<f64>) -> Vector3<f64> {
        let e = if edge.x > 0.0 { -edge } else { *edge };
        e * self.along
    }

    /// Reachable configurations pushing at `c` (at most `cap`, nearest to `seed` among those).
    fn poses_at(&mut self, c: &PushCandidate, cap: usize, seed: &Joints) -> Vec<PushPose> {
        self.set_plate(c.tilt);
        let edge = c.plate_pose.rotation * Vector3::z();
        let point = c.point + self.offset(&edge);
        let mut poses = Vec::new();
        for rot in orientations(&c.press_direction, &edge) {
            // Checked with the tip just short of the face, so that any contact is a collision
            // (one boolean query); the push itself presses PRESS_DEPTH in, pads only.
            let tcp = self
                .tip
                .tcp_for(&rot, &point, &c.press_direction, -CHECK_GAP);
            for s in self.scene.robot().ik_tcp(self.arm, &tcp).iter() {
                let q = wrap_near(&s.q, seed);
                if within_limits(&q, 0.0) && !self.scene.collides(self.arm, &q) {
                    poses.push(PushPose {
                        q,
                        in_plate: c.plate_pose.rotation.inverse() * rot,
                    });
                }
            }
            if poses.len() >= cap {
                break;
            }
        }
        poses
    }

    /// Whether `c` can be pushed; keeps the configurations found.
    pub fn check(&mut self, c: &PushCandidate) -> bool {
        let seed = self.seed;
        let poses = self.poses_at(c, 8, &seed);
        let ok = !poses.is_empty();
        self.found.insert((c.step, c.candidate), poses);
        ok
    }

    /// The push as configurations at every sub-step, continuous in joint space: per instant the
    /// reachable configuration nearest to the previous one (the first nearest to `seed`), and in
    /// between the tool kept in the plate's frame while tilt and face point are interpolated.
    /// Returns `(time s, q)` from the first instant, `dt` apart per instant.
    pub fn push_samples(&mut self, plan: &TumblePlan) -> Result<Vec<(f64, Joints)>, SkillError> {
        let mut keys: Vec<PushPose> = Vec::with_capacity(plan.instants.len());
        let mut prev = self.seed;
        let nearest = |poses: &[PushPose], prev: &Joints| {
            poses
                .iter()
                .map(|p| PushPose {
                    q: wrap_near(&p.q, prev),
                    in_plate: p.in_plate,
                })
                .min_by(|a, b| {
                    joint_distance_sq(&a.q, prev).total_cmp(&joint_distance_sq(&b.q, prev))
                })
        };
        for p in &plan.instants {
            let poses = self
                .found
                .get(&(p.step, p.candidate))
                .ok_or_else(|| SkillError::Input(format!("instant {} was not checked", p.step)))?
                .clone();
            let mut best = nearest(&poses, &prev).ok_or_else(|| {
                SkillError::Input(format!("no configuration for instant {}", p.step))
            })?;
            if p.step > 0 && max_change(&best.q, &prev) > MAX_KEY_CHANGE {
                // The few configurations kept by the check are on another branch: search all.
                let c = PushCandidate {
                    step: p.step,
                    tilt: p.tilt,
                    point: p.point_world,
                    press_direction: p.press_direction,
                    plate_pose: p.plate_pose,
                    candidate: p.candidate,
                    face_u: p.face_u,
                };
                let all = self.poses_at(&c, usize::MAX, &prev);
                if let Some(b) = nearest(&all, &prev) {
                    best = b;
                }
                if max_change(&best.q, &prev) > MAX_KEY_CHANGE {
                    return Err(SkillError::PushBranchJump {
                        arm: self.arm,
                        change_rad: max_change(&best.q, &prev),
                        step: p.step,
                    });
                }
            }
            prev = best.q;
            keys.push(best);
        }
        let dt = plan.settings.dt;
        // A configuration with the tool at `in_plate` on the face point `u` at `tilt`, nearest
        // to `seed` (the seed itself if the IK jumps).
        let at = |tilt: f64, u: f64, in_plate: &UnitQuaternion<f64>, depth: f64, seed: &Joints| {
            let pose = PlatePose::new(&plan.plate, tilt);
            let plate_pose = plan.site.plate_pose(&pose);
            let press = plan.site.dir_to_world(&pose.face_normal_in());
            let edge = plate_pose.rotation * Vector3::z();
            let contact =
                plan.site.to_world(&pose.to_plane(&Vector2::new(u, 0.0))) + self.offset(&edge);
            let rot = plate_pose.rotation * in_plate;
            let tcp = self.tip.tcp_for(&rot, &contact, &press, depth);
            ik_near(self.scene.robot(), self.arm, &tcp, seed, MAX_SAMPLE_JUMP)
        };
        let depth = |rope: RopeAction| {
            if rope == RopeAction::HoldOnly {
                -TRAIL
            } else {
                PRESS_DEPTH
            }
        };
        let p0 = &plan.instants[0];
        let q0 = at(
            p0.tilt,
            p0.face_u,
            &keys[0].in_plate,
            depth(p0.rope),
            &keys[0].q,
        )
        .unwrap_or(keys[0].q);
        let mut out = vec![(0.0, q0)];
        let mut tilts = vec![p0.tilt];
        for i in 1..plan.instants.len() {
            let (a, b) = (&plan.instants[i - 1], &plan.instants[i]);
            for k in 1..=SUBSTEPS {
                let s = k as f64 / SUBSTEPS as f64;
                let t = (i as f64 - 1.0 + s) * dt;
                let last = out.last().expect("first sample").1;
                let tilt = a.tilt + s * (b.tilt - a.tilt);
                let u = a.face_u + s * (b.face_u - a.face_u);
                let in_plate = keys[i - 1].in_plate.slerp(&keys[i].in_plate, s);
                let q = at(tilt, u, &in_plate, depth(b.rope), &last).unwrap_or_else(|| {
                    // Fall back to the joint-space blend of the two instants.
                    let qb = wrap_near(&keys[i].q, &keys[i - 1].q);
                    std::array::from_fn(|j| keys[i - 1].q[j] + s * (qb[j] - keys[i - 1].q[j]))
                });
                out.push((t, q));
                tilts.push(tilt);
            }
        }
        // Between the checked instants too, only the pads may touch the plate.
        for (&(t, q), &tilt) in out.iter().zip(&tilts) {
            self.set_plate(tilt);
            if let Some(c) = self.touch_besides_pads(&q) {
                return Err(SkillError::PushTouch {
                    arm: self.arm,
                    link: c.link.to_string(),
                    other: format!("{:?}", c.other),
                    at_s: t,
                    tilt_deg: tilt.to_degrees(),
                });
            }
        }
        Ok(out)
    }

    /// A collision of the pushing arm at `q` other than its pads on the plate.
    fn touch_besides_pads(&self, q: &Joints) -> Option<hoist_robot::Collision> {
        self.scene
            .collisions(self.arm, q)
            .into_iter()
            .find(|c| !(c.other == Body::Plate && c.link.ends_with("_pad")))
    }

    /// The TCP pose of the first instant's configuration.
    pub fn tcp(&self, q: &Joints) -> Isometry3<f64> {
        self.scene.robot().tcp_pose(self.arm, q)
    }
}

/// The holding arm's rope along the push: at each instant t_i the rope is just taut with the
/// plate at the instant's tilt (s_i); in a hold-then-loosen instant it is given `slack` m of rope
/// by 35 % of the step (s_i′) and taken back by the next instant (hld). Returns (time s, rope
/// taken in since the start, m; negative means paid out).
pub fn rope_profile(plan: &TumblePlan, falls: f64, slack: f64) -> Vec<(f64, f64)> {
    let d0 = plan.instants[0].hook_to_pin;
    let taken = |d: f64| falls * (d0 - d);
    let dt = plan.settings.dt;
    let mut out = vec![(0.0, 0.0)];
    for i in 1..plan.instants.len() {
        let (a, b) = (&plan.instants[i - 1], &plan.instants[i]);
        let (sa, sb) = (taken(a.hook_to_pin), taken(b.hook_to_pin));
        let t0 = (i - 1) as f64 * dt;
        if a.rope == RopeAction::HoldThenLoosen {
            out.push((t0 + 0.35 * dt, sa + 0.35 * (sb - sa) - slack));
        }
        out.push((t0 + dt, sb));
    }
    out
}

/// The rope profile sampled every `period` s (linear between its points).
pub fn resample(profile: &[(f64, f64)], period: f64) -> Vec<(f64, f64)> {
    let end = profile.last().map_or(0.0, |p| p.0);
    let n = (end / period).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let t = (k as f64 * period).min(end);
            let i = profile
                .partition_point(|p| p.0 <= t)
                .clamp(1, profile.len() - 1);
            let (a, b) = (profile[i - 1], profile[i]);
            let s = if b.0 > a.0 {
                (t - a.0) / (b.0 - a.0)
            } else {
                1.0
            };
            (t, a.1 + s.clamp(0.0, 1.0) * (b.1 - a.1))
        })
        .collect()
}

/// How far the holding arm can follow `profile`: its TCP moved along the rope's line away from
/// the guide sheave by the rope taken in (toward it when paying out), orientation kept, each
/// configuration clear of the robot frame, the table, obstacles and itself in `scene` (the other
/// arm pushes elsewhere; the plate stands apart from the rope). Returns the configurations up to
/// the first it cannot reach, and why not (`None` if it follows the whole profile).
pub fn holder_reach(
    scene: &PlanningScene,
    arm: ArmId,
    q0: &Joints,
    guide: &Point3<f64>,
    profile: &[(f64, f64)],
) -> (Vec<(f64, Joints)>, Option<SkillError>) {
    let robot = scene.robot();
    let start = robot.tcp_pose(arm, q0);
    let away = (Point3::from(start.translation.vector) - guide).normalize();
    let mut out = Vec::with_capacity(profile.len());
    let mut prev = *q0;
    let fails = |s: f64, touch: Option<String>| SkillError::RopeOutOfReach {
        arm,
        rope_mm: s.abs() * 1e3,
        away: s >= 0.0,
        touch,
    };
    for &(t, s) in profile {
        let pose = Translation3::from(away * s) * start;
        let Some(q) = ik_near(robot, arm, &pose, &prev, MAX_SAMPLE_JUMP) else {
            return (out, Some(fails(s, None)));
        };
        if let Err(c) = scene.check_without_other_arm(arm, &q) {
            let why = format!("{} would touch {:?}", c.link, c.other);
            return (out, Some(fails(s, Some(why))));
        }
        out.push((t, q));
        prev = q;
    }
    (out, None)
}

fn max_change(a: &Joints, b: &Joints) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
