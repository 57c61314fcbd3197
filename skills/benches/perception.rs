//! Benchmarks of rope and plate fitting on full 160×120 frames of the default camera (~19k
//! points: the room's floor and walls behind the table fill every pixel), rendered by the
//! tests' synthetic camera: `cargo bench -p hoist-skills --bench perception`.

use criterion::{Criterion, criterion_group, criterion_main};
use hoist_robot::Layout;
use hoist_skills::perception::{
    PlateBox, PlateFitParams, Region, RopeFitParams, fit_plate, fit_rope,
};
use nalgebra::{Isometry3, Point3, Vector3};

#[path = "../tests/perception/scene.rs"]
mod scene;

use scene::*;

/// The room around the robot: a floor and walls, so that every ray returns a point.
fn room(s: &mut Scene) {
    for (center, half) in [
        (Point3::new(0.0, 0.0, -0.05), Vector3::new(6.0, 6.0, 0.05)),
        (Point3::new(-1.2, 0.0, 2.5), Vector3::new(0.05, 6.0, 3.0)),
        (Point3::new(0.0, 3.0, 2.5), Vector3::new(6.0, 0.05, 3.0)),
        (Point3::new(0.0, -3.0, 2.5), Vector3::new(6.0, 0.05, 3.0)),
        (Point3::new(0.0, 0.0, 4.0), Vector3::new(6.0, 6.0, 0.05)),
    ] {
        s.push(
            Shape::Cuboid {
                pose: Isometry3::translation(center.x, center.y, center.z),
                half,
            },
            Tag::Clutter,
        );
    }
}

/// A working scene: the plywood board lifted 40°, the rope held by the right hand and hanging
/// below it, both arms, the room.
fn frame() -> Vec<Point3<f64>> {
    let g = guide();
    let hand = Point3::new(0.35, -0.2, 1.7);
    let mut s = Scene::default();
    room(&mut s);
    s.push(table(), Tag::Table);
    s.push(plate(PLYWOOD, 40f64.to_radians()), Tag::Plate);
    rope(
        &mut s,
        &[g, hand, Point3::new(hand.x, hand.y, table_z() + 0.005)],
        0.005,
    );
    arm(&mut s, hand, -1.0);
    arm(&mut s, Point3::new(0.3, 0.15, 1.45), 1.0);
    s.cloud(Noise::DEFAULT, 1)
}

fn bench(c: &mut Criterion) {
    let cloud = frame();
    let layout = Layout::default();
    println!("frame: {} points", cloud.len());

    let rope = RopeFitParams::for_layout(&layout);
    c.bench_function("fit_rope (19k points, bent at a hand)", |b| {
        b.iter(|| fit_rope(std::hint::black_box(&cloud), &rope, 7).expect("rope"))
    });

    let size = PLYWOOD;
    let pivot = Point3::new(0.58, layout.table.y[1] - size.h - 0.05, layout.table.top_z);
    let region = Region::plate_sweep(&pivot, size.l, size.h, size.w, 0.05);
    let model = PlateBox {
        pivot,
        h: size.h,
        l: size.l,
        w: size.w,
    };
    let face = PlateFitParams {
        region: Some(region),
        tilt_hint: Some(35f64.to_radians()),
        ..PlateFitParams::for_layout(&layout)
    };
    c.bench_function("fit_plate (19k points, region, hint)", |b| {
        b.iter(|| fit_plate(std::hint::black_box(&cloud), &face, 7).expect("plate"))
    });
    let boxed = PlateFitParams {
        model: Some(model),
        ..face
    };
    c.bench_function("fit_plate (19k points, region, hint, box model)", |b| {
        b.iter(|| fit_plate(std::hint::black_box(&cloud), &boxed, 7).expect("plate"))
    });
    // Without a hint the box model tries every reading of the face (three windows).
    let unhinted = PlateFitParams {
        tilt_hint: None,
        ..boxed
    };
    c.bench_function("fit_plate (19k points, region, box model, no hint)", |b| {
        b.iter(|| fit_plate(std::hint::black_box(&cloud), &unhinted, 7).expect("plate"))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
