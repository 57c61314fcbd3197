//! Property tests of the kinematics: FK∘IK = id on every solution, the generating
//! configuration is among the solutions, and nearest-to-seed returns the seed itself.

use std::f64::consts::PI;

use hoist_robot::{fk, ik};
use proptest::prelude::*;

fn joints() -> impl Strategy<Value = [f64; 6]> {
    (
        -2.0 * PI..2.0 * PI,
        -2.0 * PI..2.0 * PI,
        -PI..PI,
        -2.0 * PI..2.0 * PI,
        -2.0 * PI..2.0 * PI,
        -2.0 * PI..2.0 * PI,
    )
        .prop_map(|(a, b, c, d, e, f)| [a, b, c, d, e, f])
}

proptest! {
    #![proptest_config(crate::common::proptest_config(2000))]

    #[test]
    fn fk_of_ik_is_identity(q in joints()) {
        let pose = fk::flange_pose(&q);
        let sols = ik::solve(&pose);
        prop_assert!(!sols.is_empty());
        for s in &sols {
            let t = fk::flange_pose(&s.q);
            prop_assert!((t.translation.vector - pose.translation.vector).norm() < 1e-9);
            prop_assert!(t.rotation.angle_to(&pose.rotation) < 1e-9);
            prop_assert!(hoist_robot::ur3e::within_limits(&s.q, 0.0));
        }
    }

    #[test]
    fn nearest_to_the_generating_configuration_is_itself(q in joints()) {
        // Away from the wrist singularity, where q4 and q6 are not unique.
        prop_assume!(q[4].sin().abs() > 1e-3);
        let near = ik::solve(&fk::flange_pose(&q)).nearest(&q).unwrap();
        for j in 0..6 {
            prop_assert!((near[j] - q[j]).abs() < 1e-7, "joint {}: {} vs {}", j, near[j], q[j]);
        }
    }
}
