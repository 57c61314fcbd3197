//! Executing a plan: the holding arm's rope profile (hold in s_i, loosen in s_i′, take in or pay
//! out as the hook moves), the fingertip placement and the rope grasps.

use hoist_robot::{ArmId, Layout, Robot};
use hoist_skills::tumbling::optimiser::RopeAction;
use hoist_skills::tumbling::push::{Fingertip, resample, rope_profile};
use hoist_skills::tumbling::rope_hands::rope_grasps;
use nalgebra::{Point3, UnitQuaternion, Vector3};

use crate::common::base_plan;

/// At every instant the rope is just taut: taken in = falls × the hook's approach to the pin;
/// in each loosened state it is `slack` longer than on the straight line between the instants.
#[test]
fn the_rope_profile_holds_at_instants_and_loosens_between() {
    let plan = base_plan("plywood");
    let falls = 4.0;
    let slack = 0.015;
    let profile = rope_profile(plan, falls, slack);
    let d0 = plan.instants[0].hook_to_pin;
    let at = |t: f64| {
        profile
            .iter()
            .find(|p| (p.0 - t).abs() < 1e-9)
            .map(|p| p.1)
            .expect("a point at the instant")
    };
    for (i, p) in plan.instants.iter().enumerate() {
        let expected = falls * (d0 - p.hook_to_pin);
        assert!(
            (at(i as f64 * plan.settings.dt) - expected).abs() < 1e-12,
            "instant {i}"
        );
    }
    let loosened = plan
        .instants
        .iter()
        .filter(|p| p.rope == RopeAction::HoldThenLoosen)
        .count();
    // One loosening point per hold-then-loosen instant except the last instant's.
    assert!(profile.len() >= plan.instants.len() + loosened.saturating_sub(1));
    for w in plan.instants.windows(2) {
        if w[0].rope != RopeAction::HoldThenLoosen {
            continue;
        }
        let t = (w[0].step as f64 + 0.35) * plan.settings.dt;
        let (sa, sb) = (
            falls * (d0 - w[0].hook_to_pin),
            falls * (d0 - w[1].hook_to_pin),
        );
        let line = sa + 0.35 * (sb - sa);
        assert!((at(t) - (line - slack)).abs() < 1e-12, "step {}", w[0].step);
    }
    // The hook moves relative to the pin: the holding arm has rope to move.
    let most = profile.iter().map(|p| p.1).fold(f64::MIN, f64::max);
    let least = profile.iter().map(|p| p.1).fold(f64::MAX, f64::min);
    assert!(most - least > 0.02, "{least}..{most}");
    let last = profile.last().unwrap().1;
    // Resampling keeps the ends and interpolates in between.
    let r = resample(&profile, 0.1);
    assert_eq!(r.first().unwrap().1, 0.0);
    assert!((r.last().unwrap().1 - last).abs() < 1e-12);
    assert!(r.windows(2).all(|w| w[1].0 > w[0].0));
}

/// The fingertip's deepest pad corner lands on the pushing point, `depth` into the face,
/// whatever the tool's orientation.
#[test]
fn the_deepest_pad_corner_is_placed_on_the_point() {
    let robot = Robot::new(Layout::default()).unwrap();
    let tip = Fingertip::new(&robot, ArmId::Left);
    let press = Vector3::new(0.0, 0.8, 0.6).normalize();
    let contact = Point3::new(0.5, 0.2, 1.3);
    for (roll, pitch) in [(0.0, 0.0), (0.3, 0.5), (-1.0, 0.9)] {
        let rot = UnitQuaternion::from_euler_angles(roll, pitch, 0.4);
        let tcp = tip.tcp_for(&rot, &contact, &press, 0.002);
        // The TCP lies behind the face: the tool reaches it from outside the plate.
        let behind = (Point3::from(tcp.translation.vector) - contact).dot(&press);
        assert!(behind < 0.0, "{behind}");
        // Pressing deeper moves the tool along the press direction by exactly the difference.
        let deeper = tip.tcp_for(&rot, &contact, &press, 0.005);
        let shift = deeper.translation.vector - tcp.translation.vector;
        assert!((shift - press * 0.003).norm() < 1e-12, "{shift}");
        assert_eq!(deeper.rotation, rot);
    }
}

/// Rope grasps hold the rope across the pads: the approach perpendicular to it, the tool's y
/// along it, all centred on the point.
#[test]
fn rope_grasps_are_across_the_rope() {
    let point = Point3::new(0.25, 0.0, 1.6);
    let axis = Vector3::new(0.05, -0.25, -1.0).normalize();
    let grasps = rope_grasps(&point, &axis);
    assert_eq!(grasps.len(), 32);
    for g in &grasps {
        let z = g.rotation * Vector3::z();
        let y = g.rotation * Vector3::y();
        assert!(z.dot(&axis).abs() < 1e-9);
        assert!((y.dot(&axis).abs() - 1.0).abs() < 1e-9);
        assert!((Point3::from(g.translation.vector) - point).norm() < 1e-12);
    }
}
