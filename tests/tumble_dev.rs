//! Development harness for the tumbling phase (ignored: run with `--ignored`): hauls the plate
//! to the threshold hand over hand with the tumbling module's rope rounds (the lift's own skills
//! are on the pulling branch), then runs trees/tumble_return.xml on the same simulator.

use std::time::Duration;

use hoist_robot::ArmId;
use hoist_skills::pulling::{Executor, Progress, Step, measure, scene};
use hoist_skills::tumbling::rope_hands::{HandSettings, stroke, take_over};
use nalgebra::{Point3, Vector3};

use crate::lift_support::*;

fn run_exec(l: &mut Lift, steps: Vec<Step>) -> Result<(), String> {
    let mut exec = Executor::new(l.ctx.robot.clone(), steps, 80.0);
    loop {
        let mut sim = l.sim.lock().unwrap();
        let p = exec.poll(&mut *sim).map_err(|e| e.to_string())?;
        if p == Progress::Done {
            let gt = sim.ground_truth();
            println!(
                "  exec done at {:.1} s: max force {:.1?}, hook {:.1} N, hands {:.1?}, holding {:?}, events {}",
                sim.time_s(),
                exec.max_force_n,
                gt.hook_tension_n,
                gt.hand_force_n,
                gt.holding,
                sim.events().len()
            );
            return Ok(());
        }
        sim.run_for(TICK_S);
        if sim.time_s() > 600.0 {
            return Err("timeout".into());
        }
    }
}

fn tilt(l: &Lift) -> f64 {
    l.sim.lock().unwrap().ground_truth().tilt_deg
}

/// Haul the rope hand over hand until the plate stands at `threshold_deg`, the right arm
/// holding at the end.
pub fn haul(l: &mut Lift, threshold_deg: f64) -> Result<(), String> {
    let guide = l.ctx.robot.layout().guide_sheave;
    let mut hands = HandSettings::default();
    // First grasp: the right arm on the rope hanging from the guide.
    let m = measure(&l.ctx.backend).map_err(|e| e.to_string())?;
    let sc = scene(&l.ctx, &m, 0.0);
    let t = take_over(
        &sc,
        ArmId::Right,
        &Point3::new(guide.x, guide.y, 1.75),
        &Vector3::z(),
        &hands,
    )?;
    let steps: Vec<Step> = t
        .steps
        .into_iter()
        .take_while(|s| !matches!(s, Step::Release { .. }))
        .collect();
    run_exec(l, steps)?;
    let mut holder = ArmId::Right;
    for round in 0..30 {
        let now = tilt(l);
        println!("round {round}: tilt {now:.1}°, holder {holder}");
        if now >= threshold_deg - 1.0 && holder == ArmId::Right {
            return Ok(());
        }
        let m = measure(&l.ctx.backend).map_err(|e| e.to_string())?;
        let sc = scene(&l.ctx, &m, now.to_radians());
        hands.max_stroke = if now >= threshold_deg - 1.0 {
            0.0
        } else if now > threshold_deg - 12.0 {
            0.08
        } else {
            0.35
        };
        let mut steps = Vec::new();
        let mut after = sc.clone();
        if hands.max_stroke > 0.0 {
            if let Ok(s) = stroke(&sc, holder, &guide, false, &hands) {
                after.set_joints(holder, s.end_q);
                steps.push(s.step);
            }
        }
        let hand = Point3::from(
            l.ctx
                .robot
                .tcp_pose(holder, after.joints(holder))
                .translation
                .vector,
        );
        let up = (guide - hand).normalize();
        let mut ok = false;
        for d in [0.35, 0.3, 0.25, 0.2, 0.15] {
            if let Ok(t) = take_over(&after, holder.other(), &(hand + up * d), &up, &hands) {
                steps.extend(t.steps);
                ok = true;
                break;
            }
        }
        if !ok && steps.is_empty() {
            return Err(format!("round {round}: no stroke and no take-over"));
        }
        run_exec(l, steps)?;
        if ok {
            holder = holder.other();
        }
    }
    Err("no threshold after 30 rounds".into())
}

#[test]
#[ignore = "development harness: cargo test --release --test tests tumble_dev -- --ignored --nocapture"]
fn tumble_dev_plywood() {
    let name = std::env::var("TUMBLE_DEV_PLATE").unwrap_or_else(|_| "plywood".into());
    let s = load_scenario(&format!("{name}.yaml"), &[]);
    let threshold = s.planner.threshold.to_degrees();
    let p = s.planner.clone();
    let mut l = lift("tumble_return.xml", s);
    haul(&mut l, threshold).unwrap_or_else(|e| panic!("haul: {e}"));
    let t = l.sim.lock().unwrap().time_s();
    l.clock.set(Duration::from_secs_f64(t));
    l.tree.set("tilt_deg", threshold).unwrap();
    l.tree.set("v_max_mm_s", p.v_max * 1e3).unwrap();
    l.tree.set("gamma_deg", p.gamma.to_degrees()).unwrap();
    l.tree.set("push_force_max_n", p.push_force_max_n).unwrap();
    l.tree
        .set("tilt_step_deg", p.tilt_step.to_degrees())
        .unwrap();
    let o = l.run(t + 400.0);
    println!("{}", describe(&o));
    let gt = l.sim.lock().unwrap().ground_truth();
    println!(
        "final: tilt {:.1}°, flipped {}, resting {}",
        gt.tilt_deg, gt.flipped, gt.resting
    );
    if let Some(v) = &l.ctx.log.lock().unwrap().tumble {
        let mut v = v.clone();
        v.as_object_mut().map(|o| o.remove("plan"));
        println!("{}", serde_json::to_string_pretty(&v).unwrap());
    }
    for e in &o.events {
        println!("{e:?}");
    }
}
