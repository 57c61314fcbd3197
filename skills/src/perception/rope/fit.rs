//! [`fit_rope`]: the pulling rope found in a point cloud, as a polyline of straight segments
//! and a chain of equal cylinder elements from its top-most visible point down (paper §IV-A).
//!
//! # Algorithm
//! 1. Keep the finite points inside the [`RopeRegion`], a vertical corridor below the guide
//!    sheave.
//! 2. Top segment: RANSAC for a line that passes within `anchor_tolerance` of the guide sheave
//!    (the rope comes down from it, which rejects arm links, the plate's edges and the hook's
//!    rope). Half the hypotheses are the line through a random point and a random neighbour
//!    4–30 cm from it, half the line from the anchor through a random point (which finds a
//!    sparse rope among clutter). A line's score is the number of points in its best run along
//!    it inside a thin tube (rope radius + 3σ of noise), with gaps of at most `max_gap` and an
//!    end point needing two more within 100 mm, minus the points in the annulus around the tube
//!    (out to 2.5 tube radii) over the run: a rope is a thin line with nothing right next to
//!    it, a line drawn on an arm link or on the plate's face is not. For the top segment the
//!    best run takes with it every clean run above it, however long the gaps (nothing else
//!    hangs from the sheave). Every new best hypothesis is refined by least squares on its run
//!    (LO-RANSAC); the count of hypotheses adapts to the best run found.
//! 3. Next segments (where a hand bends the rope, or after an occlusion): the same search
//!    among the points not yet used, for lines that pass within `bend_tolerance` of the
//!    previous segment's lower end (anchored hypotheses start on the previous line up to
//!    100 mm past it: the bend hides in the gripper), go down by at least 20°, and whose run
//!    starts within `max_bend_gap` of it; a
//!    run whose middle is crowded (more points 2.5 tube radii to 60 mm from the line than in the
//!    tube) is a link, not rope. Until none is found or `max_segments` are found.
//! 4. Clean-up: a piece whose points two lines fit significantly better, by more than the
//!    rope's width at the bend, is split (a slight bend stays inside the tube); points are then
//!    given to the nearest piece and the pieces refitted a few times (a segment that took the
//!    first centimetres past a bend gives them back), neighbours that are in line merged, and
//!    a last piece that does not hang within 25° of vertical dropped (the rope ends at its top
//!    segment or a hanging piece). The top is moved up to the highest point that continues the
//!    first piece within a tube widened by 2σ.
//! 5. Axis: with the camera position known, each piece's line is moved onto the axis of the
//!    cylinder of the rope's radius through its points (only the near half of the surface is
//!    seen, so the points' line lies in front of the axis).
//! 6. Corners: consecutive segments meet at the closest point of their two lines (the bend
//!    itself is usually hidden inside the gripper); nearly parallel ones meet halfway.
//! 7. Elements: equal cylinders of `element_length` along the polyline from its top
//!    ([`RopeModel::from_polyline`]: one centred every element length from half an element
//!    below the top, so the count is the polyline's length over the element length, rounded).
//!
//! # Supported shapes and limits
//! A polyline of up to `max_segments` straight pieces, each at least `min_segment_length`
//! long with `min_segment_points` points: taut rope from the sheave to a hand, on to a lower
//! hand, and the free end hanging below the lowest hand. Pieces after the first must go down
//! by at least 20°, so the rising leg of a slack V between two hands ends the rope there. A
//! rope that curves smoothly is approximated by its longest straight pieces. The top segment
//! must pass near the guide sheave. Gaps up to `max_gap` along a segment are bridged (the
//! default camera sees the 10 mm rope in runs with such gaps); the next segment must start
//! within `max_bend_gap` of where the previous one was last seen. A bend hidden in an
//! occlusion with fewer than `min_segment_points` seen below it is cut off or, if the tube
//! takes those points, approximated by one line (elements up to ~15 mm off the rope).
//!
//! Accuracy on the default camera's clouds (400 random hand positions, z 1.3–1.75 m, the plate
//! lifted 0–60°): top segment's axis 0.28° mean, 0.68° at the 95th percentile, 2° worst (when
//! the plate hides all but 15 cm of it); top within 7.5 mm of the highest rope point; the
//! worst element of each rope 5.6 mm mean, 11 mm at the 95th percentile, 15 mm worst.
//!
//! Why one file of this length: the numbered stages above share private types (lines, pieces,
//! runs, prefix moments) and tuned constants; split by stage, each part would need the
//! others' internals. The types a caller sees are small and at the top.

use nalgebra::{Point3, Unit, Vector3};
use rand::RngExt;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use hoist_robot::{Layout, RopeModel};

use crate::perception::error::PerceptionError;
use crate::perception::pca::PrincipalAxes;
use crate::perception::ransac::{finite_points, local_iterations, partner_near};

/// One straight piece of the detected rope.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RopeSegment {
    /// Upper end, on the polyline (m).
    pub start: Point3<f64>,
    /// Lower end, on the polyline (m).
    pub end: Point3<f64>,
    /// Unit direction of the fitted line, pointing down the rope.
    pub direction: Unit<Vector3<f64>>,
    /// Points that support this piece.
    pub inliers: usize,
    /// RMS distance of those points from the fitted line (m).
    pub rms: f64,
}

/// The rope as detected: a polyline from its top-most visible point downward and the chain of
/// equal cylinder elements along it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct DetectedRope {
    /// The cylinder elements along `polyline`, top-most first
    /// ([`RopeModel::from_polyline`]: centres every element length from half an element
    /// below the top, each element's z axis up the rope).
    pub rope: RopeModel,
    /// Polyline vertices from the top down: the top, the corners, the bottom (m).
    pub polyline: Vec<Point3<f64>>,
    /// The straight pieces, from the top down.
    pub segments: Vec<RopeSegment>,
    /// Points explained by the rope (sum over the segments).
    pub inliers: usize,
    /// Finite points that were inside the region.
    pub region_points: usize,
}

impl DetectedRope {
    /// Top-most visible point of the rope (m).
    pub fn top(&self) -> Point3<f64> {
        self.polyline[0]
    }

    /// Lowest point of the detected rope (m).
    pub fn bottom(&self) -> Point3<f64> {
        self.polyline[self.polyline.len() - 1]
    }

    /// Length of the polyline (m).
    pub fn length(&self) -> f64 {
        polyline_length(&self.polyline)
    }
}

/// Where the rope is looked for: a vertical corridor around the vertical through the guide
/// sheave, the point the rope comes down from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RopeRegion {
    /// Where the rope leaves the guide sheave (m). The top segment passes near it.
    pub anchor: Point3<f64>,
    /// Radius of the corridor around the anchor's vertical (m).
    pub radius: f64,
    /// Lowest z of the corridor (m); set it above the table so the rope's coil is not used.
    pub z_min: f64,
    /// Highest z of the corridor (m); set it below the sheave so the rope over it is not used.
    pub z_max: f64,
}

impl RopeRegion {
    /// The corridor for `layout`: 0.45 m around the guide sheave's vertical (the hook's rope
    /// under the pulley pin stays outside), from 10 mm above the table top to 50 mm below the
    /// sheave.
    pub fn for_layout(layout: &Layout) -> Self {
        RopeRegion {
            anchor: layout.guide_sheave,
            radius: 0.45,
            z_min: layout.table.top_z + 0.01,
            z_max: layout.guide_sheave.z - 0.05,
        }
    }

    pub fn contains(&self, p: &Point3<f64>) -> bool {
        let dx = p.x - self.anchor.x;
        let dy = p.y - self.anchor.y;
        p.z >= self.z_min && p.z <= self.z_max && dx * dx + dy * dy <= self.radius * self.radius
    }

    fn describe(&self) -> String {
        format!(
            "corridor of radius {:.0} mm around x = {:.0} mm, y = {:.0} mm, z from {:.0} to {:.0} mm",
            self.radius * 1e3,
            self.anchor.x * 1e3,
            self.anchor.y * 1e3,
            self.z_min * 1e3,
            self.z_max * 1e3
        )
    }
}

impl Default for RopeRegion {
    fn default() -> Self {
        RopeRegion::for_layout(&Layout::default())
    }
}

/// Settings of [`fit_rope`]. Lengths in m.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct RopeFitParams {
    pub region: RopeRegion,
    /// Radius of the rope (default 5 mm, the simulator's 10 mm rope).
    pub rope_radius: f64,
    /// Length of one cylinder element (default 10 mm).
    pub element_length: f64,
    /// Standard deviation of the depth noise (default 2 mm); the inlier tube's radius is
    /// `rope_radius + 3 * noise_sigma`.
    pub noise_sigma: f64,
    /// How far from the guide sheave the top segment's line may pass (default 50 mm).
    pub anchor_tolerance: f64,
    /// How far from the previous segment's lower end the next segment's line may pass
    /// (default 50 mm; the bend is usually hidden in a gripper).
    pub bend_tolerance: f64,
    /// Longest gap between consecutive points along a segment (default 400 mm: a 10 mm rope
    /// 1.5–2 m from a 160×120 camera is hit in runs, with gaps up to about that where its
    /// image runs between two pixel columns; an arm in front of it).
    pub max_gap: f64,
    /// How far from the previous segment's lowest point the next segment's first point may be
    /// (default 200 mm: the gripper and wrist hide the bend).
    pub max_bend_gap: f64,
    /// Fewest points that make a segment (default 8).
    pub min_segment_points: usize,
    /// Shortest segment (default 50 mm).
    pub min_segment_length: f64,
    /// Most segments (default 6).
    pub max_segments: usize,
    /// Most hypotheses drawn per segment (default 4000).
    pub max_iterations: usize,
    /// Wanted probability of drawing a good hypothesis (default 0.999); stops early.
    pub confidence: f64,
    /// Camera position, if known (m): each piece's line is then moved onto the axis of the
    /// rope's cylinder, behind the points, which lie on the near half of its surface.
    pub camera: Option<Point3<f64>>,
}

impl RopeFitParams {
    /// Defaults for `layout`: its corridor and camera.
    pub fn for_layout(layout: &Layout) -> Self {
        RopeFitParams {
            region: RopeRegion::for_layout(layout),
            camera: Some(layout.camera.position),
            ..RopeFitParams::default()
        }
    }

    /// The points lie on the near half of the rope's surface: up to a radius to the side and
    /// ±3σ in depth about a line that sits about π·r/4 in front of the axis, so within
    /// r + 3σ of it but for the noise's tail.
    fn tube_radius(&self) -> f64 {
        self.rope_radius + 3.0 * self.noise_sigma
    }

    fn validate(&self) -> Result<(), PerceptionError> {
        let bad = |field: &'static str, reason: &str| {
            Err(PerceptionError::InvalidParameter {
                field,
                reason: reason.to_owned(),
            })
        };
        let positive = |v: f64| v.is_finite() && v > 0.0;
        let r = &self.region;
        if !(r.anchor.coords.iter().all(|c| c.is_finite())) {
            return bad("region.anchor", "must be finite");
        }
        if !positive(r.radius) {
            return bad("region.radius", "must be a positive length");
        }
        if !(r.z_min.is_finite() && r.z_max.is_finite() && r.z_min < r.z_max) {
            return bad("region.z_min", "must be finite and below region.z_max");
        }
        if !positive(self.rope_radius) {
            return bad("rope_radius", "must be a positive length");
        }
        if !positive(self.element_length) {
            return bad("element_length", "must be a positive length");
        }
        if !(self.noise_sigma.is_finite() && self.noise_sigma >= 0.0) {
            return bad("noise_sigma", "must be ≥ 0");
        }
        for (field, v) in [
            ("anchor_tolerance", self.anchor_tolerance),
            ("bend_tolerance", self.bend_tolerance),
            ("max_gap", self.max_gap),
            ("max_bend_gap", self.max_bend_gap),
        ] {
            if !positive(v) {
                return bad(field, "must be a positive length");
            }
        }
        if !(self.min_segment_length.is_finite() && self.min_segment_length >= 0.0) {
            return bad("min_segment_length", "must be ≥ 0");
        }
        if self.min_segment_points < 2 {
            return bad("min_segment_points", "must be at least 2");
        }
        if self.max_segments == 0 {
            return bad("max_segments", "must be at least 1");
        }
        if self.max_iterations == 0 {
            return bad("max_iterations", "must be at least 1");
        }
        if !(self.confidence > 0.0 && self.confidence < 1.0) {
            return bad("confidence", "must be in (0, 1)");
        }
        if let Some(c) = self.camera
            && !c.coords.iter().all(|v| v.is_finite())
        {
            return bad("camera", "must be finite");
        }
        Ok(())
    }
}

impl Default for RopeFitParams {
    fn default() -> Self {
        RopeFitParams {
            region: RopeRegion::default(),
            rope_radius: 0.005,
            element_length: 0.01,
            noise_sigma: 0.002,
            anchor_tolerance: 0.05,
            bend_tolerance: 0.05,
            max_gap: 0.4,
            max_bend_gap: 0.2,
            min_segment_points: 8,
            min_segment_length: 0.05,
            max_segments: 6,
            max_iterations: 4000,
            confidence: 0.999,
            camera: None,
        }
    }
}

/// Weight of an annulus point against a tube point in a line's score.
const ANNULUS_WEIGHT: f64 = 1.0;
/// Outer radius of the annulus, in tube radii.
const ANNULUS_RADIUS: f64 = 2.5;
/// How far past the previous segment's last point a bend may hide (m).
const ANCHOR_REACH: f64 = 0.1;
/// Distances between the two points of a hypothesis (m).
const PAIR_DISTANCE: std::ops::RangeInclusive<f64> = 0.04..=0.3;
/// A segment may not turn back onto the previous one by more than this (cosine of 160°).
const MAX_BEND_COS: f64 = -0.94;
/// Segments closer to parallel than this (sine of 3°) are joined end to start, not at the
/// crossing of their lines.
const MIN_CORNER_SIN: f64 = 0.052;
/// Radius out to which a later segment's middle must be free of other things (m)...
const CROWD_RADIUS: f64 = 0.06;
/// ... over this middle fraction of its length.
const CROWD_SPAN: f64 = 0.6;
/// Points that must lie near a run's end point for it to count (see `Scorer::trimmed`)...
const END_SUPPORT: usize = 2;
/// ... within this distance along the line (m): the rope is seen every 2–3 cm where it is seen.
const END_REACH: f64 = 0.1;
/// A segment within 10° of horizontal (sine) is the rope lying on something, or a line drawn on
/// a surface beside an occluder (the plate's top face next to an arm), not rope to grasp.
const MIN_DESCENT: f64 = 0.174;
/// Segments after the first go down by at least 20° (sine): rope below a hand hangs, or runs
/// taut to a lower hand. Lines that do not are links near the hand or the plate's edges. (The
/// rising leg of a slack V between two hands is lost with them.)
const MIN_LATER_DESCENT: f64 = 0.342;
/// The rope ends with its top segment or with a piece that hangs within 25° of vertical
/// (cosine): a last piece at another angle is a line on something else.
const HANGING_COS: f64 = 0.906;
/// A segment is rope only if the annulus over it holds at most this fraction of its points.
const MAX_ANNULUS_FRACTION: f64 = 0.5;
/// Gauss–Newton iterations of the cylinder fit.
const CYLINDER_ITERATIONS: usize = 20;
/// Rounds of reassigning points to the nearest piece and refitting.
const POLISH_ROUNDS: usize = 3;
/// A segment is split in two when that lowers its squared residual by this many times the
/// residual variance per point.
const SPLIT_SIGNIFICANCE: f64 = 25.0;
/// ... and the two parts turn by more than 1° (cosine).
const MIN_SPLIT_COS: f64 = 0.999_85;

/// Fits the rope in `cloud` (world frame): see the module documentation for the algorithm.
/// The same cloud, parameters and `seed` give the same rope.
///
/// Fails with [`PerceptionError`] when the cloud is empty, the region holds too few points,
/// no rope line passes near the guide sheave, or a parameter is out of range.
pub fn fit_rope(
    cloud: &[Point3<f64>],
    params: &RopeFitParams,
    seed: u64,
) -> Result<DetectedRope, PerceptionError> {
    params.validate()?;
    let finite = finite_points(cloud.iter());
    if finite.is_empty() {
        return Err(PerceptionError::EmptyCloud);
    }
    let region: Vec<[f64; 3]> = finite
        .iter()
        .filter(|p| params.region.contains(&Point3::from(**p)))
        .copied()
        .collect();
    let mut cands = region.clone();
    let region_points = cands.len();
    if region_points == 0 {
        return Err(PerceptionError::NothingInRegion {
            object: "rope",
            total: finite.len(),
            region: params.region.describe(),
        });
    }
    if region_points < params.min_segment_points {
        return Err(PerceptionError::TooFewPoints {
            object: "rope",
            found: region_points,
            needed: params.min_segment_points,
            region: params.region.describe(),
        });
    }

    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut pieces: Vec<Piece> = Vec::new();
    let mut best_unaccepted = 0;
    while pieces.len() < params.max_segments {
        let search = match pieces.last() {
            None => Search {
                anchor: params.region.anchor,
                tolerance: params.anchor_tolerance,
                window: (0.0, f64::INFINITY),
                previous: None,
            },
            Some(p) => Search {
                anchor: p.line.at(p.t1),
                tolerance: params.bend_tolerance,
                window: (-params.max_bend_gap, params.max_bend_gap),
                previous: Some(p.line.dir),
            },
        };
        let mut scorer = Scorer::new(&cands, params);
        let (piece, members) = match search_segment(&mut scorer, &search, params, &mut rng) {
            Ok(found) => found,
            Err(best) => {
                best_unaccepted = best;
                break;
            }
        };
        let mut used = vec![false; cands.len()];
        for &k in &members {
            used[k as usize] = true;
        }
        let mut k = 0;
        cands.retain(|_| {
            k += 1;
            !used[k - 1]
        });
        pieces.extend(split_bends(piece, params, 2));
    }
    let mut pieces = polish(pieces, params);
    if let Some(first) = pieces.first_mut() {
        extend_top(first, &region, params);
    }
    pieces.truncate(params.max_segments);
    while pieces.len() > 1 && pieces.last().is_some_and(|p| -p.line.dir.z < HANGING_COS) {
        pieces.pop();
    }
    if pieces.is_empty() {
        return Err(PerceptionError::NoRopeLine {
            candidates: region_points,
            best: best_unaccepted,
            needed: params.min_segment_points,
            anchor_tolerance_mm: params.anchor_tolerance * 1e3,
        });
    }
    if let Some(camera) = params.camera {
        for p in &mut pieces {
            fit_cylinder(p, &camera, params.rope_radius);
        }
    }
    let polyline = assemble_polyline(&pieces, params);
    let segments = segment_summaries(&pieces, &polyline);
    Ok(DetectedRope {
        rope: RopeModel::from_polyline(&polyline, params.element_length, params.rope_radius),
        inliers: pieces.iter().map(|p| p.points.len()).sum(),
        polyline,
        segments,
        region_points,
    })
}

fn polyline_length(polyline: &[Point3<f64>]) -> f64 {
    polyline.windows(2).map(|w| (w[1] - w[0]).norm()).sum()
}

/// A line with its direction pointing down the rope.
#[derive(Clone, Copy, Debug)]
struct Line {
    origin: Point3<f64>,
    dir: Unit<Vector3<f64>>,
}

impl Line {
    fn at(&self, t: f64) -> Point3<f64> {
        self.origin + self.dir.into_inner() * t
    }

    fn distance_to(&self, p: &Point3<f64>) -> f64 {
        let v = p - self.origin;
        (v - self.dir.into_inner() * v.dot(&self.dir)).norm()
    }

    fn distance2_to(&self, p: &[f64; 3]) -> f64 {
        let (o, d) = (&self.origin, &self.dir);
        let v = [p[0] - o.x, p[1] - o.y, p[2] - o.z];
        let t = v[0] * d.x + v[1] * d.y + v[2] * d.z;
        (v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - t * t).max(0.0)
    }

    /// The same line with its origin moved to the foot of `p`.
    fn based_at(&self, p: &Point3<f64>) -> Line {
        let t = (p - self.origin).dot(&self.dir);
        Line {
            origin: self.at(t),
            dir: self.dir,
        }
    }
}

/// What the next segment must satisfy.
struct Search {
    /// The line passes within `tolerance` of this point; run parameters are measured from
    /// its foot on the line.
    anchor: Point3<f64>,
    tolerance: f64,
    /// Allowed range of the run's first parameter.
    window: (f64, f64),
    /// Direction of the previous segment, if any.
    previous: Option<Unit<Vector3<f64>>>,
}

/// A found segment: its line, the parameters of its first and last points, its points.
struct Piece {
    line: Line,
    t0: f64,
    t1: f64,
    points: Vec<[f64; 3]>,
    rms: f64,
}

/// The best run along one line.
#[derive(Clone, Debug)]
struct Run {
    score: f64,
    count: usize,
    /// Points in the annulus over the run.
    annulus: usize,
    t0: f64,
    t1: f64,
    /// Ranges in the scorer's sorted inlier buffer.
    ranges: Vec<(usize, usize)>,
}

/// Scores lines against the candidate points, reusing its buffers.
struct Scorer<'a> {
    pts: &'a [[f64; 3]],
    tube2: f64,
    annulus2: f64,
    max_gap: f64,
    min_length: f64,
    /// (parameter, index) of the points in the tube, sorted by parameter.
    inliers: Vec<(f64, u32)>,
    /// Parameters of the points in the annulus, sorted.
    annulus: Vec<f64>,
}

impl<'a> Scorer<'a> {
    fn new(pts: &'a [[f64; 3]], params: &RopeFitParams) -> Self {
        let tube = params.tube_radius();
        Scorer {
            pts,
            tube2: tube * tube,
            annulus2: (ANNULUS_RADIUS * tube).powi(2),
            max_gap: params.max_gap,
            min_length: params.min_segment_length,
            inliers: Vec::new(),
            annulus: Vec::new(),
        }
    }

    /// The best-scoring run of tube points along `line` that starts inside `window`.
    /// With `upward`, the best run takes with it every clean run above it (between it and the
    /// anchor): the rope's first segment hangs from the sheave, and nothing else lies along it
    /// there, however long the gaps.
    fn best_run(&mut self, line: &Line, window: (f64, f64), upward: bool) -> Option<Run> {
        self.inliers.clear();
        self.annulus.clear();
        // Plain arithmetic: this loop is most of the fit's time.
        let (o, d) = (
            [line.origin.x, line.origin.y, line.origin.z],
            [line.dir.x, line.dir.y, line.dir.z],
        );
        for (i, p) in self.pts.iter().enumerate() {
            let v = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
            let t = v[0] * d[0] + v[1] * d[1] + v[2] * d[2];
            let d2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2] - t * t;
            if d2 < self.tube2 {
                self.inliers.push((t, i as u32));
            } else if d2 < self.annulus2 {
                self.annulus.push(t);
            }
        }
        if self.inliers.len() < 2 {
            return None;
        }
        self.inliers.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        self.annulus.sort_unstable_by(f64::total_cmp);
        let mut runs: Vec<Run> = Vec::new();
        let mut start = 0;
        for end in 1..=self.inliers.len() {
            let split = end == self.inliers.len()
                || self.inliers[end].0 - self.inliers[end - 1].0 > self.max_gap;
            if !split {
                continue;
            }
            let (lo, hi) = self.trimmed(start, end);
            start = end;
            if hi <= lo {
                continue;
            }
            let (t0, t1) = (self.inliers[lo].0, self.inliers[hi - 1].0);
            let a_lo = self.annulus.partition_point(|&t| t < t0);
            let a_hi = self.annulus.partition_point(|&t| t <= t1);
            let count = hi - lo;
            runs.push(Run {
                score: count as f64 - ANNULUS_WEIGHT * (a_hi - a_lo) as f64,
                count,
                annulus: a_hi - a_lo,
                t0,
                t1,
                ranges: vec![(lo, hi)],
            });
        }
        let valid = |r: &Run| {
            r.t0 >= window.0 && r.t0 <= window.1 && r.t1 - r.t0 >= self.min_length && r.t1 > 0.0
        };
        let mut best = runs
            .iter()
            .filter(|r| valid(r))
            .max_by(|a, b| a.score.total_cmp(&b.score))?
            .clone();
        if upward {
            let clean = |r: &Run| {
                r.count > END_SUPPORT
                    && r.annulus as f64 <= MAX_ANNULUS_FRACTION * r.count as f64
                    && r.t0 >= window.0
            };
            let top = best.t0;
            for r in runs.iter().filter(|r| r.t1 < top && clean(r)) {
                best.score += r.score;
                best.count += r.count;
                best.annulus += r.annulus;
                best.t0 = best.t0.min(r.t0);
                best.ranges.extend_from_slice(&r.ranges);
            }
        }
        Some(best)
    }

    /// The run `start..end` of the sorted inliers without stray ends: an end point needs
    /// [`END_SUPPORT`] more points within [`END_REACH`], so an outlier or a few points where
    /// the line grazes another object do not stretch the segment.
    fn trimmed(&self, mut start: usize, mut end: usize) -> (usize, usize) {
        let reach = END_REACH;
        let t = |i: usize| self.inliers[i].0;
        while end - start > END_SUPPORT && t(start + END_SUPPORT) - t(start) > reach {
            start += 1;
        }
        while end - start > END_SUPPORT && t(end - 1) - t(end - 1 - END_SUPPORT) > reach {
            end -= 1;
        }
        (start, end)
    }

    fn members(&self, run: &Run) -> Vec<u32> {
        run.ranges
            .iter()
            .flat_map(|&(lo, hi)| self.inliers[lo..hi].iter().map(|&(_, i)| i))
            .collect()
    }
}

/// RANSAC with local optimisation for one segment: the piece and its points' indices among the
/// scorer's. `Err` carries the largest run seen.
fn search_segment(
    scorer: &mut Scorer,
    search: &Search,
    params: &RopeFitParams,
    rng: &mut ChaCha8Rng,
) -> Result<(Piece, Vec<u32>), usize> {
    let n = scorer.pts.len();
    if n < 2 {
        return Err(0);
    }
    let mut best: Option<(Line, Run, Vec<u32>)> = None;
    let mut best_count_seen = 0;
    // Enough hypotheses to find the smallest acceptable segment; fewer once a better one is.
    let ratio = |count: usize| count as f64 / n as f64;
    let mut needed = local_iterations(
        ratio(params.min_segment_points),
        1,
        params.confidence,
        params.max_iterations,
    );
    let mut i = 0;
    while i < needed {
        i += 1;
        let Some(line) = hypothesis(scorer.pts, search, rng) else {
            continue;
        };
        let Some(run) = scorer.best_run(&line, search.window, search.previous.is_none()) else {
            continue;
        };
        best_count_seen = best_count_seen.max(run.count);
        if best.as_ref().is_some_and(|(_, b, _)| run.score <= b.score) {
            continue;
        }
        let (line, run, members) = refine(scorer, search, line, run);
        best_count_seen = best_count_seen.max(run.count);
        if best.as_ref().is_none_or(|(_, b, _)| run.score > b.score) {
            needed = local_iterations(
                ratio(run.count),
                1,
                params.confidence,
                params.max_iterations,
            );
            best = Some((line, run, members));
        }
    }
    match best {
        Some((line, run, members))
            if members.len() >= params.min_segment_points
                && run.annulus as f64 <= MAX_ANNULUS_FRACTION * run.count as f64
                && (search.previous.is_none() || !crowded(scorer.pts, &line, &run, params)) =>
        {
            let points = members.iter().map(|&k| scorer.pts[k as usize]).collect();
            Ok((Piece::new(line, run.t0, run.t1, points), members))
        }
        _ => Err(best_count_seen),
    }
}

/// Whether something other than rope lies along the middle of a run: more points between the
/// annulus and [`CROWD_RADIUS`] from the line, over the middle [`CROWD_SPAN`] of the run, than
/// the run has inliers there. A rope between two hands or below one is free along its middle
/// (hands and the plate are at its ends); a line drawn along an arm link has the link around it.
fn crowded(pts: &[[f64; 3]], line: &Line, run: &Run, params: &RopeFitParams) -> bool {
    let margin = 0.5 * (1.0 - CROWD_SPAN) * (run.t1 - run.t0);
    let (lo, hi) = (run.t0 + margin, run.t1 - margin);
    let inner = (ANNULUS_RADIUS * params.tube_radius()).powi(2);
    let tube = params.tube_radius().powi(2);
    let (mut inliers, mut crowd) = (0usize, 0usize);
    for p in pts {
        let t = (Point3::from(*p) - line.origin).dot(&line.dir);
        if t < lo || t > hi {
            continue;
        }
        let d2 = line.distance2_to(p);
        if d2 < tube {
            inliers += 1;
        } else if d2 >= inner && d2 < CROWD_RADIUS * CROWD_RADIUS {
            crowd += 1;
        }
    }
    crowd > inliers
}

impl Piece {
    fn new(line: Line, t0: f64, t1: f64, points: Vec<[f64; 3]>) -> Piece {
        let rms = (points.iter().map(|p| line.distance2_to(p)).sum::<f64>()
            / points.len().max(1) as f64)
            .sqrt();
        Piece {
            line,
            t0,
            t1,
            points,
            rms,
        }
    }

    /// The least-squares line through `points`, oriented like `like`, spanning them.
    fn fit(points: Vec<[f64; 3]>, like: &Unit<Vector3<f64>>) -> Option<Piece> {
        let pa = PrincipalAxes::of(points.iter().copied())?;
        let mut dir = pa.line_direction();
        if dir.dot(like) < 0.0 {
            dir = -dir;
        }
        let line = Line {
            origin: pa.centroid,
            dir,
        };
        let (t0, t1) = points
            .iter()
            .map(|p| (Point3::from(*p) - line.origin).dot(&line.dir))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), t| {
                (a.min(t), b.max(t))
            });
        Some(Piece::new(line, t0, t1, points))
    }

    /// Distance from `p` to this piece's line, clamped to its ends extended by
    /// [`ANCHOR_REACH`] so that a piece can grow into a bend (m).
    fn distance_to(&self, p: &[f64; 3]) -> f64 {
        let q = Point3::from(*p);
        let t = (q - self.line.origin)
            .dot(&self.line.dir)
            .clamp(self.t0 - ANCHOR_REACH, self.t1 + ANCHOR_REACH);
        (q - self.line.at(t)).norm()
    }
}

/// Lloyd-style polish of consecutive pieces: every point goes to the nearest piece and each
/// piece is refitted, a few times, so a segment that took the first few centimetres past a
/// bend gives them back; then neighbours whose bend is not significant are merged.
fn polish(mut pieces: Vec<Piece>, params: &RopeFitParams) -> Vec<Piece> {
    for _ in 0..POLISH_ROUNDS {
        if pieces.len() < 2 {
            break;
        }
        let mut groups: Vec<Vec<[f64; 3]>> = vec![Vec::new(); pieces.len()];
        for p in pieces.iter().flat_map(|pc| pc.points.iter()) {
            let nearest = (0..pieces.len())
                .min_by(|&a, &b| {
                    pieces[a]
                        .distance_to(p)
                        .total_cmp(&pieces[b].distance_to(p))
                })
                .unwrap_or(0);
            groups[nearest].push(*p);
        }
        let refit: Option<Vec<Piece>> = groups
            .into_iter()
            .zip(&pieces)
            .map(|(g, old)| {
                (g.len() >= params.min_segment_points.max(3))
                    .then(|| Piece::fit(g, &old.line.dir))
                    .flatten()
            })
            .collect();
        // A piece that lost its points keeps the previous assignment.
        let Some(refit) = refit else {
            break;
        };
        pieces = refit;
    }
    let mut merged: Vec<Piece> = Vec::new();
    for p in pieces {
        let joined = merged.last().and_then(|last| {
            let two = residual(&last.points) + residual(&p.points);
            let mut points = last.points.clone();
            points.extend_from_slice(&p.points);
            let one = residual(&points);
            // In line, or the bend between them is not significant (as in `split_bends`).
            let n = points.len() as f64;
            let in_line = last.line.dir.dot(&p.line.dir) > MIN_SPLIT_COS
                || one - two <= SPLIT_SIGNIFICANCE * two / (n - 8.0).max(1.0)
                || bend_depth(last, &p) < 2.0 * params.rope_radius;
            in_line
                .then(|| Piece::fit(points, &last.line.dir))
                .flatten()
        });
        match joined {
            Some(m) => {
                merged.pop();
                merged.push(m);
            }
            None => merged.push(p),
        }
    }
    merged
}

/// How far the ends of two consecutive pieces lie from one line through both (m). The points
/// of a thin rope seen from afar come from one edge for a stretch, then from the other (its
/// image runs between pixel columns), which looks like a bend of the rope's width.
fn bend_depth(a: &Piece, b: &Piece) -> f64 {
    let mut points = a.points.clone();
    points.extend_from_slice(&b.points);
    let Some(one) = Piece::fit(points, &a.line.dir) else {
        return 0.0;
    };
    let corners = [
        a.line.at(a.t0),
        a.line.at(a.t1),
        b.line.at(b.t0),
        b.line.at(b.t1),
    ];
    corners
        .iter()
        .map(|c| one.line.distance_to(c))
        .fold(0.0, f64::max)
}

/// Extends the rope's first piece up towards the guide sheave: the points above its top within
/// a tube widened by 2σ, in clusters of at least three points within [`END_REACH`] of each
/// other, join it whatever the gaps between them (nothing but the rope hangs from the sheave
/// along that line, and the default camera sees a near-vertical 10 mm rope in runs up to
/// half a metre apart), and the piece is refitted. Lone points are skipped.
fn extend_top(piece: &mut Piece, region: &[[f64; 3]], params: &RopeFitParams) {
    for _ in 0..2 {
        let wide = params.tube_radius() + 2.0 * params.noise_sigma;
        let mut above: Vec<(f64, [f64; 3])> = region
            .iter()
            .filter(|p| piece.line.distance2_to(p) < wide * wide)
            .map(|p| {
                (
                    (Point3::from(*p) - piece.line.origin).dot(&piece.line.dir),
                    *p,
                )
            })
            .filter(|(t, _)| *t < piece.t0 - 1e-9)
            .collect();
        above.sort_unstable_by(|a, b| b.0.total_cmp(&a.0));
        let mut added: Vec<[f64; 3]> = Vec::new();
        let mut cluster: Vec<(f64, [f64; 3])> = Vec::new();
        let mut take = |cluster: &mut Vec<(f64, [f64; 3])>| {
            if cluster.len() > END_SUPPORT {
                added.extend(cluster.iter().map(|&(_, p)| p));
            }
            cluster.clear();
        };
        for (t, p) in above {
            if cluster
                .last()
                .is_some_and(|&(last, _)| last - t > END_REACH)
            {
                take(&mut cluster);
            }
            cluster.push((t, p));
        }
        take(&mut cluster);
        if added.is_empty() {
            return;
        }
        let mut points = std::mem::take(&mut piece.points);
        points.extend(added);
        let dir = piece.line.dir;
        match Piece::fit(points, &dir) {
            Some(p) => *piece = p,
            None => return,
        }
    }
}

/// Moves a piece's line onto the axis of the rope's cylinder: the points lie on the near half
/// of a surface of known radius, so the axis is where they are all a radius away from it
/// (Gauss–Newton on the axis' shift across itself, started π·r/4 behind the least-squares
/// line, away from the camera). The direction stays the line's: where a thin rope far from
/// the camera is hit along one edge for a stretch and then along the other, the cylinder does
/// not pin the direction any better than the line, but it does pin the position.
fn fit_cylinder(piece: &mut Piece, camera: &Point3<f64>, radius: f64) {
    let mid = piece.line.at(0.5 * (piece.t0 + piece.t1));
    let away = mid - camera;
    let d = piece.line.dir.into_inner();
    let Some(back) = Unit::try_new(away - d * away.dot(&d), 1e-9) else {
        return;
    };
    let (e1, e2) = (back.into_inner(), d.cross(&back));
    let start = piece.line.origin + e1 * (std::f64::consts::FRAC_PI_4 * radius);
    // In the plane across the axis each point is at (u, v); the axis at (a, b).
    let uv: Vec<(f64, f64)> = piece
        .points
        .iter()
        .map(|p| {
            let w = Point3::from(*p) - start;
            (w.dot(&e1), w.dot(&e2))
        })
        .collect();
    let (mut a, mut b) = (0.0, 0.0);
    for _ in 0..CYLINDER_ITERATIONS {
        // Residual ρ − r with ρ the distance to the axis; its gradient is the unit vector
        // from the point to the axis.
        let (mut jtj, mut jtr) = (
            nalgebra::Matrix2::<f64>::zeros(),
            nalgebra::Vector2::zeros(),
        );
        for &(u, v) in &uv {
            let (du, dv) = (a - u, b - v);
            let rho = du.hypot(dv);
            if rho < 1e-9 {
                continue;
            }
            let j = nalgebra::Vector2::new(du / rho, dv / rho);
            jtj += j * j.transpose();
            jtr += j * (rho - radius);
        }
        let Some(step) = jtj.try_inverse().map(|m| -(m * jtr)) else {
            break;
        };
        (a, b) = (a + step.x, b + step.y);
        if step.norm() < 1e-9 {
            break;
        }
    }
    // A fit that wandered off (too few points, all on one edge) keeps the shifted line.
    let shift = if a.hypot(b) < radius {
        e1 * a + e2 * b
    } else {
        nalgebra::Vector3::zeros()
    };
    piece.line.origin = start + shift;
}

/// Sum of squared distances of `points` from their least-squares line.
fn residual(points: &[[f64; 3]]) -> f64 {
    PrefixMoments::new(points.iter().copied()).residual(0, points.len())
}

/// Splits a piece in two where two lines fit its points much better than one: a bend of a few
/// degrees stays inside the inlier tube, so RANSAC takes both sides for one line.
fn split_bends(piece: Piece, params: &RopeFitParams, depth: u32) -> Vec<Piece> {
    let n = piece.points.len();
    let min = params.min_segment_points.max(3);
    if depth == 0 || n < 2 * min {
        return vec![piece];
    }
    let mut order: Vec<(f64, [f64; 3])> = piece
        .points
        .iter()
        .map(|p| {
            (
                (Point3::from(*p) - piece.line.origin).dot(&piece.line.dir),
                *p,
            )
        })
        .collect();
    order.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let sums = PrefixMoments::new(order.iter().map(|&(_, p)| p));
    let whole = sums.residual(0, n);
    let mut best: Option<(usize, f64)> = None;
    for i in min..=n - min {
        let (t_lo, t_hi) = (order[0].0, order[n - 1].0);
        let t_split = order[i].0;
        if t_split - t_lo < params.min_segment_length || t_hi - t_split < params.min_segment_length
        {
            continue;
        }
        let r = sums.residual(0, i) + sums.residual(i, n);
        if best.is_none_or(|(_, b)| r < b) {
            best = Some((i, r));
        }
    }
    // Significant against the scatter left after the split (an F-test in effect: two lines
    // have four more parameters than one, and the best of ~n split points is taken).
    let significant = |r: f64| whole - r > SPLIT_SIGNIFICANCE * r / (n as f64 - 8.0).max(1.0);
    let Some((i, r)) = best.filter(|&(_, r)| significant(r)) else {
        return vec![piece];
    };
    let part = |range: std::ops::Range<usize>| {
        Piece::fit(
            order[range].iter().map(|&(_, p)| p).collect(),
            &piece.line.dir,
        )
    };
    let (Some(a), Some(b)) = (part(0..i), part(i..n)) else {
        return vec![piece];
    };
    // A split that does not turn, or turns by less than the rope's width, is noise.
    if a.line.dir.dot(&b.line.dir) > MIN_SPLIT_COS
        || r >= whole
        || bend_depth(&a, &b) < 2.0 * params.rope_radius
    {
        return vec![piece];
    }
    let mut out = split_bends(a, params, depth - 1);
    out.extend(split_bends(b, params, depth - 1));
    out
}

/// Prefix sums of the first and second moments of a point sequence, for the least-squares
/// line residual of any contiguous range in constant time.
struct PrefixMoments {
    /// Per prefix: count, Σp, Σp pᵀ (upper triangle: xx, xy, xz, yy, yz, zz).
    sums: Vec<([f64; 3], [f64; 6])>,
}

impl PrefixMoments {
    fn new(points: impl Iterator<Item = [f64; 3]>) -> Self {
        let mut sums = vec![([0.0; 3], [0.0; 6])];
        for p in points {
            let (s, m) = sums[sums.len() - 1];
            sums.push((
                [s[0] + p[0], s[1] + p[1], s[2] + p[2]],
                [
                    m[0] + p[0] * p[0],
                    m[1] + p[0] * p[1],
                    m[2] + p[0] * p[2],
                    m[3] + p[1] * p[1],
                    m[4] + p[1] * p[2],
                    m[5] + p[2] * p[2],
                ],
            ));
        }
        PrefixMoments { sums }
    }

    /// Sum of squared distances of points `lo..hi` from their least-squares line.
    fn residual(&self, lo: usize, hi: usize) -> f64 {
        let n = (hi - lo) as f64;
        if n < 2.0 {
            return 0.0;
        }
        let (s1, m1) = self.sums[hi];
        let (s0, m0) = self.sums[lo];
        let s: [f64; 3] = std::array::from_fn(|k| s1[k] - s0[k]);
        let m: [f64; 6] = std::array::from_fn(|k| m1[k] - m0[k]);
        // Scatter matrix about the centroid.
        let c = |i: usize, j: usize, mij: f64| mij - s[i] * s[j] / n;
        let scatter = nalgebra::Matrix3::new(
            c(0, 0, m[0]),
            c(0, 1, m[1]),
            c(0, 2, m[2]),
            c(0, 1, m[1]),
            c(1, 1, m[3]),
            c(1, 2, m[4]),
            c(0, 2, m[2]),
            c(1, 2, m[4]),
            c(2, 2, m[5]),
        );
        let largest = scatter.symmetric_eigenvalues().max();
        (scatter.trace() - largest).max(0.0)
    }
}

/// A line oriented away from the anchor and based at the anchor's foot, if it passes the
/// search's gates: half the time through a random point and a random neighbour of it, half the
/// time from near the anchor through a random point. The second kind finds a sparse rope among
/// clutter (its neighbours are then mostly clutter); its start is on the previous segment's
/// line up to [`ANCHOR_REACH`] past its last point, because the bend hides in the gripper.
fn hypothesis(pts: &[[f64; 3]], search: &Search, rng: &mut ChaCha8Rng) -> Option<Line> {
    let n = pts.len();
    let (a, b) = if rng.random::<bool>() {
        let a = pts[rng.random_range(0..n)];
        let b = partner_near(pts, &a, &PAIR_DISTANCE, rng)?;
        (Point3::from(a), Point3::from(b))
    } else {
        let reach = search.previous.map_or(Vector3::zeros(), |d| {
            d.into_inner() * rng.random_range(0.0..ANCHOR_REACH)
        });
        (
            search.anchor + reach,
            Point3::from(pts[rng.random_range(0..n)]),
        )
    };
    let mut dir = Unit::try_new(b - a, 1e-9)?;
    if (nalgebra::center(&a, &b) - search.anchor).dot(&dir) < 0.0 {
        dir = -dir;
    }
    let line = Line { origin: a, dir };
    gated(line, search)
}

/// `line` based at the anchor's foot, if it passes near the anchor, goes down (a later segment
/// by at least [`MIN_LATER_DESCENT`]) and does not turn back.
fn gated(line: Line, search: &Search) -> Option<Line> {
    let descent = if search.previous.is_some() {
        MIN_LATER_DESCENT
    } else {
        MIN_DESCENT
    };
    if line.distance_to(&search.anchor) > search.tolerance || -line.dir.z < descent {
        return None;
    }
    if search
        .previous
        .is_some_and(|prev| prev.dot(&line.dir) < MAX_BEND_COS)
    {
        return None;
    }
    Some(line.based_at(&search.anchor))
}

/// Least-squares refinement of a hypothesis on its run, repeated while the score improves.
fn refine(
    scorer: &mut Scorer,
    search: &Search,
    mut line: Line,
    mut run: Run,
) -> (Line, Run, Vec<u32>) {
    let mut members = scorer.members(&run);
    for _ in 0..4 {
        let Some(pa) = PrincipalAxes::of(members.iter().map(|&k| scorer.pts[k as usize])) else {
            break;
        };
        let mut dir = pa.line_direction();
        if dir.dot(&line.dir) < 0.0 {
            dir = -dir;
        }
        let Some(next) = gated(
            Line {
                origin: pa.centroid,
                dir,
            },
            search,
        ) else {
            break;
        };
        let Some(next_run) = scorer.best_run(&next, search.window, search.previous.is_none())
        else {
            break;
        };
        if next_run.score < run.score {
            break;
        }
        let converged = (next.dir.into_inner() - line.dir.into_inner()).norm() < 1e-9;
        line = next;
        run = next_run;
        members = scorer.members(&run);
        if converged {
            break;
        }
    }
    (line, run, members)
}

/// Polyline vertices from the top of the first piece to the bottom of the last.
fn assemble_polyline(pieces: &[Piece], params: &RopeFitParams) -> Vec<Point3<f64>> {
    let mut out = vec![pieces[0].line.at(pieces[0].t0)];
    for w in pieces.windows(2) {
        let (end, start) = (w[0].line.at(w[0].t1), w[1].line.at(w[1].t0));
        // How far the next piece starts beyond this one's end, along this one.
        let ahead = (start - end).dot(&w[0].line.dir);
        match corner(&w[0], &w[1], params) {
            Some(c) => out.push(c),
            // Nearly in line (a bridged occlusion) or overlapping ends: meet halfway, so the
            // polyline never runs back.
            None if ahead < 0.0
                || w[0].line.dir.dot(&w[1].line.dir) > (1.0 - MIN_CORNER_SIN.powi(2)).sqrt() =>
            {
                out.push(nalgebra::center(&end, &start));
            }
            None => {
                out.push(end);
                out.push(start);
            }
        }
    }
    let last = &pieces[pieces.len() - 1];
    out.push(last.line.at(last.t1));
    out.dedup_by(|a, b| (*a - *b).norm() < 1e-9);
    out
}

/// Where two consecutive pieces meet: the midpoint of the closest points of their lines, if
/// they are not nearly parallel and the crossing lies after the first piece's last point and
/// before the second's first (within [`END_REACH`] for the noise), no more than
/// `max_bend_gap` from them: the rope bends where it is hidden, not where it is seen.
fn corner(a: &Piece, b: &Piece, params: &RopeFitParams) -> Option<Point3<f64>> {
    let (da, db) = (a.line.dir.into_inner(), b.line.dir.into_inner());
    let c = da.dot(&db);
    let sin2 = 1.0 - c * c;
    if sin2 < MIN_CORNER_SIN * MIN_CORNER_SIN {
        return None;
    }
    let w = a.line.origin - b.line.origin;
    let (d, e) = (da.dot(&w), db.dot(&w));
    let s = (c * e - d) / sin2;
    let t = (e - c * d) / sin2;
    let (pa, pb) = (a.line.at(s), b.line.at(t));
    let after = s >= a.t1 - END_REACH && s <= a.t1 + params.max_bend_gap;
    let before = t <= b.t0 + END_REACH && t >= b.t0 - params.max_bend_gap;
    ((pa - pb).norm() <= params.bend_tolerance && after && before)
        .then(|| nalgebra::center(&pa, &pb))
}

fn segment_summaries(pieces: &[Piece], polyline: &[Point3<f64>]) -> Vec<RopeSegment> {
    // Each piece ends at the polyline vertex nearest its lower end.
    pieces
        .iter()
        .map(|p| {
            let nearest = |q: Point3<f64>| {
                *polyline
                    .iter()
                    .min_by(|x, y| (*x - q).norm().total_cmp(&(*y - q).norm()))
                    .unwrap_or(&q)
            };
            RopeSegment {
                start: nearest(p.line.at(p.t0)),
                end: nearest(p.line.at(p.t1)),
                direction: p.line.dir,
                inliers: p.points.len(),
                rms: p.rms,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piece(points: Vec<[f64; 3]>) -> Piece {
        Piece::fit(points, &-Vector3::z_axis()).unwrap()
    }

    #[test]
    fn prefix_residual_is_the_line_residual() {
        let pts: Vec<[f64; 3]> = (0..20)
            .map(|i| {
                let t = i as f64 * 0.05;
                [
                    0.3 * t + 0.002 * (i % 3) as f64,
                    0.001 * (i % 2) as f64,
                    2.0 - t,
                ]
            })
            .collect();
        let sums = PrefixMoments::new(pts.iter().copied());
        let p = piece(pts[4..15].to_vec());
        let direct: f64 = pts[4..15].iter().map(|q| p.line.distance2_to(q)).sum();
        assert!((sums.residual(4, 15) - direct).abs() < 1e-12);
        assert_eq!(sums.residual(3, 4), 0.0);
    }

    #[test]
    fn corner_of_a_hidden_bend() {
        // Down from (0, 0, 2) to (0, 0, 1.5), then towards +y; seen up to 1.6 and from 5 cm
        // along the second leg.
        let up: Vec<[f64; 3]> = (0..20).map(|i| [0.0, 0.0, 2.0 - 0.02 * i as f64]).collect();
        let dir = Vector3::new(0.0, 0.6, -0.8);
        let down: Vec<[f64; 3]> = (0..15)
            .map(|i| {
                let q = Point3::new(0.0, 0.0, 1.5) + dir * (0.05 + 0.02 * i as f64);
                [q.x, q.y, q.z]
            })
            .collect();
        let params = RopeFitParams::default();
        let (a, b) = (piece(up), piece(down));
        let c = corner(&a, &b, &params).expect("a corner");
        assert!((c - Point3::new(0.0, 0.0, 1.5)).norm() < 1e-9, "{c:?}");
        // Nearly parallel pieces have no corner: they meet halfway.
        let straight: Vec<[f64; 3]> = (0..10).map(|i| [0.0, 0.0, 1.4 - 0.02 * i as f64]).collect();
        assert!(corner(&a, &piece(straight), &params).is_none());
    }

    #[test]
    fn polish_merges_pieces_in_line_and_keeps_a_bend() {
        let params = RopeFitParams::default();
        let line = |z0: f64, n: usize, y: f64| -> Vec<[f64; 3]> {
            (0..n)
                .map(|i| [0.0, y * i as f64, z0 - 0.02 * i as f64])
                .collect()
        };
        let merged = polish(
            vec![piece(line(2.0, 15, 0.0)), piece(line(1.7, 15, 0.0))],
            &params,
        );
        assert_eq!(merged.len(), 1);
        assert_eq!(merged[0].points.len(), 30);
        let bent = polish(
            vec![piece(line(2.0, 15, 0.0)), piece(line(1.7, 15, 0.01))],
            &params,
        );
        assert_eq!(bent.len(), 2);
    }
}
