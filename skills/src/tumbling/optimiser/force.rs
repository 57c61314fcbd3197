//! The quasi-static force problem at one instant (paper eqs. opgoal–opsifriction1c), as a
//! convex QP with one second-order cone, solved with clarabel.
//!
//! Variables `x = [τ, F1_t, F1_n, F0_a, F0_z (, F0_a, F0_z)]`: the rope tension along the rope,
//! the fingertip force in the face frame (tangent along +u, normal into the plate), and one table
//! force per contact edge in the plane. In clarabel's form `min ½xᵀPx s.t. Ax + s = b, s ∈ K`:
//!
//! ```text
//! zero cone   τ·d + F1 + ΣF0 = −G                      force balance (opsif)
//!             Σ r × F        = −r_g × G                moment balance about the edge (opsit)
//! nonneg      τ ≥ 0
//!             μ0·F0_z ∓ F0_a ≥ 0                       table friction cone (opsifriction0c)
//!             F1_n ≥ push_normal_min                   the strict |F1| > 0 (opsif1c)
//!             μ1·F1_n ∓ F1_t ≥ 0                       fingertip friction cone (opsifriction1c)
//! SOC         (push_force_max, F1_t, F1_n)             |F1| ≤ push_force_max (opsif1c)
//! ```
//!
//! Only the values of `A` and `b` depend on the instant, the pushing point and the state, so each
//! clarabel solver is set up once and its data overwritten in place for every solve (presolve
//! off, structural zeros kept). The loosened state s′ is the held state with τ's column cleared
//! from the balance rows (τ then has nothing to do and the objective sets it to zero).
//!
//! Two answers need no clarabel run: a loosened state whose moment balance about its one edge
//! no admissible fingertip force can meet (a necessary condition, checked first), and a held
//! state whose optimum is the loosened one (τ's reduced cost at the loosened optimum is ≥ 0, so
//! the slack rope satisfies the held problem's KKT conditions).
//!
//! Why one file of this length: the QP's column layout, its assembly and the solves that read
//! the solution back by column are one piece; split, each would have to know the others' slots.

use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, SolverStatus, SupportedConeT,
};
use nalgebra::Vector2;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use super::error::{ReleaseBlock, TumbleError};
use super::pose::{ContactEdge, PlatePose, cross2};
use crate::support::PlateModel;

/// The rope in one state of an instant.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RopeState {
    /// s_i: the other arm holds the rope straight; tension τ ≥ 0 along it.
    Held,
    /// s_i′: the rope is loosened; τ = 0.
    Loosened,
}

impl std::fmt::Display for RopeState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            RopeState::Held => "rope-held",
            RopeState::Loosened => "loosened",
        })
    }
}

/// The forces on the plate in one state, plane coordinates `[a, z]`, newtons.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForceState {
    pub rope: RopeState,
    /// Rope tension τ (N); zero when loosened or released.
    pub tension: f64,
    /// Unit direction of the rope's pull on the hook (toward the pin).
    pub rope_direction: Vector2<f64>,
    /// Table force per bottom edge, `[first, second]`; zero for an edge off the table.
    pub f0_edges: [Vector2<f64>; 2],
    /// Fingertip force on the plate (zero when released).
    pub f1: Vector2<f64>,
    /// The fingertip force in the face frame: `[tangential along +u, normal into the plate]`.
    pub f1_face: [f64; 2],
    /// k1|F0|² + k2|F1|² + k3|T|² (N²), with |F0|² summed over the touching edges.
    pub cost: f64,
}

impl ForceState {
    /// The rope's force on the plate, τ·d.
    pub fn tension_force(&self) -> Vector2<f64> {
        self.rope_direction * self.tension
    }

    /// The table's total force on the plate.
    pub fn f0(&self) -> Vector2<f64> {
        self.f0_edges[0] + self.f0_edges[1]
    }
}

/// Why one force problem has no solution.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ForceFailure {
    #[error("no forces within the friction cones and the push limit balance the plate")]
    Infeasible,
    #[error("the solver stopped without a solution ({status})")]
    Numerical { status: String },
    #[error("the hook is at the pin: the rope has no direction")]
    DegenerateRope,
}

/// The geometry of one instant, in the plane, that every force problem at that instant shares.
#[derive(Clone, Debug)]
pub(crate) struct Scene {
    pub contact: ContactEdge,
    weight: f64,
    mu_table: f64,
    mu_finger: f64,
    /// Moment reference: the forward contact edge.
    reference: Vector2<f64>,
    first_edge: Vector2<f64>,
    com: Vector2<f64>,
    hook: Vector2<f64>,
    pub rope_direction: Vector2<f64>,
    tangent: Vector2<f64>,
    normal: Vector2<f64>,
    pose: PlatePose,
}

impl Scene {
    pub fn new(
        plate: &PlateModel,
        pose: &PlatePose,
        pin: &Vector2<f64>,
        gravity: f64,
    ) -> Result<Scene, ForceFailure> {
        let hook = pose.to_plane(&plate.hook_local());
        let rope = pin - hook;
        if rope.norm() < 1e-9 {
            return Err(ForceFailure::DegenerateRope);
        }
        Ok(Scene {
            contact: pose.contact,
            weight: plate.weight(gravity),
            mu_table: plate.mu_table,
            mu_finger: plate.mu_finger,
            reference: pose.forward_edge(),
            first_edge: pose.first_edge(),
            com: pose.to_plane(&plate.com_local()),
            hook,
            rope_direction: rope.normalize(),
            tangent: pose.face_tangent(),
            normal: pose.face_normal_in(),
            pose: *pose,
        })
    }

    /// The tilt (rad) of this instant.
    pub fn pose_tilt(&self) -> f64 {
        self.pose.tilt
    }

    /// The right-hand side of the moment balance: −r_g × G = m·g·(r_g)_a.
    fn gravity_moment_rhs(&self) -> f64 {
        self.weight * (self.com - self.reference).x
    }

    /// How far (m) the centre of mass is behind the forward contact edge (see
    /// [`PlatePose::com_setback`]).
    pub fn com_setback(&self) -> f64 {
        (self.com - self.reference).x
    }

    /// Moment (about the reference edge, counter-clockwise = forward) of a unit rope pull.
    pub fn rope_lever(&self) -> f64 {
        cross2(&(self.hook - self.reference), &self.rope_direction)
    }
}

/// Positions in `A`'s value array of the entries that change between solves.
#[derive(Clone, Copy, Debug)]
struct Slots {
    tau: [usize; 3],
    t: [usize; 3],
    n: [usize; 3],
    n_cone: [usize; 2],
    /// Per contact: the moment entries of (F0_a, F0_z), for contacts other than the reference.
    f0_moment: [Option<[usize; 2]>; 2],
    /// Per contact: the −μ0 entries of F0_z in its two cone rows.
    f0_cone: [[usize; 2]; 2],
}

/// One clarabel solver for a fixed number of contact edges.
struct Qp {
    solver: DefaultSolver<f64>,
    values: Vec<f64>,
    b: Vec<f64>,
    slots: Slots,
    contacts: usize,
    row_force_max: usize,
    normal_min: f64,
    weights: [f64; 3],
    runs: usize,
}

const ROW_FZ: usize = 1;
const ROW_M: usize = 2;

/// Builds a CSC matrix column by column, handing back where each entry lands.
#[derive(Default)]
struct ColumnBuilder {
    colptr: Vec<usize>,
    rowval: Vec<usize>,
    values: Vec<f64>,
}

impl ColumnBuilder {
    /// Appends an entry to the current column (rows must ascend); returns its value index.
    fn push(&mut self, row: usize, value: f64) -> usize {
        self.rowval.push(row);
        self.values.push(value);
        self.values.len() - 1
    }

    fn end_column(&mut self) {
        if self.colptr.is_empty() {
            self.colptr.push(0);
        }
        self.colptr.push(self.rowval.len());
    }
}

impl Qp {
    fn new(contacts: usize, weights: [f64; 3], max: f64, min: f64) -> Result<Qp, TumbleError> {
        let n_vars = 3 + 2 * contacts;
        let row_f0 = |c: usize| 4 + 2 * c;
        let row_normal_min = 4 + 2 * contacts;
        let (row_c1, row_c2) = (row_normal_min + 1, row_normal_min + 2);
        let row_soc = row_normal_min + 3;
        let n_rows = row_soc + 3;

        // Placeholder values are representative magnitudes: clarabel equilibrates on them once.
        let mut a = ColumnBuilder {
            colptr: vec![0],
            ..ColumnBuilder::default()
        };
        // τ
        let tau = [a.push(0, 0.5), a.push(1, 0.8), a.push(ROW_M, -0.3)];
        a.push(3, -1.0);
        a.end_column();
        // F1_t
        let t = [a.push(0, 0.6), a.push(1, 0.8), a.push(ROW_M, 0.01)];
        a.push(row_c1, 1.0);
        a.push(row_c2, -1.0);
        a.push(row_soc + 1, -1.0);
        a.end_column();
        // F1_n
        let n = [a.push(0, -0.8), a.push(1, 0.6), a.push(ROW_M, 0.3)];
        a.push(row_normal_min, -1.0);
        let n_cone = [a.push(row_c1, -0.3), a.push(row_c2, -0.3)];
        a.push(row_soc + 2, -1.0);
        a.end_column();
        // F0 per contact; the last contact is the moment reference (the forward edge), so only
        // the others have moment entries.
        let mut f0_moment = [None; 2];
        let mut f0_cone = [[0; 2]; 2];
        for c in 0..contacts {
            let with_moment = c + 1 < contacts;
            a.push(0, 1.0);
            let ma = with_moment.then(|| a.push(ROW_M, -0.01));
            a.push(row_f0(c), 1.0);
            a.push(row_f0(c) + 1, -1.0);
            a.end_column();
            a.push(ROW_FZ, 1.0);
            let mz = with_moment.then(|| a.push(ROW_M, 0.04));
            f0_cone[c] = [a.push(row_f0(c), -0.5), a.push(row_f0(c) + 1, -0.5)];
            a.end_column();
            f0_moment[c] = ma.zip(mz).map(|(ma, mz)| [ma, mz]);
        }
        let slots = Slots {
            tau,
            t,
            n,
            n_cone,
            f0_moment,
            f0_cone,
        };
        let values = a.values.clone();
        let a = CscMatrix::new(n_rows, n_vars, a.colptr, a.rowval, a.values);
        let p = diagonal(&objective_diagonal(weights, contacts));
        let q = vec![0.0; n_vars];
        let mut b = vec![0.0; n_rows];
        b[ROW_FZ] = 50.0;
        b[row_normal_min] = -min;
        b[row_soc] = max;
        let cones = [
            SupportedConeT::ZeroConeT(3),
            SupportedConeT::NonnegativeConeT(row_soc - 3),
            SupportedConeT::SecondOrderConeT(3),
        ];
        // Data updates need presolve off and structural zeros kept. The KKT systems are tiny and
        // well conditioned: iterative refinement costs a quarter of the solve time and changes
        // nothing at clarabel's default tolerances (the closed-form tests hold to 1e-7).
        let settings = DefaultSettingsBuilder::default()
            .verbose(false)
            .presolve_enable(false)
            .input_sparse_dropzeros(false)
            .iterative_refinement_enable(false)
            .build()
            .map_err(|e| TumbleError::Solver {
                reason: e.to_string(),
            })?;
        let solver = DefaultSolver::new(&p, &q, &a, &b, &cones, settings).map_err(|e| {
            TumbleError::Solver {
                reason: e.to_string(),
            }
        })?;
        Ok(Qp {
            solver,
            values,
            b,
            slots,
            contacts,
            row_force_max: row_soc,
            normal_min: min,
            weights,
            runs: 0,
        })
    }

    /// Solves one state. For the loosened state also says whether its solution is optimal for
    /// the held state too (see [`Qp::slack_rope_optimal`]).
    fn solve(
        &mut self,
        scene: &Scene,
        u: f64,
        rope: RopeState,
    ) -> Result<(ForceState, bool), ForceFailure> {
        let s = self.slots;
        let point = scene.pose.to_plane(&Vector2::new(u, 0.0));
        let r1 = point - scene.reference;
        let held = rope == RopeState::Held;
        let d = scene.rope_direction;
        let rope_column = [d.x, d.y, scene.rope_lever()];
        let (e_u, e_v) = (scene.tangent, scene.normal);
        let t = [e_u.x, e_u.y, cross2(&r1, &e_u)];
        let n = [e_v.x, e_v.y, cross2(&r1, &e_v)];
        if !held && self.contacts == 1 && self.moment_out_of_reach(scene, t[2], n[2]) {
            return Err(ForceFailure::Infeasible);
        }
        let v = &mut self.values;
        for k in 0..3 {
            v[s.tau[k]] = if held { rope_column[k] } else { 0.0 };
            v[s.t[k]] = t[k];
            v[s.n[k]] = n[k];
        }
        v[s.n_cone[0]] = -scene.mu_finger;
        v[s.n_cone[1]] = -scene.mu_finger;
        for c in 0..scene.contact.count() {
            v[s.f0_cone[c][0]] = -scene.mu_table;
            v[s.f0_cone[c][1]] = -scene.mu_table;
            if let Some([ma, mz]) = s.f0_moment[c] {
                // Only the first edge, standing on both: its lever from the second edge.
                let r = scene.first_edge - scene.reference;
                v[ma] = -r.y;
                v[mz] = r.x;
            }
        }
        self.b[ROW_FZ] = scene.weight;
        self.b[ROW_M] = scene.gravity_moment_rhs();
        let update = self
            .solver
            .update_A(&self.values)
            .and_then(|()| self.solver.update_b(&self.b));
        if let Err(e) = update {
            return Err(ForceFailure::Numerical {
                status: e.to_string(),
            });
        }
        self.solver.solve();
        self.runs += 1;
        let solution = &self.solver.solution;
        match solution.status {
            SolverStatus::Solved | SolverStatus::AlmostSolved => {}
            SolverStatus::PrimalInfeasible | SolverStatus::AlmostPrimalInfeasible => {
                return Err(ForceFailure::Infeasible);
            }
            status => {
                return Err(ForceFailure::Numerical {
                    status: format!("{status:?}"),
                });
            }
        }
        let x = &solution.x;
        let tension = if held { x[0].max(0.0) } else { 0.0 };
        let mut f0_edges = [Vector2::zeros(); 2];
        match scene.contact {
            ContactEdge::First => f0_edges[0] = Vector2::new(x[3], x[4]),
            ContactEdge::Second => f0_edges[1] = Vector2::new(x[3], x[4]),
            ContactEdge::Both => {
                f0_edges[0] = Vector2::new(x[3], x[4]);
                f0_edges[1] = Vector2::new(x[5], x[6]);
            }
        }
        let f1_face = [x[1], x[2]];
        let [k1, k2, k3] = self.weights;
        let cost = k1 * f0_edges.iter().map(|f| f.norm_squared()).sum::<f64>()
            + k2 * (x[1] * x[1] + x[2] * x[2])
            + k3 * tension * tension;
        let slack_optimal = !held && Self::slack_rope_optimal(&solution.z, &rope_column);
        let state = ForceState {
            rope,
            tension,
            rope_direction: d,
            f0_edges,
            f1: e_u * x[1] + e_v * x[2],
            f1_face,
            cost,
        };
        Ok((state, slack_optimal))
    }

    /// A necessary condition of the loosened state with one contact edge, checked before
    /// calling the solver: the moment balance about the edge, `m_t·F1_t + m_n·F1_n = M`, must be
    /// reachable with `|F1_t| ≤ μ1·F1_n` and `push_normal_min ≤ F1_n ≤ push_force_max`. It
    /// settles the many pushing points that are too close to the edge (or too far) without an
    /// interior-point run.
    fn moment_out_of_reach(&self, scene: &Scene, m_t: f64, m_n: f64) -> bool {
        let moment = scene.gravity_moment_rhs();
        let spread = scene.mu_finger * m_t.abs();
        let (most, least) = (m_n + spread, m_n - spread);
        let (n_min, n_max) = (self.normal_min, self.b[self.row_force_max]);
        let reach_max = (n_min * most).max(n_max * most);
        let reach_min = (n_min * least).min(n_max * least);
        let tol = 1e-9 * (1.0 + moment.abs());
        moment > reach_max + tol || moment < reach_min - tol
    }

    /// Whether a loosened-state optimum is also the held-state optimum: the held problem is the
    /// loosened one plus the variable τ ≥ 0, so the loosened solution with τ = 0 satisfies the
    /// held problem's KKT conditions iff τ's reduced cost, `(d_a, d_z, r_t × d)·z` over the
    /// balance rows' multipliers z (clarabel: `Px + q + Aᵀz = 0`), is non-negative. Strict
    /// convexity makes that optimum the unique one, and saves the held solve.
    fn slack_rope_optimal(z: &[f64], rope_column: &[f64; 3]) -> bool {
        let reduced: f64 = (0..3).map(|k| rope_column[k] * z[k]).sum();
        let scale = 1.0 + z[..3].iter().map(|z| z.abs()).sum::<f64>();
        reduced >= -1e-7 * scale
    }

    /// Overwrites the objective weights and the push limit (for diagnostics), returning the old.
    fn reconfigure(&mut self, weights: [f64; 3], max: f64) -> Result<([f64; 3], f64), String> {
        let diag = objective_diagonal(weights, self.contacts);
        self.solver.update_P(&diag).map_err(|e| e.to_string())?;
        let old = (self.weights, self.b[self.row_force_max]);
        self.weights = weights;
        self.b[self.row_force_max] = max;
        Ok(old)
    }
}

/// The diagonal of P for `½xᵀPx = k3·τ² + k2·|F1|² + k1·Σ|F0|²`.
fn objective_diagonal(weights: [f64; 3], contacts: usize) -> Vec<f64> {
    let [k1, k2, k3] = weights;
    let mut diag = vec![2.0 * k3, 2.0 * k2, 2.0 * k2];
    diag.extend(std::iter::repeat_n(2.0 * k1, 2 * contacts));
    diag
}

fn diagonal(diag: &[f64]) -> CscMatrix<f64> {
    let n = diag.len();
    CscMatrix::new(n, n, (0..=n).collect(), (0..n).collect(), diag.to_vec())
}

/// Solves the force problems of the tumbling planner, reusing one clarabel solver per contact
/// count across all instants, pushing points and states.
pub struct ForceSolver {
    single: Qp,
    double: Qp,
    push_force_max: f64,
    push_normal_min: f64,
    weights: [f64; 3],
}

impl ForceSolver {
    /// Solvers for weights `[k1, k2, k3]`, the push limit and the least normal push (N).
    pub fn new(
        weights: [f64; 3],
        push_force_max: f64,
        push_normal_min: f64,
    ) -> Result<Self, TumbleError> {
        Ok(ForceSolver {
            single: Qp::new(1, weights, push_force_max, push_normal_min)?,
            double: Qp::new(2, weights, push_force_max, push_normal_min)?,
            push_force_max,
            push_normal_min,
            weights,
        })
    }

    /// The least-cost forces with the fingertip at `u` (m up the pushing face) on `plate` at
    /// `pose`, the pin at `pin` (plane), in the given rope state.
    pub fn solve(
        &mut self,
        plate: &PlateModel,
        pose: &PlatePose,
        pin: &Vector2<f64>,
        gravity: f64,
        u: f64,
        rope: RopeState,
    ) -> Result<ForceState, ForceFailure> {
        let scene = Scene::new(plate, pose, pin, gravity)?;
        self.solve_scene(&scene, u, rope)
    }

    pub(crate) fn solve_scene(
        &mut self,
        scene: &Scene,
        u: f64,
        rope: RopeState,
    ) -> Result<ForceState, ForceFailure> {
        self.qp(scene).solve(scene, u, rope).map(|(state, _)| state)
    }

    /// Both states of an instant whose rope is loosened: `(held, loosened)`. The loosened
    /// state is solved first — it is the held one plus τ = 0, so if it fails the point is out —
    /// and the held solve is skipped when the slack rope is optimal for it too.
    pub(crate) fn solve_pair(
        &mut self,
        scene: &Scene,
        u: f64,
    ) -> Result<(ForceState, ForceState), (RopeState, ForceFailure)> {
        let qp = self.qp(scene);
        let (loose, slack_optimal) = qp
            .solve(scene, u, RopeState::Loosened)
            .map_err(|e| (RopeState::Loosened, e))?;
        let held = if slack_optimal {
            ForceState {
                rope: RopeState::Held,
                ..loose.clone()
            }
        } else {
            qp.solve(scene, u, RopeState::Held)
                .map_err(|e| (RopeState::Held, e))?
                .0
        };
        Ok((held, loose))
    }

    fn qp(&mut self, scene: &Scene) -> &mut Qp {
        match scene.contact.count() {
            1 => &mut self.single,
            _ => &mut self.double,
        }
    }

    /// The least fingertip force |F1| (N) that holds the plate with the fingertip at `u`,
    /// ignoring the push limit; `None` if no push at that point can. For diagnosing failures.
    pub(crate) fn least_push(&mut self, scene: &Scene, u: f64, rope: RopeState) -> Option<f64> {
        let qp = self.qp(scene);
        // Small weights on F0 and T keep the problem strictly convex.
        let (old_weights, old_max) = qp.reconfigure([1e-6, 1.0, 1e-6], 1e6).ok()?;
        let result = qp.solve(scene, u, rope).ok().map(|(s, _)| s.f1.norm());
        qp.reconfigure(old_weights, old_max).ok()?;
        result
    }

    /// How many times clarabel has run (all states, all diagnostics).
    pub fn solver_runs(&self) -> usize {
        self.single.runs + self.double.runs
    }

    /// The push limit (N) these solvers enforce.
    pub fn push_force_max(&self) -> f64 {
        self.push_force_max
    }

    /// The least normal push (N) these solvers enforce.
    pub fn push_normal_min(&self) -> f64 {
        self.push_normal_min
    }

    /// The objective weights `[k1, k2, k3]`.
    pub fn weights(&self) -> [f64; 3] {
        self.weights
    }
}

/// The plate held by rope and table alone, the fingertip gone (the end of the push): the
/// unique solution of the three balance equations, checked against τ ≥ 0 and the table's cone.
pub(crate) fn release(scene: &Scene, weights: [f64; 3]) -> Result<ForceState, ReleaseBlock> {
    let lever = scene.rope_lever();
    let tension = if lever.abs() < 1e-12 {
        f64::INFINITY
    } else {
        // τ·(r_t × d) = m·g·(r_g)_a
        scene.gravity_moment_rhs() / lever
    };
    if !(tension >= 0.0 && tension.is_finite()) {
        return Err(ReleaseBlock::RopeWouldPush { tension_n: tension });
    }
    let f0 = Vector2::new(0.0, scene.weight) - scene.rope_direction * tension;
    if f0.y <= 0.0 {
        return Err(ReleaseBlock::TableLifts { normal_n: f0.y });
    }
    let needed = f0.x.abs() / f0.y;
    if needed > scene.mu_table {
        return Err(ReleaseBlock::TableSlips {
            needed,
            mu_table: scene.mu_table,
        });
    }
    let mut f0_edges = [Vector2::zeros(); 2];
    let edge = if scene.contact == ContactEdge::First {
        0
    } else {
        1
    };
    f0_edges[edge] = f0;
    let [k1, _, k3] = weights;
    Ok(ForceState {
        rope: RopeState::Held,
        tension,
        rope_direction: scene.rope_direction,
        f0_edges,
        f1: Vector2::zeros(),
        f1_face: [0.0, 0.0],
        cost: k1 * f0.norm_squared() + k3 * tension * tension,
    })
}
