//! Runs the lifting tree against the simulator for the lift tests: a scenario becomes a
//! simulator, a skill context and a tree with the scenario's planner settings on its root
//! blackboard; the run loop ticks the tree and steps the physics between ticks.

#![allow(dead_code)]

use std::path::Path;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use hoist::scenario::{self, Scenario};
use hoist_engine::{
    ManualClock, NodeStatus, Registry, Resources, TransitionLog, Tree, TreeBuilder, TreeFiles,
};
use hoist_robot::{GraspSet, Robot, SceneBox, SharedBackend};
use hoist_sim::{Com, HookCorner, Sim, SimEvent};
use hoist_skills::context::{PlateKnowledge, PullRecord, SkillContext, SkillLog};
use hoist_skills::pulling::Weights;
use hoist_skills::tumble::{ComPosition, PlateModel};
use nalgebra::{Point3, Vector3};

use crate::support::repo;

/// Tick period of the run loop (s of simulated time).
pub const TICK_S: f64 = 0.02;

/// A tree wired to a simulated world.
pub struct Lift {
    pub scenario: Scenario,
    pub sim: Arc<Mutex<Sim>>,
    pub ctx: Arc<SkillContext>,
    pub tree: Tree,
    pub clock: Arc<ManualClock>,
    pub transitions: TransitionLog,
}

/// How a run ended.
pub struct Outcome {
    pub status: NodeStatus,
    pub failure: Option<String>,
    pub pulls: Vec<PullRecord>,
    pub events: Vec<SimEvent>,
    pub tilt_deg: f64,
    pub max_hand_force_n: [f64; 2],
    pub resting: bool,
    pub holding: [bool; 2],
    pub sim_s: f64,
    pub wall_s: f64,
    /// Every failure in the trace: (time s, node, reason).
    pub failures: Vec<(f64, String, String)>,
}

impl Outcome {
    pub fn rope_drops(&self) -> usize {
        self.events
            .iter()
            .filter(|e| matches!(e, SimEvent::RopeDrop { .. }))
            .count()
    }

    pub fn actions(&self, arm: hoist_robot::ArmId) -> usize {
        self.pulls
            .iter()
            .filter(|p| p.arm == arm && p.kind == hoist_skills::context::PullKind::Pull)
            .count()
    }

    pub fn pull_records(&self) -> impl Iterator<Item = &PullRecord> {
        self.pulls
            .iter()
            .filter(|p| p.kind == hoist_skills::context::PullKind::Pull)
    }
}

/// What the planner knows of the scenario's plate before seeing it.
pub fn plate_knowledge(s: &Scenario) -> PlateKnowledge {
    let p = &s.sim.plate;
    let layout = s.layout();
    let [cx, cy] = p.center.unwrap_or_else(|| p.default_center(layout));
    PlateKnowledge {
        model: PlateModel {
            h: p.h,
            w: p.w,
            l: p.l,
            mass: p.mass_kg,
            com: match p.com {
                Com::Center => ComPosition::Center,
                Com::Quarter => ComPosition::Quarter,
                Com::At { u, v } => ComPosition::At { u, v },
            },
            hook: match p.hook {
                HookCorner::TopLeft => hoist_skills::tumble::HookCorner::TopLeft,
                HookCorner::TopRight => hoist_skills::tumble::HookCorner::TopRight,
            },
            mu_table: p.mu_table,
            mu_finger: p.mu_finger,
        },
        pivot_mid: Point3::new(cx, cy + 0.5 * p.h, layout.table.top_z),
        toward_hook: -Vector3::y(),
    }
}

pub fn load_scenario(name: &str, overrides: &[&str]) -> Scenario {
    let path = repo().join("scenarios").join(name);
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    scenario::load(&path, &o).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// Build `tree` (a file under trees/) for `scenario`.
pub fn lift(tree: &str, scenario: Scenario) -> Lift {
    let sim = Arc::new(Mutex::new(scenario.build_sim().expect("scenario builds")));
    let backend: SharedBackend = sim.clone();
    let robot = Arc::new(Robot::new(scenario.layout().clone()).expect("robot"));
    let obstacles = scenario
        .sim
        .obstacles
        .iter()
        .map(|o| SceneBox::axis_aligned(o.center.coords, o.size))
        .collect();
    let ctx = Arc::new(SkillContext {
        backend,
        robot,
        grasps: Arc::new(GraspSet::default_2f85().expect("grasps")),
        obstacles,
        plate: plate_knowledge(&scenario),
        seed: scenario.planner.seed,
        log: Arc::new(Mutex::new(SkillLog::default())),
    });
    let mut registry = Registry::new();
    hoist_skills::register(&mut registry).expect("skills register");
    let mut resources = Resources::new();
    resources.insert(ctx.clone());
    let clock = Arc::new(ManualClock::new());
    let path = repo().join("trees").join(tree);
    let files = TreeFiles::load(&path).unwrap_or_else(|d| panic!("{d}"));
    let mut t = TreeBuilder::new(&registry)
        .resources(resources)
        .clock(clock.clone())
        .build(&files)
        .unwrap_or_else(|d| panic!("{d}"));
    let transitions = TransitionLog::new();
    t.add_observer(Box::new(transitions.clone()));
    if std::env::var_os("HOIST_TEST_LOG").is_some() {
        let _ = tracing_subscriber::fmt()
            .with_env_filter(std::env::var("HOIST_TEST_LOG").unwrap_or_default())
            .with_test_writer()
            .try_init();
    }
    let p = &scenario.planner;
    t.set("threshold_deg", p.threshold.to_degrees()).unwrap();
    t.set("weights", Weights(p.weights)).unwrap();
    t.set("goal_samples", p.goal_samples as i64).unwrap();
    t.set("hand_force_max_n", p.hand_force_max_n).unwrap();
    Lift {
        scenario,
        sim,
        ctx,
        tree: t,
        clock,
        transitions,
    }
}

impl Lift {
    /// Tick until the tree finishes or `max_sim_s` of simulated time pass.
    pub fn run(&mut self, max_sim_s: f64) -> Outcome {
        let wall = Instant::now();
        let mut status;
        loop {
            status = self.tree.tick_once();
            if status != NodeStatus::Running {
                break;
            }
            let t = {
                let mut sim = self.sim.lock().unwrap();
                sim.run_for(TICK_S);
                sim.time_s()
            };
            self.clock.set(Duration::from_secs_f64(t));
            if t > max_sim_s {
                self.tree.halt();
                break;
            }
        }
        let failure = (status == NodeStatus::Failure)
            .then(|| self.tree.last_failure().map(|f| format!("{}: {}", f.node, f.reason)))
            .flatten();
        let sim = self.sim.lock().unwrap();
        let gt = sim.ground_truth();
        Outcome {
            status,
            failure,
            pulls: self.ctx.log.lock().unwrap().pulls.clone(),
            events: sim.events().to_vec(),
            tilt_deg: gt.tilt_deg,
            max_hand_force_n: sim.stats().max_hand_force_n,
            resting: gt.resting,
            holding: gt.holding,
            sim_s: sim.time_s(),
            wall_s: wall.elapsed().as_secs_f64(),
            failures: self
                .transitions
                .take()
                .into_iter()
                .filter_map(|r| {
                    (r.to == NodeStatus::Failure)
                        .then(|| r.reason.map(|why| (r.time.as_secs_f64(), r.path, why)))
                        .flatten()
                })
                .collect(),
        }
    }
}

/// A printable line per pull (for test output).
pub fn describe(o: &Outcome) -> String {
    let mut s = format!(
        "status {:?} {:?}; tilt {:.1}°, drops {}, max force {:.1?} N, sim {:.1} s, wall {:.2} s\n",
        o.status,
        o.failure,
        o.tilt_deg,
        o.rope_drops(),
        o.max_hand_force_n,
        o.sim_s,
        o.wall_s
    );
    for p in &o.pulls {
        s += &format!(
            "  {:5} {:6} {:7.1} mm {:5.1} N  tilt {:5.1} → {:?} (pred {:?})  goal {:.0?}  q {:?} plan {:.1} ms\n",
            p.arm.name(),
            format!("{:?}", p.kind),
            p.distance_mm,
            p.force_n,
            p.tilt_before_deg,
            p.tilt_after_deg.map(|t| (t * 10.0).round() / 10.0),
            p.predicted_tilt_deg.map(|t| (t * 10.0).round() / 10.0),
            p.goal_mm,
            p.q.map(|q| ((q.length * 100.0).round() / 100.0, (q.load * 100.0).round() / 100.0, (q.grasps * 100.0).round() / 100.0)),
            p.planning_s.total() * 1e3
        );
    }
    for (t, node, why) in &o.failures {
        s += &format!("  ! {t:7.2} s {node}: {why}\n");
    }
    let _ = Path::new("");
    s
}
