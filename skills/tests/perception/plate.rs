//! fit_plate on rendered clouds: the paper's three plates from flat to past vertical, with and
//! without the box model and the hint; the table when the plate lies flat; a flipped plate;
//! clutter; failures and their messages; reproducibility.

use hoist_robot::Layout;
use hoist_skills::perception::{
    PerceptionError, PlateBox, PlateFit, PlateFitParams, Region, SeenFace, fit_plate,
    tilt_about_axis,
};
use nalgebra::{Isometry3, Point3, Vector3};

use crate::scene::*;

/// The plates of the paper's Table I, by name.
pub const PLATES: [(&str, PlateSize); 3] = [
    ("acrylic", ACRYLIC),
    ("stainless", STAINLESS),
    ("plywood", PLYWOOD),
];

/// Midpoint of the plate's pivot edge where the scenes put it.
pub fn pivot(size: PlateSize) -> Point3<f64> {
    let t = Layout::default().table;
    Point3::new(0.58, t.y[1] - size.h - 0.05, t.top_z)
}

/// What DetectPlate knows about a plate: where it can be, and its box.
pub fn known(size: PlateSize) -> (Region, PlateBox) {
    let p = pivot(size);
    let region = Region::plate_sweep(&p, size.l, size.h, size.w, 0.05);
    let model = PlateBox {
        pivot: p,
        h: size.h,
        l: size.l,
        w: size.w,
    };
    (region, model)
}

/// The table, the plate at `tilt_deg`, the rope hanging from the sheave and both arms near it.
pub fn plate_scene(size: PlateSize, tilt_deg: f64) -> Scene {
    let g = guide();
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    s.push(plate(size, tilt_deg.to_radians()), Tag::Plate);
    rope(
        &mut s,
        &[g, Point3::new(g.x, g.y, table_z() + 0.005)],
        0.005,
    );
    arm(&mut s, Point3::new(0.3, 0.1, 1.5), 1.0);
    arm(&mut s, Point3::new(0.3, -0.1, 1.4), -1.0);
    s
}

fn params(size: PlateSize, hint_deg: Option<f64>, with_model: bool) -> PlateFitParams {
    let (region, model) = known(size);
    PlateFitParams {
        region: Some(region),
        model: with_model.then_some(model),
        tilt_hint: hint_deg.map(f64::to_radians),
        ..PlateFitParams::for_layout(&Layout::default())
    }
}

fn fit(size: PlateSize, tilt_deg: f64, p: &PlateFitParams, seed: u64) -> PlateFit {
    let cloud = plate_scene(size, tilt_deg).cloud(Noise::DEFAULT, seed);
    fit_plate(&cloud, p, seed).unwrap_or_else(|e| panic!("tilt {tilt_deg}°: {e}"))
}

fn error_deg(f: &PlateFit, tilt_deg: f64) -> f64 {
    (f.tilt.to_degrees() - tilt_deg).abs()
}

#[test]
fn tilt_within_a_degree_from_flat_to_past_vertical_with_the_box_model() {
    for (name, size) in PLATES {
        for tilt in (0..=120).step_by(10).map(f64::from) {
            for hint in [None, Some(tilt - 5.0)] {
                let f = fit(size, tilt, &params(size, hint, true), tilt as u64);
                let e = error_deg(&f, tilt);
                assert!(
                    e < 1.0,
                    "{name} at {tilt}° (hint {hint:?}): read {:.2}° ({:?})",
                    f.tilt.to_degrees(),
                    f.seen
                );
            }
        }
    }
}

#[test]
fn tilt_from_the_face_alone_with_a_hint() {
    // Without the model the large face gives the tilt wherever the camera sees it; in the band
    // where it is edge-on (55° to 61° for these plates) the edge face is read, less precisely,
    // or the thin acrylic board shows no face big enough.
    for (name, size) in PLATES {
        for tilt in (0..=120).step_by(10).map(f64::from) {
            let p = params(size, Some(tilt - 5.0), false);
            let cloud = plate_scene(size, tilt).cloud(Noise::DEFAULT, 100 + tilt as u64);
            match fit_plate(&cloud, &p, 3) {
                Ok(f) => {
                    let limit = if (45.0..=70.0).contains(&tilt) {
                        2.0
                    } else {
                        1.0
                    };
                    let e = error_deg(&f, tilt);
                    assert!(
                        e < limit,
                        "{name} at {tilt}°: read {:.2}° ({:?})",
                        f.tilt.to_degrees(),
                        f.seen
                    );
                    assert_eq!(f.face_tilt, Some(f.tilt));
                    assert!(f.model.is_none());
                }
                Err(e) => {
                    assert!(
                        name == "acrylic" && (45.0..=65.0).contains(&tilt),
                        "{name} at {tilt}°: {e}"
                    );
                    assert!(matches!(e, PerceptionError::NoPlateFace { .. }), "{e:?}");
                }
            }
        }
    }
}

#[test]
fn past_vertical_reads_over_ninety_without_a_hint() {
    for (name, size) in PLATES {
        for tilt in [100.0, 120.0, 150.0] {
            let f = fit(size, tilt, &params(size, None, false), 7);
            assert!(
                error_deg(&f, tilt) < 1.0,
                "{name} at {tilt}°: {:.2}°",
                f.tilt.to_degrees()
            );
            assert_eq!(f.seen, SeenFace::Large);
        }
    }
}

#[test]
fn flat_plate_is_not_the_table() {
    for (name, size) in PLATES {
        let f = fit(size, 0.0, &params(size, None, false), 5);
        assert!(
            error_deg(&f, 0.0) < 0.5,
            "{name}: {:.2}°",
            f.tilt.to_degrees()
        );
        // The face found is the plate's top, a thickness above the table.
        assert!(
            (f.face.point.z - (table_z() + size.w)).abs() < 0.005,
            "{name}: face at {:?}",
            f.face.point
        );
        assert!((f.table.point.z - table_z()).abs() < 0.003 && f.table_inliers > 1000);
        assert!(f.table.normal.z > 0.9999);
        // Its size is the plate's.
        assert!(
            (f.extent[0] - size.l).abs() < 0.03 && (f.extent[1] - size.h).abs() < 0.03,
            "{name}: {:?}",
            f.extent
        );
    }
}

#[test]
fn table_height_a_little_off() {
    // The table is fitted near the nominal height, so a calibration 15 mm off still works.
    let size = PLYWOOD;
    for dz in [-0.015, 0.015] {
        let p = PlateFitParams {
            table_z: table_z() + dz,
            ..params(size, None, false)
        };
        let f = fit(size, 0.0, &p, 9);
        assert!((f.table.point.z - table_z()).abs() < 0.003);
        assert!((f.face.point.z - (table_z() + size.w)).abs() < 0.005);
    }
}

#[test]
fn flipped_plate_needs_the_hint_or_the_model() {
    let size = STAINLESS;
    let with_hint = fit(size, 180.0, &params(size, Some(170.0), false), 11);
    assert!(
        error_deg(&with_hint, 180.0) < 1.0,
        "{:.2}°",
        with_hint.tilt.to_degrees()
    );
    // Modulo 180° a flipped plate looks like a flat one: without a hint it reads about 0°.
    let no_hint = fit(size, 180.0, &params(size, None, false), 11);
    assert!(
        no_hint.tilt.to_degrees().abs() < 1.0,
        "{:.2}°",
        no_hint.tilt.to_degrees()
    );
    // The box lies on the other side of the pivot when flipped.
    let model = fit(size, 180.0, &params(size, None, true), 11);
    assert!(
        error_deg(&model, 180.0) < 1.0,
        "{:.2}°",
        model.tilt.to_degrees()
    );
}

#[test]
fn the_normal_is_the_upper_face_normal() {
    let axis = PlateFitParams::default().pivot_axis;
    for tilt in [0.0, 30.0, 60.0, 100.0, 150.0] {
        let f = fit(PLYWOOD, tilt, &params(PLYWOOD, Some(tilt - 3.0), false), 13);
        let a = tilt_about_axis(&f.face.normal, &axis).unwrap();
        let face_tilt = f.face_tilt.unwrap();
        // Equal modulo a full turn.
        let d = (a - face_tilt + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
            - std::f64::consts::PI;
        assert!(d.abs() < 1e-9, "{tilt}°: normal at {a}, tilt {face_tilt}");
        // It is the upper face's: lifting by α turns +z about the pivot axis by α.
        let expected =
            nalgebra::UnitQuaternion::from_axis_angle(&axis, tilt.to_radians()) * Vector3::z();
        assert!(
            f.face.normal.dot(&expected) > 0.999,
            "{tilt}°: {:?}",
            f.face.normal
        );
    }
}

#[test]
fn edge_on_view_reads_the_edge_face() {
    // The plywood's large faces are edge-on to the default camera at about 61°.
    let f = fit(PLYWOOD, 61.0, &params(PLYWOOD, Some(55.0), false), 15);
    assert_eq!(f.seen, SeenFace::Edge);
    assert!(error_deg(&f, 61.0) < 2.0, "{:.2}°", f.tilt.to_degrees());
    // The box model uses the edge's position instead of its normal.
    let m = fit(PLYWOOD, 61.0, &params(PLYWOOD, Some(55.0), true), 15);
    assert!(error_deg(&m, 61.0) < 0.5, "{:.2}°", m.tilt.to_degrees());
    // The thin acrylic board is edge-on at about 55°, where it often shows no face of 30
    // points: the box alone.
    let mut boxed = 0;
    for tilt in (50..=60).map(f64::from) {
        let b = fit(
            ACRYLIC,
            tilt,
            &params(ACRYLIC, Some(tilt - 5.0), true),
            tilt as u64,
        );
        assert!(
            error_deg(&b, tilt) < 1.0,
            "{tilt}°: {:.2}° ({:?})",
            b.tilt.to_degrees(),
            b.seen
        );
        if b.seen == SeenFace::Box {
            boxed += 1;
            assert_eq!((b.face_tilt, b.faces_found), (None, 0));
            assert_eq!(b.inliers, b.model.unwrap().explained);
        }
    }
    assert!(boxed > 0, "the box-only path was not taken");
}

#[test]
fn arm_at_the_plate_and_no_region() {
    // A hand pushing the plate's upper face, inside the plate's region.
    let size = PLYWOOD;
    let tilt = 70.0f64;
    let mut s = plate_scene(size, tilt);
    let pose = plate_pose(size, tilt.to_radians());
    let touch = pose * Point3::new(0.0, 0.0, 0.5 * size.w + 0.02);
    arm(&mut s, touch, 1.0);
    let cloud = s.cloud(Noise::DEFAULT, 17);
    let f = fit_plate(&cloud, &params(size, Some(65.0), false), 3).unwrap();
    assert!(error_deg(&f, tilt) < 1.0, "{:.2}°", f.tilt.to_degrees());
    // Without a region, the arms' curved links do not beat the plate's face.
    let p = PlateFitParams {
        tilt_hint: Some(65f64.to_radians()),
        ..PlateFitParams::default()
    };
    let f = fit_plate(&cloud, &p, 3).unwrap();
    assert!(error_deg(&f, tilt) < 1.0, "{:.2}°", f.tilt.to_degrees());
}

#[test]
fn same_seed_same_fit() {
    let p = params(STAINLESS, None, true);
    let cloud = plate_scene(STAINLESS, 40.0).cloud(Noise::DEFAULT, 19);
    let a = fit_plate(&cloud, &p, 23).unwrap();
    assert_eq!(a, fit_plate(&cloud, &p, 23).unwrap());
    for seed in 24..28 {
        let b = fit_plate(&cloud, &p, seed).unwrap();
        assert!((a.tilt - b.tilt).abs().to_degrees() < 0.1);
    }
}

#[test]
fn empty_cloud_and_nothing_above_the_table() {
    let p = params(PLYWOOD, None, false);
    assert_eq!(fit_plate(&[], &p, 1), Err(PerceptionError::EmptyCloud));
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    let clean = Noise {
        outliers: 0.0,
        scattered: 0.0,
        ..Noise::DEFAULT
    };
    let err = fit_plate(&s.cloud(clean, 1), &p, 1).unwrap_err();
    assert!(
        matches!(
            err,
            PerceptionError::NothingInRegion {
                object: "plate",
                ..
            }
        ),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("plate region") && msg.contains("more than 10 mm above the table"),
        "{msg}"
    );
}

#[test]
fn no_face_among_lines_and_outliers() {
    // The rope and scattered outliers above the table: no planar face.
    let g = guide();
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    rope(
        &mut s,
        &[g, Point3::new(g.x, g.y, table_z() + 0.005)],
        0.005,
    );
    let err = fit_plate(&s.cloud(Noise::DEFAULT, 2), &PlateFitParams::default(), 1).unwrap_err();
    assert!(
        matches!(err, PerceptionError::NoPlateFace { .. }),
        "{err:?}"
    );
    assert!(
        err.to_string()
            .contains("no face at least 25 mm wide has 30 or more"),
        "{err}"
    );
}

#[test]
fn a_face_along_the_pivot_axis_shows_no_tilt() {
    // A wall whose face looks along x, the pivot axis.
    let mut s = Scene::default();
    s.push(table(), Tag::Table);
    s.push(
        Shape::Cuboid {
            pose: Isometry3::translation(0.8, 0.2, 1.35),
            half: Vector3::new(0.02, 0.2, 0.25),
        },
        Tag::Clutter,
    );
    let clean = Noise {
        outliers: 0.0,
        scattered: 0.0,
        ..Noise::DEFAULT
    };
    let err = fit_plate(&s.cloud(clean, 3), &PlateFitParams::default(), 1).unwrap_err();
    assert!(matches!(err, PerceptionError::NoTiltFace { .. }), "{err:?}");
}

#[test]
fn a_hint_far_off_is_refused() {
    let size = PLYWOOD;
    let cloud = plate_scene(size, 20.0).cloud(Noise::DEFAULT, 4);
    let err = fit_plate(&cloud, &params(size, Some(100.0), false), 1).unwrap_err();
    assert!(
        matches!(err, PerceptionError::NoFaceNearHint { .. }),
        "{err:?}"
    );
    let msg = err.to_string();
    assert!(
        msg.contains("within 45° of the hint 100.0°") && msg.contains("reads 20."),
        "{msg}"
    );
}

#[test]
fn invalid_parameters_name_the_field() {
    let cloud = plate_scene(PLYWOOD, 0.0).cloud(Noise::DEFAULT, 5);
    let base = params(PLYWOOD, None, true);
    let cases: [(PlateFitParams, &str); 5] = [
        (
            PlateFitParams {
                pivot_axis: Vector3::z_axis(),
                ..base
            },
            "pivot_axis",
        ),
        (
            PlateFitParams {
                distance_threshold: -1.0,
                ..base
            },
            "distance_threshold",
        ),
        (
            PlateFitParams {
                min_inliers: 2,
                ..base
            },
            "min_inliers",
        ),
        (
            PlateFitParams {
                tilt_hint: Some(f64::INFINITY),
                ..base
            },
            "tilt_hint",
        ),
        (
            PlateFitParams {
                model: Some(PlateBox {
                    h: 0.0,
                    ..base.model.unwrap()
                }),
                ..base
            },
            "model",
        ),
    ];
    for (p, field) in cases {
        match fit_plate(&cloud, &p, 1) {
            Err(PerceptionError::InvalidParameter { field: f, .. }) => assert_eq!(f, field),
            other => panic!("{field}: {other:?}"),
        }
    }
}
