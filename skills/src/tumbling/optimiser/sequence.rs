//! The globally optimal sequence of pushing points: dynamic programming over pairs of
//! consecutive points.
//!
//! The speed constraint (paper eq. opsspeed) couples two consecutive instants, the direction
//! constraint (eq. oppushdir) three, so the DP state at step i is the pair (point at i−1, point
//! at i): `V_i(k, j) = c_i(j) + min_l { V_{i−1}(l, k) : turn(l → k → j) ≤ γ }`, over pairs whose
//! step |p_i(j) − p_{i−1}(k)| ≤ v_max·Δt. It is exact over the discretised face, in
//! O(N·M³) time for N instants and M candidates (a few hundred microseconds for 11 × 40).
//!
//! At an instant where the rope alone holds the plate the fingertip may lift off and land
//! anywhere at the next instant ([`SequenceProblem::lift_off`]): that step is free of the speed
//! constraint, and its jump constrains no turn. Each lift-off costs [`LIFT_OFF_COST`], more than
//! any sequence's forces, so a sequence lifts off only where no continuous one exists, and as
//! rarely as it can.

use nalgebra::Vector2;

use super::error::SequenceBlock;

/// Displacements shorter than this (m) have no direction: they constrain no turn.
const STILL: f64 = 1e-9;

/// What one lift-off adds to a sequence's cost: above any sum of instant costs (N², at most a
/// few thousand), so fewer lift-offs always win.
pub const LIFT_OFF_COST: f64 = 1e7;

/// A sequence problem: per instant, each candidate's cost and position.
#[derive(Clone, Copy, Debug)]
pub struct SequenceProblem<'a> {
    /// `costs[i][j]`: the cost of candidate j at instant i; non-finite marks it unusable.
    pub costs: &'a [Vec<f64>],
    /// `positions[i][j]`: where candidate j is at instant i (m; any Euclidean frame).
    pub positions: &'a [Vec<Vector2<f64>>],
    /// Largest distance between consecutive points (m); `None` disables the speed constraint.
    pub max_step: Option<f64>,
    /// Largest angle (rad) between consecutive displacements; `None` disables the constraint.
    pub max_turn: Option<f64>,
    /// `lift_off[i]`: the fingertip may leave the face at instant i and land anywhere at
    /// instant i + 1 (the rope alone holds the plate at i). Shorter than the instants: the
    /// rest do not.
    pub lift_off: &'a [bool],
}

/// A chosen candidate per instant and the summed cost.
#[derive(Clone, Debug, PartialEq)]
pub struct Sequence {
    pub points: Vec<usize>,
    pub cost: f64,
}

/// Where and why no sequence exists: no sequence of usable candidates reaches `step`.
#[derive(Clone, Debug, PartialEq)]
pub struct Blocked {
    pub step: usize,
    pub block: SequenceBlock,
}

/// The displacements between two consecutive instants' candidates.
struct Transition {
    /// `[k * m_cur + j]`: unit displacement from candidate k (before) to j (after).
    unit: Vec<Vector2<f64>>,
    /// Its length (m).
    length: Vec<f64>,
    m_cur: usize,
    /// The fingertip may lift off before this step (any length; a jump has no direction).
    free: bool,
}

impl Transition {
    fn new(before: &[Vector2<f64>], after: &[Vector2<f64>], free: bool) -> Self {
        let mut unit = Vec::with_capacity(before.len() * after.len());
        let mut length = Vec::with_capacity(unit.capacity());
        for p in before {
            for q in after {
                let d = q - p;
                let n = d.norm();
                length.push(n);
                unit.push(if n < STILL { Vector2::zeros() } else { d / n });
            }
        }
        Transition {
            unit,
            length,
            m_cur: after.len(),
            free,
        }
    }

    fn at(&self, k: usize, j: usize) -> usize {
        k * self.m_cur + j
    }
}

impl SequenceProblem<'_> {
    fn step_ok(&self, length: f64) -> bool {
        self.max_step
            .is_none_or(|max| length <= max * (1.0 + 1e-9) + 1e-12)
    }

    /// Whether step `at` of `tr` is a lift-off: longer than the speed limit allows, before an
    /// instant the fingertip may land at anew.
    fn jumps(&self, tr: &Transition, at: usize) -> bool {
        tr.free && !self.step_ok(tr.length[at])
    }

    /// Step `at` of `tr` as the turn constraint sees it: a jump has no direction.
    fn motion(&self, tr: &Transition, at: usize) -> (Vector2<f64>, f64) {
        if self.jumps(tr, at) {
            (Vector2::zeros(), 0.0)
        } else {
            (tr.unit[at], tr.length[at])
        }
    }

    /// The cost step `at` of `tr` adds besides its instant's: a lift-off's, or nothing; `None`
    /// when the speed constraint forbids the step.
    fn step_cost(&self, tr: &Transition, at: usize) -> Option<f64> {
        if self.step_ok(tr.length[at]) {
            Some(0.0)
        } else if tr.free {
            Some(LIFT_OFF_COST)
        } else {
            None
        }
    }

    /// The instants after which the chosen sequence lifts off.
    pub fn lift_offs(&self, points: &[usize]) -> Vec<usize> {
        (0..points.len().saturating_sub(1))
            .filter(|&i| {
                self.lift_off.get(i).copied().unwrap_or(false) && {
                    let d = self.positions[i + 1][points[i + 1]] - self.positions[i][points[i]];
                    !self.step_ok(d.norm())
                }
            })
            .collect()
    }

    fn turn_ok(&self, cos_max: f64, a: (Vector2<f64>, f64), b: (Vector2<f64>, f64)) -> bool {
        self.max_turn.is_none() || a.1 < STILL || b.1 < STILL || a.0.dot(&b.0) >= cos_max - 1e-12
    }

    /// The least-cost sequence satisfying both constraints, or where every sequence stops.
    pub fn solve(&self) -> Result<Sequence, Blocked> {
        let n = self.costs.len();
        assert_eq!(n, self.positions.len(), "costs and positions per instant");
        for (c, p) in self.costs.iter().zip(self.positions) {
            assert_eq!(c.len(), p.len(), "a cost and a position per candidate");
        }
        let usable = |i: usize, j: usize| self.costs[i][j].is_finite();
        for i in 0..n {
            if !(0..self.costs[i].len()).any(|j| usable(i, j)) {
                return Err(Blocked {
                    step: i,
                    block: SequenceBlock::NoCandidate,
                });
            }
        }
        if n == 0 {
            return Ok(Sequence {
                points: Vec::new(),
                cost: 0.0,
            });
        }
        if n == 1 {
            let j = argmin(&self.costs[0]).expect("a usable candidate");
            return Ok(self.sequence(vec![j]));
        }
        let cos_max = self.max_turn.map_or(-1.0, f64::cos);
        let transitions: Vec<Transition> = (1..n)
            .map(|i| {
                let free = self.lift_off.get(i - 1).copied().unwrap_or(false);
                Transition::new(&self.positions[i - 1], &self.positions[i], free)
            })
            .collect();

        // Step 1: V_1(k, j) = c_0(k) + c_1(j).
        let tr = &transitions[0];
        let (m0, m1) = (self.costs[0].len(), self.costs[1].len());
        let mut value = vec![f64::INFINITY; m0 * m1];
        for k in (0..m0).filter(|&k| usable(0, k)) {
            for j in (0..m1).filter(|&j| usable(1, j)) {
                if let Some(extra) = self.step_cost(tr, tr.at(k, j)) {
                    value[tr.at(k, j)] = self.costs[0][k] + self.costs[1][j] + extra;
                }
            }
        }
        if value.iter().all(|v| v.is_infinite()) {
            return Err(self.blocked(1, &value, &transitions));
        }

        // Steps 2..n: extend each pair (k, j) by the best predecessor l whose turn is within γ.
        let mut backs: Vec<Vec<u32>> = Vec::with_capacity(n - 2);
        for i in 2..n {
            let (before, now) = (&transitions[i - 2], &transitions[i - 1]);
            let (m_prev, m_mid, m_cur) = (
                self.costs[i - 2].len(),
                self.costs[i - 1].len(),
                self.costs[i].len(),
            );
            let mut next = vec![f64::INFINITY; m_mid * m_cur];
            let mut back = vec![u32::MAX; m_mid * m_cur];
            let mut preds: Vec<(f64, usize)> = Vec::with_capacity(m_prev);
            for k in 0..m_mid {
                preds.clear();
                preds.extend(
                    (0..m_prev)
                        .map(|l| (value[before.at(l, k)], l))
                        .filter(|(v, _)| v.is_finite()),
                );
                if preds.is_empty() {
                    continue;
                }
                // Cheapest predecessor first: the first one within γ is the best.
                preds.sort_by(|a, b| a.0.total_cmp(&b.0));
                for j in (0..m_cur).filter(|&j| usable(i, j)) {
                    let out = now.at(k, j);
                    let Some(extra) = self.step_cost(now, out) else {
                        continue;
                    };
                    let b = self.motion(now, out);
                    let found = preds.iter().find(|&&(_, l)| {
                        self.turn_ok(cos_max, self.motion(before, before.at(l, k)), b)
                    });
                    if let Some(&(v, l)) = found {
                        next[out] = v + self.costs[i][j] + extra;
                        back[out] = l as u32;
                    }
                }
            }
            if next.iter().all(|v| v.is_infinite()) {
                return Err(self.blocked(i, &value, &transitions));
            }
            value = next;
            backs.push(back);
        }

        // Best final pair, then walk the back pointers.
        let best = argmin(&value).expect("a finite final pair");
        let last = transitions.last().expect("n ≥ 2");
        let (mut k, mut j) = (best / last.m_cur, best % last.m_cur);
        let mut points = vec![0; n];
        points[n - 1] = j;
        points[n - 2] = k;
        for i in (2..n).rev() {
            let l = backs[i - 2][transitions[i - 1].at(k, j)] as usize;
            points[i - 2] = l;
            j = k;
            k = l;
        }
        Ok(self.sequence(points))
    }

    fn sequence(&self, points: Vec<usize>) -> Sequence {
        let cost = points
            .iter()
            .enumerate()
            .map(|(i, &j)| self.costs[i][j])
            .sum();
        Sequence { points, cost }
    }

    /// Explains why no pair reaches `step`, given the pair values `value` of `step − 1`
    /// (for step 1: the step-1 values themselves, all infinite).
    fn blocked(&self, step: usize, value: &[f64], transitions: &[Transition]) -> Blocked {
        let now = &transitions[step - 1];
        let usable_now: Vec<usize> = (0..self.costs[step].len())
            .filter(|&j| self.costs[step][j].is_finite())
            .collect();
        // Candidates at step − 1 that some sequence reaches.
        let m_mid = self.costs[step - 1].len();
        let reached: Vec<usize> = if step == 1 {
            (0..m_mid)
                .filter(|&k| self.costs[0][k].is_finite())
                .collect()
        } else {
            let before = &transitions[step - 2];
            (0..m_mid)
                .filter(|&k| {
                    (0..self.costs[step - 2].len()).any(|l| value[before.at(l, k)].is_finite())
                })
                .collect()
        };
        let nearest = reached
            .iter()
            .flat_map(|&k| usable_now.iter().map(move |&j| now.length[now.at(k, j)]))
            .fold(f64::INFINITY, f64::min);
        if let Some(limit) = self.max_step
            && !self.step_ok(nearest)
        {
            return Blocked {
                step,
                block: SequenceBlock::Speed {
                    nearest_mm: nearest * 1e3,
                    limit_mm: limit * 1e3,
                },
            };
        }
        if let (Some(limit), true) = (self.max_turn, step >= 2) {
            let before = &transitions[step - 2];
            let mut smallest = f64::INFINITY;
            for &k in &reached {
                for l in 0..self.costs[step - 2].len() {
                    let into = before.at(l, k);
                    if !value[into].is_finite() {
                        continue;
                    }
                    for &j in &usable_now {
                        let out = now.at(k, j);
                        if self.step_ok(now.length[out]) {
                            let c = before.unit[into].dot(&now.unit[out]).clamp(-1.0, 1.0);
                            smallest = smallest.min(c.acos());
                        }
                    }
                }
            }
            return Blocked {
                step,
                block: SequenceBlock::Direction {
                    smallest_turn_deg: smallest.to_degrees(),
                    limit_deg: limit.to_degrees(),
                },
            };
        }
        Blocked {
            step,
            block: SequenceBlock::NoCandidate,
        }
    }
}

fn argmin(values: &[f64]) -> Option<usize> {
    values
        .iter()
        .enumerate()
        .filter(|(_, v)| v.is_finite())
        .min_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, _)| i)
}
