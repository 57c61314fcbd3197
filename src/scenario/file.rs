//! The scenario file as written (mm, deg, kg, N, s): its serde types are the one description
//! of the keys, their types and their defaults (a key that is absent takes the default its doc
//! comment names), and [`ranges`] holds every numeric key's physical range. Values stay in the
//! file's units until [`super::validate`] builds the simulator's world (the one place that
//! needs SI); the planner settings reach the tree as written.

use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The physical range of every numeric key, `(low, high)` in the key's unit. Out of range is a
/// located error; so is NaN or an infinity (refused when the file is read).
pub mod ranges {
    /// A plate's side lengths `h_mm`, `l_mm` (mm).
    pub const PLATE_SIDE_MM: (f64, f64) = (10.0, 3000.0);
    /// `plate.w_mm`.
    pub const PLATE_THICKNESS_MM: (f64, f64) = (1.0, 1000.0);
    /// `plate.mass_kg`, above 0: what a crane with four falls lifts with two UR3e.
    pub const MASS_KG: (f64, f64) = (0.0, 200.0);
    /// `mu_table`, `mu_finger`, `pulley.guide_friction`.
    pub const FRICTION: (f64, f64) = (0.0, 2.0);
    /// Any point of the world (pin, guide, table, camera, obstacles), per axis (mm).
    pub const WORLD_MM: (f64, f64) = (-10_000.0, 10_000.0);
    /// `pulley.falls`.
    pub const FALLS: (u32, u32) = (1, 12);
    /// `pulley.efficiency`, above 0.
    pub const EFFICIENCY: (f64, f64) = (0.0, 1.0);
    /// `pulley.rope_diameter_mm`.
    pub const ROPE_DIAMETER_MM: (f64, f64) = (1.0, 50.0);
    /// `pulley.bridle_mm` (and above half the hooked edge), `slack_mm`, `hanging_mm` (mm).
    pub const ROPE_MM: (f64, f64) = (0.0, 20_000.0);
    /// An obstacle's size, per axis, above 0 (mm).
    pub const OBSTACLE_MM: (f64, f64) = (0.0, 10_000.0);
    /// `camera.noise_mm`, `faults[].camera_noise.noise_mm`.
    pub const NOISE_MM: (f64, f64) = (0.0, 100.0);
    /// `camera.fov_deg`.
    pub const FOV_DEG: (f64, f64) = (1.0, 170.0);
    /// `camera.width_px`, `height_px`.
    pub const PIXELS: (u32, u32) = (1, 4096);
    /// `planner.weights`, `tumble_weights`: each at least 0, not all 0.
    pub const WEIGHT: (f64, f64) = (0.0, 1e6);
    /// `planner.threshold_deg`, strictly between.
    pub const THRESHOLD_DEG: (f64, f64) = (0.0, 90.0);
    /// `planner.goal_samples`: memory and planning time grow with it.
    pub const GOAL_SAMPLES: (u32, u32) = (1, 100_000);
    /// `planner.v_max_mm_s`, above 0.
    pub const V_MAX_MM_S: (f64, f64) = (0.0, 1000.0);
    /// `planner.gamma_deg`, above 0.
    pub const GAMMA_DEG: (f64, f64) = (0.0, 180.0);
    /// `push_force_max_n`, `hand_force_max_n`, above 0: a UR3e pushes with at most about 100 N
    /// (above, the tumbling problem is not a robot's any more).
    pub const FORCE_N: (f64, f64) = (0.0, 200.0);
    /// `planner.tilt_step_deg`.
    pub const TILT_STEP_DEG: (f64, f64) = (0.1, 45.0);
    /// `sim.rate_hz`.
    pub const RATE_HZ: (f64, f64) = (100.0, 10_000.0);
    /// `sim.time_limit_s`, above 0: a day of simulated time.
    pub const TIME_LIMIT_S: (f64, f64) = (0.0, 86_400.0);
    /// Fault times (s).
    pub const FAULT_S: (f64, f64) = (0.0, 1e9);
    /// `grasp_slip.hold_n`.
    pub const HOLD_N: (f64, f64) = (0.0, 1000.0);
    /// `grasp_slip.grasp`, `motion_fail.motion`: counted from 1.
    pub const COUNT: (u32, u32) = (1, 1_000_000);
    /// `camera.dropout` (below the high end), `motion_fail.at_fraction`,
    /// `camera_outliers.fraction`.
    pub const FRACTION: (f64, f64) = (0.0, 1.0);
}

/// A hoist scenario file (SPEC §7): the world, the planner settings, faults and what a scenario
/// test expects. Units as the key names say: mm, deg, kg, N, s. Every key is optional but
/// `plate`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    /// Shown in messages and reports.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// Free text.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// The tree a scenario test runs, relative to the scenario file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree: Option<String>,
    pub plate: PlateFile,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pulley: Option<PulleyFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<TableFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub camera: Option<CameraFile>,
    /// Boxes the planners avoid (and the simulator collides with).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<ObstacleFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arms: Option<ArmsFile>,
    #[serde(default)]
    pub planner: PlannerFile,
    #[serde(default)]
    pub sim: SimFile,
    /// Faults the simulator injects during the run.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub faults: Vec<FaultFile>,
    /// Interpreted by [`super::expect`] (a map of checks, see there).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(schema_with = "super::expect::json_schema")]
    pub expect: Option<serde_json::Value>,
    /// BehaviorTree.CPP substitution rules: a path to a JSON/YAML file, or the rules inline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(schema_with = "substitutions_schema")]
    pub substitutions: Option<serde_json::Value>,
    /// Skill plugins (shared libraries), relative to the scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plugins: Vec<String>,
}

/// `com: center | quarter | [u_mm, v_mm]`.
#[derive(Clone, Debug, PartialEq, Serialize, JsonSchema)]
#[serde(untagged)]
pub enum ComFile {
    Named(ComName),
    /// [u_mm, v_mm] on the plate's side, from the pivot edge and from the pushed face (mm).
    At([f64; 2]),
}

impl<'de> Deserialize<'de> for ComFile {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> serde::de::Visitor<'de> for V {
            type Value = ComFile;
            fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
                f.write_str("`center`, `quarter` or [u_mm, v_mm]")
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<ComFile, E> {
                match s {
                    "center" => Ok(ComFile::Named(ComName::Center)),
                    "quarter" => Ok(ComFile::Named(ComName::Quarter)),
                    other => Err(E::invalid_value(serde::de::Unexpected::Str(other), &self)),
                }
            }
            fn visit_seq<A: serde::de::SeqAccess<'de>>(
                self,
                mut seq: A,
            ) -> Result<ComFile, A::Error> {
                let u = seq
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(0, &self))?;
                let v = seq
                    .next_element()?
                    .ok_or_else(|| serde::de::Error::invalid_length(1, &self))?;
                if seq.next_element::<f64>()?.is_some() {
                    return Err(serde::de::Error::invalid_length(3, &self));
                }
                Ok(ComFile::At([u, v]))
            }
        }
        d.deserialize_any(V)
    }
}

/// The plate's centre of mass: its geometric centre, or a quarter of the way from the pivot
/// edge.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ComName {
    Center,
    Quarter,
}

/// The corner of the hooked edge the crane's hook is attached to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum HookFile {
    TopLeft,
    TopRight,
}

/// The plate: a box lying on the table, hooked at one corner of the edge nearer the robot.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PlateFile {
    /// Pivot edge to hooked edge (mm).
    #[schemars(range(min = ranges::PLATE_SIDE_MM.0, max = ranges::PLATE_SIDE_MM.1))]
    pub h_mm: f64,
    /// Along the pivot edge, world x (mm).
    #[schemars(range(min = ranges::PLATE_SIDE_MM.0, max = ranges::PLATE_SIDE_MM.1))]
    pub l_mm: f64,
    /// Thickness (mm).
    #[schemars(range(min = ranges::PLATE_THICKNESS_MM.0, max = ranges::PLATE_THICKNESS_MM.1))]
    pub w_mm: f64,
    /// Mass (kg), above 0.
    #[schemars(range(max = ranges::MASS_KG.1), extend("exclusiveMinimum" = ranges::MASS_KG.0))]
    pub mass_kg: f64,
    /// μ0, plate–table (default 0.6, the plywood board's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::FRICTION.0, max = ranges::FRICTION.1))]
    pub mu_table: Option<f64>,
    /// μ1, plate–fingertip (default 0.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::FRICTION.0, max = ranges::FRICTION.1))]
    pub mu_finger: Option<f64>,
    /// Centre of mass: `center` (default), `quarter`, or [u_mm, v_mm] on the plate's side.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com: Option<ComFile>,
    /// The hooked corner (default `top_left`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hook: Option<HookFile>,
    /// Where the plate lies on the table, [x, y] of its centre (mm; default: the hooked edge
    /// as near under the pulley pin as the flip allows).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub center_mm: Option<[f64; 2]>,
}

/// The crane's pulley blocks and rope.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PulleyFile {
    /// Rope falls between the blocks (default 4: the hook rises by the pulled length / 4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::FALLS.0, max = ranges::FALLS.1))]
    pub falls: Option<u32>,
    /// Upper block's pin, hook side, [x, y, z] in the world (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub pin_mm: Option<[f64; 3]>,
    /// Guide sheave where the pulling rope comes down, [x, y, z] (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub guide_mm: Option<[f64; 3]>,
    /// Efficiency of the blocks, above 0 (default 0.95).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(
        range(max = ranges::EFFICIENCY.1),
        extend("exclusiveMinimum" = ranges::EFFICIENCY.0)
    )]
    pub efficiency: Option<f64>,
    /// Friction coefficient of the rope on the guide sheave (default 0.1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::FRICTION.0, max = ranges::FRICTION.1))]
    pub guide_friction: Option<f64>,
    /// Rope diameter (mm; default 10).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::ROPE_DIAMETER_MM.0, max = ranges::ROPE_DIAMETER_MM.1))]
    pub rope_diameter_mm: Option<f64>,
    /// Length of each bridle leg from the hook to the hooked edge's ends (mm; more than half
    /// of `plate.l_mm`; default `plate.l_mm`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::ROPE_MM.0, max = ranges::ROPE_MM.1))]
    pub bridle_mm: Option<f64>,
    /// Rope slack at the start (mm; default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::ROPE_MM.0, max = ranges::ROPE_MM.1))]
    pub slack_mm: Option<f64>,
    /// Free rope below the guide sheave, above 0 (mm; default: down to the table and 2000 mm
    /// coiled on it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(max = ranges::ROPE_MM.1), extend("exclusiveMinimum" = ranges::ROPE_MM.0))]
    pub hanging_mm: Option<f64>,
}

/// The table (default: the layout's, SPEC §3).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TableFile {
    /// Height of the top, world z (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1))]
    pub top_mm: Option<f64>,
    /// [min, max] of the top along world x (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub x_mm: Option<[f64; 2]>,
    /// [min, max] of the top along world y (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub y_mm: Option<[f64; 2]>,
}

/// The simulated depth camera.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CameraFile {
    /// Depth noise, standard deviation (mm; default 2).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::NOISE_MM.0, max = ranges::NOISE_MM.1))]
    pub noise_mm: Option<f64>,
    /// Fraction of pixels lost, from 0 to below 1 (default 0.01).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(
        range(min = ranges::FRACTION.0),
        extend("exclusiveMaximum" = ranges::FRACTION.1)
    )]
    pub dropout: Option<f64>,
    /// The camera's position in the world (mm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub position_mm: Option<[f64; 3]>,
    /// The point it looks at (mm), not its position.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub look_at_mm: Option<[f64; 3]>,
    /// Vertical field of view (deg).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::FOV_DEG.0, max = ranges::FOV_DEG.1))]
    pub fov_deg: Option<f64>,
    /// Image width (pixels).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::PIXELS.0, max = ranges::PIXELS.1))]
    pub width_px: Option<u32>,
    /// Image height (pixels).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(range(min = ranges::PIXELS.0, max = ranges::PIXELS.1))]
    pub height_px: Option<u32>,
}

/// A box obstacle, axis-aligned.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    /// Centre in the world, [x, y, z] (mm).
    #[schemars(inner(range(min = ranges::WORLD_MM.0, max = ranges::WORLD_MM.1)))]
    pub center_mm: [f64; 3],
    /// Size along x, y, z, each above 0 (mm).
    #[schemars(schema_with = "obstacle_size_schema")]
    pub size_mm: [f64; 3],
}

/// The arms' joint angles at the start (default: the layout's home).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ArmsFile {
    /// Left arm, joints 1–6 (deg), within the UR3e's limits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(schema_with = "joint_angles_schema")]
    pub left_q_deg: Option<[f64; 6]>,
    /// Right arm, joints 1–6 (deg), within the UR3e's limits.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    #[schemars(schema_with = "joint_angles_schema")]
    pub right_q_deg: Option<[f64; 6]>,
}

/// `planner:`, in the file's units; every key has its default here, and the tree reads them
/// as written (`{@threshold_deg}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerFile {
    /// ω = [ω_length, ω_load, ω_grasps] of Q = ωᵀf (paper eq. J); each at least 0, not all 0.
    #[schemars(
        inner(range(min = ranges::WEIGHT.0, max = ranges::WEIGHT.1)),
        extend("not" = {"items": {"const": 0}})
    )]
    pub weights: [f64; 3],
    /// Lift until this tilt (deg), strictly between.
    #[schemars(extend(
        "exclusiveMinimum" = ranges::THRESHOLD_DEG.0,
        "exclusiveMaximum" = ranges::THRESHOLD_DEG.1
    ))]
    pub threshold_deg: f64,
    /// Goal samples per arm.
    #[schemars(range(min = ranges::GOAL_SAMPLES.0, max = ranges::GOAL_SAMPLES.1))]
    pub goal_samples: u32,
    /// Largest pushing-point speed (mm/s), above 0.
    #[schemars(
        range(max = ranges::V_MAX_MM_S.1),
        extend("exclusiveMinimum" = ranges::V_MAX_MM_S.0)
    )]
    pub v_max_mm_s: f64,
    /// Largest turn of the pushing direction between steps (deg), above 0.
    #[schemars(range(max = ranges::GAMMA_DEG.1), extend("exclusiveMinimum" = ranges::GAMMA_DEG.0))]
    pub gamma_deg: f64,
    /// Largest finger force of the tumbling push (N), above 0.
    #[schemars(range(max = ranges::FORCE_N.1), extend("exclusiveMinimum" = ranges::FORCE_N.0))]
    pub push_force_max_n: f64,
    /// Hand force above which an action aborts (N), above 0.
    #[schemars(range(max = ranges::FORCE_N.1), extend("exclusiveMinimum" = ranges::FORCE_N.0))]
    pub hand_force_max_n: f64,
    /// Seed of every randomised part of the run (the simulator's too).
    pub seed: u64,
    /// Tilt step of the tumbling trajectory (deg).
    #[schemars(range(min = ranges::TILT_STEP_DEG.0, max = ranges::TILT_STEP_DEG.1))]
    pub tilt_step_deg: f64,
    /// k1, k2, k3 of the tumbling objective; each at least 0, not all 0.
    #[schemars(
        inner(range(min = ranges::WEIGHT.0, max = ranges::WEIGHT.1)),
        extend("not" = {"items": {"const": 0}})
    )]
    pub tumble_weights: [f64; 3],
}

impl Default for PlannerFile {
    fn default() -> Self {
        PlannerFile {
            weights: [1.0, 1.0, 1.0],
            threshold_deg: 50.0,
            goal_samples: 300,
            v_max_mm_s: 30.0,
            gamma_deg: 20.0,
            push_force_max_n: 30.0,
            hand_force_max_n: 30.0,
            seed: 1,
            tilt_step_deg: 5.0,
            tumble_weights: [1.0, 150.0, 1.0],
        }
    }
}

/// `sim:`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields, default)]
pub struct SimFile {
    /// Physics steps per simulated second (Hz).
    #[schemars(range(min = ranges::RATE_HZ.0, max = ranges::RATE_HZ.1))]
    pub rate_hz: f64,
    /// Virtual time after which a simulated run is stopped as a failure (s), above 0.
    #[schemars(
        range(max = ranges::TIME_LIMIT_S.1),
        extend("exclusiveMinimum" = ranges::TIME_LIMIT_S.0)
    )]
    pub time_limit_s: f64,
}

impl Default for SimFile {
    fn default() -> Self {
        SimFile {
            rate_hz: 240.0,
            time_limit_s: 1800.0,
        }
    }
}

/// An arm of the dual-arm robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum ArmFile {
    Left,
    Right,
}

/// One fault, externally tagged: `- grasp_slip: {arm: right, after_s: 2}`. Times are
/// simulated seconds from the start of the run.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FaultFile {
    /// `after_s` (s) after the arm's `grasp`-th closing on the rope (from 1), its grip holds only
    /// `hold_n` (N); above that the rope slides through the fingers (0: it slides out).
    GraspSlip {
        arm: ArmFile,
        #[serde(default = "one")]
        #[schemars(range(min = ranges::COUNT.0, max = ranges::COUNT.1))]
        grasp: u32,
        #[serde(default)]
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        after_s: f64,
        #[serde(default)]
        #[schemars(range(min = ranges::HOLD_N.0, max = ranges::HOLD_N.1))]
        hold_n: f64,
    },
    /// At `at_s` (s) the rope jumps out of `arm`'s gripper (out of both when no arm is given).
    RopeLost {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        arm: Option<ArmFile>,
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        at_s: f64,
    },
    /// The arm's `motion`-th trajectory (from 1) fails at `at_fraction` of its duration.
    MotionFail {
        arm: ArmFile,
        #[serde(default = "one")]
        #[schemars(range(min = ranges::COUNT.0, max = ranges::COUNT.1))]
        motion: u32,
        #[serde(default = "half")]
        #[schemars(range(min = ranges::FRACTION.0, max = ranges::FRACTION.1))]
        at_fraction: f64,
    },
    /// Between `from_s` and `until_s` (s), a `fraction` of the camera's points lie at random
    /// depths along their rays.
    CameraOutliers {
        #[schemars(range(min = ranges::FRACTION.0, max = ranges::FRACTION.1))]
        fraction: f64,
        #[serde(default)]
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        from_s: f64,
        #[serde(default = "forever")]
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        until_s: f64,
    },
    /// Between `from_s` and `until_s` (s), the camera's depth noise is `noise_mm` (mm).
    CameraNoise {
        #[schemars(range(min = ranges::NOISE_MM.0, max = ranges::NOISE_MM.1))]
        noise_mm: f64,
        #[serde(default)]
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        from_s: f64,
        #[serde(default = "forever")]
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        until_s: f64,
    },
    /// At `at_s` (s) the arm enters a protective stop: its motion stops and it reports the fault.
    ProtectiveStop {
        arm: ArmFile,
        #[schemars(range(min = ranges::FAULT_S.0, max = ranges::FAULT_S.1))]
        at_s: f64,
    },
}

fn one() -> u32 {
    1
}

fn half() -> f64 {
    0.5
}

fn forever() -> f64 {
    1.0e9
}

/// Six joint angles (deg), each within the simulated UR3e's limit of that joint.
fn joint_angles_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    let joints: Vec<serde_json::Value> = hoist_sim::arm::Q_LIMIT
        .iter()
        .map(|l| {
            let deg = l.to_degrees();
            serde_json::json!({"type": "number", "minimum": -deg, "maximum": deg})
        })
        .collect();
    schemars::json_schema!({
        "type": "array",
        "prefixItems": joints,
        "items": false,
        "minItems": 6,
        "maxItems": 6,
    })
}

/// Three sizes (mm), each above the low end of [`ranges::OBSTACLE_MM`] and at most its high end.
fn obstacle_size_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    let (lo, hi) = ranges::OBSTACLE_MM;
    schemars::json_schema!({
        "type": "array",
        "items": {"type": "number", "exclusiveMinimum": lo, "maximum": hi},
        "minItems": 3,
        "maxItems": 3,
    })
}

/// A path to a rules file (JSON or YAML, relative to the scenario), or the rules inline.
fn substitutions_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
    schemars::json_schema!({
        "description": "BehaviorTree.CPP substitution rules: a path to a JSON/YAML file \
                        (relative to the scenario file), or the rules inline",
        "anyOf": [
            {"type": "string"},
            {
                "type": "object",
                "properties": {
                    "TestNodeConfigs": {"type": "object"},
                    "SubstitutionRules": {"type": "object"},
                },
                "additionalProperties": false,
            },
        ],
    })
}
