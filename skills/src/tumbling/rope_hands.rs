//! Hand over hand: one arm holds the loaded rope while the other takes it over, then moves it
//! along the straight line toward the guide sheave (paying rope out: the plate goes down) or
//! away from it (taking rope in). Each round is planned from the measured state and carried out
//! as [`Step`]s by the pulling executor, which keeps the invariant: the holder lets go only
//! once the taker holds.

use hoist_robot::ik::wrap_near;
use hoist_robot::{ArmId, Joints, PlanningScene, RrtConfig, rrt_connect, time_parameterize};
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, Unit, UnitQuaternion, Vector3};

use super::cartesian::{at_speed, ik_free_sorted, line_path, log_no_path, timed};
use crate::support::{SkillError, Step};

/// The gripper's opening while it approaches the rope (m).
pub const OPEN_WIDTH: f64 = 0.085;
/// A released hand backs off to where it is at least this clear of everything (m), if it can:
/// RRT-Connect's edges ask half its 20 mm resolution of clearance.
const OFF_CLEARANCE: f64 = 0.010;

/// Settings of the rounds.
#[derive(Clone, Copy, Debug)]
pub struct HandSettings {
    /// Hand speed along the rope (m/s).
    pub stroke_speed: f64,
    /// Longest stroke (m).
    pub max_stroke: f64,
    /// Shortest stroke worth a round (m).
    pub min_stroke: f64,
    /// The approach: this far back from the grasp along the approach axis (m).
    pub approach: f64,
    /// Joint speed scale of transfer motions.
    pub speed_scale: f64,
    /// RRT-Connect seed.
    pub seed: u64,
}

impl Default for HandSettings {
    fn default() -> Self {
        HandSettings {
            stroke_speed: 0.06,
            max_stroke: 0.40,
            min_stroke: 0.05,
            approach: 0.08,
            speed_scale: 0.5,
            seed: 1,
        }
    }
}

/// Grasp poses on a rope running along `axis` through `point`: the approach perpendicular to the
/// rope from 16 directions, the rope across the pads (along the tool's y), both ways round.
pub fn rope_grasps(point: &Point3<f64>, axis: &Vector3<f64>) -> Vec<Isometry3<f64>> {
    let y0 = axis.normalize();
    let side = if y0.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let z0 = y0.cross(&side).normalize();
    let mut out = Vec::new();
    for k in 0..16 {
        let z =
            Rotation3::from_axis_angle(&Unit::new_normalize(y0), k as f64 * 22.5f64.to_radians())
                * z0;
        for y in [y0, -y0] {
            let x = y.cross(&z);
            out.push(Isometry3::from_parts(
                Translation3::from(point.coords),
                UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z])),
            ));
        }
    }
    out
}

/// A planned take-over: the taker's approach, grasp, the holder's release and back-off.
pub struct TakeOver {
    pub steps: Vec<Step>,
    /// The [`Then`] score of the grasp (0 without one).
    pub score: f64,
}

/// What the taker does after a take-over, by which its grasp is chosen: a score of the scene
/// the take-over leaves (the taker on the rope, the holder backed off), `None` if the grasp will
/// not do. The highest score is tried first.
pub type Then<'a> = &'a dyn Fn(&PlanningScene) -> Option<f64>;

/// A [`Then`] scoring a grasp by the stroke the taker can then make toward (`feed`) or away
/// from the guide sheave.
pub fn then_stroke(
    guide: Point3<f64>,
    feed: bool,
    s: HandSettings,
    taker: ArmId,
) -> impl Fn(&PlanningScene) -> Option<f64> {
    move |scene: &PlanningScene| Some(stroke_path(scene, taker, &guide, feed, &s).1)
}

/// A grasp that passed the cheap checks (IK, the straight approach, the holder's back-off).
struct Candidate {
    q_pre: Joints,
    onto: Vec<Joints>,
    off: Vec<Joints>,
    /// The back-off needs one of the last resorts.
    off_late: bool,
    score: f64,
}

/// Plan `taker` taking the rope over from `holder` at `point` (rope along `axis` there): RRT to
/// the pre-grasp pose, straight onto the rope, close, then the holder opens and backs off along
/// its approach axis. `scene` has both arms where they are and the plate. With `then`, of the
/// feasible grasps the one it scores highest is tried first.
// Why one function of this length: the grasp search and its failure counts are one loop whose
// tallies make the reason; the back-off and the steps are helpers below.
pub fn take_over(
    scene: &PlanningScene,
    taker: ArmId,
    point: &Point3<f64>,
    axis: &Vector3<f64>,
    s: &HandSettings,
    then: Option<Then<'_>>,
) -> Result<TakeOver, SkillError> {
    const MAX_TRIED: usize = 40;
    let holder = taker.other();
    let robot = scene.robot().clone();
    let q_taker = *scene.joints(taker);
    let q_holder = *scene.joints(holder);
    let mut open_scene = scene.clone();
    open_scene.set_gripper_width(taker, OPEN_WIDTH);
    let h_pose = robot.tcp_pose(holder, &q_holder);
    // Approaching from the robot's side (+x) first: backing off then moves the hand toward the
    // robot, away from the plate.
    let mut grasps = rope_grasps(point, axis);
    grasps.sort_by(|a, b| {
        let ax = (a.rotation * Vector3::z()).x;
        let bx = (b.rotation * Vector3::z()).x;
        bx.total_cmp(&ax)
    });
    let mut candidates = Vec::new();
    let (mut tried, mut blocked_onto, mut blocked_off, mut rejected) = (0, 0, 0, 0);
    'grasps: for grasp in grasps {
        let back = grasp * Translation3::new(0.0, 0.0, -s.approach);
        for q_pre in ik_free_sorted(&open_scene, taker, &back, &q_taker) {
            tried += 1;
            if tried > MAX_TRIED {
                break 'grasps;
            }
            // Straight onto the rope.
            let (onto, covered) = line_path(
                &open_scene,
                taker,
                &q_pre,
                &back,
                &(grasp.rotation * Vector3::z()),
                s.approach,
                0.01,
            );
            if covered < s.approach - 1e-6 {
                blocked_onto += 1;
                continue;
            }
            let q_grasp = *onto.last().expect("q_pre");
            // The holder's back-off, with the taker on the rope: back along its approach axis,
            // else toward the robot, down, and at the edge of its reach toward its base, its own
            // side or up (grasps that need those come last).
            let mut held = open_scene.clone();
            held.set_joints(taker, q_grasp);
            held.set_gripper_width(holder, OPEN_WIDTH);
            let off = holder_back_off(&held, holder, &q_holder, &h_pose);
            let Some((off_dir, off)) = off else {
                blocked_off += 1;
                continue;
            };
            let score = match then {
                None => 0.0,
                Some(then) => {
                    held.set_joints(holder, *off.last().expect("q_holder"));
                    held.set_gripper_width(taker, scene.gripper_width(holder));
                    match then(&held) {
                        Some(v) => v,
                        None => {
                            rejected += 1;
                            continue;
                        }
                    }
                }
            };
            candidates.push(Candidate {
                q_pre,
                onto,
                off,
                off_late: off_dir >= 3,
                score,
            });
        }
    }
    let at = format!(
        "({:.0}, {:.0}, {:.0}) mm",
        point.x * 1e3,
        point.y * 1e3,
        point.z * 1e3
    );
    if candidates.is_empty() {
        tracing::debug!(
            target: "hoist_skills",
            "take-over by the {taker} arm at {at}: {tried} pre-grasp configurations, {blocked_onto} \
             could not move onto the rope, for {blocked_off} the holder could not back off, \
             {rejected} would not do for what follows"
        );
        let why = if tried > MAX_TRIED {
            format!("no approach onto the rope at {at} plans ({MAX_TRIED} tried)")
        } else if rejected > 0 {
            format!("of the grasps of the rope at {at}, none suits what follows ({rejected} tried)")
        } else {
            format!("no collision-free grasp of the rope at {at}")
        };
        return Err(SkillError::RopeHand { arm: taker, why });
    }
    // Stable: among equal scores the approach order above stands.
    candidates.sort_by(|a, b| {
        b.score
            .total_cmp(&a.score)
            .then(a.off_late.cmp(&b.off_late))
    });
    let config = RrtConfig {
        seed: s.seed,
        // An iteration budget, not a time limit: the run stays reproducible.
        max_iterations: 6000,
        ..RrtConfig::default()
    };
    for c in candidates {
        let path = match rrt_connect(&open_scene, taker, &q_taker, &c.q_pre, &config) {
            Ok(p) => p,
            Err(e) => {
                let what = format!("take-over by the {taker} arm at {at}");
                log_no_path(&open_scene, taker, &q_taker, &c.q_pre, &what, &e);
                continue;
            }
        };
        let Ok(transfer) = time_parameterize(&path, s.speed_scale) else {
            continue;
        };
        let Ok(onto) = timed(&at_speed(&c.onto, 0.01, 0.05), 1.0) else {
            continue;
        };
        let Ok(away) = timed(&at_speed(&c.off, 0.01, 0.08), 1.0) else {
            continue;
        };
        let opened = scene.gripper_width(taker) >= OPEN_WIDTH - 0.005;
        let steps = take_over_steps(taker, opened, transfer, onto, away);
        return Ok(TakeOver {
            steps,
            score: c.score,
        });
    }
    Err(SkillError::RopeHand {
        arm: taker,
        why: format!("no collision-free path to a grasp of the rope at {at}"),
    })
}

/// The holder's back-off with the taker on the rope, 50–100 mm: back along its approach axis,
/// else toward the robot, down, and at the edge of its reach toward its base, its own side or up
/// (the index says which; grasps that need the last three come last). Of those that go 50 mm,
/// the first that ends clear of everything by the planner's edge clearance: an arm left closer
/// has a hard time moving off again.
fn holder_back_off(
    held: &PlanningScene,
    holder: ArmId,
    q_holder: &Joints,
    h_pose: &Isometry3<f64>,
) -> Option<(usize, Vec<Joints>)> {
    let robot = held.robot();
    let own_side = Vector3::y() * robot.base(holder).translation.y.signum();
    let to_base = robot.base(holder).translation.vector - h_pose.translation.vector;
    let mut offs = [
        h_pose.rotation * -Vector3::z(),
        -Vector3::x(),
        -Vector3::z(),
        to_base.normalize(),
        own_side,
        Vector3::z(),
    ]
    .into_iter()
    .enumerate()
    .map(|(k, d)| (k, line_path(held, holder, q_holder, h_pose, &d, 0.10, 0.01)))
    .filter(|(_, (_, len))| *len >= 0.05);
    let first = offs.next();
    let clear = |(_, (path, _)): &(usize, (Vec<Joints>, f64))| {
        let end = path.last().expect("q_holder");
        held.clearance(holder, end).distance >= OFF_CLEARANCE
    };
    let off = match first {
        Some(f) if !clear(&f) => offs.find(clear).or(Some(f)),
        f => f,
    };
    off.map(|(k, (path, _))| (k, path))
}

/// The steps of a take-over: open if needed, approach, onto the rope, close, verify, then the
/// holder lets go (only once the taker holds) and backs off.
fn take_over_steps(
    taker: ArmId,
    opened: bool,
    transfer: hoist_robot::JointTrajectory,
    onto: hoist_robot::JointTrajectory,
    away: hoist_robot::JointTrajectory,
) -> Vec<Step> {
    let holder = taker.other();
    let mut steps = Vec::new();
    if !opened {
        steps.push(Step::Open(taker));
    }
    steps.extend([
        Step::Move {
            arm: taker,
            what: "approach to the rope",
            trajectory: transfer,
            pull: false,
        },
        Step::Move {
            arm: taker,
            what: "move onto the rope",
            trajectory: onto,
            pull: false,
        },
        Step::Close(taker),
        Step::Settle(0.2),
        Step::VerifyHold(taker, "after closing on the rope"),
        Step::Release {
            arm: holder,
            keeper: taker,
        },
        Step::Move {
            arm: holder,
            what: "back-off from the rope",
            trajectory: away,
            pull: false,
        },
    ]);
    steps
}

/// A stroke of the holding arm along the rope's line: toward the guide sheave (`feed`, paying
/// rope out) or away from it, as far as it goes up to `s.max_stroke`.
pub struct Stroke {
    pub step: Step,
    pub length: f64,
    pub end_q: Joints,
}

/// The joint path of a stroke of `arm` from where it is along the line to (`feed`) or from the
/// guide sheave, as far as it goes up to `s.max_stroke`, and its length (m). A stroke stopped
/// by the arm's reach ends 80 mm short of it, so that the hand can still back off the rope at
/// the next hand-over.
pub fn stroke_path(
    scene: &PlanningScene,
    arm: ArmId,
    guide: &Point3<f64>,
    feed: bool,
    s: &HandSettings,
) -> (Vec<Joints>, f64) {
    let q0 = *scene.joints(arm);
    let pose = scene.robot().tcp_pose(arm, &q0);
    let hand = Point3::from(pose.translation.vector);
    let toward = (guide - hand).normalize();
    let dir = if feed { toward } else { -toward };
    let (mut path, mut length) = line_path(scene, arm, &q0, &pose, &dir, s.max_stroke, 0.01);
    if length < s.max_stroke - 1e-6 && path.len() > 9 {
        path.truncate(path.len() - 8);
        length -= 0.08;
    }
    (path, length)
}

/// Plan a stroke (see [`stroke_path`]) as a timed step; fails if it would be shorter than
/// `s.min_stroke`.
pub fn stroke(
    scene: &PlanningScene,
    arm: ArmId,
    guide: &Point3<f64>,
    feed: bool,
    s: &HandSettings,
) -> Result<Stroke, SkillError> {
    let q0 = *scene.joints(arm);
    let (path, length) = stroke_path(scene, arm, guide, feed, s);
    if length < s.min_stroke {
        return Err(SkillError::ShortStroke {
            arm,
            length_mm: length * 1e3,
            toward: feed,
        });
    }
    let trajectory = timed(&at_speed(&path, 0.01, s.stroke_speed), 1.0)?;
    Ok(Stroke {
        step: Step::Move {
            arm,
            what: if feed {
                "rope return stroke"
            } else {
                "rope take-in stroke"
            },
            trajectory,
            pull: !feed,
        },
        length,
        end_q: wrap_near(path.last().expect("q0"), &q0),
    })
}
