//! Synthetic scenes for the perception tests and benchmark: analytic shapes (capsules for the
//! rope and arm links, boxes for the table, plate and gripper) seen by the default layout's
//! 160×120 depth camera, one ray per pixel as the simulator casts them, with Gaussian depth
//! noise along the ray, dropouts and outliers, all seeded. The shapes are ray-cast exactly, so
//! the clouds show what a camera shows: only the near side of things, occlusions, and point
//! densities that fall off with distance and obliquity.

#![allow(dead_code)]

use hoist_robot::Layout;
use nalgebra::{Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// Which object a shape belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    Rope,
    Plate,
    Table,
    Clutter,
}

#[derive(Clone, Copy, Debug)]
pub enum Shape {
    /// The segment a–b swept by a sphere of radius r.
    Capsule {
        a: Point3<f64>,
        b: Point3<f64>,
        r: f64,
    },
    /// A box of half extents `half` at `pose` (world ← box).
    Cuboid {
        pose: Isometry3<f64>,
        half: Vector3<f64>,
    },
}

/// A shape prepared for ray casting with plain arithmetic (the tests run unoptimised): a
/// bounding sphere to skip most rays, then the exact intersection.
enum Prepared {
    Capsule {
        a: [f64; 3],
        ba: [f64; 3],
        r: f64,
        center: [f64; 3],
        radius: f64,
    },
    Cuboid {
        /// Rows of the box ← world rotation.
        rows: [[f64; 3]; 3],
        origin: [f64; 3],
        half: [f64; 3],
        radius: f64,
    },
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Whether the ray `o + s d` (unit d) passes within `radius` of `c` ahead of `o`.
fn near_sphere(o: &[f64; 3], d: &[f64; 3], c: &[f64; 3], radius: f64) -> bool {
    let oc = sub(c, o);
    let t = dot(&oc, d);
    let far = dot(&oc, &oc) - t * t;
    far <= radius * radius && (t > 0.0 || dot(&oc, &oc) <= radius * radius)
}

impl Prepared {
    fn new(shape: &Shape) -> Prepared {
        match *shape {
            Shape::Capsule { a, b, r } => {
                let c = nalgebra::center(&a, &b);
                Prepared::Capsule {
                    a: [a.x, a.y, a.z],
                    ba: [b.x - a.x, b.y - a.y, b.z - a.z],
                    r,
                    center: [c.x, c.y, c.z],
                    radius: 0.5 * (b - a).norm() + r,
                }
            }
            Shape::Cuboid { pose, half } => {
                let m = pose.rotation.to_rotation_matrix().into_inner();
                let t = pose.translation.vector;
                Prepared::Cuboid {
                    rows: std::array::from_fn(|i| [m[(0, i)], m[(1, i)], m[(2, i)]]),
                    origin: [t.x, t.y, t.z],
                    half: [half.x, half.y, half.z],
                    radius: half.norm(),
                }
            }
        }
    }

    /// Distance along the unit ray `o + s d` to the first hit, if any.
    fn cast(&self, o: &[f64; 3], d: &[f64; 3]) -> Option<f64> {
        match self {
            Prepared::Capsule {
                a,
                ba,
                r,
                center,
                radius,
            } => near_sphere(o, d, center, *radius)
                .then(|| cast_capsule(o, d, a, ba, *r))
                .flatten(),
            Prepared::Cuboid {
                rows,
                origin,
                half,
                radius,
            } => {
                if !near_sphere(o, d, origin, *radius) {
                    return None;
                }
                let v = sub(o, origin);
                let lo = rows.map(|r| dot(&r, &v));
                let ld = rows.map(|r| dot(&r, d));
                cast_box(&lo, &ld, half)
            }
        }
    }
}

/// Ray–capsule intersection (the cylinder's side, then the end spheres), after Quílez.
fn cast_capsule(o: &[f64; 3], d: &[f64; 3], a: &[f64; 3], ba: &[f64; 3], r: f64) -> Option<f64> {
    let oa = sub(o, a);
    let baba = dot(ba, ba);
    let bard = dot(ba, d);
    let baoa = dot(ba, &oa);
    let rdoa = dot(d, &oa);
    let oaoa = dot(&oa, &oa);
    let qa = baba - bard * bard;
    let qb = baba * rdoa - baoa * bard;
    let qc = baba * oaoa - baoa * baoa - r * r * baba;
    let h = qb * qb - qa * qc;
    if h >= 0.0 && qa > 1e-12 {
        let t = (-qb - h.sqrt()) / qa;
        let y = baoa + t * bard;
        if t > 0.0 && y > 0.0 && y < baba {
            return Some(t);
        }
    }
    let b = [a[0] + ba[0], a[1] + ba[1], a[2] + ba[2]];
    let sphere = |c: &[f64; 3]| {
        let oc = sub(o, c);
        let bq = dot(&oc, d);
        let cq = dot(&oc, &oc) - r * r;
        let hq = bq * bq - cq;
        (hq >= 0.0).then(|| -bq - hq.sqrt()).filter(|t| *t > 0.0)
    };
    match (sphere(a), sphere(&b)) {
        (Some(x), Some(y)) => Some(x.min(y)),
        (x, y) => x.or(y),
    }
}

/// Ray–box intersection in the box frame (slabs).
fn cast_box(o: &[f64; 3], d: &[f64; 3], half: &[f64; 3]) -> Option<f64> {
    let (mut t0, mut t1) = (f64::NEG_INFINITY, f64::INFINITY);
    for i in 0..3 {
        if d[i].abs() < 1e-15 {
            if o[i].abs() > half[i] {
                return None;
            }
            continue;
        }
        let a = (-half[i] - o[i]) / d[i];
        let b = (half[i] - o[i]) / d[i];
        t0 = t0.max(a.min(b));
        t1 = t1.min(a.max(b));
    }
    (t0 <= t1 && t0 > 0.0).then_some(t0)
}

/// Camera noise of one frame.
#[derive(Clone, Copy, Debug)]
pub struct Noise {
    /// Standard deviation along the ray (m).
    pub sigma: f64,
    /// Fraction of rays that return nothing.
    pub dropout: f64,
    /// Fraction of returned points replaced by a random depth along the ray.
    pub outliers: f64,
    /// Extra points scattered uniformly in the box around the scene, as a fraction of the hits.
    pub scattered: f64,
}

impl Noise {
    /// The simulator's default camera noise plus 1% outliers and 1% scattered points.
    pub const DEFAULT: Noise = Noise {
        sigma: 0.002,
        dropout: 0.01,
        outliers: 0.01,
        scattered: 0.01,
    };
    pub const NONE: Noise = Noise {
        sigma: 0.0,
        dropout: 0.0,
        outliers: 0.0,
        scattered: 0.0,
    };
}

/// A labelled scene.
#[derive(Clone, Debug, Default)]
pub struct Scene {
    pub shapes: Vec<(Shape, Tag)>,
}

impl Scene {
    pub fn push(&mut self, shape: Shape, tag: Tag) {
        self.shapes.push((shape, tag));
    }

    /// Renders the scene from the default layout's camera: points (world) and the tag of the
    /// shape each came from (`None` for outliers).
    pub fn render(&self, noise: Noise, seed: u64) -> Vec<(Point3<f64>, Option<Tag>)> {
        let cam = Layout::default().camera;
        let pose = cam.pose();
        let origin = Point3::from(pose.translation.vector);
        let (w, h) = (cam.width_px, cam.height_px);
        let f = 0.5 * f64::from(h) / (0.5 * cam.fov_y).tan();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        let gauss = Normal::new(0.0, noise.sigma).expect("finite sigma");
        let mut out = Vec::with_capacity((w * h) as usize);
        let prepared: Vec<(Prepared, Tag)> = self
            .shapes
            .iter()
            .map(|(s, t)| (Prepared::new(s), *t))
            .collect();
        let o = [origin.x, origin.y, origin.z];
        for v in 0..h {
            for u in 0..w {
                let x = (f64::from(u) + 0.5 - 0.5 * f64::from(w)) / f;
                let y = (f64::from(v) + 0.5 - 0.5 * f64::from(h)) / f;
                let dir = pose.rotation * Vector3::new(x, y, 1.0).normalize();
                let d = [dir.x, dir.y, dir.z];
                let hit = prepared
                    .iter()
                    .filter_map(|(s, tag)| s.cast(&o, &d).map(|t| (t, *tag)))
                    .min_by(|a, b| a.0.total_cmp(&b.0));
                let Some((depth, tag)) = hit else {
                    continue;
                };
                let (drop, outlier, od): (f64, f64, f64) =
                    (rng.random(), rng.random(), rng.random());
                let e = gauss.sample(&mut rng);
                if drop < noise.dropout {
                    continue;
                }
                if outlier < noise.outliers {
                    out.push((origin + dir * (0.3 + od * (depth - 0.3)), None));
                } else {
                    out.push((origin + dir * (depth + e), Some(tag)));
                }
            }
        }
        let scattered = (noise.scattered * out.len() as f64).round() as usize;
        for _ in 0..scattered {
            let p = Point3::new(
                rng.random_range(-0.2..1.0),
                rng.random_range(-0.6..0.9),
                rng.random_range(1.0..2.5),
            );
            out.push((p, None));
        }
        out
    }

    /// Rendered points without labels.
    pub fn cloud(&self, noise: Noise, seed: u64) -> Vec<Point3<f64>> {
        self.render(noise, seed)
            .into_iter()
            .map(|(p, _)| p)
            .collect()
    }
}

/// The default table as a box.
pub fn table() -> Shape {
    let t = Layout::default().table;
    Shape::Cuboid {
        pose: Isometry3::translation(
            0.5 * (t.x[0] + t.x[1]),
            0.5 * (t.y[0] + t.y[1]),
            t.top_z - 0.5 * t.thickness,
        ),
        half: Vector3::new(
            0.5 * (t.x[1] - t.x[0]),
            0.5 * (t.y[1] - t.y[0]),
            0.5 * t.thickness,
        ),
    }
}

/// A rope of radius `r` along `polyline`.
pub fn rope(scene: &mut Scene, polyline: &[Point3<f64>], r: f64) {
    for w in polyline.windows(2) {
        scene.push(
            Shape::Capsule {
                a: w[0],
                b: w[1],
                r,
            },
            Tag::Rope,
        );
    }
}

/// A plate's size: h from the pivot edge to the hooked edge, l along the pivot edge, w thick.
#[derive(Clone, Copy, Debug)]
pub struct PlateSize {
    pub h: f64,
    pub l: f64,
    pub w: f64,
}

/// The paper's plates (Table I).
pub const ACRYLIC: PlateSize = PlateSize {
    h: 0.3,
    l: 0.3,
    w: 0.04,
};
pub const STAINLESS: PlateSize = PlateSize {
    h: 0.3,
    l: 0.4,
    w: 0.15,
};
pub const PLYWOOD: PlateSize = PlateSize {
    h: 0.5,
    l: 0.4,
    w: 0.044,
};

/// The plate turned by `tilt` (rad) about −x from lying flat where the simulator puts it by
/// default (pivot edge 50 mm plus one plate height inside the table's +y edge, x under the
/// pulley pin), resting on its pivot edge up to vertical and on the other bottom edge past it.
pub fn plate_pose(size: PlateSize, tilt: f64) -> Isometry3<f64> {
    let layout = Layout::default();
    let pivot_y = layout.table.y[1] - size.h - 0.05;
    let rot = UnitQuaternion::from_axis_angle(&-Vector3::x_axis(), tilt);
    let (hh, hw) = (0.5 * size.h, 0.5 * size.w);
    // Past vertical the plate rolls onto its upper face's pivot-side edge, a thickness further.
    let (edge, contact_y) = if tilt <= std::f64::consts::FRAC_PI_2 {
        (Vector3::new(0.0, hh, -hw), pivot_y)
    } else {
        (Vector3::new(0.0, hh, hw), pivot_y + size.w)
    };
    let contact = Vector3::new(layout.pulley_pin.x, contact_y, layout.table.top_z);
    Isometry3::from_parts(Translation3::from(contact - rot * edge), rot)
}

pub fn plate(size: PlateSize, tilt: f64) -> Shape {
    Shape::Cuboid {
        pose: plate_pose(size, tilt),
        half: Vector3::new(0.5 * size.l, 0.5 * size.h, 0.5 * size.w),
    }
}

/// An arm-like chain reaching a hand at `hand` from the arm base on the `side` (+1 left,
/// −1 right): forearm and upper-arm capsules, a wrist, and a two-pad gripper around the hand.
pub fn arm(scene: &mut Scene, hand: Point3<f64>, side: f64) {
    let base = Point3::new(0.0, side * 0.2585, 1.6105);
    let wrist = hand + Vector3::new(-0.12, side * 0.05, 0.03);
    let elbow = nalgebra::center(&base, &wrist) + Vector3::new(0.05, side * 0.15, 0.15);
    for (a, b, r) in [
        (base, elbow, 0.05),
        (elbow, wrist, 0.04),
        (wrist, hand + Vector3::new(-0.05, 0.0, 0.0), 0.035),
    ] {
        scene.push(Shape::Capsule { a, b, r }, Tag::Clutter);
    }
    for s in [-1.0, 1.0] {
        scene.push(
            Shape::Cuboid {
                pose: Isometry3::translation(hand.x, hand.y + s * 0.012, hand.z),
                half: Vector3::new(0.01, 0.004, 0.018),
            },
            Tag::Clutter,
        );
    }
}

/// The guide sheave of the default layout.
pub fn guide() -> Point3<f64> {
    Layout::default().guide_sheave
}

/// The default table top height.
pub fn table_z() -> f64 {
    Layout::default().table.top_z
}

/// Distance from `p` to the polyline `line`, and the nearest point on it.
pub fn distance_to_polyline(line: &[Point3<f64>], p: &Point3<f64>) -> (f64, Point3<f64>) {
    line.windows(2)
        .map(|w| {
            let ab = w[1] - w[0];
            let t = ((p - w[0]).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
            let q = w[0] + ab * t;
            ((p - q).norm(), q)
        })
        .min_by(|a, b| a.0.total_cmp(&b.0))
        .expect("a polyline of two points or more")
}

/// The highest and lowest points of the rope's axis seen in a rendered frame, inside
/// `region`: the feet on the polyline of its highest and lowest rope points that have two more
/// rope points within 100 mm below (above) them: lone points at the ends do not count, as in
/// `fit_rope`.
pub fn visible_rope_ends(
    frame: &[(Point3<f64>, Option<Tag>)],
    line: &[Point3<f64>],
    region: &hoist_skills::perception::RopeRegion,
) -> (Point3<f64>, Point3<f64>) {
    let mut feet: Vec<Point3<f64>> = frame
        .iter()
        .filter(|(p, t)| *t == Some(Tag::Rope) && region.contains(p))
        .map(|(p, _)| distance_to_polyline(line, p).1)
        .collect();
    feet.sort_by(|a, b| b.z.total_cmp(&a.z));
    let top = (0..feet.len())
        .find(|&i| i + 2 < feet.len() && (feet[i + 2] - feet[i]).norm() <= 0.1)
        .map_or(feet[0], |i| feet[i]);
    let bottom = (0..feet.len())
        .rev()
        .find(|&i| i >= 2 && (feet[i - 2] - feet[i]).norm() <= 0.1)
        .map_or(feet[feet.len() - 1], |i| feet[i]);
    (top, bottom)
}

/// The points of a rendered frame.
pub fn points(frame: &[(Point3<f64>, Option<Tag>)]) -> Vec<Point3<f64>> {
    frame.iter().map(|(p, _)| *p).collect()
}

/// Angle between two directions (rad).
pub fn angle(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.angle(b)
}
