//! The scenario file as written (mm, deg, kg, N, s), parsed strictly: unknown keys are refused.
//! Nothing here is checked for range or converted; [`super::validate`] does that.

use serde::{Deserialize, Serialize};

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
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<PlannerFile>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sim: Option<SimFile>,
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
    pub mu_table: f64,
    pub mu_finger: f64,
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

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PlannerFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub weights: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub threshold_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_samples: Option<u32>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub v_max_mm_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub push_force_max_n: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hand_force_max_n: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tilt_step_deg: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tumble_weights: Option<[f64; 3]>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SimFile {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rate_hz: Option<f64>,
    /// Virtual time after which a simulated run is stopped as a failure (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_limit_s: Option<f64>,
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
