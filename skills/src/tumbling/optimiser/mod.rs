//! The sliding-push tumbling optimiser (paper §V): the quasi-static force problem at each
//! tilt, and the globally optimal sequence of pushing points over the whole push.
//!
//! This module plans; it does not move anything. The `TumblePush` skill executes a
//! [`TumblePlan`] (pushing arm along the contact points, other arm holding and loosening the
//! rope); the pushing arm's IK and collision check come in through the closure of
//! [`TumblePlanner::plan_checked`].
//!
//! # Conventions (shared with the simulator)
//!
//! Everything happens in the vertical *tumbling plane* perpendicular to the pivot edge, through
//! the middle of the plate's length `l`. Plane coordinates are `[a, z]` (m): `a` horizontal,
//! pointing from the pivot edge toward where the hooked edge lies when the plate is flat (toward
//! the robot's centre line), `z` up, origin on the first pivot edge at table height.
//! [`TumbleSite`] maps the plane into the world.
//!
//! The plate's body frame `[u, v]` (m): `u` from the pivot edge toward the hooked edge (`0..h`),
//! `v` across the thickness from the face that lies on the table (`0..w`). Its corners:
//!
//! ```text
//!   v                 hook `top_left` (h, w) — upper face when flat
//!   ^  (0,w) +-------------------------------+
//!   |  second|          upper face           |
//!   |  edge  +-------------------------------+ hook `top_right` (h, 0) — lower face
//!   |  (0,0) first (pivot) edge   pushing face (v = 0)
//!   +------------------------------------------> u
//! ```
//!
//! - **Tilt** α is the plate's rotation about its pivot axis from lying flat (α = 0), positive
//!   when the hooked edge rises; 180° is flipped. The plate rotates about the *first* edge
//!   `(0, 0)` while α < 90°. At α = 90° it stands on its end face, touching the table with both
//!   bottom edges; past 90° it rotates about the *second* edge `(0, w)`, which reached the
//!   table at plane point `[-w, 0]` ([`ContactEdge`]).
//! - **Hook** ([`HookCorner`](crate::support::HookCorner), paper r_h1/r_h2): `top_left` = `(h, w)`, `top_right` = `(h, 0)`.
//! - **Centre of mass** ([`ComPosition`](crate::support::ComPosition), paper r_g1/r_g2): `center` = `(h/2, w/2)`, `quarter`
//!   = `(h/4, w/2)`, or a given `(u, v)`.
//! - **Rope**: the tension T acts at the hook along the line from the hook to the upper pulley
//!   pin projected into the plane, so its direction changes with the tilt.
//! - **Pushing face**: the face that lay on the table (`v = 0`); once lifted it faces the robot.
//!   Candidate pushing points are `u` values spread evenly over it, `face_margin` away from
//!   both ends.
//! - **Forces** are plane vectors `[a, z]` in newtons, acting *on the plate*: F0 from the table
//!   at the contact edge, F1 from the fingertip at the pushing point, T from the rope at the hook.
//!
//! # The force problem at one instant (paper eqs. opgoal–opsifriction1c)
//!
//! Unknowns: tension τ ≥ 0 along the rope, F0 in the table's friction cone |F0_a| ≤ μ0·F0_z,
//! F1 in the fingertip's friction cone around the face's inward normal, |F1_t| ≤ μ1·F1_n, with
//! `push_normal_min ≤ F1_n` and |F1| ≤ `push_force_max`. The paper's open bound 0 < |F1| becomes
//! a small positive normal force (default 1 N): a fingertip that presses with zero force has left
//! the face, and the strict inequality is not something a solver (or a robot) can hold. Force
//! balance T + G + F0 + F1 = 0 and moment balance about the contact edge; minimise
//! k1|F0|² + k2|F1|² + k3|T|². A convex QP with one second-order cone, solved with clarabel
//! ([`ForceSolver`]).
//!
//! # Which states each instant needs (paper: s_0 →lsn s_0′ →hld s_1 … s_{n−1}′ →hld s_n)
//!
//! A push on the pushing face always turns the plate *forward* (toward flipping) about the
//! contact edge: about the first edge its moment is u·F1_n > 0 whatever the friction; about the
//! second edge it is u·F1_n + w·F1_t, which is negative only within μ1·w (≈ 15 mm) of the edge,
//! where holding the plate back would take far more than the push limit. Gravity's moment about
//! the forward contact edge, on the other hand, changes sign:
//!
//! - While the centre of mass is *behind* the contact edge (gravity would lower the plate back),
//!   the push alone can hold the plate: the instant has both the rope-held state s_i and the
//!   loosened state s_i′ (T = 0) — the rope is loosened and the push moves the plate on
//!   ([`RopeAction::HoldThenLoosen`]).
//! - While the centre of mass is *beyond* the contact edge (past the tipping point, or, before
//!   90°, between the balance over the first edge and the drop onto the end face), gravity turns
//!   the plate forward and only the rope can hold it back. Loosening the rope there would drop
//!   the plate, so s_i′ has no equilibrium and is not part of the plan: the instant is rope-held
//!   only ([`RopeAction::HoldOnly`]); the holding arm pays the rope out to lower the plate while
//!   the fingertip keeps a light contact. Within `balance_margin` of the balance the plate counts
//!   as tipping: loosening the rope there is unsafe. If the rope pulls forward too (its line
//!   passes beyond the contact edge), nothing can hold the plate and the plan fails
//!   ([`Infeasibility::NothingHoldsBack`]): the stainless box hooked at its lower corner, say,
//!   topples onto its end face at 63°.
//! - The last instant is s_n, held. There the planner also checks the *release* state (the
//!   fingertip gone, rope and table alone): the paper's "equilibrium when the robot moves away
//!   from the pushing point". If the rope and the table's friction cannot hold the plate then, the
//!   plan fails.
//!
//! # The trajectory
//!
//! Instants run from the start tilt in `tilt_step` steps until the first one at or past the
//! tipping tilt (com above the second edge) plus `overshoot`; for the centre com this is the
//! 90° + atan(w/h) + 10°. Each instant's cost is the sum over its states. One pushing
//! point per instant is chosen so that consecutive contact points are at most v_max·Δt apart in
//! the world (paper eq. opsspeed) and the displacement between them turns at most γ between
//! steps (eq. oppushdir); the sequence with the least total cost is found exactly by dynamic
//! programming over pairs of consecutive points ([`SequenceProblem`]). The pushing arm's
//! kinematic check runs lazily along the optimum; a rejected (step, point) is excluded and the
//! next best sequence is found.
//! Where the rope alone holds the plate (a hold-only instant) the fingertip may lift off and land
//! elsewhere at the next instant, at a cost above any sequence's forces: the plan lifts off only
//! where no continuous sequence exists ([`TumblePlan::lift_offs`]; the push is carried out to the
//! first and planned again from there).
//!
//! Candidates that the speed constraint alone keeps off every sequence are not solved, and the
//! instants' force problems run on `threads` workers; neither changes the plan.

mod error;
mod force;
mod plan;
mod planner;
mod pose;
mod sequence;
mod settings;
mod site;
mod table;

pub use error::{Infeasibility, ReleaseBlock, SequenceBlock, TumbleError};
pub use force::{ForceFailure, ForceSolver, ForceState, RopeState};
pub use plan::{PushInstant, RopeAction, TumblePlan};
pub use planner::{PushCandidate, TumblePlanner, plan_tumble};
pub use pose::{ContactEdge, PlatePose, cross2};
pub use sequence::{Blocked, LIFT_OFF_COST, Sequence, SequenceProblem};
pub use settings::TumbleSettings;
pub use site::TumbleSite;
