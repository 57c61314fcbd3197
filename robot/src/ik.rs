//! Closed-form inverse kinematics of a UR3e: all (up to 8) joint solutions for a flange pose.
//!
//! Derivation (standard DH, α1 = α4 = π/2, α5 = −π/2): write T = T1·(T2T3T4)·(T5T6). Joints
//! 2–4 are parallel, so T2T3T4 = Rz(θ234)·Rx(π/2) with a planar offset. Comparing the rows of
//! T1⁻¹·T with the product on the right gives, with R = (r_ij) and p the flange pose:
//! - row 3, position: s1·(px − d6 r13) − c1·(py − d6 r23) = d4 → two θ1 (shoulder "left/right");
//! - row 3, rotation: c5 = s1 r13 − c1 r23, s5·c6 = s1 r11 − c1 r21, s5·s6 = c1 r22 − s1 r12
//!   → two θ5 (wrist "up/down", the sign of s5) and θ6;
//! - rows 1–2: θ234 from the rotation, then a planar two-link problem for θ2, θ3 (elbow "up/down",
//!   the sign of θ3), and θ4 = θ234 − θ2 − θ3.
//!
//! Solutions are returned *canonical*: every joint in (−π, π], which is inside the UR3e's limits
//! (±2π, elbow ±π). Each canonical solution has up to 2⁵ wrapped twins (θ ± 2π on every joint but
//! the elbow); [`IkSolutions::nearest`] picks, per joint, the wrap nearest to the seed, so the best
//! wrapped variant is found without enumerating them.
//!
//! At the wrist singularity (s5 = 0) joints 4 and 6 are coaxial and only their sum is defined:
//! θ6 is set to 0 there. Poses with the wrist centre inside the shoulder cylinder (radius d4) or
//! out of reach have no solution.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Vector3};

use crate::arm::Joints;
use crate::ur3e::{DH, DhParams, JOINT_LIMITS};

/// |s5| below which the wrist counts as singular and θ6 is fixed to 0.
const WRIST_SINGULAR: f64 = 1e-12;
/// How far |cos θ3| may exceed 1 through rounding before the branch counts as out of reach.
const ELBOW_SLACK: f64 = 1e-10;

/// Which of the 8 analytic branches a solution belongs to. Away from singularities a branch
/// varies continuously with the pose, so a straight-line motion stays in one branch.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct IkBranch(u8);

impl IkBranch {
    /// All 8 branches, in index order.
    pub const ALL: [IkBranch; 8] = [
        IkBranch(0),
        IkBranch(1),
        IkBranch(2),
        IkBranch(3),
        IkBranch(4),
        IkBranch(5),
        IkBranch(6),
        IkBranch(7),
    ];

    fn new(shoulder: usize, wrist: usize, elbow: usize) -> Self {
        IkBranch((shoulder | (wrist << 1) | (elbow << 2)) as u8)
    }

    /// 0..8: bit 0 the shoulder root, bit 1 the wrist flip (s5 < 0), bit 2 the elbow (θ3 < 0).
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The second root of θ1 (θ1 = φ + π − δ instead of φ + δ).
    pub fn shoulder_second(self) -> bool {
        self.0 & 1 != 0
    }

    /// sin θ5 < 0.
    pub fn wrist_flipped(self) -> bool {
        self.0 & 2 != 0
    }

    /// θ3 < 0.
    pub fn elbow_negative(self) -> bool {
        self.0 & 4 != 0
    }
}

/// One joint solution and its branch.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct IkSolution {
    /// Joint positions (rad), each in (−π, π].
    pub q: Joints,
    /// Which analytic branch it comes from.
    pub branch: IkBranch,
}

/// Up to 8 canonical solutions, without allocation.
#[derive(Clone, Copy, Debug, Default)]
pub struct IkSolutions {
    sols: [IkSolution; 8],
    len: usize,
}

impl IkSolutions {
    /// Number of solutions (0 when the pose is unreachable).
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the pose is unreachable.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The solutions, in branch order.
    pub fn as_slice(&self) -> &[IkSolution] {
        &self.sols[..self.len]
    }

    /// The solutions, in branch order.
    pub fn iter(&self) -> std::slice::Iter<'_, IkSolution> {
        self.as_slice().iter()
    }

    /// The solution of `branch`, if that branch reaches the pose.
    pub fn branch(&self, branch: IkBranch) -> Option<&IkSolution> {
        self.iter().find(|s| s.branch == branch)
    }

    /// The solution nearest to `seed` (Euclidean joint distance) over all canonical solutions
    /// and all their wraps within the joint limits. `None` when there is no solution.
    pub fn nearest(&self, seed: &Joints) -> Option<Joints> {
        self.iter()
            .map(|s| wrap_near(&s.q, seed))
            .min_by(|a, b| joint_distance_sq(a, seed).total_cmp(&joint_distance_sq(b, seed)))
    }

    fn push(&mut self, q: Joints, branch: IkBranch) {
        self.sols[self.len] = IkSolution { q, branch };
        self.len += 1;
    }
}

impl<'a> IntoIterator for &'a IkSolutions {
    type Item = &'a IkSolution;
    type IntoIter = std::slice::Iter<'a, IkSolution>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// Squared Euclidean distance between two joint vectors.
pub fn joint_distance_sq(a: &Joints, b: &Joints) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// `q` with each joint moved by a multiple of 2π to be nearest to `seed`, staying within the
/// joint limits (the same joint angle, so the same pose).
pub fn wrap_near(q: &Joints, seed: &Joints) -> Joints {
    std::array::from_fn(|j| {
        let [lo, hi] = JOINT_LIMITS[j];
        let k = ((seed[j] - q[j]) / (2.0 * PI)).round();
        // The nearest wrap, or its neighbours if that one leaves the limits.
        [k, k - 1.0, k + 1.0]
            .into_iter()
            .map(|k| q[j] + 2.0 * PI * k)
            .filter(|v| *v >= lo && *v <= hi)
            .min_by(|a, b| (a - seed[j]).abs().total_cmp(&(b - seed[j]).abs()))
            .unwrap_or(q[j])
    })
}

/// Wrap an angle into (−π, π].
pub fn wrap_angle(x: f64) -> f64 {
    let y = x - 2.0 * PI * (x / (2.0 * PI)).round();
    if y <= -PI { y + 2.0 * PI } else { y }
}

/// All solutions for base ← flange `pose` (the UR controller's base frame, like URScript).
pub fn solve(pose: &Isometry3<f64>) -> IkSolutions {
    solve_rp(
        &DH,
        pose.rotation.to_rotation_matrix().matrix(),
        &pose.translation.vector,
    )
}

/// All solutions for a flange pose given as a rotation matrix and a position, for parameters
/// `dh`.
pub fn solve_rp(dh: &DhParams, r: &Matrix3<f64>, p: &Vector3<f64>) -> IkSolutions {
    solve_branches(dh, r, p, 0xff)
}

/// Only the solutions of the branches whose bit is set in `mask` (bit i: branch index i),
/// skipping the work for the others: the shared-grasp computation needs one branch per grasp.
pub fn solve_branches(dh: &DhParams, r: &Matrix3<f64>, p: &Vector3<f64>, mask: u8) -> IkSolutions {
    let mut out = IkSolutions::default();
    // No flange pose lies farther from the base than the links laid end to end; past that (a
    // non-finite or absurd position among them, where the squares below would overflow and
    // every joint come out NaN) there is no solution.
    let reach = dh.d1.abs() + dh.a2.abs() + dh.a3.abs() + dh.d4.abs() + dh.d5.abs() + dh.d6.abs();
    let norm = p.norm();
    if norm.is_nan() || norm > reach || !r.iter().all(|x| x.is_finite()) {
        return out;
    }
    let (r11, r12, r13) = (r[(0, 0)], r[(0, 1)], r[(0, 2)]);
    let (r21, r22, r23) = (r[(1, 0)], r[(1, 1)], r[(1, 2)]);
    let (r31, r33) = (r[(2, 0)], r[(2, 2)]);
    let (px, py, pz) = (p.x, p.y, p.z);

    // θ1: s1·A − c1·B = d4 with (A, B) the wrist centre's horizontal position.
    let a = px - dh.d6 * r13;
    let b = py - dh.d6 * r23;
    let rr = a * a + b * b;
    let h2 = rr - dh.d4 * dh.d4;
    if h2 < 0.0 || rr == 0.0 {
        return out;
    }
    let h = h2.sqrt();
    // θ1 = φ + δ or φ + π − δ, φ = atan2(B, A), δ = asin(d4/√rr): sines and cosines directly.
    let shoulders = [
        ((b * h + a * dh.d4) / rr, (a * h - b * dh.d4) / rr),
        ((-b * h + a * dh.d4) / rr, (-a * h - b * dh.d4) / rr),
    ];
    let a2a3 = 2.0 * dh.a2 * dh.a3;
    let l2 = dh.a2 * dh.a2 + dh.a3 * dh.a3;
    for (si, &(s1, c1)) in shoulders.iter().enumerate() {
        if mask & (0b0101_0101 << si) == 0 {
            continue;
        }
        let t1 = s1.atan2(c1);
        let c5 = s1 * r13 - c1 * r23;
        let u = s1 * r11 - c1 * r21; // s5·c6
        let v = c1 * r22 - s1 * r12; // s5·s6
        let s5_abs = (u * u + v * v).sqrt();
        let a234 = c1 * r11 + s1 * r21;
        let k234 = c1 * r13 + s1 * r23; // −c234·s5
        // The wrist flip negates s5, so θ5 → −θ5 and θ6 → θ6 + π: one atan2 each.
        let t5_up = s5_abs.atan2(c5);
        let singular = s5_abs < WRIST_SINGULAR;
        let t6_up = if singular { 0.0 } else { v.atan2(u) };
        for wi in 0..2 {
            if mask & (0b0001_0001 << (si + 2 * wi)) == 0 {
                continue;
            }
            let s5 = if wi == 0 { s5_abs } else { -s5_abs };
            let t5 = if wi == 0 { t5_up } else { -t5_up };
            let (s6, c6, t6) = if singular {
                (0.0, 1.0, 0.0)
            } else if wi == 0 {
                (v / s5, u / s5, t6_up)
            } else {
                (v / s5, u / s5, t6_up + PI)
            };
            // θ234 from whichever form is better conditioned.
            let (s234, c234) = if s5 * s5 > 0.5 {
                (-r33 / s5, -k234 / s5)
            } else {
                let (wx, wy) = (c5 * c6, s6);
                let w2 = wx * wx + wy * wy;
                ((r31 * wx - a234 * wy) / w2, (a234 * wx + r31 * wy) / w2)
            };
            let t234 = s234.atan2(c234);
            let kc = c1 * px + s1 * py + c234 * s5 * dh.d6 - s234 * dh.d5;
            let ks = pz - dh.d1 + s234 * s5 * dh.d6 + c234 * dh.d5;
            let mut c3 = (kc * kc + ks * ks - l2) / a2a3;
            if c3.abs() > 1.0 {
                if c3.abs() > 1.0 + ELBOW_SLACK {
                    continue;
                }
                c3 = c3.signum();
            }
            let s3_abs = (1.0 - c3 * c3).sqrt();
            let t3_up = s3_abs.atan2(c3);
            for ei in 0..2 {
                if ei == 1 && s3_abs == 0.0 {
                    break; // both elbow roots coincide
                }
                let branch = IkBranch::new(si, wi, ei);
                if mask & (1 << branch.index()) == 0 {
                    continue;
                }
                let (s3, t3) = if ei == 0 {
                    (s3_abs, t3_up)
                } else {
                    (-s3_abs, -t3_up)
                };
                // θ2 = atan2(KS, KC) − atan2(a3 s3, a2 + a3 c3), as one atan2.
                let (ya, xa) = (dh.a3 * s3, dh.a2 + dh.a3 * c3);
                let t2 = (ks * xa - kc * ya).atan2(kc * xa + ks * ya);
                let t4 = t234 - t2 - t3;
                out.push(
                    [
                        wrap_angle(t1),
                        wrap_angle(t2),
                        wrap_angle(t3),
                        wrap_angle(t4),
                        t5,
                        wrap_angle(t6),
                    ],
                    branch,
                );
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fk::flange_pose;

    fn assert_reaches(q: &Joints, pose: &Isometry3<f64>) {
        let t = flange_pose(q);
        let dp = (t.translation.vector - pose.translation.vector).norm();
        let dr = t.rotation.angle_to(&pose.rotation);
        assert!(dp < 1e-9 && dr < 1e-9, "q {q:?}: off by {dp} m, {dr} rad");
    }

    #[test]
    fn all_eight_solutions_reach_a_generic_pose() {
        let q0 = [0.4, -1.2, 1.1, -0.6, 0.9, 0.3];
        let pose = flange_pose(&q0);
        let sols = solve(&pose);
        assert_eq!(sols.len(), 8);
        for s in &sols {
            assert_reaches(&s.q, &pose);
        }
        let near = sols.nearest(&q0).unwrap();
        assert!(joint_distance_sq(&near, &q0) < 1e-18);
    }

    #[test]
    fn nearest_picks_the_wrap_next_to_the_seed() {
        let q0 = [
            0.4 - 2.0 * PI,
            -1.2,
            1.1,
            -0.6 + 2.0 * PI,
            0.9 - 2.0 * PI,
            0.3 - 2.0 * PI,
        ];
        let sols = solve(&flange_pose(&q0));
        let near = sols.nearest(&q0).unwrap();
        assert!(joint_distance_sq(&near, &q0) < 1e-18, "{near:?}");
    }

    #[test]
    fn wrist_singularity_still_reaches_the_pose() {
        let q0 = [0.2, -1.0, 1.2, -0.3, 0.0, 0.5];
        let pose = flange_pose(&q0);
        let sols = solve(&pose);
        assert!(!sols.is_empty());
        for s in &sols {
            assert_reaches(&s.q, &pose);
        }
    }

    #[test]
    fn masked_solve_returns_exactly_the_requested_branches() {
        let pose = flange_pose(&[0.4, -1.2, 1.1, -0.6, 0.9, 0.3]);
        let (r, p) = (
            pose.rotation.to_rotation_matrix().into_inner(),
            pose.translation.vector,
        );
        let all = solve_rp(&DH, &r, &p);
        for mask in [0b0000_0001u8, 0b1000_0000, 0b0011_0100, 0xff] {
            let some = solve_branches(&DH, &r, &p, mask);
            let expected: Vec<_> = all
                .iter()
                .filter(|s| mask & (1 << s.branch.index()) != 0)
                .collect();
            assert_eq!(some.iter().collect::<Vec<_>>(), expected, "mask {mask:#b}");
        }
    }

    #[test]
    fn out_of_reach_has_no_solution() {
        let pose = Isometry3::translation(0.8, 0.0, 0.2);
        assert!(solve(&pose).is_empty());
    }

    #[test]
    fn absurd_or_non_finite_positions_have_no_solution() {
        // Issue 16: a translation of 1e155 overflowed the squares and gave 8 solutions of NaN.
        for x in [1e155, 1e300, f64::MAX, f64::INFINITY, f64::NAN] {
            let sols = solve_rp(&DH, &Matrix3::identity(), &Vector3::new(x, 0.0, 0.0));
            assert!(
                sols.is_empty(),
                "x = {x}: {:?}",
                sols.iter().collect::<Vec<_>>()
            );
        }
        let r = Matrix3::from_element(f64::NAN);
        assert!(solve_rp(&DH, &r, &Vector3::new(0.2, 0.1, 0.2)).is_empty());
    }

    #[test]
    fn wrap_angle_range() {
        for x in [-7.0, -PI, -3.0, 0.0, 3.0, PI, 7.0, 100.0] {
            let y = wrap_angle(x);
            assert!(y > -PI && y <= PI);
            assert!(
                ((x - y) / (2.0 * PI)).fract().abs() < 1e-9
                    || ((x - y) / (2.0 * PI)).fract().abs() > 1.0 - 1e-9
            );
        }
    }
}
