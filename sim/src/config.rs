//! What a simulated world is made of, in SI units: the plate, the crane's rope, the camera's
//! noise, obstacles, faults and numerical settings. The root package's scenario files (mm, deg,
//! kg) are converted into this; every field has a documented default.

use hoist_robot::{Joints, Layout};
use nalgebra::{Point3, Vector3};

use crate::error::SimError;
use crate::faults::Fault;

/// Where the plate's centre of mass is (paper Fig. 11: r_g1, r_g2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Com {
    /// The geometric centre (r_g1).
    Center,
    /// On the mid-thickness line at h/4 from the pivot edge (r_g2).
    Quarter,
    /// `u` from the pivot edge along h and `v` from the bottom face along w (m).
    At { u: f64, v: f64 },
}

/// Which corner of the hooked edge, in the side view of the standing plate seen from the
/// robot (paper Fig. 11: r_h1, r_h2), the hook's bridle is tied to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HookCorner {
    /// r_h1: on the face that is up while the plate lies flat (it lands face down after the
    /// flip).
    TopLeft,
    /// r_h2: on the face that lies on the table while the plate is flat (the face the finger
    /// pushes during the tumble).
    TopRight,
}

/// The plate (SPEC §7 `plate:`), SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlateSpec {
    /// Pivot edge to hooked edge (m).
    pub h: f64,
    /// Along the pivot edge, world x (m).
    pub l: f64,
    /// Thickness (m).
    pub w: f64,
    pub mass_kg: f64,
    pub com: Com,
    pub hook: HookCorner,
    /// Coulomb friction plate–table (μ0).
    pub mu_table: f64,
    /// Coulomb friction plate–fingertip (μ1).
    pub mu_finger: f64,
    /// World (x, y) of the plate's centre while it lies flat; `None` places it as
    /// [`PlateSpec::default_center`] says.
    pub center: Option<[f64; 2]>,
}

impl PlateSpec {
    /// The paper's plywood board (Table I), the default scenario's plate.
    pub fn plywood() -> Self {
        PlateSpec {
            h: 0.5,
            l: 0.4,
            w: 0.044,
            mass_kg: 6.4,
            com: Com::Center,
            hook: HookCorner::TopLeft,
            mu_table: 0.6,
            mu_finger: 0.3,
            center: None,
        }
    }

    /// The paper's acrylic board (Table I).
    pub fn acrylic() -> Self {
        PlateSpec {
            h: 0.3,
            l: 0.3,
            w: 0.04,
            mass_kg: 4.0,
            mu_table: 0.5,
            mu_finger: 0.4,
            ..PlateSpec::plywood()
        }
    }

    /// The paper's stainless box (Table I).
    pub fn stainless() -> Self {
        PlateSpec {
            h: 0.3,
            l: 0.4,
            w: 0.15,
            mass_kg: 6.0,
            mu_table: 0.4,
            mu_finger: 0.1,
            ..PlateSpec::plywood()
        }
    }

    /// Default placement: the pivot edge one plate height plus one thickness plus 50 mm inside
    /// the table's far (+y) edge, so the flipped plate — which rolls over onto its second edge
    /// and lands beyond it — still lies on the table; x centred under the pulley pin. This puts
    /// the hook as near under the pin as the table allows.
    pub fn default_center(&self, layout: &Layout) -> [f64; 2] {
        let pivot_y = layout.table.y[1] - 0.05 - self.h - self.w;
        [layout.pulley_pin.x, pivot_y - 0.5 * self.h]
    }

    /// Centre of mass in the plate's body frame (origin at the box centre, axes along world
    /// x, y, z while it lies flat; +y points from the hooked edge to the pivot edge).
    pub fn com_local(&self) -> Vector3<f64> {
        let (u, v) = match self.com {
            Com::Center => (0.5 * self.h, 0.5 * self.w),
            Com::Quarter => (0.25 * self.h, 0.5 * self.w),
            Com::At { u, v } => (u, v),
        };
        Vector3::new(0.0, 0.5 * self.h - u, v - 0.5 * self.w)
    }
}

/// Rope lying coiled on the table at the start beyond what hangs down to it (m), by default:
/// lowering a flipped plate pays out more rope than lifting it took in, since its hook lands on
/// the far side (2.5 m for the plywood board in the default layout).
pub const DEFAULT_COILED_M: f64 = 2.0;

/// The crane's rope and friction (SPEC §7 `pulley:`; pin, guide and falls are in the
/// [`Layout`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CraneSpec {
    /// Efficiency of each tackle sheave (default 0.95, a plain-bearing sheave).
    pub efficiency: f64,
    /// Capstan friction coefficient on the guide sheave (default 0.1).
    pub guide_friction: f64,
    /// Rope diameter (default 10 mm).
    pub rope_diameter: f64,
    /// Bridle leg length from the hook to each end of the hooked edge (default: the plate's
    /// l, legs at 30° from the falls).
    pub bridle_len: Option<f64>,
    /// Extra falls length beyond just taut at the start (default 0: taut, unloaded).
    pub slack: f64,
    /// Pulling rope below the guide at the start (default: down to the table, with
    /// [`DEFAULT_COILED_M`] more lying on it).
    pub hanging: Option<f64>,
    /// Stiffness of the falls at the hook (default 5·10⁴ N/m: 0.6 mm stretch under a 30 N
    /// load; softer than real rope so the explicit coupling is stable at the physics step).
    pub k_falls: f64,
    /// Stiffness of one bridle leg (default 5·10⁴ N/m).
    pub k_bridle: f64,
    /// Axial stiffness EA of the pulling rope (default 10⁵ N).
    pub rope_ea: f64,
    /// Damping along each taut bridle leg (default 200 N·s/m).
    pub damping: f64,
    /// Shortest falls length, blocks touching (default 0.15 m).
    pub falls_min: f64,
    /// Grip friction coefficient rope–finger pad (default 0.5): a grip holds
    /// 2 · this · grip force before the rope slides.
    pub grip_friction: f64,
}

impl Default for CraneSpec {
    fn default() -> Self {
        CraneSpec {
            efficiency: 0.95,
            guide_friction: 0.1,
            rope_diameter: 0.01,
            bridle_len: None,
            slack: 0.0,
            hanging: None,
            k_falls: 5.0e4,
            k_bridle: 5.0e4,
            rope_ea: 1.0e5,
            damping: 200.0,
            falls_min: 0.15,
            grip_friction: 0.5,
        }
    }
}

/// Depth-camera noise (SPEC §7 `camera:`); pose and resolution are in the [`Layout`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraSpec {
    /// Standard deviation of the depth noise along each ray (default 2 mm).
    pub noise: f64,
    /// Probability that a ray returns nothing (default 0.01).
    pub dropout: f64,
}

impl Default for CameraSpec {
    fn default() -> Self {
        CameraSpec {
            noise: 0.002,
            dropout: 0.01,
        }
    }
}

/// A fixed box in the world.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Obstacle {
    pub center: Point3<f64>,
    /// Full edge lengths (m).
    pub size: Vector3<f64>,
}

/// Numerical settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsSpec {
    /// Fixed physics step (default 1/240 s).
    pub dt: f64,
}

impl Default for PhysicsSpec {
    fn default() -> Self {
        PhysicsSpec { dt: 1.0 / 240.0 }
    }
}

/// Everything [`crate::Sim::new`] needs.
#[derive(Clone, Debug, PartialEq)]
pub struct SimConfig {
    pub layout: Layout,
    pub plate: PlateSpec,
    pub crane: CraneSpec,
    pub camera: CameraSpec,
    pub obstacles: Vec<Obstacle>,
    pub faults: Vec<Fault>,
    pub physics: PhysicsSpec,
    /// Joint positions of the arms at the start, indexed by [`hoist_robot::ArmId::index`]
    /// (default: the layout's home).
    pub initial_q: [Joints; 2],
    /// Seed of the camera noise and every other random choice of the simulator.
    pub seed: u64,
}

impl Default for SimConfig {
    fn default() -> Self {
        let layout = Layout::default();
        SimConfig {
            initial_q: layout.home,
            layout,
            plate: PlateSpec::plywood(),
            crane: CraneSpec::default(),
            camera: CameraSpec::default(),
            obstacles: Vec::new(),
            faults: Vec::new(),
            physics: PhysicsSpec::default(),
            seed: 1,
        }
    }
}

impl SimConfig {
    /// Checks what the simulator itself relies on (scenario files are range-checked before
    /// this, with positions).
    pub fn validate(&self) -> Result<(), SimError> {
        let bad = |field: &str, reason: String| {
            Err(SimError::Config {
                field: field.to_owned(),
                reason,
            })
        };
        let p = &self.plate;
        for (name, v) in [
            ("plate.h", p.h),
            ("plate.l", p.l),
            ("plate.w", p.w),
            ("plate.mass_kg", p.mass_kg),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, format!("must be positive, got {v}"));
            }
        }
        for (name, v) in [
            ("plate.mu_table", p.mu_table),
            ("plate.mu_finger", p.mu_finger),
        ] {
            if !(0.0..=2.0).contains(&v) {
                return bad(name, format!("must be in [0, 2], got {v}"));
            }
        }
        if let Com::At { u, v } = p.com
            && !((0.0..=p.h).contains(&u) && (0.0..=p.w).contains(&v))
        {
            return bad(
                "plate.com",
                format!(
                    "({u}, {v}) m lies outside the plate's {} × {} m side",
                    p.h, p.w
                ),
            );
        }
        let t = &self.layout.table;
        let [cx, cy] = p.center.unwrap_or_else(|| p.default_center(&self.layout));
        if cx - 0.5 * p.l < t.x[0]
            || cx + 0.5 * p.l > t.x[1]
            || cy - 0.5 * p.h < t.y[0]
            || cy + 0.5 * p.h > t.y[1]
        {
            return bad(
                "plate.center",
                format!("the plate at ({cx:.3}, {cy:.3}) m does not lie on the table"),
            );
        }
        let c = &self.crane;
        if !(c.efficiency > 0.0 && c.efficiency <= 1.0) {
            return bad(
                "pulley.efficiency",
                format!("must be in (0, 1], got {}", c.efficiency),
            );
        }
        if !(0.0..=2.0).contains(&c.guide_friction) {
            return bad(
                "pulley.guide_friction",
                format!("must be in [0, 2], got {}", c.guide_friction),
            );
        }
        if let Some(b) = c.bridle_len
            && b <= 0.5 * p.l
        {
            return bad(
                "pulley.bridle_mm",
                format!("{b} m cannot reach both ends of a {} m edge", p.l),
            );
        }
        if self.layout.falls == 0 {
            return bad("pulley.falls", "must be at least 1".to_owned());
        }
        if !(self.physics.dt > 0.0 && self.physics.dt <= 0.01) {
            return bad(
                "sim.dt",
                format!("must be in (0, 0.01] s, got {}", self.physics.dt),
            );
        }
        if !(0.0..1.0).contains(&self.camera.dropout) || self.camera.noise < 0.0 {
            return bad(
                "camera",
                "noise must be ≥ 0 and dropout in [0, 1)".to_owned(),
            );
        }
        for f in &self.faults {
            f.validate()?;
        }
        Ok(())
    }
}
