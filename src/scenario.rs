//! Scenario files (SPEC §7): the world, planner settings, faults and expectations of a run,
//! in YAML with mm, deg, kg, N and s. Loading is strict and in two stages: [`file`](mod@file) parses the
//! document with serde-saphyr (syntax errors, wrong types, unknown and missing keys, with
//! line:column), `--set` overrides are applied to the parsed document ([`overrides`]), then
//! [`validate`] range-checks every value — reporting all problems at once, each with its key path
//! and position ([`locate`]) — and converts to SI: the simulator's [`SimConfig`] and the
//! planner's [`PlannerSettings`]. It never panics on bad input; the CLI exits 2 on a
//! [`ScenarioError`].
//!
//! It does not run anything: the run assembly builds a [`hoist_sim::Sim`] with
//! [`Scenario::build_sim`], plans in [`Scenario::layout`] and hands [`PlannerSettings`] to the
//! skills.
//!
//! # Keys (every section optional but `plate`)
//!
//! ```yaml
//! name: plywood                      # for messages and reports
//! tree: ../trees/flip_plate.xml      # the tree `hoist test` runs, relative to this file
//! plate:   {h_mm, l_mm, w_mm, mass_kg, mu_table, mu_finger,   # required
//!           com: center | quarter | [u_mm, v_mm],  hook: top_left | top_right,
//!           center_mm: [x, y]}       # default: hook edge as near under the pin as the flip allows
//! pulley:  {falls: 4, pin_mm: [x,y,z], guide_mm: [x,y,z], efficiency: 0.95, guide_friction: 0.1,
//!           rope_diameter_mm: 10, bridle_mm: <l_mm>, slack_mm: 0, hanging_mm: <to the table + 2000 coiled on it>}
//! table:   {top_mm, x_mm: [min, max], y_mm: [min, max]}
//! camera:  {noise_mm: 2, dropout: 0.01, position_mm, look_at_mm, fov_deg, width_px, height_px}
//! obstacles: [{center_mm: [x,y,z], size_mm: [a,b,c]}]
//! arms:    {left_q_deg: [6 joints], right_q_deg: [...]}      # default: the layout's home
//! planner: {weights: [1,1,1], threshold_deg: 50, goal_samples: 300, v_max_mm_s: 30, gamma_deg: 20,
//!           push_force_max_n: 30, hand_force_max_n: 30, seed: 1, tilt_step_deg: 5,
//!           tumble_weights: [1, 150, 1]}
//! sim:     {rate_hz: 240, time_limit_s: 1800}   # a simulated run longer than this fails
//! faults:  [{grasp_slip: {arm, grasp: 1, after_s: 0, hold_n: 0}}, {rope_lost: {arm?, at_s}},
//!           {motion_fail: {arm, motion: 1, at_fraction: 0.5}},
//!           {camera_outliers: {fraction, from_s: 0, until_s: ∞}},
//!           {camera_noise: {noise_mm, from_s, until_s}}, {protective_stop: {arm, at_s}}]
//! expect:  {...}                     # see [`expect`]
//! substitutions: rules.json          # or {TestNodeConfigs: {...}, SubstitutionRules: {...}}
//! plugins: [path/to/libskill.so]
//! ```
//! `--set KEY=VALUE` takes a dotted path into this document (list items by index:
//! `obstacles.0.size_mm=[100, 100, 300]`) and a YAML value; `--seed N` is `--set planner.seed=N`.

pub mod error;
pub mod expect;
pub mod file;
pub mod locate;
pub mod overrides;
pub mod validate;

use std::path::{Path, PathBuf};

use hoist_sim::SimConfig;
use serde::Serialize;

pub use error::{Position, Problem, ScenarioError};
pub use expect::{Bound, Expect};
pub use file::ScenarioFile;

/// The planner's settings, SI (from `planner:`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlannerSettings {
    /// ω = [ω_length, ω_load, ω_grasps] of Q = ωᵀf (paper eq. J).
    pub weights: [f64; 3],
    /// Lift until this tilt (rad).
    pub threshold: f64,
    /// Goal samples per arm.
    pub goal_samples: usize,
    /// Largest pushing-point speed (m/s).
    pub v_max: f64,
    /// Largest turn of the pushing direction between steps (rad).
    pub gamma: f64,
    pub push_force_max_n: f64,
    pub hand_force_max_n: f64,
    /// Seed of every randomised part of the run (the simulator's too).
    pub seed: u64,
    /// Tilt step of the tumbling trajectory (rad).
    pub tilt_step: f64,
    /// k1, k2, k3 of the tumbling objective.
    pub tumble_weights: [f64; 3],
}

impl Default for PlannerSettings {
    fn default() -> Self {
        PlannerSettings {
            weights: [1.0, 1.0, 1.0],
            threshold: 50f64.to_radians(),
            goal_samples: 300,
            v_max: 0.03,
            gamma: 20f64.to_radians(),
            push_force_max_n: 30.0,
            hand_force_max_n: 30.0,
            seed: 1,
            tilt_step: 5f64.to_radians(),
            tumble_weights: [1.0, 150.0, 1.0],
        }
    }
}

/// BehaviorTree.CPP substitution rules for a scenario test.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub enum Substitutions {
    /// A JSON or YAML file of rules.
    File(PathBuf),
    /// The rules written in the scenario (`TestNodeConfigs`, `SubstitutionRules`).
    Inline(serde_json::Value),
}

/// A loaded, validated scenario.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    pub name: Option<String>,
    /// The file it came from.
    pub source: Option<PathBuf>,
    /// The tree a scenario test runs (resolved against the scenario's folder).
    pub tree: Option<PathBuf>,
    /// The simulated world.
    pub sim: SimConfig,
    pub planner: PlannerSettings,
    /// Present when the scenario is a test.
    pub expect: Option<Expect>,
    pub substitutions: Option<Substitutions>,
    /// Plugin libraries (resolved against the scenario's folder).
    pub plugins: Vec<PathBuf>,
    /// A simulated run still going after this much virtual time fails (s, `sim.time_limit_s`).
    pub time_limit_s: f64,
}

/// Default of `sim.time_limit_s`: half an hour of virtual time.
pub const DEFAULT_TIME_LIMIT_S: f64 = 1800.0;

impl Scenario {
    /// The simulated world of this scenario, ready to run (its seed is `planner.seed`).
    pub fn build_sim(&self) -> Result<hoist_sim::Sim, hoist_sim::SimError> {
        hoist_sim::Sim::new(self.sim.clone())
    }

    /// The world layout (arm bases, table, crane, camera) the planner must use too.
    pub fn layout(&self) -> &hoist_robot::Layout {
        &self.sim.layout
    }
}

/// The shipped default scenario (the paper's plywood board).
pub const DEFAULT_SCENARIO: &str = include_str!("../scenarios/plywood.yaml");

/// Read and load `path`, with `--set` overrides applied before validation.
pub fn load(path: &Path, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    let source = std::fs::read_to_string(path).map_err(|source| ScenarioError::Read {
        path: path.to_owned(),
        source,
    })?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut s = load_str(&source, path, dir, overrides)?;
    s.source = Some(path.to_owned());
    Ok(s)
}

/// Load the shipped default scenario (plywood) with overrides.
pub fn load_default(overrides: &[String]) -> Result<Scenario, ScenarioError> {
    load_str(
        DEFAULT_SCENARIO,
        Path::new("scenarios/plywood.yaml"),
        Path::new("scenarios"),
        overrides,
    )
}

/// Load scenario text; `name` names it in messages, `dir` resolves its relative paths.
pub fn load_str(
    source: &str,
    name: &Path,
    dir: &Path,
    overrides: &[String],
) -> Result<Scenario, ScenarioError> {
    let locator = locate::Locator::new(source);
    let at = |line_col: Option<(usize, usize)>| Position {
        file: name.to_owned(),
        line_col,
    };
    let mut file: ScenarioFile = serde_saphyr::from_str(source).map_err(|e| {
        let line_col = e
            .location()
            .map(|l| (l.line() as usize, l.column() as usize));
        let message = plain_message(&e);
        // A missing key is reported at its mapping, an unknown or mistyped one at itself.
        let key = match line_col {
            Some(lc) if message.starts_with("missing field") => locator.container_at(lc),
            Some(lc) => locator.key_at(lc).unwrap_or_default(),
            None => "",
        }
        .to_owned();
        ScenarioError::Syntax(Problem {
            at: at(line_col),
            key,
            message,
        })
    })?;
    let mut set_keys = Vec::new();
    for assignment in overrides {
        let fail = |message: String| ScenarioError::Override {
            assignment: assignment.clone(),
            message,
        };
        let (path, value) = overrides::parse_assignment(assignment).map_err(fail)?;
        let mut doc = serde_json::to_value(&file).map_err(|e| fail(e.to_string()))?;
        overrides::apply(&mut doc, &path, value).map_err(fail)?;
        file = serde_json::from_value(doc).map_err(|e| fail(e.to_string()))?;
        set_keys.push(path.join("."));
    }
    let (scenario, checks) = validate::build(&file, dir);
    match scenario {
        Some(s) => Ok(s),
        None => Err(ScenarioError::Invalid(
            checks
                .problems
                .into_iter()
                .map(|(key, message)| {
                    // Positions of `--set` keys are in no file.
                    let overridden = set_keys.iter().any(|k| {
                        key.replace('[', ".")
                            .replace(']', "")
                            .starts_with(k.as_str())
                    });
                    let (at, message) = if overridden {
                        (
                            Position {
                                file: PathBuf::from("--set"),
                                line_col: None,
                            },
                            message,
                        )
                    } else {
                        (at(locator.value(&key)), message)
                    };
                    Problem { at, key, message }
                })
                .collect(),
        )),
    }
}

/// serde-saphyr's message without its snippet and position suffix (we print the position first).
fn plain_message(e: &serde_saphyr::Error) -> String {
    let text = e.without_snippet().to_string();
    let text = text.lines().next().unwrap_or_default().to_owned();
    match text.rfind(" at line ") {
        Some(cut) => text[..cut].to_owned(),
        None => text,
    }
}

#[cfg(test)]
mod tests;
