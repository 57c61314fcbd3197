//! Shared helpers of the integration tests.

use std::sync::{Arc, OnceLock};

use hoist_robot::{Layout, Robot};
use nalgebra::Isometry3;
use proptest::test_runner::{Config, RngSeed};

/// The shipped robot in the default layout, loaded once.
pub fn robot() -> Arc<Robot> {
    static ROBOT: OnceLock<Arc<Robot>> = OnceLock::new();
    ROBOT
        .get_or_init(|| Arc::new(Robot::new(Layout::default()).expect("shipped URDF loads")))
        .clone()
}

/// Position (m) and angle (rad) between two poses.
pub fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    (
        (a.translation.vector - b.translation.vector).norm(),
        a.rotation.angle_to(&b.rotation),
    )
}

/// Property-test settings: `cases` cases from a fixed seed, so CI runs the same cases every time
/// (`HOIST_PROPTEST_SEED` explores others locally), and no regression files written into the
/// source tree — a case found this way becomes a named test.
pub fn proptest_config(cases: u32) -> Config {
    let seed = std::env::var("HOIST_PROPTEST_SEED").map_or(0x5eed, |s| {
        s.parse()
            .unwrap_or_else(|_| panic!("HOIST_PROPTEST_SEED={s:?} is not a u64"))
    });
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}
