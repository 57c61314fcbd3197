//! Whole plans: the paper's three plates, the §V-B.3 variants (μ1 = 0.05, quarter-point com,
//! the other hook corner), the report section, and the failures a user can meet.

use hoist_skills::support::{ComPosition, HookCorner, InvalidPlate, PlateModel};
use hoist_skills::tumbling::optimiser::{
    ContactEdge, Infeasibility, RopeAction, RopeState, TumbleError, TumblePlanner, TumbleSettings,
    TumbleSite,
};
use nalgebra::{Point3, Vector3};

use crate::common::{base_plan, check_plan, paper_plates, site};

#[test]
fn the_paper_plates_tumble_within_the_push_limit() {
    for (name, plate, _) in paper_plates() {
        let plan = base_plan(name);
        check_plan(plan);
        assert!(
            plan.max_push_force <= 30.0,
            "{name}: {} N",
            plan.max_push_force
        );
        // The push does real work somewhere: it holds the plate with the rope loosened.
        let loosened_push = plan
            .instants
            .iter()
            .filter_map(|p| p.loosened.as_ref())
            .map(|s| s.f1.norm())
            .fold(0.0, f64::max);
        assert!(
            loosened_push > 5.0,
            "{name}: largest loosened push {loosened_push} N"
        );
        // First edge before 90°, second after: the contact switches once.
        let contacts: Vec<ContactEdge> = plan.instants.iter().map(|p| p.contact).collect();
        assert_eq!(contacts.first(), Some(&ContactEdge::First));
        assert_eq!(contacts.last(), Some(&ContactEdge::Second));
        // Past the tipping tilt only the rope holds the plate.
        for p in plan
            .instants
            .iter()
            .filter(|p| p.tilt > plate.tipping_tilt())
        {
            assert_eq!(p.rope, RopeAction::HoldOnly, "{name} step {}", p.step);
            assert!(p.held.tension > 0.0);
        }
        assert!(plan.solver_runs <= plan.force_problems);
        assert_eq!(plan.sequence_solves, 1);
    }
}

/// Thin plates drop onto their end face, so their contact points stay close to the pivot-edge
/// geometry; the 150 mm stainless box needs a real push over its second edge past 90°.
#[test]
fn a_thick_plate_is_pushed_over_its_second_edge() {
    let plan = base_plan("stainless");
    let over_second = plan
        .instants
        .iter()
        .filter(|p| p.contact == ContactEdge::Second && p.rope == RopeAction::HoldThenLoosen)
        .map(|p| p.loosened.as_ref().unwrap().f1.norm())
        .fold(0.0, f64::max);
    assert!(
        over_second > 5.0,
        "push over the second edge: {over_second} N"
    );
    // Between its balance over the first edge (63.4°) and 90° the box falls forward onto its
    // end face: the rope holds it there.
    for p in &plan.instants {
        let deg = p.tilt.to_degrees();
        if deg > 63.5 && deg < 90.0 {
            assert_eq!(p.rope, RopeAction::HoldOnly, "{deg}°");
        }
    }
}

#[test]
fn the_report_section_has_the_spec_fields() {
    let plan = base_plan("plywood");
    let report = serde_json::to_value(plan.report()).unwrap();
    let points = report["points"].as_array().unwrap();
    assert_eq!(points.len(), plan.instants.len());
    for (point, instant) in points.iter().zip(&plan.instants) {
        let keys: Vec<&str> = point
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        assert_eq!(
            keys,
            ["tilt_deg", "contact_mm", "f0_n", "f1_n", "tension_n"]
        );
        assert!((point["tilt_deg"].as_f64().unwrap() - instant.tilt.to_degrees()).abs() < 1e-9);
        let contact: Vec<f64> = serde_json::from_value(point["contact_mm"].clone()).unwrap();
        assert!((contact[2] - instant.point_world.z * 1e3).abs() < 1e-9);
        assert_eq!(point["f1_n"].as_array().unwrap().len(), 2);
    }
    assert!(report["planning_s"].as_f64().unwrap() > 0.0);
    assert_eq!(
        report["max_push_force_n"].as_f64().unwrap(),
        plan.max_push_force
    );
    // The whole plan round-trips through JSON.
    let json = serde_json::to_string(plan).unwrap();
    let back: hoist_skills::tumbling::optimiser::TumblePlan = serde_json::from_str(&json).unwrap();
    assert_eq!(back.instants.len(), plan.instants.len());
}

/// World coordinates: the default site puts the pivot edge along x, the plate falling toward
/// +y; contact points are on the pushing face, at the plate's mid-length plane.
#[test]
fn contact_points_are_on_the_face_in_the_world() {
    let plan = base_plan("plywood");
    for p in &plan.instants {
        assert!((p.point_world.x - 0.58).abs() < 1e-12);
        assert!(p.point_world.z > 1.094);
        // The point is on the plate's v = 0 face, at u = face_u.
        let body = p.plate_pose.inverse_transform_point(&p.point_world);
        assert!((body - Point3::new(p.face_u, 0.0, 0.0)).norm() < 1e-9);
        let normal = p.plate_pose.inverse_transform_vector(&p.press_direction);
        assert!((normal - Vector3::y()).norm() < 1e-9);
        // The press direction points away from the robot's side (−y is toward the hook side).
        if p.tilt < 85f64.to_radians() {
            assert!(p.press_direction.y > 0.0);
        }
    }
}

/// Paper §V-B.3: a slippery fingertip (μ1 = 0.05), the quarter-point centre of mass and the
/// other hooking corner, on each plate: a valid plan, or a failure that says why. Two fail, for
/// a physical reason: the stainless box with its com at the quarter point has passed its
/// balance over the pivot edge (45°) before the 49° threshold, and hooked at its lower corner
/// it passes it at 63.4° while the rope still pulls forward — nothing holds it back, it topples
/// onto its end face.
#[test]
fn the_paper_variants_plan_or_explain() {
    let mut planned = 0;
    for (name, plate, start) in paper_plates() {
        let variants = [
            (
                "mu1 0.05",
                PlateModel {
                    mu_finger: 0.05,
                    ..plate.clone()
                },
            ),
            (
                "quarter com",
                PlateModel {
                    com: ComPosition::Quarter,
                    ..plate.clone()
                },
            ),
            (
                "top_right hook",
                PlateModel {
                    hook: HookCorner::TopRight,
                    ..plate.clone()
                },
            ),
        ];
        for (variant, plate) in variants {
            let result = TumblePlanner::new(TumbleSettings::default()).unwrap().plan(
                &plate,
                &site(&plate),
                start,
            );
            match (name, variant, result) {
                ("stainless", "quarter com" | "top_right hook", Err(e)) => {
                    let TumbleError::NoFeasiblePoint {
                        state,
                        reason,
                        tilt_deg,
                        ..
                    } = &e
                    else {
                        panic!("{name} {variant}: {e}")
                    };
                    assert_eq!(*state, RopeState::Held);
                    assert!(
                        matches!(reason, Infeasibility::NothingHoldsBack { .. }),
                        "{e}"
                    );
                    // It fails where the com has passed the pivot edge.
                    assert!(tilt_deg.to_radians() > plate.balance_tilt_first());
                    assert!(e.to_string().contains("topples forward"), "{e}");
                }
                (_, _, Ok(plan)) => {
                    check_plan(&plan);
                    assert!(plan.max_push_force <= 30.0, "{name} {variant}");
                    planned += 1;
                }
                (_, _, Err(e)) => panic!("{name} {variant}: {e}"),
            }
        }
    }
    assert_eq!(planned, 7);
    // The com lower in the plate (quarter point) tips later and needs less push (paper: "the
    // maximum duty of a robot hand gets smaller").
    for name in ["acrylic", "plywood"] {
        let (_, plate, start) = paper_plates().into_iter().find(|p| p.0 == name).unwrap();
        let quarter = PlateModel {
            com: ComPosition::Quarter,
            ..plate.clone()
        };
        assert!(quarter.tipping_tilt() > plate.tipping_tilt());
        let q = TumblePlanner::new(TumbleSettings::default())
            .unwrap()
            .plan(&quarter, &site(&quarter), start)
            .unwrap();
        assert!(
            q.max_push_force < 0.6 * base_plan(name).max_push_force,
            "{name}"
        );
    }
}

#[test]
fn a_heavy_plate_needs_more_push_than_allowed() {
    let plate = PlateModel {
        mass: 25.0,
        ..PlateModel::plywood()
    };
    let err = TumblePlanner::new(TumbleSettings::default())
        .unwrap()
        .plan(&plate, &site(&plate), 57f64.to_radians())
        .expect_err("too heavy");
    let TumbleError::NoFeasiblePoint {
        step,
        state,
        reason,
        ..
    } = &err
    else {
        panic!("unexpected {err}")
    };
    assert_eq!(*step, 0);
    assert_eq!(*state, RopeState::Loosened);
    let Infeasibility::PushLimit {
        needed_n, limit_n, ..
    } = reason
    else {
        panic!("unexpected {reason}")
    };
    assert!(*needed_n > 30.0 && *limit_n == 30.0);
    let text = err.to_string();
    assert!(
        text.contains("step 0 (tilt 57.0°, loosened state)"),
        "{text}"
    );
    assert!(text.contains("least push"), "{text}");
}

#[test]
fn without_friction_nothing_holds_the_plate() {
    let plate = PlateModel {
        mu_table: 0.0,
        ..PlateModel::plywood()
    };
    let err = TumblePlanner::new(TumbleSettings::default())
        .unwrap()
        .plan(&plate, &site(&plate), 57f64.to_radians())
        .expect_err("frictionless table");
    assert!(
        matches!(
            &err,
            TumbleError::NoFeasiblePoint {
                reason: Infeasibility::NoEquilibrium { .. },
                ..
            }
        ),
        "{err}"
    );
    assert!(err.to_string().contains("friction cones"));
}

#[test]
fn bad_inputs_are_named() {
    let plywood = PlateModel::plywood();
    let mut planner = TumblePlanner::new(TumbleSettings::default()).unwrap();
    let site = site(&plywood);

    let light = PlateModel {
        mass: -1.0,
        ..plywood.clone()
    };
    let err = planner.plan(&light, &site, 1.0).unwrap_err();
    assert!(
        matches!(
            err,
            TumbleError::InvalidPlate(InvalidPlate { field: "mass", .. })
        ),
        "{err}"
    );

    let outside = PlateModel {
        com: ComPosition::At { u: 0.6, v: 0.02 },
        ..plywood.clone()
    };
    let err = planner.plan(&outside, &site, 1.0).unwrap_err();
    assert!(
        matches!(
            err,
            TumbleError::InvalidPlate(InvalidPlate { field: "com.u", .. })
        ),
        "{err}"
    );

    let err = planner
        .plan(&plywood, &site, 100f64.to_radians())
        .unwrap_err();
    assert!(matches!(err, TumbleError::StartTilt { .. }), "{err}");
    assert!(err.to_string().contains("95.0°"), "{err}");

    let settings = TumbleSettings {
        face_samples: 1,
        ..TumbleSettings::default()
    };
    let err = TumblePlanner::new(settings).err().expect("invalid");
    assert!(
        matches!(
            err,
            TumbleError::InvalidSetting {
                field: "face_samples",
                ..
            }
        ),
        "{err}"
    );

    let settings = TumbleSettings {
        push_normal_min: 40.0,
        ..TumbleSettings::default()
    };
    let err = TumblePlanner::new(settings).err().expect("invalid");
    assert!(err.to_string().contains("push_normal_min"), "{err}");

    let err = TumbleSite::new(
        Point3::origin(),
        Vector3::new(0.0, 1.0, 0.5),
        Point3::new(0.0, 0.0, 2.0),
    )
    .unwrap_err();
    assert!(err.to_string().contains("horizontal"), "{err}");
    let err = TumbleSite::new(
        Point3::new(0.0, 0.0, 1.0),
        Vector3::y(),
        Point3::new(0.0, 0.0, 0.5),
    )
    .unwrap_err();
    assert!(err.to_string().contains("above the table"), "{err}");

    let settings = TumbleSettings {
        face_margin: 0.3,
        ..TumbleSettings::default()
    };
    let err = TumblePlanner::new(settings)
        .unwrap()
        .plan(&plywood, &site, 1.0)
        .unwrap_err();
    assert!(
        matches!(
            err,
            TumbleError::InvalidSetting {
                field: "face_margin",
                ..
            }
        ),
        "{err}"
    );
}

/// The planner takes the pivot edge and the pin as inputs: the same plate on a site rotated
/// and moved in the world gives the same plane-frame plan, with world points moved along.
#[test]
fn the_site_is_an_input() {
    let plate = PlateModel::acrylic();
    let start = 50f64.to_radians();
    let base = base_plan("acrylic");
    // Rotate the whole scene 90° about z and shift it: the plane geometry is unchanged.
    let moved = TumbleSite::new(
        Point3::new(0.2 - 0.67, 0.1, 0.8),
        Vector3::x(),
        Point3::new(0.2 - 0.67 + plate.h, 0.1 + 0.3, 0.8 + 1.406),
    )
    .unwrap();
    let other = TumblePlanner::new(TumbleSettings::default())
        .unwrap()
        .plan(&plate, &moved, start)
        .unwrap();
    assert!((other.total_cost - base.total_cost).abs() < 1e-6 * base.total_cost);
    for (a, b) in base.instants.iter().zip(&other.instants) {
        assert_eq!(a.candidate, b.candidate);
        assert!((a.point_plane - b.point_plane).norm() < 1e-12);
        assert!((moved.to_plane(&b.point_world) - a.point_plane).norm() < 1e-12);
    }
}

/// The force problems run on several workers; the plan does not depend on how many.
#[test]
fn plans_do_not_depend_on_the_worker_count() {
    let plate = PlateModel::stainless();
    let plans: Vec<_> = [1, 2, 3]
        .into_iter()
        .map(|threads| {
            TumblePlanner::new(TumbleSettings {
                threads,
                ..TumbleSettings::default()
            })
            .unwrap()
            .plan(&plate, &site(&plate), 49f64.to_radians())
            .unwrap()
        })
        .collect();
    for other in &plans[1..] {
        assert_eq!(other.instants, plans[0].instants);
        assert_eq!(other.total_cost.to_bits(), plans[0].total_cost.to_bits());
        assert_eq!(other.solver_runs, plans[0].solver_runs);
    }
    // A failure is the earliest failing instant's, whatever the worker count.
    let heavy = PlateModel {
        mass: 40.0,
        ..PlateModel::plywood()
    };
    let errors: Vec<String> = [1, 3]
        .into_iter()
        .map(|threads| {
            TumblePlanner::new(TumbleSettings {
                threads,
                ..TumbleSettings::default()
            })
            .unwrap()
            .plan(&heavy, &site(&heavy), 57f64.to_radians())
            .unwrap_err()
            .to_string()
        })
        .collect();
    assert_eq!(errors[0], errors[1]);
    assert!(errors[0].contains("step 0"), "{}", errors[0]);
}

#[test]
fn the_plan_sink_sees_every_instant_with_world_forces_that_balance_the_push() {
    use hoist_robot::ArmId;
    use hoist_skills::viz::PushPlanView;
    let plan = base_plan("plywood");
    let view: PushPlanView = plan.view(ArmId::Left);
    assert_eq!(view.arm, Some(ArmId::Left));
    assert_eq!(view.steps.len(), plan.instants.len());
    let pin = plan.site.to_world(&plan.site.pin_plane());
    for (step, instant) in view.steps.iter().zip(&plan.instants) {
        assert!((step.contact - instant.point_world).norm() < 1e-12);
        assert!((step.tilt_deg - instant.tilt.to_degrees()).abs() < 1e-9);
        let force = |name: &str| step.forces.iter().find(|f| f.name == name);
        let f1 = force("F1").expect("the fingertip force");
        assert!((f1.at - instant.point_world).norm() < 1e-12);
        // The world arrow is the planner's force, not a re-scaled one.
        assert!((f1.force.norm() - instant.held.f1.norm()).abs() < 1e-9);
        if instant.held.f1.norm() > 1e-6 {
            // The fingertip presses into the plate.
            assert!(f1.force.dot(&instant.press_direction) > 0.0, "{step:?}");
        }
        // Forces lie in the tumbling plane's world directions: the sum of all the arrows is
        // the planner's balance against gravity (the weight is the only force not drawn).
        let sum: Vector3<f64> = step.forces.iter().map(|f| f.force).sum();
        let weight = plan.plate.weight(9.81);
        assert!(
            (sum - Vector3::new(0.0, 0.0, weight)).norm() < 1e-3 * weight,
            "{sum:?} vs weight {weight}"
        );
        let t = force("T").expect("the rope");
        if t.force.norm() > 1e-6 {
            assert!(
                t.force.dot(&(pin - t.at)) > 0.0,
                "the rope pulls toward the pin"
            );
        }
    }
}
