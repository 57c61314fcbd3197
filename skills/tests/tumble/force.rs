//! The force problem of one instant: closed-form equilibria, an independent brute-force
//! minimiser, and the physics of which states can exist where.

use hoist_skills::support::PlateModel;
use hoist_skills::tumbling::optimiser::{
    ContactEdge, ForceFailure, ForceSolver, ForceState, PlatePose, RopeAction, RopeState,
    TumblePlanner, TumbleSettings, cross2,
};
use nalgebra::Vector2;

use crate::common::{balance_residual, base_plan, check_plan, cone_violation, paper_plates, site};

const G: f64 = 9.81;

fn solver() -> ForceSolver {
    let s = TumbleSettings::default();
    ForceSolver::new(s.weights, s.push_force_max, s.push_normal_min).expect("solver")
}

fn solve(
    plate: &PlateModel,
    tilt_deg: f64,
    u: f64,
    rope: RopeState,
) -> Result<ForceState, ForceFailure> {
    let pose = PlatePose::new(plate, tilt_deg.to_radians());
    solver().solve(plate, &pose, &site(plate).pin_plane(), G, u, rope)
}

/// A plate standing on its end face (90°), centre of mass between the two edges, stands by
/// itself: with the rope loosened the fingertip presses only with its least contact force, and
/// the table carries the weight on both edges as the moment balance about the second edge says:
/// N1·w + w·F1_t + u·F1_n − m·g·w/2 = 0.
#[test]
fn standing_on_both_edges_needs_no_push() {
    let plate = PlateModel::acrylic();
    let settings = TumbleSettings::default();
    let weight = plate.weight(G);
    for u in [0.05, 0.15, 0.28] {
        let state = solve(&plate, 90.0, u, RopeState::Loosened).expect("stands");
        let [t, n] = state.f1_face;
        assert!(
            (n - settings.push_normal_min).abs() < 1e-6,
            "u {u}: normal push {n}"
        );
        assert!(t.abs() <= plate.mu_finger * n + 1e-9);
        assert_eq!(state.tension, 0.0);
        assert!((state.f0() + state.f1 - Vector2::new(0.0, weight)).norm() < 1e-6);
        let first = weight / 2.0 - t - u * n / plate.w;
        assert!(
            (state.f0_edges[0].y - first).abs() < 1e-6,
            "u {u}: {:?}",
            state.f0_edges
        );
        // Both edges press on the table: it stands.
        assert!(
            state.f0_edges.iter().all(|f| f.y > 5.0),
            "u {u}: {:?}",
            state.f0_edges
        );
    }
}

/// Nearly flat (10°), rope held: the rope carries the plate and the push stays at its least
/// normal force. With F1_n at its bound the problem has a closed form: about the first edge
/// F1_t has no moment, so τ = (m·g·(r_g)_a − u·F1_n) / (r_t × d); F1_t minimises
/// k1|F0(t)|² + k2·t², t = k1·F0(0)·e_u / (k1 + k2).
#[test]
fn flat_plate_is_held_by_the_rope() {
    let plate = PlateModel::plywood();
    let settings = TumbleSettings::default();
    let [k1, k2, _] = settings.weights;
    let alpha = 10f64.to_radians();
    let u = 0.25;
    let state = solve(&plate, 10.0, u, RopeState::Held).expect("held");

    // The geometry by hand: pivot at the origin, pin at [h, 2.5 − 1.094] (hook under the pin).
    let (c, s) = (alpha.cos(), alpha.sin());
    let rot = |x: f64, y: f64| Vector2::new(c * x - s * y, s * x + c * y);
    let hook = rot(plate.h, plate.w);
    let com = rot(plate.h / 2.0, plate.w / 2.0);
    let pin = Vector2::new(plate.h, 2.5 - 1.094);
    let d = (pin - hook).normalize();
    let (e_u, e_v) = (Vector2::new(c, s), Vector2::new(-s, c));
    let weight = plate.weight(G);
    let n = settings.push_normal_min;
    let tau = (weight * com.x - u * n) / (hook.x * d.y - hook.y * d.x);
    let f0_free = Vector2::new(0.0, weight) - d * tau - e_v * n;
    let t = k1 * f0_free.dot(&e_u) / (k1 + k2);
    let f0 = f0_free - e_u * t;

    assert!(
        (state.f1_face[1] - n).abs() < 1e-6,
        "normal push {}",
        state.f1_face[1]
    );
    assert!(
        (state.f1_face[0] - t).abs() < 1e-6,
        "tangential push {} vs {t}",
        state.f1_face[0]
    );
    assert!(
        (state.tension - tau).abs() < 1e-5,
        "tension {} vs {tau}",
        state.tension
    );
    assert!(
        (state.f0() - f0).norm() < 1e-5,
        "table {:?} vs {f0:?}",
        state.f0()
    );
    assert!(state.tension > 0.45 * weight, "the rope carries the plate");
}

/// The loosened state about one edge in closed form: with τ = 0 the moment balance leaves one
/// free parameter s, F1 = a + b·s in the face frame; F0 = (0, m·g) − F1 and the cost are
/// quadratic in s and every constraint is linear in s except |F1| ≤ max. Returns the optimal
/// cost, or how far the feasible interval is from being non-empty.
fn loosened_closed_form(
    plate: &PlateModel,
    pose: &PlatePose,
    u: f64,
    settings: &TumbleSettings,
) -> Result<f64, f64> {
    assert_ne!(pose.contact, ContactEdge::Both);
    let [k1, k2, _] = settings.weights;
    let edge = pose.forward_edge();
    let r1 = pose.to_plane(&Vector2::new(u, 0.0)) - edge;
    let (e_u, e_v) = (pose.face_tangent(), pose.face_normal_in());
    let (m_t, m_n) = (cross2(&r1, &e_u), cross2(&r1, &e_v));
    let weight = plate.weight(G);
    let moment = weight * (pose.to_plane(&plate.com_local()) - edge).x;
    // (t, n) = a + b·s on the moment line m_t·t + m_n·n = moment.
    let (a, b) = if m_t.abs() < 1e-12 {
        (Vector2::new(0.0, moment / m_n), Vector2::new(1.0, 0.0))
    } else {
        (
            Vector2::new(moment / m_t, 0.0),
            Vector2::new(-m_n / m_t, 1.0),
        )
    };
    let world = |f: Vector2<f64>| e_u * f.x + e_v * f.y;
    // Linear constraints g0 + g1·s ≥ 0.
    let f0_at = |f: Vector2<f64>| Vector2::new(0.0, weight) - world(f);
    let (f0a, f0b) = (f0_at(a), -world(b));
    let (mu0, mu1) = (plate.mu_table, plate.mu_finger);
    let linear = [
        (a.y - settings.push_normal_min, b.y),
        (mu1 * a.y - a.x, mu1 * b.y - b.x),
        (mu1 * a.y + a.x, mu1 * b.y + b.x),
        (mu0 * f0a.y - f0a.x, mu0 * f0b.y - f0b.x),
        (mu0 * f0a.y + f0a.x, mu0 * f0b.y + f0b.x),
    ];
    let (mut lo, mut hi) = (-1e9, 1e9);
    for (g0, g1) in linear {
        if g1.abs() < 1e-15 {
            if g0 < 0.0 {
                return Err(-g0);
            }
        } else if g1 > 0.0 {
            lo = f64::max(lo, -g0 / g1);
        } else {
            hi = f64::min(hi, -g0 / g1);
        }
    }
    // |a + b·s|² ≤ max²
    let (qa, qb, qc) = (
        b.norm_squared(),
        2.0 * a.dot(&b),
        a.norm_squared() - settings.push_force_max.powi(2),
    );
    let disc = qb * qb - 4.0 * qa * qc;
    if disc < 0.0 {
        return Err(f64::INFINITY);
    }
    lo = lo.max((-qb - disc.sqrt()) / (2.0 * qa));
    hi = hi.min((-qb + disc.sqrt()) / (2.0 * qa));
    if lo > hi {
        return Err(lo - hi);
    }
    // cost(s) = k1|f0a + f0b·s|² + k2|a + b·s|², minimised over [lo, hi].
    let cost = |s: f64| k1 * (f0a + f0b * s).norm_squared() + k2 * (a + b * s).norm_squared();
    let vertex = -(k1 * f0a.dot(&f0b) + k2 * a.dot(&b)) / (k1 * f0b.norm_squared() + k2 * qa);
    Ok(cost(vertex.clamp(lo, hi)))
}

/// Every loosened single-edge state of the paper's plates, at every instant and candidate,
/// agrees with the closed form: the same feasibility and the same optimal cost.
#[test]
fn loosened_states_match_the_closed_form() {
    let settings = TumbleSettings::default();
    let mut solver = solver();
    let (mut feasible, mut infeasible) = (0, 0);
    for (name, plate, start) in paper_plates() {
        let planner = TumblePlanner::new(settings.clone()).unwrap();
        let pin = site(&plate).pin_plane();
        for tilt in planner.tilts(&plate, start).unwrap() {
            let pose = PlatePose::new(&plate, tilt);
            if pose.contact == ContactEdge::Both {
                continue;
            }
            for u in planner.candidates(&plate).unwrap() {
                let qp = solver.solve(&plate, &pose, &pin, G, u, RopeState::Loosened);
                let exact = loosened_closed_form(&plate, &pose, u, &settings);
                let at = format!("{name} {:.0}° u {:.0} mm", tilt.to_degrees(), u * 1e3);
                match (qp, exact) {
                    (Ok(state), Ok(cost)) => {
                        feasible += 1;
                        assert!(
                            (state.cost - cost).abs() <= 1e-6 * cost,
                            "{at}: cost {} vs closed form {cost}",
                            state.cost
                        );
                    }
                    (Err(ForceFailure::Infeasible), Err(_)) => infeasible += 1,
                    // Within rounding of the boundary either answer is right.
                    (Ok(_), Err(gap)) if gap < 1e-7 => {}
                    (qp, exact) => panic!("{at}: solver {qp:?}, closed form {exact:?}"),
                }
            }
        }
    }
    // Both outcomes occur a lot: the comparison is not vacuous.
    assert!(
        feasible > 300 && infeasible > 300,
        "{feasible} feasible, {infeasible} infeasible"
    );
}

/// An independent minimiser for a rope-held single-edge state, by enumerating active sets.
/// In the fingertip force p = (F1_t, F1_n) the moment balance gives τ and the force balance F0,
/// both affine in p, so the problem is a 2-D convex quadratic over linear constraints (τ ≥ 0,
/// both friction cones, F1_n ≥ min) and the disc |p| ≤ max. Its optimum is the free minimum,
/// the minimum along one constraint line, or a vertex of two — take the cheapest feasible one
/// (the disc's rim is sampled). Returns the least cost.
fn held_exact(plate: &PlateModel, pose: &PlatePose, u: f64, settings: &TumbleSettings) -> f64 {
    let [k1, k2, k3] = settings.weights;
    let edge = pose.forward_edge();
    let r1 = pose.to_plane(&Vector2::new(u, 0.0)) - edge;
    let (e_u, e_v) = (pose.face_tangent(), pose.face_normal_in());
    let hook = pose.to_plane(&plate.hook_local());
    let d = (site(plate).pin_plane() - hook).normalize();
    let lever = cross2(&(hook - edge), &d);
    let weight = plate.weight(G);
    let moment = weight * (pose.to_plane(&plate.com_local()) - edge).x;
    let tau =
        |p: Vector2<f64>| (moment - cross2(&r1, &e_u) * p.x - cross2(&r1, &e_v) * p.y) / lever;
    let f0 = |p: Vector2<f64>| Vector2::new(0.0, weight) - d * tau(p) - e_u * p.x - e_v * p.y;
    let cost =
        |p: Vector2<f64>| k1 * f0(p).norm_squared() + k2 * p.norm_squared() + k3 * tau(p).powi(2);
    let (mu0, mu1) = (plate.mu_table, plate.mu_finger);
    let constraints: [Box<dyn Fn(Vector2<f64>) -> f64>; 6] = [
        Box::new(tau),
        Box::new(|p| p.y - settings.push_normal_min),
        Box::new(move |p| mu1 * p.y - p.x),
        Box::new(move |p| mu1 * p.y + p.x),
        Box::new(|p| mu0 * f0(p).y - f0(p).x),
        Box::new(|p| mu0 * f0(p).y + f0(p).x),
    ];
    // Affine g(p) = a·p + b, read off exactly.
    let lines: Vec<(Vector2<f64>, f64)> = constraints
        .iter()
        .map(|g| {
            let b = g(Vector2::zeros());
            (Vector2::new(g(Vector2::x()) - b, g(Vector2::y()) - b), b)
        })
        .collect();
    let feasible = |p: Vector2<f64>| {
        lines.iter().all(|(a, b)| a.dot(&p) + b >= -1e-9)
            && p.norm() <= settings.push_force_max * (1.0 + 1e-12)
    };
    // The quadratic ½pᵀHp + gᵀp + c, read off by differences (exact for a quadratic).
    let c0 = cost(Vector2::zeros());
    let at = |t: f64, n: f64| cost(Vector2::new(t, n));
    let h = nalgebra::Matrix2::new(
        at(1.0, 0.0) + at(-1.0, 0.0) - 2.0 * c0,
        at(1.0, 1.0) - at(1.0, 0.0) - at(0.0, 1.0) + c0,
        at(1.0, 1.0) - at(1.0, 0.0) - at(0.0, 1.0) + c0,
        at(0.0, 1.0) + at(0.0, -1.0) - 2.0 * c0,
    );
    let g = Vector2::new(
        (at(1.0, 0.0) - at(-1.0, 0.0)) / 2.0,
        (at(0.0, 1.0) - at(0.0, -1.0)) / 2.0,
    );
    let mut candidates = vec![-h.try_inverse().unwrap() * g];
    for (i, (a, b)) in lines.iter().enumerate() {
        // Along a·p + b = 0: p = p0 + s·v.
        let v = Vector2::new(-a.y, a.x);
        let p0 = -a * (*b / a.norm_squared());
        let s = -v.dot(&(h * p0 + g)) / v.dot(&(h * v));
        candidates.push(p0 + v * s);
        for (a2, b2) in &lines[i + 1..] {
            let m = nalgebra::Matrix2::new(a.x, a.y, a2.x, a2.y);
            if let Some(inv) = m.try_inverse() {
                candidates.push(inv * Vector2::new(-b, -b2));
            }
        }
    }
    let max = settings.push_force_max;
    candidates.extend((0..=100_000).map(|k| {
        let angle = std::f64::consts::PI * k as f64 / 100_000.0;
        Vector2::new(angle.cos(), angle.sin()) * max
    }));
    candidates
        .into_iter()
        .filter(|&p| feasible(p))
        .map(cost)
        .fold(f64::INFINITY, f64::min)
}

/// The QP optimum of rope-held states equals the active-set enumeration's to 1e-7 relative.
#[test]
fn held_states_match_an_active_set_enumeration() {
    let settings = TumbleSettings::default();
    let cases = [
        (PlateModel::plywood(), 57.0, 0.33),
        (PlateModel::plywood(), 62.0, 0.20),
        (PlateModel::acrylic(), 50.0, 0.29),
        (PlateModel::acrylic(), 70.0, 0.10),
        (PlateModel::stainless(), 94.0, 0.29),
        (PlateModel::plywood(), 102.0, 0.15),
    ];
    for (plate, tilt, u) in cases {
        let state = solve(&plate, tilt, u, RopeState::Held).expect("held state");
        let pose = PlatePose::new(&plate, f64::to_radians(tilt));
        let exact = held_exact(&plate, &pose, u, &settings);
        let gap = (state.cost - exact).abs() / exact;
        assert!(gap < 1e-7, "{tilt}°: qp {} exact {exact}", state.cost);
    }
}

/// Past the tipping point (and, before 90°, between the balance over the first edge and the
/// end face) gravity turns the plate over, and a push on the pushing face only turns it
/// further: no pushing point can hold it with the rope loosened, while the held rope can.
/// Where the centre of mass is behind the edge, the push alone does hold it somewhere.
#[test]
fn only_the_rope_holds_a_tipping_plate() {
    let settings = TumbleSettings::default();
    let planner = TumblePlanner::new(settings.clone()).unwrap();
    for (name, plate, _) in paper_plates() {
        let tipping = plate.tipping_tilt().to_degrees();
        let balance = plate.balance_tilt_first().to_degrees();
        let faces = planner.candidates(&plate).unwrap();
        let count = |tilt: f64, rope: RopeState| {
            faces
                .iter()
                .filter(|&&u| solve(&plate, tilt, u, rope).is_ok())
                .count()
        };
        for tilt in [tipping + 2.0, tipping + 10.0, (balance + 90.0) / 2.0] {
            assert_eq!(count(tilt, RopeState::Loosened), 0, "{name} at {tilt:.1}°");
            assert!(
                count(tilt, RopeState::Held) > faces.len() / 2,
                "{name} at {tilt:.1}°"
            );
        }
        for tilt in [balance - 10.0, (90.0 + tipping) / 2.0] {
            assert!(count(tilt, RopeState::Loosened) > 0, "{name} at {tilt:.1}°");
        }
    }
}

/// Every state of every candidate of the paper's plates balances (force and moment about a
/// point other than the one the solver used) and respects its cones and bounds.
#[test]
fn every_solution_balances_within_its_cones() {
    let settings = TumbleSettings::default();
    let mut solver = solver();
    let mut checked = 0;
    for (_, plate, start) in paper_plates() {
        let planner = TumblePlanner::new(settings.clone()).unwrap();
        let pin = site(&plate).pin_plane();
        for tilt in planner.tilts(&plate, start).unwrap() {
            let pose = PlatePose::new(&plate, tilt);
            for u in planner.candidates(&plate).unwrap() {
                for rope in [RopeState::Held, RopeState::Loosened] {
                    if let Ok(state) = solver.solve(&plate, &pose, &pin, G, u, rope) {
                        assert!(balance_residual(&plate, &pose, u, &state) < 1e-6);
                        assert!(cone_violation(&plate, &pose, &state, &settings) < 1e-6);
                        checked += 1;
                    }
                }
            }
        }
    }
    assert!(checked > 1000, "{checked} states checked");
}

/// The planner's held states at loosening instants (skipped when the slack rope is provably
/// optimal) equal a direct held solve.
#[test]
fn held_states_of_a_plan_equal_direct_solves() {
    let mut solver = solver();
    let mut compared = 0;
    for (name, plate, _) in paper_plates() {
        let plan = base_plan(name);
        check_plan(plan);
        let pin = site(&plate).pin_plane();
        for p in plan
            .instants
            .iter()
            .filter(|p| p.rope == RopeAction::HoldThenLoosen)
        {
            let pose = PlatePose::new(&plate, p.tilt);
            let direct = solver
                .solve(&plate, &pose, &pin, G, p.face_u, RopeState::Held)
                .unwrap();
            assert!(
                (direct.cost - p.held.cost).abs() <= 1e-6 * direct.cost,
                "{name} step {}: {} vs {}",
                p.step,
                direct.cost,
                p.held.cost
            );
            assert!((direct.tension - p.held.tension).abs() < 1e-4);
            compared += 1;
        }
    }
    assert!(compared >= 15);
}
