//! Shared fixtures: the paper's plates on the default layout, and the invariants every plan
//! must satisfy.

use hoist_skills::support::PlateModel;
use hoist_skills::tumbling::optimiser::{
    ContactEdge, ForceState, PlatePose, RopeAction, TumblePlan, TumblePlanner, TumbleSettings,
    TumbleSite, cross2,
};
use std::sync::OnceLock;

use nalgebra::{Point3, Vector2};

/// The upper pulley pin of the default layout (SPEC §3).
pub const PIN: [f64; 3] = [0.58, 0.37, 2.5];
pub const TABLE_Z: f64 = 1.094;

/// A plate with its hooked edge under the default pin, pivot edge parallel to world x.
pub fn site(plate: &PlateModel) -> TumbleSite {
    TumbleSite::hooked_edge_under_pin(Point3::from(PIN), TABLE_Z, plate.h).expect("site")
}

/// The paper's three plates (Table I) with the threshold tilts of the brief (rad).
pub fn paper_plates() -> Vec<(&'static str, PlateModel, f64)> {
    vec![
        ("acrylic", PlateModel::acrylic(), 50f64.to_radians()),
        ("stainless", PlateModel::stainless(), 49f64.to_radians()),
        ("plywood", PlateModel::plywood(), 57f64.to_radians()),
    ]
}

/// The default-settings plan of a paper plate by name, computed once per test binary.
pub fn base_plan(name: &str) -> &'static TumblePlan {
    static PLANS: OnceLock<Vec<(&'static str, TumblePlan)>> = OnceLock::new();
    let plans = PLANS.get_or_init(|| {
        paper_plates()
            .into_iter()
            .map(|(name, plate, start)| (name, plan(&plate, start, TumbleSettings::default())))
            .collect()
    });
    &plans
        .iter()
        .find(|(n, _)| *n == name)
        .expect("a paper plate")
        .1
}

pub fn plan(plate: &PlateModel, start: f64, settings: TumbleSettings) -> TumblePlan {
    TumblePlanner::new(settings)
        .expect("planner")
        .plan(plate, &site(plate), start)
        .unwrap_or_else(|e| panic!("plan failed: {e}"))
}

/// Largest violation of force and moment balance (N, N·m; moments about the plane origin, not
/// the contact edge the solver used) of a state of `plate` at `pose` pushed at `u`.
pub fn balance_residual(plate: &PlateModel, pose: &PlatePose, u: f64, state: &ForceState) -> f64 {
    let g = Vector2::new(0.0, -plate.weight(9.81));
    let hook = pose.to_plane(&plate.hook_local());
    let com = pose.to_plane(&plate.com_local());
    let push = pose.to_plane(&Vector2::new(u, 0.0));
    let edges = [pose.first_edge(), pose.second_edge()];
    let t = state.tension_force();
    let force = t + g + state.f0() + state.f1;
    let moment = cross2(&hook, &t)
        + cross2(&com, &g)
        + cross2(&push, &state.f1)
        + cross2(&edges[0], &state.f0_edges[0])
        + cross2(&edges[1], &state.f0_edges[1]);
    force.norm().max(moment.abs())
}

/// Largest violation of the cones and bounds (N) of a state.
pub fn cone_violation(
    plate: &PlateModel,
    pose: &PlatePose,
    state: &ForceState,
    settings: &TumbleSettings,
) -> f64 {
    let [t, n] = state.f1_face;
    let f1 = pose.face_tangent() * t + pose.face_normal_in() * n;
    let mut worst: f64 = (f1 - state.f1).norm();
    worst = worst.max(t.abs() - plate.mu_finger * n);
    worst = worst.max(settings.push_normal_min - n);
    worst = worst.max(state.f1.norm() - settings.push_force_max);
    worst = worst.max(-state.tension);
    let touching = match pose.contact {
        ContactEdge::First => [true, false],
        ContactEdge::Both => [true, true],
        ContactEdge::Second => [false, true],
    };
    for (f0, touches) in state.f0_edges.iter().zip(touching) {
        if touches {
            worst = worst.max(f0.x.abs() - plate.mu_table * f0.y);
        } else {
            worst = worst.max(f0.norm());
        }
    }
    worst
}

/// Everything a plan promises: its instants span start → tipping + overshoot in equal steps,
/// the contact switches at 90°, each state balances within its cones, the rope is loosened only
/// where the push alone can hold the plate, and the trajectory constraints hold.
pub fn check_plan(plan: &TumblePlan) {
    let s = &plan.settings;
    let plate = &plan.plate;
    let n = plan.instants.len();
    assert!(n >= 2);
    let last = &plan.instants[n - 1];
    assert!(last.tilt >= plate.tipping_tilt() + s.overshoot - 1e-9);
    assert!(last.tilt < plate.tipping_tilt() + s.overshoot + s.tilt_step);
    for (i, p) in plan.instants.iter().enumerate() {
        assert_eq!(p.step, i);
        if i > 0 {
            let step = p.tilt - plan.instants[i - 1].tilt;
            assert!((step - s.tilt_step).abs() < 1e-12);
        }
        let pose = PlatePose::new(plate, p.tilt);
        let expected_contact = if (p.tilt - std::f64::consts::FRAC_PI_2).abs() < 1e-9 {
            ContactEdge::Both
        } else if p.tilt < std::f64::consts::FRAC_PI_2 {
            ContactEdge::First
        } else {
            ContactEdge::Second
        };
        assert_eq!(p.contact, expected_contact, "step {i}");
        let setback = pose.com_setback(plate);
        let loosen = i + 1 < n && setback > s.balance_margin;
        assert_eq!(
            p.rope == RopeAction::HoldThenLoosen,
            loosen,
            "step {i}: setback {setback}"
        );
        assert_eq!(p.loosened.is_some(), loosen);
        for state in std::iter::once(&p.held).chain(p.loosened.as_ref()) {
            let r = balance_residual(plate, &pose, p.face_u, state);
            assert!(r < 1e-5, "step {i} {:?}: balance residual {r}", state.rope);
            let c = cone_violation(plate, &pose, state, s);
            assert!(c < 1e-5, "step {i} {:?}: cone violation {c}", state.rope);
        }
        if let Some(loose) = &p.loosened {
            assert_eq!(loose.tension, 0.0);
            // The held state can only do better than the loosened one (τ = 0 is allowed).
            assert!(p.held.cost <= loose.cost * (1.0 + 1e-6) + 1e-6);
        }
        assert!(p.face_u >= s.face_margin - 1e-12 && p.face_u <= plate.h - s.face_margin + 1e-12);
        let world = plan
            .site
            .to_world(&pose.to_plane(&Vector2::new(p.face_u, 0.0)));
        assert!((world - p.point_world).norm() < 1e-12);
        assert!(p.max_push_force() <= s.push_force_max + 1e-6);
    }
    if let Some(max) = s.max_step() {
        for (i, d) in plan.step_lengths().iter().enumerate() {
            assert!(*d <= max + 1e-9, "step {i}: {d} m > {max} m");
        }
    }
    if let Some(max) = s.max_turn() {
        for (i, t) in plan.turns().iter().enumerate() {
            assert!(*t <= max + 1e-9, "turn {i}: {t} rad > {max} rad");
        }
    }
    let total: f64 = plan.instants.iter().map(|p| p.cost).sum();
    assert!((total - plan.total_cost).abs() <= 1e-9 * total);
    let max_push = plan
        .instants
        .iter()
        .map(|p| p.max_push_force())
        .fold(0.0, f64::max);
    assert_eq!(max_push, plan.max_push_force);
    // Released: rope and table alone balance the plate at the last tilt.
    let pose = PlatePose::new(plate, last.tilt);
    assert_eq!(plan.release.f1, Vector2::zeros());
    assert!(balance_residual(plate, &pose, last.face_u, &plan.release) < 1e-9);
    assert!(plan.release.tension >= 0.0);
    let f0 = plan.release.f0();
    assert!(f0.y > 0.0 && f0.x.abs() <= plate.mu_table * f0.y);
}
