//! Planning time of one pulling action (paper Table III: initial grasps + init-goal pairs +
//! QP/RRT), with the default 300 goal samples, in the plywood scenario's simulated world at
//! the start of a lift: the right arm's initial grasp point from the top of the detected rope,
//! the ranked init-goal pairs, then the approach (RRT-Connect), the close and the straight-line
//! QP pull of the best pair that plans. `cargo bench --bench pulling`.
//!
//! The paper reports 4.6–6.7 s per action (Python, i9-9900K); the goal here is ≤ 50 ms median.

use criterion::{Criterion, criterion_group, criterion_main};
use hoist::run::Session;
use hoist_robot::ArmId;
use hoist_skills::lifting::{ActionInput, ActionSettings, LiftMemory, Mode, plan_action};
use hoist_skills::lifting::{ScoreRequest, score_pairs};
use hoist_skills::perception::{RopeFitParams, fit_rope};
use hoist_skills::support::Weights;
use hoist_skills::support::measure;

fn pulling_action(c: &mut Criterion) {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let scenario =
        hoist::scenario::load(&root.join("scenarios/plywood.yaml"), &[]).expect("scenario");
    let session = Session::sim(&scenario, Default::default()).expect("simulator");
    let ctx = session.context.clone();
    let cloud = ctx
        .backend
        .lock()
        .unwrap()
        .point_cloud()
        .expect("a camera frame");
    let rope = fit_rope(
        &cloud.points,
        &RopeFitParams::for_layout(ctx.robot.layout()),
        1,
    )
    .expect("the rope is seen")
    .rope;
    let m = measure(&ctx).expect("joints");
    let settings = ActionSettings::new(&ctx);
    let request = |seed| ScoreRequest {
        arm: ArmId::Right,
        tilt_deg: 0.0,
        weights: Weights([1.0, 1.0, 1.0]),
        samples: 300,
        min_pull_m: 0.05,
        max_pairs: 30,
        seed,
    };
    // One action as the tree plans it: the ranked pairs at the first valid grasp point, then
    // the approach, close and pull of the best pair that plans.
    let plan_once = |memory: &LiftMemory, seed: u64| {
        let pairs = score_pairs(&ctx, &m, &rope, memory, &request(seed)).expect("pairs");
        let inp = ActionInput {
            ctx: &ctx,
            measured: &m,
            tilt: 0.0,
            pairs: &pairs,
            prediction: None,
            settings: &settings,
            seed,
        };
        let action = plan_action(&inp, ArmId::Right, Mode::Pull);
        (pairs, action)
    };
    // As the tree does: a grasp point whose pairs do not plan is invalidated and the next one
    // down is tried. The benchmark then times the action at the grasp point that plans.
    let mut memory = LiftMemory::default();
    for attempt in 0..5 {
        let t0 = std::time::Instant::now();
        let (pairs, action) = plan_once(&memory, 1);
        match action {
            Ok(_) => break,
            Err(e) => {
                eprintln!(
                    "grasp point {attempt} (element {}) does not plan ({e}); {:.0} ms spent",
                    pairs.init.element,
                    t0.elapsed().as_secs_f64() * 1e3
                );
                memory.invalidate(ArmId::Right, pairs.init.center(), 0.0);
            }
        }
    }
    let mut seed = 0u64;
    let mut plan = || {
        seed += 1;
        let (pairs, action) = plan_once(&memory, seed);
        let action = action.expect("a pull plans");
        (pairs.planning_s, action.motion_s)
    };
    // What one action costs by part (the report's planning_s), printed once.
    let (t, motion) = plan();
    eprintln!(
        "one action: initial grasps {:.1} ms, init-goal pairs {:.1} ms, motion {:.1} ms",
        t.initial_grasps * 1e3,
        t.init_goal * 1e3,
        motion * 1e3
    );
    let mut g = c.benchmark_group("pulling");
    g.sample_size(20);
    g.bench_function("plan_one_action_300_goals", |b| b.iter(&mut plan));
    g.finish();
}

criterion_group!(benches, pulling_action);
criterion_main!(benches);
