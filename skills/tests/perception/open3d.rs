//! Cross-check of fit_plate's plane against an independent implementation, open3d's
//! `segment_plane`, on committed clouds. The clouds are written by the ignored test
//! `write_open3d_fixtures`; `scripts/check_ransac_open3d.py` fits them with open3d and writes
//! `open3d_planes.json` beside them; this test compares without Python.

use std::path::PathBuf;

use hoist_skills::perception::{PlateFitParams, fit_plate, tilt_about_axis};
use nalgebra::{Point3, Unit, Vector3};
use serde_json::Value;

use crate::plate::{PLATES, known, plate_scene};
use crate::scene::*;

/// The clouds: plate, tilt (deg), the render's seed.
const CASES: [(&str, f64, u64); 6] = [
    ("plywood", 0.0, 1),
    ("plywood", 30.0, 2),
    ("plywood", 100.0, 3),
    ("stainless", 20.0, 4),
    ("stainless", 130.0, 5),
    ("acrylic", 40.0, 6),
];

fn dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/perception")
}

fn file_name(plate: &str, tilt: f64) -> String {
    format!("plate_{plate}_{tilt:.0}deg.xyz")
}

/// The points fit_plate searches for faces: above the table, in the plate's region.
fn candidates(plate: &str, tilt: f64, seed: u64) -> Vec<Point3<f64>> {
    let size = PLATES.iter().find(|(n, _)| *n == plate).expect("a plate").1;
    let (region, _) = known(size);
    plate_scene(size, tilt)
        .cloud(Noise::DEFAULT, seed)
        .into_iter()
        .filter(|p| region.contains(p) && p.z > table_z() + 0.01)
        .collect()
}

fn read_xyz(path: &PathBuf) -> Vec<Point3<f64>> {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    text.lines()
        .enumerate()
        .map(|(i, line)| {
            let v: Vec<f64> = line
                .split_whitespace()
                .map(|s| {
                    s.parse()
                        .unwrap_or_else(|e| panic!("{}:{}: {e}", path.display(), i + 1))
                })
                .collect();
            assert_eq!(v.len(), 3, "{}:{}: three numbers", path.display(), i + 1);
            Point3::new(v[0], v[1], v[2])
        })
        .collect()
}

/// Writes the clouds (run once, then `python3 scripts/check_ransac_open3d.py`).
#[test]
#[ignore = "writes the fixtures; run by hand"]
fn write_open3d_fixtures() {
    std::fs::create_dir_all(dir()).unwrap();
    for (plate, tilt, seed) in CASES {
        let text: String = candidates(plate, tilt, seed)
            .iter()
            .map(|p| format!("{:.6} {:.6} {:.6}\n", p.x, p.y, p.z))
            .collect();
        std::fs::write(dir().join(file_name(plate, tilt)), text).unwrap();
    }
}

#[test]
fn plane_agrees_with_open3d() {
    let results: Value = serde_json::from_str(
        &std::fs::read_to_string(dir().join("open3d_planes.json")).expect("open3d results"),
    )
    .expect("json");
    let axis = PlateFitParams::default().pivot_axis;
    for (plate, tilt, _) in CASES {
        let name = file_name(plate, tilt);
        let cloud = read_xyz(&dir().join(&name));
        let o3d = &results["planes"][&name];
        let n: Vec<f64> = o3d["normal"]
            .as_array()
            .unwrap_or_else(|| panic!("{name} missing from open3d_planes.json"))
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        let o3d_normal = Unit::new_normalize(Vector3::new(n[0], n[1], n[2]));
        let o3d_inliers = o3d["inliers"].as_u64().unwrap() as f64;

        let params = PlateFitParams {
            tilt_hint: Some((tilt - 5.0).to_radians()),
            ..PlateFitParams::default()
        };
        let fit = fit_plate(&cloud, &params, 1).unwrap_or_else(|e| panic!("{name}: {e}"));
        let angle = fit
            .face
            .normal
            .dot(&o3d_normal)
            .abs()
            .min(1.0)
            .acos()
            .to_degrees();
        println!(
            "{name}: normals {angle:.3}° apart, inliers {} vs open3d {o3d_inliers}, tilt {:.2}°",
            fit.inliers,
            fit.tilt.to_degrees()
        );
        assert!(angle < 0.5, "{name}: normals {angle:.3}° apart");
        // The same face: the inlier counts agree (ours keeps the face's main body only).
        let ratio = fit.inliers as f64 / o3d_inliers;
        assert!(
            (0.85..=1.05).contains(&ratio),
            "{name}: {} inliers, open3d {o3d_inliers}",
            fit.inliers
        );
        // open3d's plane gives the same tilt, read the same way, within half a degree of the
        // truth.
        let o3d_tilt = tilt_about_axis(&o3d_normal, &axis).unwrap().to_degrees();
        let folded = (o3d_tilt - tilt + 90.0).rem_euclid(180.0) - 90.0;
        assert!(
            folded.abs() < 0.5,
            "{name}: open3d's normal reads {o3d_tilt:.2}°"
        );
        assert!(
            (fit.tilt.to_degrees() - tilt).abs() < 0.5,
            "{name}: ours {:.2}°",
            fit.tilt.to_degrees()
        );
    }
}
