//! hoist-sim: the simulated [`hoist_robot::Backend`] — rapier3d rigid-body physics of the plate,
//! the crane pulley blocks and rope, the arms and grippers, and a ray-cast depth camera, all on
//! virtual time. It does not plan or decide anything: skills do, through the Backend trait.
//!
//! Build one with [`Sim::new`] from a [`SimConfig`] (the root package turns scenario files into
//! one), step it with [`hoist_robot::Backend::advance`] (or [`Sim::run_for`]), read what really happened with
//! [`Sim::ground_truth`], [`Sim::events`] and [`Sim::stats`].
//!
//! # The model
//!
//! **Frames and units.** SI, world z up, gravity −9.81 m/s² along z. rapier3d and parry3d run in
//! f32 with glam types; everything else is nalgebra f64, converted in [`convert`] only.
//!
//! **Plate.** A dynamic box h × l × w (pivot edge to hooked edge, along the pivot edge = world x,
//! thickness) with the scenario's mass and centre of mass set on the body (inertia: the box's
//! central inertia). It lies flat with its pivot edge — the lower face's far (+y) edge —
//! parallel to x and the hooked edge nearer the robot's centre line (smaller y); lifting the
//! hooked edge turns it about the pivot edge in the y–z plane and after the flip it lies beyond
//! the pivot edge. Default placement ([`PlateSpec::default_center`]): pivot edge at
//! y = table y_max − 0.05 m − h − w, x centred under the pulley pin, so the flipped plate still lies on
//! the table with the hook as near under the pin as that allows. `com`: `Center` (paper r_g1),
//! `Quarter` (r_g2: mid-thickness, h/4 from the pivot edge), or (u, v) from the pivot edge and the
//! lower face. `hook`: the corner of the hooked edge in the side view of the standing plate seen
//! from the robot — `TopLeft` (r_h1, on the face that is up while flat), `TopRight` (r_h2, on the
//! face on the table while flat). Friction: plate–table μ0, plate–fingertip μ1 (Coulomb, exact
//! per pair, see [`world`]).
//!
//! **Crane.** Upper block pin (layout `pulley_pin`), lower block and hook, `falls` rope parts.
//! The hook is a massless point in equilibrium between the falls and a two-leg bridle to both ends
//! of the hooked edge (which keeps the plate from yawing); every rope part is a stiff one-sided
//! spring, so the *hook tension* is read from the falls' stretch ([`hook`]). The falls' rest
//! length is `L0 − pulled / falls`: the hook rises by the pulled rope over the falls. `L0` makes
//! the rope just taut on the flat plate (plus `slack`). Defaults: falls and bridle 5·10⁴ N/m
//! (0.6 mm stretch at 30 N), bridle legs as long as the plate's l, 200 N·s/m damping along
//! taut legs, blocks meet at 0.15 m.
//!
//! **Pulling side and hand force** ([`crane`], [`tackle`]). Rope state: the length pulled over
//! the guide sheave, and which grippers hold which rope point. Each physics step the rope runs
//! over the guide until the pulling side balances the hook load through the tackle and the guide:
//! hand tension = W / Σ_{k=1..n} η^k · e^{μβ} while pulling (η = 0.95 per sheave, μ = 0.1 capstan
//! friction over the guide's wrap angle β, which depends on the direction from the guide to the
//! hand — the physics behind the paper's f_load), W / Σ η^{−k} · e^{−μβ} while rope runs back, and
//! no motion in between. The pulling rope is elastic (EA = 10⁵ N); a grip holds at most
//! 2 · 0.5 · grip force before the rope slides through it. A hand moving away from the guide along
//! the rope pulls rope in; moving towards it gives rope back while the load keeps it taut. If no
//! grip holds a loaded rope it runs back, the plate falls and a [`SimEvent::RopeDrop`] is
//! recorded. All of these are scenario-overridable ([`CraneSpec`]).
//!
//! **Arms and grippers.** Joint trajectories are executed in virtual time (cubic Hermite, as
//! [`hoist_robot::JointTrajectory::sample`]); a trajectory that breaks the UR3e limits (±360°,
//! elbow ±180°, 180°/s for the first three joints, 360°/s for the wrists; checked at the
//! waypoints and inside each segment) or does not start within 1e-3 rad of the current joints is
//! rejected. `halt` stops the arm where it is. Every collision primitive of the robot crate's
//! URDF model ([`kinematics::RobotArms`]) is a kinematic body following forward kinematics,
//! fingers included; the robot's stationary frame is fixed. The 2F-85's fingertip pads push the
//! plate with friction μ1; a link (or a pad away from the plate) touching the plate, table, an
//! obstacle, the frame or the other arm is recorded as [`SimEvent::ArmContact`] (contacts with
//! the frame the arm starts with are its mounting, not events). The gripper's opening moves at
//! the commanded 20–150 mm/s over its 85 mm stroke; closing with the rope between its pads it
//! stops at the rope's diameter with an object detected and holds that rope point; closing on
//! nothing it closes fully. The wrist wrench is the rope's pull on the hand plus the pads'
//! contact forces (normal and friction impulses over the step), about the flange.
//!
//! [`Sim::set_free_hand`] drives a hand along a Cartesian path without its arm (its links leave
//! the world): for physics tests and experiments that need no planner.
//!
//! **Camera** ([`camera`]). A pinhole at the layout's camera pose casting one ray per pixel with
//! parry3d against a BVH of the plate, table, obstacles, rope (capsules along the pulling side,
//! falls and bridle), lower block, arm links and pads; Gaussian depth noise along the ray
//! (default 2 mm) and dropouts (default 1%), seeded.
//!
//! **Time.** Fixed physics step (default 1/240 s); `advance(dt)` runs whole steps and carries the
//! remainder. One seed drives all randomness: the same seed and the same calls give identical
//! results.
//!
//! **Faults** ([`faults`]): grasp slip, rope lost, failed motion, camera outliers and noise,
//! protective stop.
//!
//! **Speed** (`cargo bench -p hoist-sim`, this 2-core machine, shared): a lifting phase (one arm
//! pulling the loaded rope along a joint trajectory) runs about 90× faster than real time
//! (2 simulated seconds in ≈ 21 ms, ≈ 45 µs per 1/240 s step); a 160 × 120 camera frame takes
//! ≈ 3.4 ms (≈ 5.7 M rays/s), 320 × 240 ≈ 23 ms (≈ 3.4 M rays/s; the arms' cylinders are GJK ray
//! casts).

pub mod arm;
mod backend;
pub mod camera;
pub mod config;
pub mod convert;
pub mod crane;
pub mod error;
pub mod events;
pub mod faults;
pub mod gripper;
pub mod hook;
pub mod kinematics;
pub mod plate;
mod sim;
pub mod tackle;
pub mod testing;
pub mod world;

pub use config::{
    CameraSpec, Com, CraneSpec, DEFAULT_COILED_M, HookCorner, Obstacle, PhysicsSpec, PlateSpec,
    SimConfig,
};
pub use error::SimError;
pub use events::{SimEvent, Touched};
pub use faults::Fault;
pub use sim::{GroundTruth, HandPath, RunStats, Sim};
