//! fit_rope on rendered clouds: straight, bent at one or two hands, occluded, among arms, the
//! plate and outliers; the chain of elements; failures and their messages; reproducibility.

use hoist_robot::Layout;
use hoist_skills::perception::{DetectedRope, PerceptionError, RopeFitParams, fit_rope};
use nalgebra::{Isometry3, Point3, Vector3};

use crate::scene::*;

fn params() -> RopeFitParams {
    RopeFitParams::for_layout(&Layout::default())
}

/// The rope hanging from the guide sheave to the table.
fn hanging() -> Vec<Point3<f64>> {
    let g = guide();
    vec![g, Point3::new(g.x, g.y, table_z() + 0.005)]
}

/// A scene with the rope along `line`, the table, the plywood board at `plate_tilt_deg` and an
/// arm holding the rope at each of `hands` (+1 left, −1 right).
fn scene(line: &[Point3<f64>], hands: &[(Point3<f64>, f64)], plate_tilt_deg: f64) -> Scene {
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    rope(&mut s, line, 0.005);
    s.push(plate(PLYWOOD, plate_tilt_deg.to_radians()), Tag::Plate);
    for &(h, side) in hands {
        arm(&mut s, h, side);
    }
    s
}

fn deg(rad: f64) -> f64 {
    rad.to_degrees()
}

/// Every element centre lies within `tol` of the true rope axis, and the elements are equal,
/// contiguous and as many as the polyline's length in element lengths.
fn check_elements(rope: &DetectedRope, truth: &[Point3<f64>], tol: f64) {
    let el = &rope.rope;
    assert!((el.element_length_m - 0.01).abs() < 1e-12 && (el.radius_m - 0.005).abs() < 1e-12);
    assert_eq!(
        el.len(),
        (rope.length() / 0.01).round() as usize,
        "one element per 10 mm of the {:.3} m polyline",
        rope.length()
    );
    for (i, e) in el.elements.iter().enumerate() {
        let (d, _) = distance_to_polyline(truth, &e.center());
        assert!(
            d < tol,
            "element {i} at {:?} is {:.1} mm off the rope",
            e.center(),
            d * 1e3
        );
        // Elements point up the rope.
        assert!(e.axis().z > 0.0, "element {i} axis {:?}", e.axis());
    }
    for w in el.elements.windows(2) {
        let gap = (w[1].center() - w[0].center()).norm();
        assert!(gap <= 0.01 + 1e-9 && gap > 0.005, "element spacing {gap}");
    }
}

#[test]
fn straight_rope_among_arms_plate_and_outliers() {
    let line = hanging();
    let hands = [
        (Point3::new(0.35, 0.16, 1.5), 1.0),
        (Point3::new(0.35, -0.16, 1.4), -1.0),
    ];
    let s = scene(&line, &hands, 30.0);
    let frame = s.render(Noise::DEFAULT, 11);
    let (top, bottom) = visible_rope_ends(&frame, &line, &params().region);
    let rope = fit_rope(&points(&frame), &params(), 3).expect("rope found");

    assert_eq!(rope.segments.len(), 1, "{:#?}", rope.segments);
    let axis = rope.segments[0].direction;
    assert!(deg(angle(&axis, &-Vector3::z())) < 1.0, "axis {axis:?}");
    assert!(
        (rope.top() - top).norm() < 0.01,
        "top {:?}, truth {top:?}",
        rope.top()
    );
    assert!(
        (rope.bottom() - bottom).norm() < 0.03,
        "bottom {:?}, truth {bottom:?}",
        rope.bottom()
    );
    // As many elements as the seen rope is long, give or take the ends.
    let seen = (top - bottom).norm();
    assert!(
        (rope.rope.len() as f64 - seen / 0.01).abs() <= 3.0,
        "{} elements for {seen:.3} m",
        rope.rope.len()
    );
    check_elements(&rope, &line, 0.004);
    // The rope's points are inliers; the arms, plate, table and outliers are not.
    let rope_points = s
        .render(Noise::DEFAULT, 11)
        .iter()
        .filter(|(_, t)| *t == Some(Tag::Rope))
        .count();
    assert!(
        rope.inliers <= rope_points + 3 && rope.inliers * 10 >= rope_points * 9,
        "{} of {rope_points}",
        rope.inliers
    );
}

/// The right hand holding the rope 200 mm to the side of the sheave's vertical, the free end
/// hanging below it.
fn one_hand() -> (Vec<Point3<f64>>, Point3<f64>) {
    let hand = Point3::new(0.35, -0.2, 1.7);
    (
        vec![
            guide(),
            hand,
            Point3::new(hand.x, hand.y, table_z() + 0.005),
        ],
        hand,
    )
}

#[test]
fn rope_bent_at_a_hand() {
    let (line, hand) = one_hand();
    let s = scene(&line, &[(hand, -1.0)], 0.0);
    let frame = s.render(Noise::DEFAULT, 21);
    let (top, bottom) = visible_rope_ends(&frame, &line, &params().region);
    let rope = fit_rope(&points(&frame), &params(), 5).expect("rope found");

    assert_eq!(rope.segments.len(), 2, "{:#?}", rope.segments);
    assert!(deg(angle(&rope.segments[0].direction, &(hand - guide()))) < 1.0);
    // The free end below the hand is seen by under twenty points.
    assert!(deg(angle(&rope.segments[1].direction, &-Vector3::z())) < 2.0);
    assert!((rope.top() - top).norm() < 0.01);
    assert!((rope.bottom() - bottom).norm() < 0.03);
    // The bend is hidden in the gripper; the segments' lines meet there.
    let corner = rope.polyline[1];
    assert!(
        (corner - hand).norm() < 0.03,
        "corner {corner:?}, hand {hand:?}"
    );
    check_elements(&rope, &line, 0.006);
}

#[test]
fn rope_between_two_hands() {
    let (h1, h2) = (Point3::new(0.35, -0.2, 1.7), Point3::new(0.35, 0.10, 1.4));
    let line = vec![guide(), h1, h2, Point3::new(h2.x, h2.y, table_z() + 0.005)];
    let s = scene(&line, &[(h1, -1.0), (h2, 1.0)], 0.0);
    let rope = fit_rope(&s.cloud(Noise::DEFAULT, 31), &params(), 7).expect("rope found");

    assert_eq!(rope.segments.len(), 3, "{:#?}", rope.segments);
    assert!(deg(angle(&rope.segments[0].direction, &(h1 - guide()))) < 1.0);
    assert!(deg(angle(&rope.segments[1].direction, &(h2 - h1))) < 2.0);
    assert!(deg(angle(&rope.segments[2].direction, &-Vector3::z())) < 2.0);
    assert!((rope.polyline[1] - h1).norm() < 0.03 && (rope.polyline[2] - h2).norm() < 0.03);
    check_elements(&rope, &line, 0.006);
}

#[test]
fn slight_bend_is_split_not_averaged() {
    // A hand that grips the hanging rope and moves it 50 mm: the bend (3.8°) stays within the
    // inlier tube, so only the split test sees it.
    let g = guide();
    let hand = Point3::new(0.25, -0.05, 1.75);
    let line = vec![g, hand, Point3::new(hand.x, hand.y, table_z() + 0.005)];
    let s = scene(&line, &[(hand, -1.0)], 50.0);
    let rope = fit_rope(&s.cloud(Noise::DEFAULT, 41), &params(), 9).expect("rope found");
    assert!(rope.segments.len() >= 2, "{:#?}", rope.segments);
    assert!(deg(angle(&rope.segments[0].direction, &(hand - g))) < 1.0);
    // The polyline never runs back up.
    for w in rope.polyline.windows(2) {
        assert!(w[1].z < w[0].z, "{:?}", rope.polyline);
    }
    check_elements(&rope, &line, 0.008);
}

#[test]
fn occlusion_shorter_than_the_gap_is_bridged() {
    let line = hanging();
    let mut s = scene(&line, &[], 0.0);
    // A forearm-sized box between the camera and the rope.
    s.push(
        Shape::Cuboid {
            pose: Isometry3::translation(0.0, 0.08, 1.85),
            half: Vector3::new(0.05, 0.05, 0.05),
        },
        Tag::Clutter,
    );
    let frame = s.render(Noise::DEFAULT, 51);
    let (top, bottom) = visible_rope_ends(&frame, &line, &params().region);
    let rope = fit_rope(&points(&frame), &params(), 11).expect("rope found");
    assert!((rope.top() - top).norm() < 0.01);
    assert!((rope.bottom() - bottom).norm() < 0.03);
    for sg in &rope.segments {
        assert!(deg(angle(&sg.direction, &-Vector3::z())) < 1.0);
    }
    check_elements(&rope, &line, 0.004);
}

#[test]
fn heavy_outliers_and_noise() {
    let line = hanging();
    let s = scene(&line, &[(Point3::new(0.35, 0.16, 1.5), 1.0)], 20.0);
    let noise = Noise {
        sigma: 0.003,
        dropout: 0.05,
        outliers: 0.05,
        scattered: 0.05,
    };
    let p = RopeFitParams {
        noise_sigma: 0.003,
        ..params()
    };
    let frame = s.render(noise, 61);
    let rope = fit_rope(&points(&frame), &p, 13).expect("rope found");
    assert!(deg(angle(&rope.segments[0].direction, &-Vector3::z())) < 1.0);
    let (top, _) = visible_rope_ends(&frame, &line, &params().region);
    assert!((rope.top() - top).norm() < 0.015);
}

#[test]
fn same_seed_same_rope_other_seed_close() {
    let (line, hand) = one_hand();
    let cloud = scene(&line, &[(hand, -1.0)], 0.0).cloud(Noise::DEFAULT, 71);
    let a = fit_rope(&cloud, &params(), 17).unwrap();
    let b = fit_rope(&cloud, &params(), 17).unwrap();
    assert_eq!(a, b);
    for seed in 18..22 {
        let c = fit_rope(&cloud, &params(), seed).unwrap();
        assert!((a.top() - c.top()).norm() < 0.005);
        assert!(deg(angle(&a.segments[0].direction, &c.segments[0].direction)) < 0.5);
    }
}

#[test]
fn empty_and_non_finite_clouds() {
    assert_eq!(
        fit_rope(&[], &params(), 1),
        Err(PerceptionError::EmptyCloud)
    );
    let nan = vec![Point3::new(f64::NAN, 0.0, 1.0); 100];
    let err = fit_rope(&nan, &params(), 1).unwrap_err();
    assert_eq!(err, PerceptionError::EmptyCloud);
    assert_eq!(
        err.to_string(),
        "the point cloud is empty (no finite points)"
    );
}

#[test]
fn rope_outside_the_region() {
    // Only the table: nothing in the corridor.
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    let clean = Noise {
        outliers: 0.0,
        scattered: 0.0,
        ..Noise::DEFAULT
    };
    let cloud = s.cloud(clean, 81);
    let err = fit_rope(&cloud, &params(), 1).unwrap_err();
    assert!(
        matches!(err, PerceptionError::NothingInRegion { object: "rope", .. }),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("rope region") && msg.contains("outside the region"),
        "{msg}"
    );
    assert!(
        msg.contains("radius 450 mm around x = 250 mm, y = 0 mm"),
        "{msg}"
    );
    // The plate's corner and scattered outliers in the corridor are no rope either.
    s.push(plate(PLYWOOD, 0.0), Tag::Plate);
    let err = fit_rope(&s.cloud(Noise::DEFAULT, 81), &params(), 1).unwrap_err();
    assert!(matches!(err, PerceptionError::NoRopeLine { .. }), "{err:?}");
}

#[test]
fn too_few_points() {
    let cloud: Vec<_> = (0..5)
        .map(|i| Point3::new(0.25, 0.0, 1.5 + 0.05 * i as f64))
        .collect();
    let err = fit_rope(&cloud, &params(), 1).unwrap_err();
    assert!(
        matches!(
            err,
            PerceptionError::TooFewPoints {
                found: 5,
                needed: 8,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .starts_with("only 5 points in the rope region"),
        "{err}"
    );
}

#[test]
fn a_wall_or_a_rope_away_from_the_sheave_is_no_rope() {
    // A wall in the corridor: plenty of points, no line with an empty annulus.
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    s.push(
        Shape::Cuboid {
            pose: Isometry3::translation(0.35, 0.0, 1.8),
            half: Vector3::new(0.01, 0.2, 0.4),
        },
        Tag::Clutter,
    );
    let err = fit_rope(&s.cloud(Noise::DEFAULT, 91), &params(), 1).unwrap_err();
    assert!(matches!(err, PerceptionError::NoRopeLine { .. }), "{err:?}");
    assert!(
        err.to_string().contains("within 50 mm of the guide sheave"),
        "{err}"
    );

    // A rope 150 mm beside the sheave's vertical: a fine line, but not the one from the sheave.
    let g = guide();
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    rope(
        &mut s,
        &[
            Point3::new(g.x + 0.15, g.y, g.z),
            Point3::new(g.x + 0.15, g.y, 1.2),
        ],
        0.005,
    );
    let err = fit_rope(&s.cloud(Noise::DEFAULT, 92), &params(), 1).unwrap_err();
    assert!(matches!(err, PerceptionError::NoRopeLine { .. }), "{err:?}");
}

#[test]
fn invalid_parameters_name_the_field() {
    let cloud = hanging();
    let cases: [(RopeFitParams, &str); 5] = [
        (
            RopeFitParams {
                rope_radius: 0.0,
                ..params()
            },
            "rope_radius",
        ),
        (
            RopeFitParams {
                element_length: f64::NAN,
                ..params()
            },
            "element_length",
        ),
        (
            RopeFitParams {
                confidence: 1.0,
                ..params()
            },
            "confidence",
        ),
        (
            RopeFitParams {
                max_segments: 0,
                ..params()
            },
            "max_segments",
        ),
        (
            RopeFitParams {
                region: hoist_skills::perception::RopeRegion {
                    z_min: 2.0,
                    z_max: 1.0,
                    ..params().region
                },
                ..params()
            },
            "region.z_min",
        ),
    ];
    for (p, field) in cases {
        match fit_rope(&cloud, &p, 1) {
            Err(PerceptionError::InvalidParameter { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
}
