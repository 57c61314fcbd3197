//! Benchmarks of the tumbling planner: one force QP, the sequence DP alone, and the whole
//! optimisation for the paper's plywood board (goal ≤ 50 ms).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use hoist_skills::support::PlateModel;
use hoist_skills::tumbling::optimiser::{
    ForceSolver, PlatePose, RopeState, SequenceProblem, TumblePlanner, TumbleSettings, TumbleSite,
};
use nalgebra::{Point3, Vector2};

fn site(plate: &PlateModel) -> TumbleSite {
    TumbleSite::hooked_edge_under_pin(Point3::new(0.58, 0.37, 2.5), 1.094, plate.h)
        .expect("default site")
}

/// One rope-held force problem (clarabel run) at 62°, the pushing point moving along the face.
fn force_qp(c: &mut Criterion) {
    let plate = PlateModel::plywood();
    let pin = site(&plate).pin_plane();
    let pose = PlatePose::new(&plate, 62f64.to_radians());
    let s = TumbleSettings::default();
    let mut solver = ForceSolver::new(s.weights, s.push_force_max, s.push_normal_min).unwrap();
    let mut u = 0.2;
    c.bench_function("tumble/force_qp", |b| {
        b.iter(|| {
            u = if u > 0.48 { 0.2 } else { u + 0.01 };
            black_box(solver.solve(&plate, &pose, &pin, 9.81, u, RopeState::Held))
        })
    });
}

/// Setting up the clarabel solvers (one per contact count).
fn solver_setup(c: &mut Criterion) {
    let s = TumbleSettings::default();
    c.bench_function("tumble/force_solver_new", |b| {
        b.iter(|| {
            black_box(ForceSolver::new(
                s.weights,
                s.push_force_max,
                s.push_normal_min,
            ))
        })
    });
}

/// The DP over pairs for the plywood board's shape: 11 instants × 40 candidates.
fn sequence_dp(c: &mut Criterion) {
    let plate = PlateModel::plywood();
    let planner = TumblePlanner::new(TumbleSettings::default()).unwrap();
    let tilts = planner.tilts(&plate, 57f64.to_radians()).unwrap();
    let faces = planner.candidates(&plate).unwrap();
    let positions: Vec<Vec<Vector2<f64>>> = tilts
        .iter()
        .map(|&t| {
            let pose = PlatePose::new(&plate, t);
            faces
                .iter()
                .map(|&u| pose.to_plane(&plate.face_point(u)))
                .collect()
        })
        .collect();
    // Costs falling with height up the face, as the push's lever grows.
    let costs: Vec<Vec<f64>> = tilts
        .iter()
        .map(|_| faces.iter().map(|&u| 1e3 / u).collect())
        .collect();
    let problem = SequenceProblem {
        costs: &costs,
        positions: &positions,
        max_step: Some(0.03),
        max_turn: Some(20f64.to_radians()),
        lift_off: &[],
    };
    c.bench_function("tumble/sequence_dp_11x40", |b| {
        b.iter(|| black_box(problem.solve().unwrap()))
    });
}

/// The whole tumbling optimisation: every force problem, the DP, the plan.
fn whole_plan(c: &mut Criterion) {
    let plate = PlateModel::plywood();
    let site = site(&plate);
    let start = 57f64.to_radians();
    let mut planner = TumblePlanner::new(TumbleSettings::default()).unwrap();
    c.bench_function("tumble/plan_plywood", |b| {
        b.iter(|| black_box(planner.plan(&plate, &site, start).unwrap()))
    });
    let one = TumbleSettings {
        threads: 1,
        ..TumbleSettings::default()
    };
    let mut planner = TumblePlanner::new(one).unwrap();
    c.bench_function("tumble/plan_plywood_1_thread", |b| {
        b.iter(|| black_box(planner.plan(&plate, &site, start).unwrap()))
    });
}

criterion_group!(benches, force_qp, solver_setup, sequence_dp, whole_plan);
criterion_main!(benches);
