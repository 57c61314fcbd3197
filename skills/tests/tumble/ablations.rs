//! The paper's ablations (§V-B.1–2, Figs. 12–13): what the speed and direction constraints do,
//! and how larger limits relax the trajectory. The DP is exact, so relaxing a limit can never
//! raise the cost; where a constraint was active, dropping it must change the trajectory the
//! way the paper describes.

use hoist_skills::support::PlateModel;
use hoist_skills::tumbling::optimiser::{TumblePlan, TumbleSettings};

use crate::common::{base_plan, check_plan, plan};

fn max(values: Vec<f64>) -> f64 {
    values.into_iter().fold(0.0, f64::max)
}

fn largest_step_mm(plan: &TumblePlan) -> f64 {
    max(plan.step_lengths()) * 1e3
}

fn largest_turn_deg(plan: &TumblePlan) -> f64 {
    max(plan.turns()).to_degrees()
}

/// Without eq. (opsspeed) the plywood board is pushed higher up — less force, longer steps:
/// "the distance between adjacent pushing points becomes large".
#[test]
fn without_the_speed_constraint_the_steps_grow() {
    let plate = PlateModel::plywood();
    let base = base_plan("plywood");
    let free = plan(
        &plate,
        57f64.to_radians(),
        TumbleSettings {
            enforce_speed: false,
            ..TumbleSettings::default()
        },
    );
    check_plan(&free);
    assert!(largest_step_mm(base) <= 30.0 + 1e-6);
    assert!(
        largest_step_mm(&free) > 35.0,
        "{} mm",
        largest_step_mm(&free)
    );
    assert!(free.total_cost < base.total_cost * 0.9);
    assert!(free.max_push_force < base.max_push_force);
}

/// Without eq. (oppushdir) the acrylic board's trajectory oscillates: "the trajectory gets
/// oscillated" — the push direction turns far more than γ between steps.
#[test]
fn without_the_direction_constraint_the_turns_grow() {
    let plate = PlateModel::acrylic();
    let base = base_plan("acrylic");
    let free = plan(
        &plate,
        50f64.to_radians(),
        TumbleSettings {
            enforce_direction: false,
            ..TumbleSettings::default()
        },
    );
    check_plan(&free);
    assert!(largest_turn_deg(base) <= 20.0 + 1e-6);
    assert!(
        largest_turn_deg(&free) > 40.0,
        "{}°",
        largest_turn_deg(&free)
    );
    assert!(free.total_cost < base.total_cost);
    // Oscillation: the pushing point moves down and up again more than once.
    let reversals = |plan: &TumblePlan| {
        let u: Vec<f64> = plan.instants.iter().map(|p| p.face_u).collect();
        let moves: Vec<f64> = u
            .windows(2)
            .map(|w| w[1] - w[0])
            .filter(|d| d.abs() > 1e-9)
            .collect();
        moves.windows(2).filter(|m| m[0] * m[1] < 0.0).count()
    };
    assert!(
        reversals(&free) > reversals(base),
        "{} vs {}",
        reversals(&free),
        reversals(base)
    );

    // Without either constraint the trajectory jumps: "jitters and jerks".
    let neither = plan(
        &plate,
        50f64.to_radians(),
        TumbleSettings {
            enforce_direction: false,
            enforce_speed: false,
            ..TumbleSettings::default()
        },
    );
    assert!(neither.total_cost <= free.total_cost * (1.0 + 1e-12));
    assert!(
        largest_step_mm(&neither) > 60.0,
        "{} mm",
        largest_step_mm(&neither)
    );
}

/// Larger v_max (Fig. 13 c–d) and larger γ (Fig. 13 a–b): the cost never rises, the relaxed
/// limit goes slack, and where the old limit was active the trajectory uses the new room.
#[test]
fn larger_limits_relax_the_trajectory() {
    let cases = [
        ("plywood", PlateModel::plywood(), 57.0),
        ("acrylic", PlateModel::acrylic(), 50.0),
    ];
    for (name, plate, start) in cases {
        let base = base_plan(name);
        let mut previous = base.total_cost;
        for v_mm_s in [45.0, 60.0] {
            let relaxed = plan(
                &plate,
                f64::to_radians(start),
                TumbleSettings {
                    v_max: v_mm_s / 1e3,
                    ..TumbleSettings::default()
                },
            );
            check_plan(&relaxed);
            assert!(
                relaxed.total_cost <= previous * (1.0 + 1e-12),
                "{name} v_max {v_mm_s}"
            );
            assert!(
                largest_step_mm(&relaxed) < v_mm_s - 1.0,
                "{name}: v_max slack"
            );
            previous = relaxed.total_cost;
        }
        let mut previous = base.total_cost;
        for gamma_deg in [40.0, 60.0] {
            let relaxed = plan(
                &plate,
                f64::to_radians(start),
                TumbleSettings {
                    gamma: f64::to_radians(gamma_deg),
                    ..TumbleSettings::default()
                },
            );
            check_plan(&relaxed);
            assert!(
                relaxed.total_cost <= previous * (1.0 + 1e-12),
                "{name} γ {gamma_deg}"
            );
            assert!(
                largest_turn_deg(&relaxed) < gamma_deg - 1.0,
                "{name}: γ slack"
            );
            previous = relaxed.total_cost;
        }
    }
    // Active limits: the plywood board's speed limit and the acrylic board's direction limit.
    let plywood_45 = plan(
        &PlateModel::plywood(),
        57f64.to_radians(),
        TumbleSettings {
            v_max: 0.045,
            ..TumbleSettings::default()
        },
    );
    assert!(largest_step_mm(&plywood_45) > 30.0 + 1.0);
    assert!(plywood_45.total_cost < base_plan("plywood").total_cost * 0.9);
    let acrylic_40 = plan(
        &PlateModel::acrylic(),
        50f64.to_radians(),
        TumbleSettings {
            gamma: 40f64.to_radians(),
            ..TumbleSettings::default()
        },
    );
    assert!(largest_turn_deg(&acrylic_40) > 20.0 + 1.0);
    assert!(acrylic_40.total_cost < base_plan("acrylic").total_cost);
}
