//! Property tests over random scenes (proptest, fixed seed so CI is reproducible): random plate
//! tilts for fit_plate, random hand positions for fit_rope.

use hoist_robot::Layout;
use hoist_skills::perception::{RopeFitParams, fit_plate, fit_rope};
use nalgebra::Point3;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

use crate::plate::{PLATES, known, plate_scene};
use crate::scene::*;

fn config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(0x5eed),
        failure_persistence: None,
        ..Config::default()
    }
}

proptest! {
    #![proptest_config(config(48))]

    /// With the box model the tilt is within 1° anywhere from flat to 120°, for any plate,
    /// noise draw and hint within 10° of the truth (or none).
    #[test]
    fn plate_tilt_within_a_degree(
        plate in 0usize..3,
        tilt_deg in 0.0f64..120.0,
        hint_off in prop::option::of(-10.0f64..10.0),
        seed in any::<u64>(),
    ) {
        let (name, size) = PLATES[plate];
        let (region, model) = known(size);
        let params = hoist_skills::perception::PlateFitParams {
            region: Some(region),
            model: Some(model),
            tilt_hint: hint_off.map(|o| (tilt_deg + o).to_radians()),
            ..hoist_skills::perception::PlateFitParams::for_layout(&Layout::default())
        };
        let cloud = plate_scene(size, tilt_deg).cloud(Noise::DEFAULT, seed);
        let fit = fit_plate(&cloud, &params, seed).map_err(|e| TestCaseError::fail(format!("{name} at {tilt_deg:.1}°: {e}")))?;
        let err = (fit.tilt.to_degrees() - tilt_deg).abs();
        prop_assert!(err < 1.0, "{} at {:.2}°: read {:.2}° ({:?})", name, tilt_deg, fit.tilt.to_degrees(), fit.seen);
    }

    /// Without the model, where the camera sees a large face (away from the band where it is
    /// edge-on, 45° to 70° for these plates), the face gives the tilt within 1°.
    #[test]
    fn plate_tilt_from_the_face(
        plate in 0usize..3,
        tilt_deg in prop_oneof![0.0f64..40.0, 75.0f64..120.0],
        seed in any::<u64>(),
    ) {
        let (name, size) = PLATES[plate];
        let (region, _) = known(size);
        let params = hoist_skills::perception::PlateFitParams {
            region: Some(region),
            tilt_hint: Some((tilt_deg - 5.0).to_radians()),
            ..hoist_skills::perception::PlateFitParams::for_layout(&Layout::default())
        };
        let cloud = plate_scene(size, tilt_deg).cloud(Noise::DEFAULT, seed);
        let fit = fit_plate(&cloud, &params, seed).map_err(|e| TestCaseError::fail(format!("{name} at {tilt_deg:.1}°: {e}")))?;
        let err = (fit.tilt.to_degrees() - tilt_deg).abs();
        prop_assert!(err < 1.0, "{} at {:.2}°: read {:.2}°", name, tilt_deg, fit.tilt.to_degrees());
    }

    /// A hand holding the rope where the arms grasp it (z 1.3–1.75 m, SPEC §3), 100–250 mm to
    /// either side of the sheave, the plate lifted up to 60° (it hides part of the rope): the
    /// top segment's axis within 1.5° of the rope's (1° where 0.5 m of it is seen unbroken;
    /// here the plate or the arm may leave two short runs), its top within 10 mm of the highest
    /// point seen, every element within 20 mm of the rope (a bend hidden in the gripper with
    /// few points below it is approximated by one line).
    #[test]
    fn rope_held_by_a_hand(
        left in any::<bool>(),
        x in 0.2f64..0.4,
        y in 0.1f64..0.25,
        z in 1.3f64..1.75,
        plate_tilt_deg in 0.0f64..60.0,
        seed in any::<u64>(),
    ) {
        let side = if left { 1.0 } else { -1.0 };
        let g = guide();
        let hand = Point3::new(x, side * y, z);
        let line = vec![g, hand, Point3::new(hand.x, hand.y, table_z() + 0.005)];
        let mut s = Scene::default();
        s.push(table(), Tag::Table);
        rope(&mut s, &line, 0.005);
        s.push(plate(PLYWOOD, plate_tilt_deg.to_radians()), Tag::Plate);
        arm(&mut s, hand, side);
        let params = RopeFitParams::for_layout(&Layout::default());
        let frame = s.render(Noise::DEFAULT, seed);
        let (top, _) = visible_rope_ends(&frame, &line, &params.region);
        let rope = fit_rope(&points(&frame), &params, seed)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let axis_err = angle(&rope.segments[0].direction, &(hand - g)).to_degrees();
        prop_assert!(axis_err < 1.5, "axis {:.2}° off", axis_err);
        prop_assert!((rope.top() - top).norm() < 0.01, "top {:?}, seen {:?}", rope.top(), top);
        for e in &rope.rope.elements {
            let (d, _) = distance_to_polyline(&line, &e.center());
            prop_assert!(d < 0.02, "element at {:?} {:.1} mm off", e.center(), d * 1e3);
        }
    }
}
