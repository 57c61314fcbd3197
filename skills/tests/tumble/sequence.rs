//! The sequence DP against exhaustive search, and its explanations when nothing fits.

use hoist_skills::tumbling::optimiser::{Blocked, SequenceBlock, SequenceProblem};
use nalgebra::Vector2;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The cost of `seq` and its lift-offs, or `None` when it is not admissible — written directly
/// from the paper's eqs. (opsspeed) and (oppushdir), step by step: a step past the speed limit
/// is a lift-off where `problem.lift_off` allows one (its jump constrains no turn), else the
/// sequence is not admissible.
fn cost_with_lift_offs(problem: &SequenceProblem, seq: &[usize]) -> Option<(f64, usize)> {
    let p: Vec<Vector2<f64>> = seq
        .iter()
        .enumerate()
        .map(|(i, &j)| problem.positions[i][j])
        .collect();
    if seq
        .iter()
        .enumerate()
        .any(|(i, &j)| !problem.costs[i][j].is_finite())
    {
        return None;
    }
    let too_long = |d: &Vector2<f64>| {
        problem
            .max_step
            .is_some_and(|max| d.norm() > max * (1.0 + 1e-9) + 1e-12)
    };
    // Each step's displacement, or None for a lift-off's jump.
    let mut steps: Vec<Option<Vector2<f64>>> = Vec::new();
    let mut jumps = 0;
    for i in 0..seq.len() - 1 {
        let d = p[i + 1] - p[i];
        if too_long(&d) {
            if !problem.lift_off.get(i).copied().unwrap_or(false) {
                return None;
            }
            jumps += 1;
            steps.push(None);
        } else {
            steps.push(Some(d));
        }
    }
    if let Some(gamma) = problem.max_turn {
        for w in steps.windows(2) {
            let (Some(a), Some(b)) = (w[0], w[1]) else {
                continue;
            };
            if a.norm() < 1e-9 || b.norm() < 1e-9 {
                continue;
            }
            let c = a.dot(&b) / (a.norm() * b.norm());
            if c.clamp(-1.0, 1.0).acos() > gamma + 1e-9 {
                return None;
            }
        }
    }
    let cost: f64 = seq
        .iter()
        .enumerate()
        .map(|(i, &j)| problem.costs[i][j])
        .sum();
    Some((cost, jumps))
}

/// Every sequence of `n` candidates out of `m` each, in lexicographic order.
fn every_sequence(n: usize, m: usize, mut f: impl FnMut(&[usize])) {
    let mut seq = vec![0; n];
    loop {
        f(&seq);
        let mut i = n;
        loop {
            if i == 0 {
                return;
            }
            i -= 1;
            seq[i] += 1;
            if seq[i] < m {
                break;
            }
            seq[i] = 0;
        }
    }
}

/// The best admissible sequence by exhaustive search: the fewest lift-offs, then the least
/// cost, as `(lift-offs, cost)`.
fn brute_force(problem: &SequenceProblem) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    every_sequence(problem.costs.len(), problem.costs[0].len(), |seq| {
        if let Some((cost, jumps)) = cost_with_lift_offs(problem, seq)
            && best.is_none_or(|b| jumps < b.0 || (jumps == b.0 && cost < b.1))
        {
            best = Some((jumps, cost));
        }
    });
    best
}

/// Where the fingertip may lift off stops the speed limit from blocking the push: the DP finds
/// the sequence with the fewest lift-offs and, among those, the least cost — against every
/// sequence.
#[test]
fn lift_offs_are_taken_only_where_needed_and_the_dp_stays_optimal() {
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let (mut with_jumps, mut solved) = (0, 0);
    for case in 0..1200 {
        let (costs, positions, max_step, max_turn) = random_instance(&mut rng);
        let n = costs.len();
        let lift_off: Vec<bool> = (0..n - 1).map(|_| rng.random_bool(0.4)).collect();
        let problem = SequenceProblem {
            costs: &costs,
            positions: &positions,
            max_step,
            max_turn,
            lift_off: &lift_off,
        };
        match (problem.solve(), brute_force(&problem)) {
            (Ok(s), Some((jumps, cost))) => {
                solved += 1;
                let (dp_cost, dp_jumps) =
                    cost_with_lift_offs(&problem, &s.points).expect("admissible");
                assert_eq!(dp_jumps, jumps, "case {case}: lift-offs");
                assert_eq!(problem.lift_offs(&s.points).len(), jumps, "case {case}");
                assert!(
                    (dp_cost - cost).abs() < 1e-9,
                    "case {case}: {dp_cost} vs {cost}"
                );
                assert!(
                    (s.cost - cost).abs() < 1e-9,
                    "case {case}: the cost has no penalty"
                );
                with_jumps += usize::from(jumps > 0);
            }
            (Err(_), None) => {}
            (dp, brute) => panic!("case {case}: dp {dp:?}, exhaustive {brute:?}"),
        }
    }
    assert!(
        solved > 300 && with_jumps > 20,
        "{solved} solved, {with_jumps} with lift-offs"
    );
}

/// Costs, positions, max step and max turn of a sequence problem.
type Instance = (
    Vec<Vec<f64>>,
    Vec<Vec<Vector2<f64>>>,
    Option<f64>,
    Option<f64>,
);

/// A random instance shaped like a push: candidates along a rotating segment, random costs,
/// some candidates unusable, random limits (sometimes off).
fn random_instance(rng: &mut ChaCha8Rng) -> Instance {
    let n = rng.random_range(2..=5);
    let m = rng.random_range(3..=6);
    let mut costs = Vec::new();
    let mut positions = Vec::new();
    for i in 0..n {
        let angle = 0.9 + 0.12 * i as f64 + rng.random_range(-0.02..0.02);
        let dir = Vector2::new(angle.cos(), angle.sin());
        positions.push((0..m).map(|j| dir * (0.05 + 0.06 * j as f64)).collect());
        costs.push(
            (0..m)
                .map(|_| {
                    if rng.random_bool(0.15) {
                        f64::INFINITY
                    } else {
                        rng.random_range(0.0..100.0)
                    }
                })
                .collect(),
        );
    }
    let max_step = rng.random_bool(0.8).then(|| rng.random_range(0.02..0.15));
    let max_turn = rng.random_bool(0.8).then(|| rng.random_range(0.05..1.5));
    (costs, positions, max_step, max_turn)
}

#[test]
fn dp_is_optimal_against_exhaustive_search() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let (mut solved, mut blocked) = (0, 0);
    for case in 0..400 {
        let (costs, positions, max_step, max_turn) = random_instance(&mut rng);
        let problem = SequenceProblem {
            costs: &costs,
            positions: &positions,
            max_step,
            max_turn,
            lift_off: &[],
        };
        match (problem.solve(), brute_force(&problem)) {
            (Ok(seq), Some((0, best))) => {
                solved += 1;
                let (cost, _) = cost_with_lift_offs(&problem, &seq.points)
                    .unwrap_or_else(|| panic!("case {case}: inadmissible"));
                assert!((cost - seq.cost).abs() < 1e-9);
                assert!(
                    (seq.cost - best).abs() < 1e-9,
                    "case {case}: dp {} vs {best}",
                    seq.cost
                );
            }
            (Err(_), None) => blocked += 1,
            (dp, brute) => panic!("case {case}: dp {dp:?}, exhaustive {brute:?}"),
        }
    }
    assert!(
        solved > 100 && blocked > 20,
        "{solved} solved, {blocked} blocked"
    );
}

/// Points on a line, 10 mm apart per candidate.
fn line(n: usize, m: usize) -> Vec<Vec<Vector2<f64>>> {
    (0..n)
        .map(|i| {
            (0..m)
                .map(|j| Vector2::new(0.01 * j as f64, 0.001 * i as f64))
                .collect()
        })
        .collect()
}

#[test]
fn a_blocked_speed_constraint_is_named() {
    // Step 2's only usable point is 50 mm from every step-1 point: 30 mm allowed.
    let positions = line(3, 6);
    let mut costs = vec![vec![1.0; 6]; 3];
    costs[1] = vec![
        1.0,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
    ];
    costs[2] = vec![
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        f64::INFINITY,
        1.0,
    ];
    let problem = SequenceProblem {
        costs: &costs,
        positions: &positions,
        max_step: Some(0.03),
        max_turn: None,
        lift_off: &[],
    };
    let Err(Blocked { step, block }) = problem.solve() else {
        panic!("blocked expected")
    };
    assert_eq!(step, 2);
    let SequenceBlock::Speed {
        nearest_mm,
        limit_mm,
    } = block
    else {
        panic!("speed expected, got {block:?}")
    };
    assert!((nearest_mm - (50f64.powi(2) + 1.0).sqrt()).abs() < 1e-6);
    assert!((limit_mm - 30.0).abs() < 1e-9);
    assert!(block.to_string().contains("speed constraint"));
}

#[test]
fn a_blocked_direction_constraint_is_named() {
    // Forced to go right then straight back left: a 180° turn against γ = 20°.
    let positions = line(3, 3);
    let inf = f64::INFINITY;
    let costs = vec![
        vec![1.0, inf, inf],
        vec![inf, inf, 1.0],
        vec![1.0, inf, inf],
    ];
    let problem = SequenceProblem {
        costs: &costs,
        positions: &positions,
        max_step: None,
        max_turn: Some(20f64.to_radians()),
        lift_off: &[],
    };
    let Err(Blocked { step, block }) = problem.solve() else {
        panic!("blocked expected")
    };
    assert_eq!(step, 2);
    let SequenceBlock::Direction {
        smallest_turn_deg,
        limit_deg,
    } = block
    else {
        panic!("direction expected, got {block:?}")
    };
    assert!(smallest_turn_deg > 170.0 && (limit_deg - 20.0).abs() < 1e-9);
    // Without the direction constraint the same instance has a sequence.
    let free = SequenceProblem {
        max_turn: None,
        lift_off: &[],
        ..problem
    };
    assert_eq!(free.solve().expect("sequence").points, vec![0, 2, 0]);
}
