use std::sync::Arc;
use hoist_robot::*;
use nalgebra::{Point3, Vector3};

#[test]
fn explore_rrt() {
    let robot = Arc::new(Robot::new(Layout::default()).unwrap());
    let grasps = GraspSet::default_2f85().unwrap();
    let scene = PlanningScene::new(robot.clone());
    let guide = robot.layout().guide_sheave;
    let arm = ArmId::Right;
    let home = robot.layout().home[arm.index()];
    for z in [2.0, 1.95, 1.9, 1.85, 1.8, 1.75, 1.7] {
        let el = element_frame(&Point3::new(guide.x, guide.y, z), &Vector3::z());
        let ig = init_grasps(&scene, arm, &grasps, &el, &home);
        let mut ok = 0; let mut n = 0;
        let t = std::time::Instant::now();
        for c in ig.candidates.iter() {
            n += 1;
            let cfg = RrtConfig { max_iterations: 4000, ..RrtConfig::default() };
            let r = rrt_connect(&scene, arm, &home, &c.q, &cfg);
            if r.is_ok() { ok += 1; }
            if n <= 3 { println!("  z={z} grasp {:?} branch {} q {:.2?} -> {:?} dist {:.2}", c.grasp, c.branch.index(), c.q, r.as_ref().map(|p| p.len()).map_err(|e| e.to_string()), ik::joint_distance_sq(&home, &c.q).sqrt()); }
        }
        println!("z={z}: {ok}/{n} candidates reachable by RRT in {:.1} ms", t.elapsed().as_secs_f64()*1e3);
    }
    println!("home {home:.2?}");
}
