//! Scenario files (SPEC §7): the world, planner settings, faults and expectations of a run,
//! in YAML with mm, deg, kg, N and s. Loading is strict and in two stages, and reports every
//! problem of both at once, each `FILE:LINE:COL: key: message`: hoist-config reads the
//! document into [`file`](mod@file)'s types (syntax, wrong types, missing keys, unknown keys
//! with "did you mean", NaN and infinities), with `--set KEY=VALUE` values put into the document
//! first (their problems name the `--set`); then [`validate`] checks every value against its
//! physical range ([`file::ranges`]) and builds the simulator's [`SimConfig`] (SI). The planner
//! settings stay in the file's units ([`PlannerFile`]) and reach the tree as written. It never
//! panics on bad input; the CLI exits 2 on a [`ScenarioError`].
//!
//! It does not run anything: the run assembly builds a [`hoist_sim::Sim`] with
//! [`Scenario::build_sim`], plans in [`Scenario::layout`] and hands the planner settings to the
//! tree. [`show`] prints a loaded scenario with every default filled in.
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
pub mod overrides;
pub mod show;
pub mod validate;

use std::path::{Path, PathBuf};

use hoist_sim::SimConfig;
use serde::Serialize;

pub use error::ScenarioError;
pub use expect::{Bound, Expect};
pub use file::{PlannerFile, ScenarioFile};
pub use hoist_config::{Location, Problem, Problems};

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
    /// The simulated world (SI).
    pub sim: SimConfig,
    /// The planner settings, in the file's units.
    pub planner: PlannerFile,
    /// Present when the scenario is a test.
    pub expect: Option<Expect>,
    pub substitutions: Option<Substitutions>,
    /// Plugin libraries (resolved against the scenario's folder).
    pub plugins: Vec<PathBuf>,
    /// A simulated run still going after this much virtual time fails (s, `sim.time_limit_s`).
    pub time_limit_s: f64,
    /// The file as read (with its `--set` values), for [`show`].
    pub file: ScenarioFile,
}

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

/// Read and load `path` (a regular file of at most `hoist_config::limits::MAX_FILE_BYTES`),
/// with `--set` overrides applied before validation. The path `-` reads standard input (named
/// `<stdin>` in messages; its relative paths resolve against the current directory).
pub fn load(path: &Path, overrides: &[String]) -> Result<Scenario, ScenarioError> {
    if path == Path::new("-") {
        let source = read_stdin().map_err(|p| ScenarioError::Invalid(Problems(vec![p])))?;
        return load_str(&source, Path::new(STDIN_NAME), Path::new("."), overrides);
    }
    let source =
        hoist_config::read_text(path).map_err(|p| ScenarioError::Invalid(Problems(vec![p])))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    let mut s = load_str(&source, path, dir, overrides)?;
    s.source = Some(path.to_owned());
    Ok(s)
}

/// What messages call a scenario read from standard input.
pub const STDIN_NAME: &str = "<stdin>";

/// Standard input as text, within the size limit of a file.
fn read_stdin() -> Result<String, Problem> {
    use std::io::Read;
    let limit = hoist_config::limits::MAX_FILE_BYTES;
    let fail = |message: String| Problem {
        at: Location {
            source: STDIN_NAME.to_owned(),
            line_col: None,
        },
        key: String::new(),
        message,
    };
    let mut bytes = Vec::new();
    std::io::stdin()
        .take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(format!("cannot read: {e}")))?;
    if bytes.len() as u64 > limit {
        return Err(fail(format!(
            "larger than the {limit} bytes a file may have"
        )));
    }
    String::from_utf8(bytes).map_err(|e| {
        fail(format!(
            "not UTF-8: byte {} is not valid",
            e.utf8_error().valid_up_to()
        ))
    })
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
    let mut doc = hoist_config::Document::parse(source, &name.display().to_string())
        .map_err(ScenarioError::Invalid)?;
    for assignment in overrides {
        let fail = |message: String| ScenarioError::Override {
            assignment: assignment.clone(),
            message,
        };
        let (key, value) = assignment
            .split_once('=')
            .ok_or_else(|| fail("expected KEY=VALUE".into()))?;
        if value.trim().is_empty() {
            return Err(fail("the value is empty".into()));
        }
        doc.set(key.trim(), value).map_err(fail)?;
    }
    let reading = doc.read::<ScenarioFile>();
    let mut checks = hoist_config::Checks::new(&doc, &reading.placeholders);
    let clean = reading.problems.is_empty();
    let scenario = reading
        .value
        .as_ref()
        .and_then(|file| validate::build(file, dir, &mut checks, clean));
    let mut problems = reading.problems;
    problems.extend(checks.problems);
    match scenario {
        Some(s) if problems.is_empty() => Ok(s),
        _ => Err(ScenarioError::Invalid(doc.sorted(problems))),
    }
}

#[cfg(test)]
mod tests;
