//! [`fit_plate`]: the plate's largest planar face found in a point cloud, and its tilt about
//! the pivot axis from that face's normal (paper §IV-E), optionally refined by fitting the
//! plate's box to all its points ([`PlateBox`]).
//!
//! # Algorithm
//! 1. Table: among the points within `table_tolerance` of the nominal table height, RANSAC for
//!    a plane within 10° of horizontal, refined by least squares; the nominal plane if fewer
//!    than `min_inliers` support it. Points less than `table_clearance` above it (and all
//!    below it) are dropped, and so are those outside `region` if one is given. A plate lying
//!    flat has its top face `w` (≥ 40 mm for the paper's plates) above the table, beyond the
//!    tolerance, so it is never taken for the table.
//! 2. Faces: up to `max_faces` planes in turn by RANSAC (one random point and two random
//!    neighbours 3–40 cm from it, adaptive count, least-squares refinement of every new best),
//!    the inliers of one removed before the next. A plane's score is its inliers minus twice
//!    the points in the shell from 1 to 3 inlier distances around it: a box face has an empty
//!    shell, a plane touching a curved arm link cuts a strip whose shell is as full as the
//!    strip. Each face keeps its main body (the largest cluster of its inliers along the pivot
//!    and then across it, gaps over 100 mm split), refitted. Planes less than 25 mm wide
//!    (10th–90th percentile) either way are lines (the rope, the bridle) and are dropped.
//! 3. The face and how to read it (`choose_face`): the best-scoring face whose normal is over
//!    60° from the pivot axis, read as a large face; or a face perpendicular to it that
//!    touches it along an edge and is wider across the pivot (the plate's large face next to
//!    an edge face). If a reference disagrees with that reading by more than its window (the
//!    hint, 45°; without a hint, the long axis of a side face, the faces perpendicular to the
//!    pivot axis, 20°), the best-scoring face that agrees read as a large face, or else read as
//!    an edge face (its angle ± 90°; only a face less than half as wide across the pivot as
//!    along it), is taken.
//! 4. Tilt: the angle from world +z to the face normal, both projected on the plane
//!    perpendicular to the pivot axis, right-handed about the axis.
//! 5. With a [`PlateBox`] (the plate's size and pivot edge), the tilt that best fits the box,
//!    turning about its pivot edge, to all points above the table (truncated least squares,
//!    1° grid then golden section) near the hint, or near each reading the face allows; with no
//!    face at all, over the whole range ([`SeenFace::Box`]).
//!
//! # Which face, and the tilt's branch
//! The camera may see the upper face or the lower one. Their normals are opposite, so their
//! angles differ by 180° and are equal modulo 180°: the tilt is taken modulo 180° and the seen
//! face need not be known. What is left is the choice among α + k·180°: without a hint the
//! tilt is put in [−10°, 170°) (a plate lying flat reads about 0°, not 179.9°; one past vertical
//! reads > 90°); with `tilt_hint` (the previous measurement) it is the value nearest the hint,
//! so a plate flipped onto the table reads about 180° when the hint is near 180°. With a model
//! and no hint the range is [−10°, 190°]: the box lies on one side of the pivot when flat and
//! on the other when flipped. The returned normal is the as-placed upper face's normal, the one
//! whose angle is the face's tilt.
//!
//! # Limits
//! Where the camera sees the large faces edge-on (the face's plane through the camera: about
//! 55° for the 300 mm plates and 61° for the 500 mm plywood from the default camera), only the
//! hooked edge's face (the plate's thickness wide) and the side faces are left for about ±8°.
//! Without a model the edge face's normal then gives the tilt to about a degree (0.8° for the
//! acrylic board, 1.3° for the plywood in the tests), only with a hint (without one it is read
//! as the large face, 90° off), and the 40 mm acrylic board may show no face of 30 points at
//! all. The box model brings every tilt from 0° to 125° under 0.5° in the tests, with or
//! without a hint. A planar face of clutter inside `region` larger than the plate's visible
//! one (a box obstacle) wins; curved links do not. Without a region, a room's walls win: give
//! one ([`Region::plate_sweep`]) wherever more than the table, the plate and the robot is seen.
//!
//! Why one file of this length: the stages above share their private types (raw planes, faces,
//! the face chooser) and tuned constants; split by stage, each part would need the others'
//! internals.

use nalgebra::{Point3, Unit, UnitQuaternion, Vector3};
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use hoist_robot::Layout;

use super::model::{ModelFit, PlateBox};
use crate::perception::error::PerceptionError;
use crate::perception::pca::PrincipalAxes;
use crate::perception::ransac::{finite_points, local_iterations, partner_near};

/// A plane through `point` with unit `normal`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    pub point: Point3<f64>,
    pub normal: Unit<Vector3<f64>>,
}

impl Plane {
    /// Signed distance of `p` along the normal (m).
    pub fn signed_distance(&self, p: &Point3<f64>) -> f64 {
        (p - self.point).dot(&self.normal)
    }
}

/// An axis-aligned box of the world (m).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Region {
    pub min: Point3<f64>,
    pub max: Point3<f64>,
}

impl Region {
    /// The space a plate can sweep while it turns about its pivot edge, grown by `margin`:
    /// for a pivot edge along world x with midpoint `pivot` on the table, the plate `l` long
    /// along it, `h` from it to the hooked edge, `w` thick, lying towards −y when flat (the
    /// default layout). Past vertical it rolls onto its other bottom edge, `w` further in +y.
    pub fn plate_sweep(pivot: &Point3<f64>, l: f64, h: f64, w: f64, margin: f64) -> Region {
        let reach = h.hypot(w);
        Region {
            min: Point3::new(
                pivot.x - 0.5 * l - margin,
                pivot.y - reach - margin,
                pivot.z,
            ),
            max: Point3::new(
                pivot.x + 0.5 * l + margin,
                pivot.y + w + reach + margin,
                pivot.z + reach + margin,
            ),
        }
    }

    pub fn contains(&self, p: &Point3<f64>) -> bool {
        (0..3).all(|i| p[i] >= self.min[i] && p[i] <= self.max[i])
    }
}

/// Settings of [`fit_plate`]. Lengths in m, angles in rad.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateFitParams {
    /// Nominal height of the table top (default 1.094 m).
    pub table_z: f64,
    /// The table plane is looked for among the points within this of `table_z`
    /// (default 20 mm, half the thinnest plate).
    pub table_tolerance: f64,
    /// Points less than this above the table are not the plate (default 10 mm).
    pub table_clearance: f64,
    /// The pivot axis' direction; the tilt is right-handed about it. Default −x: the default
    /// layout's pivot edge is the plate's +y edge and lifting the −y edge turns the plate
    /// about −x, so a lift reads positive (as the simulator measures it).
    pub pivot_axis: Unit<Vector3<f64>>,
    /// Only points in this box are the plate's, if given (the table is fitted on all points).
    pub region: Option<Region>,
    /// Inlier distance from a plane (default 6 mm, 3σ of 2 mm noise).
    pub distance_threshold: f64,
    /// Fewest inliers of a face (default 30).
    pub min_inliers: usize,
    /// Most faces extracted before choosing the largest (default 4).
    pub max_faces: usize,
    /// Most hypotheses per plane (default 1000).
    pub max_iterations: usize,
    /// Wanted probability of drawing a good hypothesis (default 0.999); stops early.
    pub confidence: f64,
    /// The previous tilt (rad), if known: picks the branch of the tilt and prefers faces that
    /// agree with it.
    pub tilt_hint: Option<f64>,
    /// The plate's box and pivot, if known: the tilt read from the face is then refined by
    /// fitting the box to all the plate's points (see [`PlateBox`]).
    pub model: Option<PlateBox>,
}

impl PlateFitParams {
    /// Defaults for `layout`: its table height.
    pub fn for_layout(layout: &Layout) -> Self {
        PlateFitParams {
            table_z: layout.table.top_z,
            ..PlateFitParams::default()
        }
    }

    fn validate(&self) -> Result<(), PerceptionError> {
        let bad = |field: &'static str, reason: &str| {
            Err(PerceptionError::InvalidParameter {
                field,
                reason: reason.to_owned(),
            })
        };
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if !self.table_z.is_finite() {
            return bad("table_z", "must be finite");
        }
        for (field, v) in [
            ("table_tolerance", self.table_tolerance),
            ("table_clearance", self.table_clearance),
            ("distance_threshold", self.distance_threshold),
        ] {
            if !positive(v) {
                return bad(field, "must be a positive length");
            }
        }
        let a = self.pivot_axis.into_inner();
        if !a.iter().all(|c| c.is_finite()) || (a.norm() - 1.0).abs() > 1e-6 {
            return bad("pivot_axis", "must be a finite unit vector");
        }
        if a.z.abs() > (80f64).to_radians().cos() {
            return bad("pivot_axis", "must be within 80° of horizontal");
        }
        if let Some(r) = self.region
            && !(0..3).all(|i| r.min[i].is_finite() && r.max[i].is_finite() && r.min[i] < r.max[i])
        {
            return bad("region", "min must be finite and below max on every axis");
        }
        if self.min_inliers < 3 {
            return bad("min_inliers", "must be at least 3");
        }
        if self.max_faces == 0 {
            return bad("max_faces", "must be at least 1");
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", "must be at least 1");
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            return bad("confidence", "must be in (0, 1)");
        }
        if self.tilt_hint.is_some_and(|h| !h.is_finite()) {
            return bad("tilt_hint", "must be finite");
        }
        if let Some(Err(reason)) = self.model.map(|m| m.validate()) {
            return bad("model", reason);
        }
        Ok(())
    }
}

impl Default for PlateFitParams {
    fn default() -> Self {
        PlateFitParams {
            table_z: Layout::default().table.top_z,
            table_tolerance: 0.02,
            table_clearance: 0.01,
            pivot_axis: -Vector3::x_axis(),
            region: None,
            distance_threshold: 0.006,
            min_inliers: 30,
            max_faces: 4,
            max_iterations: 1000,
            confidence: 0.999,
            tilt_hint: None,
            model: None,
        }
    }
}

/// Which of the plate's faces the tilt was read from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum SeenFace {
    /// One of the two large faces (either; they give the same tilt modulo 180°).
    Large,
    /// An edge face perpendicular to them (the hooked or pivot edge's face), read as the tilt
    /// ± 90°: only when a hint or a side face says which, and the large face is seen too
    /// obliquely to be found. Less accurate: an edge face is only the plate's thickness wide.
    Edge,
    /// No face: the tilt is the box model's fit alone, and `face` the model's upper large face
    /// at that tilt, `inliers` the points within the inlier distance of the box, `rms` the root
    /// of its mean truncated squared distance. Only with a [`PlateBox`].
    Box,
}

/// The plate as detected: its largest planar face and the tilt that face shows.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlateFit {
    /// The face: centroid of its inliers, and the as-placed upper face's unit normal (the one
    /// whose angle about the pivot axis is `tilt`).
    pub face: Plane,
    /// Which face the tilt was read from.
    pub seen: SeenFace,
    /// Points on the face.
    pub inliers: usize,
    /// RMS distance of those points from the plane (m).
    pub rms: f64,
    /// Rotation about the pivot axis from lying flat (rad); see the module documentation for
    /// its range. The box model's tilt when a model was given and fitted, else `face_tilt`.
    pub tilt: f64,
    /// The tilt read from the face alone (rad); `None` when no face was read (`seen` is
    /// [`SeenFace::Box`]).
    pub face_tilt: Option<f64>,
    /// The box model's fit, when a model was given.
    pub model: Option<ModelFit>,
    /// The face's extent along the pivot axis and across it (m).
    pub extent: [f64; 2],
    /// The fitted table plane (normal up).
    pub table: Plane,
    /// Points on the table plane (0 when the nominal plane was used).
    pub table_inliers: usize,
    /// Planes extracted before choosing.
    pub faces_found: usize,
    /// Points above the table that were searched.
    pub candidates: usize,
}

/// Lower end of the tilt's range without a hint.
const UNHINTED_MIN_TILT: f64 = -10.0 * std::f64::consts::PI / 180.0;
/// Upper end of the box model's tilt range without a hint.
const MODEL_MAX_TILT: f64 = 190.0 * std::f64::consts::PI / 180.0;
/// Half width of the box model's search around each reading of the face (rad).
const MODEL_WINDOW: f64 = 20.0 * std::f64::consts::PI / 180.0;
/// Faces whose normal is within 60° of the pivot axis do not show the tilt.
const SIDE_FACE_COS: f64 = 0.5;
/// The table's normal is within 10° of vertical.
const TABLE_NORMAL_COS: f64 = 0.984_807_753;
/// Readings within this of the hint agree with it (rad).
const HINT_WINDOW: f64 = std::f64::consts::FRAC_PI_4;
/// Readings within this of a side face's reading agree with it (rad).
const SIDE_WINDOW: f64 = 20.0 * std::f64::consts::PI / 180.0;
/// An edge face is less than this fraction as wide across the pivot as it is long along it.
const EDGE_ASPECT: f64 = 0.5;
/// A side face's normal is within 30° of the pivot axis.
const SIDE_FACE_AXIS_COS: f64 = 0.866;
/// A side face's long axis is read when it is this many times longer than wide (standard
/// deviations; a uniform h × w rectangle gives h / w).
const SIDE_ELONGATION: f64 = 2.5;
/// Gaps that split a face's inliers into separate bodies (m).
const FACE_GAP: f64 = 0.1;
/// A face narrower than this (10th to 90th percentile) in either direction is a line (the
/// rope, a link's silhouette).
const MIN_FACE_WIDTH: f64 = 0.025;
/// Planes tried beyond `max_faces`, for the narrow ones that are not faces.
const EXTRA_PLANES: usize = 3;
/// Faces after the first need this fraction of its inliers.
const MIN_FACE_FRACTION: f64 = 0.2;
/// Two faces are perpendicular when the cosine between their normals is below this (15°).
const PERPENDICULAR_COS: f64 = 0.26;
/// Two faces touch when points of one lie this close to the other's plane and bounds (m).
const TOUCH_DISTANCE: f64 = 0.03;
/// Outer radius of the shell around a plane, in inlier distances.
const SHELL: f64 = 3.0;
/// Weight of a shell point against an inlier in a plane's score.
const SHELL_WEIGHT: f64 = 2.0;
/// Distances between the points of a plane hypothesis (m).
const SAMPLE_DISTANCE: std::ops::RangeInclusive<f64> = 0.03..=0.4;

/// Fits the plate's largest planar face in `cloud` (world frame) and measures its tilt: see
/// the module documentation. The same cloud, parameters and `seed` give the same fit.
///
/// Fails with [`PerceptionError`] when the cloud is empty, too few points lie above the table,
/// no plane has enough inliers, every plane is a side face, or a parameter is out of range.
// Why one function of this length: the stages run in order, each on the previous one's
// result, with early exits that name the stage that failed.
pub fn fit_plate(
    cloud: &[Point3<f64>],
    params: &PlateFitParams,
    seed: u64,
) -> Result<PlateFit, PerceptionError> {
    params.validate()?;
    let finite = finite_points(cloud.iter());
    if finite.is_empty() {
        return Err(PerceptionError::EmptyCloud);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let (table, table_inliers) = fit_table(&finite, params, &mut rng);

    let mut cands: Vec<[f64; 3]> = finite
        .iter()
        .filter(|p| {
            table.signed_distance(&Point3::from(**p)) > params.table_clearance
                && params.region.is_none_or(|r| r.contains(&Point3::from(**p)))
        })
        .copied()
        .collect();
    let candidates = cands.len();
    let above = params.model.is_some().then(|| cands.clone());
    let describe = || match params.region {
        Some(r) => format!(
            "more than {:.0} mm above the table and inside x {:.0}..{:.0}, y {:.0}..{:.0}, z {:.0}..{:.0} mm",
            params.table_clearance * 1e3,
            r.min.x * 1e3,
            r.max.x * 1e3,
            r.min.y * 1e3,
            r.max.y * 1e3,
            r.min.z * 1e3,
            r.max.z * 1e3
        ),
        None => format!(
            "more than {:.0} mm above the table at z = {:.0} mm",
            params.table_clearance * 1e3,
            table.point.z * 1e3
        ),
    };
    if candidates == 0 {
        return Err(PerceptionError::NothingInRegion {
            object: "plate",
            total: finite.len(),
            region: describe(),
        });
    }
    if candidates < params.min_inliers {
        return Err(PerceptionError::TooFewPoints {
            object: "plate",
            found: candidates,
            needed: params.min_inliers,
            region: describe(),
        });
    }

    let mut faces: Vec<Face> = Vec::new();
    let (mut planes, mut largest) = (0, 0);
    // Later faces compete with the first only if they are not much smaller.
    let mut wanted = params.min_inliers;
    while faces.len() < params.max_faces
        && planes < params.max_faces + EXTRA_PLANES
        && cands.len() >= wanted
    {
        let (plane, count) = ransac_plane(&cands, params, wanted, None, &mut rng);
        largest = largest.max(count);
        let Some(plane) = plane.filter(|_| count >= wanted) else {
            break;
        };
        planes += 1;
        let face = Face::build(&cands, &plane, params);
        // A plane that is no face (a line's plane, scattered bits) gives up all its inliers.
        let raw = RawPlane::of(&plane);
        match face {
            Some(face) if face.members.len() >= params.min_inliers && face.is_wide() => {
                cands.retain(|p| !face.owns(p, params.distance_threshold, 0.0));
                if faces.is_empty() {
                    let fraction = MIN_FACE_FRACTION * face.members.len() as f64;
                    wanted = wanted.max(fraction.ceil() as usize);
                }
                faces.push(face);
            }
            _ => cands.retain(|p| raw.distance(p).abs() >= params.distance_threshold),
        }
    }
    let choice = if faces.is_empty() {
        Err(PerceptionError::NoPlateFace {
            candidates,
            planes,
            largest,
            needed: params.min_inliers,
            width_mm: MIN_FACE_WIDTH * 1e3,
        })
    } else {
        choose_face(&faces, params)
    };
    let boxed = params.model.zip(above.as_deref());
    let choice = match (choice, boxed) {
        (Ok(choice), _) => choice,
        // No face to read, but the box may still fit what is seen of the plate.
        (Err(e), Some((model, pts))) => {
            return box_only(&model, pts, params, table, table_inliers, candidates).ok_or(e);
        }
        (Err(e), None) => return Err(e),
    };
    let face = choice.face;
    let model = boxed.map(|(m, pts)| fit_model(&m, pts, &choice, params));
    let tilt = match model {
        Some(fit) if fit.explained >= params.min_inliers => fit.tilt,
        _ => choice.tilt,
    };
    // The large face's normal: the seen face's normal turned about the pivot axis by what
    // separates its angle from the tilt (a multiple of 90°).
    let raw = tilt_about_axis(&face.plane.normal, &params.pivot_axis).unwrap_or(choice.tilt);
    let quarter_turns = ((choice.tilt - raw) / std::f64::consts::FRAC_PI_2).round();
    let turn = UnitQuaternion::from_axis_angle(
        &params.pivot_axis,
        quarter_turns * std::f64::consts::FRAC_PI_2,
    );
    Ok(PlateFit {
        face: Plane {
            point: face.plane.point,
            normal: Unit::new_normalize(turn * face.plane.normal.into_inner()),
        },
        seen: choice.kind,
        inliers: face.members.len(),
        rms: face.rms,
        tilt,
        face_tilt: Some(choice.tilt),
        model,
        extent: face.extent,
        table,
        table_inliers,
        faces_found: faces.len(),
        candidates,
    })
}

/// The chosen face, how it was read, and the tilt.
struct Choice<'a> {
    face: &'a Face,
    kind: SeenFace,
    tilt: f64,
    /// Whether a hint or a side face said how to read the face.
    referenced: bool,
}

/// The box model fitted near the face's reading: within 45° of the hint if there is one.
/// Otherwise within 20° of each reading the face allows, in [−10°, 190°]: its tilt and the
/// tilt 180° on (the box tells a flat plate from a flipped one), and, when nothing said how
/// to read the face, ± 90° (large face or edge face).
fn fit_model(
    model: &PlateBox,
    pts: &[[f64; 3]],
    choice: &Choice,
    params: &PlateFitParams,
) -> ModelFit {
    let quarter = std::f64::consts::FRAC_PI_2;
    let windows: Vec<(f64, f64)> = match params.tilt_hint {
        Some(h) => vec![(h - HINT_WINDOW, h + HINT_WINDOW)],
        None => {
            let step = if choice.referenced { 2 } else { 1 };
            (0..4)
                .step_by(step)
                .map(|k| choice.tilt + k as f64 * quarter)
                .map(|t| {
                    t - std::f64::consts::TAU
                        * ((t - UNHINTED_MIN_TILT) / std::f64::consts::TAU).floor()
                })
                .filter(|t| *t <= MODEL_MAX_TILT)
                .map(|t| (t - MODEL_WINDOW, t + MODEL_WINDOW))
                .collect()
        }
    };
    windows
        .into_iter()
        .map(|w| model.fit(pts, &params.pivot_axis, w, params.distance_threshold))
        .min_by(|a, b| a.cost.total_cmp(&b.cost))
        .expect("at least one window")
}

/// The box alone, when no face could be read: fitted within 45° of the hint, or over
/// [−10°, 190°]; a fit that explains fewer than `min_inliers` points is none.
fn box_only(
    model: &PlateBox,
    pts: &[[f64; 3]],
    params: &PlateFitParams,
    table: Plane,
    table_inliers: usize,
    candidates: usize,
) -> Option<PlateFit> {
    let window = match params.tilt_hint {
        Some(h) => (h - HINT_WINDOW, h + HINT_WINDOW),
        None => (UNHINTED_MIN_TILT, MODEL_MAX_TILT),
    };
    let fit = model.fit(pts, &params.pivot_axis, window, params.distance_threshold);
    if fit.explained < params.min_inliers {
        return None;
    }
    let (rot, center) = model.pose(&params.pivot_axis, fit.tilt);
    let normal = Unit::new_normalize(rot * Vector3::z());
    Some(PlateFit {
        face: Plane {
            point: center + normal.into_inner() * (0.5 * model.w),
            normal,
        },
        seen: SeenFace::Box,
        inliers: fit.explained,
        rms: fit.cost.sqrt(),
        tilt: fit.tilt,
        face_tilt: None,
        model: Some(fit),
        extent: [model.l, model.h],
        table,
        table_inliers,
        faces_found: 0,
        candidates,
    })
}

/// One way of reading the tilt from one face.
#[derive(Clone, Copy)]
struct Reading<'a> {
    face: &'a Face,
    kind: SeenFace,
    /// Modulo π; put on a branch before use.
    raw: f64,
}

/// The face that shows the tilt, read in order of preference:
/// 1. the best-scoring face among those whose normal is over 60° from the pivot axis, read as
///    a large face, or a face perpendicular to it that touches it along an edge and is wider
///    across the pivot (the two are the plate's large face and an edge face, and the large one
///    is the wider);
/// 2. if that disagrees with the reference (the hint within 45°, or else the long axis of a side
///    face, one of the two perpendicular to the pivot axis, within 20°): the best-scoring face
///    read as a large face that agrees, then the best-scoring face read as an edge face (its
///    angle ± 90°) that agrees and is less than half as wide across the pivot as along it.
fn choose_face<'a>(
    faces: &'a [Face],
    params: &PlateFitParams,
) -> Result<Choice<'a>, PerceptionError> {
    let axis = &params.pivot_axis;
    let tilted: Vec<(&Face, f64)> = faces
        .iter()
        .filter(|f| f.plane.normal.dot(axis).abs() < SIDE_FACE_COS)
        .filter_map(|f| tilt_about_axis(&f.plane.normal, axis).map(|raw| (f, raw)))
        .collect();
    // A side face's long axis runs from the pivot edge to the hooked edge, 90° from the large
    // face's normal: a rough tilt that says how to read the other faces.
    let side = faces
        .iter()
        .filter(|f| {
            f.plane.normal.dot(axis).abs() > SIDE_FACE_AXIS_COS && f.elongation >= SIDE_ELONGATION
        })
        .max_by(|a, b| a.score.total_cmp(&b.score))
        .and_then(|f| tilt_about_axis(&f.long_axis, axis))
        .map(|raw| raw + std::f64::consts::FRAC_PI_2);
    let by_score = |a: &&(&Face, f64), b: &&(&Face, f64)| a.0.score.total_cmp(&b.0.score);
    let mut primary = tilted.iter().max_by(by_score).copied();
    if let Some(p) = primary {
        let wider = tilted
            .iter()
            .filter(|(f, _)| {
                f.plane.normal.dot(&p.0.plane.normal).abs() < PERPENDICULAR_COS
                    && f.extent[1] > p.0.extent[1]
                    && f.touches(p.0)
            })
            .max_by(|a, b| a.0.extent[1].total_cmp(&b.0.extent[1]));
        if let Some(&w) = wider {
            primary = Some(w);
        }
    }
    let reference = match (params.tilt_hint, side) {
        (Some(h), _) => Some((h, HINT_WINDOW)),
        (None, Some(s)) => Some((branch(s, None), SIDE_WINDOW)),
        (None, None) => None,
    };
    let choice = |r: Reading<'a>, at: Option<f64>| Choice {
        face: r.face,
        kind: r.kind,
        tilt: branch(r.raw, at.or(params.tilt_hint)),
        referenced: at.is_some(),
    };
    let Some((reference, window)) = reference else {
        let Some((face, raw)) = primary else {
            return Err(PerceptionError::NoTiltFace { faces: faces.len() });
        };
        let large = Reading {
            face,
            kind: SeenFace::Large,
            raw,
        };
        return Ok(choice(large, None));
    };
    let agrees = |r: &Reading| (branch(r.raw, Some(reference)) - reference).abs() <= window;
    // Only a face much narrower across the pivot than along it can be an edge face.
    let read = |kind: SeenFace, shift: f64| {
        tilted
            .iter()
            .filter(move |(f, _)| {
                kind == SeenFace::Large || f.extent[1] < EDGE_ASPECT * f.extent[0]
            })
            .map(move |&(face, raw)| Reading {
                face,
                kind,
                raw: raw + shift,
            })
    };
    let first = primary.map(|(face, raw)| Reading {
        face,
        kind: SeenFace::Large,
        raw,
    });
    let best = |it: &mut dyn Iterator<Item = Reading<'a>>| {
        it.filter(|r| agrees(r))
            .max_by(|a, b| a.face.score.total_cmp(&b.face.score))
    };
    first
        .filter(|r| agrees(r))
        .or_else(|| best(&mut read(SeenFace::Large, 0.0)))
        .or_else(|| best(&mut read(SeenFace::Edge, std::f64::consts::FRAC_PI_2)))
        .map(|r| choice(r, Some(reference)))
        .ok_or(PerceptionError::NoFaceNearHint {
            faces: faces.len(),
            hint_deg: reference.to_degrees(),
            best_deg: first.map_or(f64::NAN, |r| branch(r.raw, Some(reference)).to_degrees()),
        })
}

/// Signed angle (rad, in (−π, π]) from world +z to `normal`, both projected on the plane
/// perpendicular to `axis`, right-handed about `axis`. `None` when either projection vanishes
/// (the normal or +z along the axis).
pub fn tilt_about_axis(normal: &Vector3<f64>, axis: &Unit<Vector3<f64>>) -> Option<f64> {
    let a = axis.into_inner();
    let project = |v: Vector3<f64>| Unit::try_new(v - a * v.dot(&a), 1e-6);
    let n = project(*normal)?;
    let z = project(Vector3::z())?;
    Some(a.dot(&z.cross(&n)).atan2(z.dot(&n)))
}

/// The tilt congruent to `raw` modulo π: nearest the hint, or in [−10°, 170°) without one.
fn branch(raw: f64, hint: Option<f64>) -> f64 {
    let pi = std::f64::consts::PI;
    match hint {
        Some(h) => raw + pi * ((h - raw) / pi).round(),
        None => raw - pi * ((raw - UNHINTED_MIN_TILT) / pi).floor(),
    }
}

/// The table plane: RANSAC among the points near the nominal height, or the nominal plane.
fn fit_table(points: &[[f64; 3]], params: &PlateFitParams, rng: &mut ChaCha8Rng) -> (Plane, usize) {
    let nominal = Plane {
        point: Point3::new(0.0, 0.0, params.table_z),
        normal: Vector3::z_axis(),
    };
    let band: Vec<[f64; 3]> = points
        .iter()
        .filter(|p| (p[2] - params.table_z).abs() < params.table_tolerance)
        .copied()
        .collect();
    if band.len() < params.min_inliers {
        return (nominal, 0);
    }
    let (plane, count) = ransac_plane(
        &band,
        params,
        params.min_inliers,
        Some(TABLE_NORMAL_COS),
        rng,
    );
    match plane {
        Some(mut p) if count >= params.min_inliers => {
            if p.normal.z < 0.0 {
                p.normal = -p.normal;
            }
            (p, count)
        }
        _ => (nominal, 0),
    }
}

/// A plane as plain numbers for the scoring loops: n·p = d.
#[derive(Clone, Copy)]
struct RawPlane {
    n: [f64; 3],
    d: f64,
}

impl RawPlane {
    fn of(plane: &Plane) -> Self {
        let n = [plane.normal.x, plane.normal.y, plane.normal.z];
        let p = &plane.point;
        RawPlane {
            n,
            d: n[0] * p.x + n[1] * p.y + n[2] * p.z,
        }
    }

    #[inline(always)]
    fn distance(&self, p: &[f64; 3]) -> f64 {
        self.n[0] * p[0] + self.n[1] * p[1] + self.n[2] * p[2] - self.d
    }

    /// Points within `tau` of the plane, and the score: those minus the points in the shell
    /// from `tau` to [`SHELL`]·`tau`. A face of a box has an almost empty shell; a plane that
    /// touches a curved surface (an arm link) cuts a strip from it whose width grows with the
    /// square root of the distance, so its shell holds about 0.7 of its inliers.
    fn score(&self, pts: &[[f64; 3]], tau: f64) -> (usize, f64) {
        let outer = SHELL * tau;
        let (mut inliers, mut shell) = (0usize, 0usize);
        for p in pts {
            let d = self.distance(p).abs();
            if d < tau {
                inliers += 1;
            } else if d < outer {
                shell += 1;
            }
        }
        (inliers, inliers as f64 - SHELL_WEIGHT * shell as f64)
    }
}

/// The plane with the most inliers among `pts`, refined by least squares; with `vertical_cos`,
/// only planes whose normal is that close to vertical. Draws enough hypotheses to find a plane
/// of `wanted` inliers. Returns the plane (if any hypothesis passed) and its inlier count.
fn ransac_plane(
    pts: &[[f64; 3]],
    params: &PlateFitParams,
    wanted: usize,
    vertical_cos: Option<f64>,
    rng: &mut ChaCha8Rng,
) -> (Option<Plane>, usize) {
    let n = pts.len();
    let tau = params.distance_threshold;
    let accept = |pl: &Plane| vertical_cos.is_none_or(|c| pl.normal.z.abs() >= c);
    let mut best: Option<(Plane, usize, f64)> = None;
    let ratio = |k: usize| k as f64 / n as f64;
    let mut needed = local_iterations(ratio(wanted), 2, params.confidence, params.max_iterations);
    let mut i = 0;
    while i < needed && n >= 3 {
        i += 1;
        let a = pts[rng.random_range(0..n)];
        let (Some(b), Some(c)) = (
            partner_near(pts, &a, &SAMPLE_DISTANCE, rng),
            partner_near(pts, &a, &SAMPLE_DISTANCE, rng),
        ) else {
            continue;
        };
        let (a, b, c) = (Point3::from(a), Point3::from(b), Point3::from(c));
        // Samples spanning a sliver of a triangle give a poor normal.
        let Some(normal) = Unit::try_new((b - a).cross(&(c - a)), 1e-4) else {
            continue;
        };
        let plane = Plane { point: a, normal };
        if !accept(&plane) {
            continue;
        }
        let (k, score) = RawPlane::of(&plane).score(pts, tau);
        if best.as_ref().is_some_and(|b| score <= b.2) {
            continue;
        }
        // Local optimisation: least squares on the inliers while the score grows.
        let (mut plane, mut k, mut score) = (plane, k, score);
        for _ in 0..3 {
            let Some(refined) = refit(pts, &plane, tau) else {
                break;
            };
            let (rk, rscore) = RawPlane::of(&refined).score(pts, tau);
            if rscore < score || !accept(&refined) {
                break;
            }
            (plane, k, score) = (refined, rk, rscore);
        }
        needed = local_iterations(ratio(k), 2, params.confidence, params.max_iterations);
        best = Some((plane, k, score));
    }
    match best {
        Some((p, k, _)) => (Some(p), k),
        None => (None, 0),
    }
}

/// Least-squares plane of the inliers of `plane`.
fn refit(pts: &[[f64; 3]], plane: &Plane, tau: f64) -> Option<Plane> {
    let raw = RawPlane::of(plane);
    let pa = PrincipalAxes::of(pts.iter().filter(|p| raw.distance(p).abs() < tau).copied())?;
    Some(Plane {
        point: pa.centroid,
        normal: pa.plane_normal(),
    })
}

/// One extracted planar face.
struct Face {
    plane: Plane,
    members: Vec<[f64; 3]>,
    /// Members minus the shell around the plane (see [`RawPlane::score`]).
    score: f64,
    rms: f64,
    /// Along the pivot (in-plane) and across it (m).
    extent: [f64; 2],
    /// Robust extents (10th to 90th percentile) in the same directions (m).
    width: [f64; 2],
    /// In-plane direction of the largest spread.
    long_axis: Vector3<f64>,
    /// Standard deviation along `long_axis` over that across it.
    elongation: f64,
    /// In-plane unit directions of `extent`.
    frame: [Vector3<f64>; 2],
    /// Ranges of the main body in `frame` coordinates from `plane.point`.
    bounds: [(f64, f64); 2],
}

impl Face {
    /// The face of `plane` among `pts`: its inliers' main body, refitted.
    fn build(pts: &[[f64; 3]], plane: &Plane, params: &PlateFitParams) -> Option<Face> {
        let tau = params.distance_threshold;
        let raw = RawPlane::of(plane);
        let mut members: Vec<[f64; 3]> = pts
            .iter()
            .filter(|p| raw.distance(p).abs() < tau)
            .copied()
            .collect();
        let frame = in_plane_frame(&plane.normal, &params.pivot_axis);
        for dir in &frame {
            members = main_body(&members, &plane.point, dir);
        }
        let pa = PrincipalAxes::of(members.iter().copied())?;
        let plane = Plane {
            point: pa.centroid,
            normal: pa.plane_normal(),
        };
        let frame = in_plane_frame(&plane.normal, &params.pivot_axis);
        let bounds = frame.map(|dir| range_along(&members, &plane.point, &dir));
        let raw = RawPlane::of(&plane);
        let rms = (members.iter().map(|p| raw.distance(p).powi(2)).sum::<f64>()
            / members.len() as f64)
            .sqrt();
        // The shell over the main body only: what lies beyond it is other objects.
        let outer = SHELL * tau;
        let shell = pts
            .iter()
            .filter(|p| {
                let d = raw.distance(p).abs();
                d >= tau && d < outer && within(p, &plane.point, &frame, &bounds, 0.0)
            })
            .count();
        let width = frame.map(|dir| spread(&members, &plane.point, &dir));
        let elongation = (pa.variances[0] / pa.variances[1].max(1e-12)).sqrt();
        Some(Face {
            long_axis: pa.line_direction().into_inner(),
            elongation,
            plane,
            rms,
            score: members.len() as f64 - SHELL_WEIGHT * shell as f64,
            width,
            extent: bounds.map(|(lo, hi)| hi - lo),
            members,
            frame,
            bounds,
        })
    }

    /// Whether `p` is within `tau` of the plane and inside the main body's bounds grown by
    /// `margin`.
    /// Whether it is two-dimensional: not the plane through a line (the rope, the bridle)
    /// with a few stray points.
    fn is_wide(&self) -> bool {
        self.width.iter().all(|&w| w >= MIN_FACE_WIDTH)
    }

    fn owns(&self, p: &[f64; 3], tau: f64, margin: f64) -> bool {
        RawPlane::of(&self.plane).distance(p).abs() < tau
            && within(p, &self.plane.point, &self.frame, &self.bounds, margin)
    }

    /// Whether some points of `other` lie on this face's edge region: they share an edge.
    fn touches(&self, other: &Face) -> bool {
        other
            .members
            .iter()
            .filter(|p| self.owns(p, TOUCH_DISTANCE, TOUCH_DISTANCE))
            .nth(2)
            .is_some()
    }
}

/// Whether `p`'s in-plane coordinates lie in `bounds` grown by `margin`.
fn within(
    p: &[f64; 3],
    origin: &Point3<f64>,
    frame: &[Vector3<f64>; 2],
    bounds: &[(f64, f64); 2],
    margin: f64,
) -> bool {
    (0..2).all(|k| {
        let s = coordinate(p, origin, &frame[k]);
        s >= bounds[k].0 - margin && s <= bounds[k].1 + margin
    })
}

/// In-plane unit directions: the pivot axis projected on the plane, and the one across it.
fn in_plane_frame(normal: &Unit<Vector3<f64>>, axis: &Unit<Vector3<f64>>) -> [Vector3<f64>; 2] {
    let n = normal.into_inner();
    let along = Unit::try_new(axis.into_inner() - n * n.dot(axis), 1e-6)
        .map(Unit::into_inner)
        // A face perpendicular to the axis: any in-plane direction will do.
        .unwrap_or_else(|| {
            n.cross(&Vector3::z())
                .try_normalize(1e-6)
                .unwrap_or(Vector3::y())
        });
    [along, n.cross(&along)]
}

/// The points of the largest cluster along `dir` (gaps over [`FACE_GAP`] split).
fn main_body(pts: &[[f64; 3]], origin: &Point3<f64>, dir: &Vector3<f64>) -> Vec<[f64; 3]> {
    let mut s: Vec<(f64, usize)> = pts
        .iter()
        .enumerate()
        .map(|(i, p)| (coordinate(p, origin, dir), i))
        .collect();
    s.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut best = (0, 0);
    let mut start = 0;
    for end in 1..=s.len() {
        if end == s.len() || s[end].0 - s[end - 1].0 > FACE_GAP {
            if end - start > best.1 - best.0 {
                best = (start, end);
            }
            start = end;
        }
    }
    s[best.0..best.1].iter().map(|&(_, i)| pts[i]).collect()
}

fn coordinate(p: &[f64; 3], origin: &Point3<f64>, dir: &Vector3<f64>) -> f64 {
    (p[0] - origin.x) * dir.x + (p[1] - origin.y) * dir.y + (p[2] - origin.z) * dir.z
}

/// The 10th-to-90th percentile range of the coordinates along `dir`.
fn spread(pts: &[[f64; 3]], origin: &Point3<f64>, dir: &Vector3<f64>) -> f64 {
    let mut s: Vec<f64> = pts.iter().map(|p| coordinate(p, origin, dir)).collect();
    if s.is_empty() {
        return 0.0;
    }
    s.sort_unstable_by(f64::total_cmp);
    let at = |q: f64| s[((s.len() - 1) as f64 * q).round() as usize];
    at(0.9) - at(0.1)
}

fn range_along(pts: &[[f64; 3]], origin: &Point3<f64>, dir: &Vector3<f64>) -> (f64, f64) {
    pts.iter()
        .map(|p| coordinate(p, origin, dir))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), s| {
            (lo.min(s), hi.max(s))
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tilt_sign_and_branches() {
        let axis = -Vector3::x_axis();
        // Rotating +z about −x by 30° tilts it towards +y.
        let n = Vector3::new(0.0, 30f64.to_radians().sin(), 30f64.to_radians().cos());
        let raw = tilt_about_axis(&n, &axis).unwrap();
        assert!((raw - 30f64.to_radians()).abs() < 1e-12);
        // The opposite face reads 180° off and lands on the same branch.
        let opp = tilt_about_axis(&-n, &axis).unwrap();
        assert!((branch(opp, None) - 30f64.to_radians()).abs() < 1e-12);
        // A flat plate whose normal is a hair past vertical reads a hair below zero…
        let flat = tilt_about_axis(&Vector3::new(0.0, -0.001, 1.0), &axis).unwrap();
        assert!(branch(flat, None) < 0.0 && branch(flat, None) > -0.01);
        // …and reads about 180° when the hint says it was flipped.
        assert!((branch(flat, Some(3.0)) - std::f64::consts::PI).abs() < 0.01);
        // A normal along the axis has no tilt.
        assert!(tilt_about_axis(&Vector3::x(), &axis).is_none());
    }

    #[test]
    fn main_body_drops_a_far_cluster() {
        let mut pts: Vec<_> = (0..20).map(|i| [i as f64 * 0.01, 0.0, 0.0]).collect();
        pts.extend((0..5).map(|i| [1.0 + i as f64 * 0.01, 0.0, 0.0]));
        let kept = main_body(&pts, &Point3::origin(), &Vector3::x());
        assert_eq!(kept.len(), 20);
        let range = range_along(&kept, &Point3::origin(), &Vector3::x());
        assert!((range.1 - 0.19).abs() < 1e-12 && range.0.abs() < 1e-12);
    }
}
