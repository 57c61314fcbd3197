//! The scenario file as written (mm, deg, kg, N, s): its serde types are the one description
//! of the keys, their types and their defaults (a key that is absent takes the default its doc
//! comment names), and [`ranges`] holds every numeric key's physical range. Values stay in the
//! file's units until [`super::validate`] builds the simulator's world (the one place that
//! needs SI); the planner settings reach the tree as written.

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
}

/// The whole file (SPEC §7).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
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
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub obstacles: Vec<ObstacleFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub arms: Option<ArmsFile>,
    #[serde(default)]
    pub planner: PlannerFile,
    #[serde(default)]
    pub sim: SimFile,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub faults: Vec<FaultFile>,
    /// Interpreted by [`super::expect`] (a map of checks, see there).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub expect: Option<serde_json::Value>,
    /// BehaviorTree.CPP substitution rules: a path to a JSON/YAML file, or the rules inline.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub substitutions: Option<serde_json::Value>,
    /// Skill plugins (shared libraries), relative to the scenario file.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub plugins: Vec<String>,
}

/// `com: center | quarter | [u_mm, v_mm]`.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum ComFile {
    Named(ComName),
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

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ComName {
    Center,
    Quarter,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum HookFile {
    TopLeft,
    TopRight,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlateFile {
    pub h_mm: f64,
    pub l_mm: f64,
    pub w_mm: f64,
    pub mass_kg: f64,
    /// μ0, plate–table (default 0.6, the plywood board's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_table: Option<f64>,
    /// μ1, plate–fingertip (default 0.3).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_finger: Option<f64>,
    /// Default `center`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub com: Option<ComFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hook: Option<HookFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center_mm: Option<[f64; 2]>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PulleyFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub falls: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pin_mm: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide_mm: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub efficiency: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide_friction: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rope_diameter_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bridle_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub slack_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hanging_mm: Option<f64>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x_mm: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub y_mm: Option<[f64; 2]>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CameraFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub noise_mm: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dropout: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub position_mm: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub look_at_mm: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fov_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_px: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_px: Option<u32>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleFile {
    pub center_mm: [f64; 3],
    pub size_mm: [f64; 3],
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmsFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left_q_deg: Option<[f64; 6]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right_q_deg: Option<[f64; 6]>,
}

/// `planner:`, in the file's units; every key has its default here, and the tree reads them
/// as written (`{@threshold_deg}`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PlannerFile {
    /// ω = [ω_length, ω_load, ω_grasps] of Q = ωᵀf (paper eq. J).
    pub weights: [f64; 3],
    /// Lift until this tilt (deg).
    pub threshold_deg: f64,
    /// Goal samples per arm.
    pub goal_samples: u32,
    /// Largest pushing-point speed (mm/s).
    pub v_max_mm_s: f64,
    /// Largest turn of the pushing direction between steps (deg).
    pub gamma_deg: f64,
    pub push_force_max_n: f64,
    pub hand_force_max_n: f64,
    /// Seed of every randomised part of the run (the simulator's too).
    pub seed: u64,
    /// Tilt step of the tumbling trajectory (deg).
    pub tilt_step_deg: f64,
    /// k1, k2, k3 of the tumbling objective.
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
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SimFile {
    /// Physics steps per simulated second.
    pub rate_hz: f64,
    /// Virtual time after which a simulated run is stopped as a failure (s).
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

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ArmFile {
    Left,
    Right,
}

/// One fault, externally tagged: `- grasp_slip: {arm: right, after_s: 2}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum FaultFile {
    GraspSlip {
        arm: ArmFile,
        #[serde(default = "one")]
        grasp: u32,
        #[serde(default)]
        after_s: f64,
        #[serde(default)]
        hold_n: f64,
    },
    RopeLost {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        arm: Option<ArmFile>,
        at_s: f64,
    },
    MotionFail {
        arm: ArmFile,
        #[serde(default = "one")]
        motion: u32,
        #[serde(default = "half")]
        at_fraction: f64,
    },
    CameraOutliers {
        fraction: f64,
        #[serde(default)]
        from_s: f64,
        #[serde(default = "forever")]
        until_s: f64,
    },
    CameraNoise {
        noise_mm: f64,
        #[serde(default)]
        from_s: f64,
        #[serde(default = "forever")]
        until_s: f64,
    },
    ProtectiveStop {
        arm: ArmFile,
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
