//! Which simulator runs the paper's experiments need: Table II's plates × weight settings, and
//! the goal-distribution runs of Figs. 8–10 (one plate, 15 seeds per setting, with and without
//! the obstacle). Runs that two uses share (same plate, weights, obstacle and seed) run once.

use std::collections::BTreeMap;
use std::path::PathBuf;

use serde::{Deserialize, Serialize};

/// The four weight settings of Table II, in the paper's order: ω = [length, load, grasps].
pub const TABLE_WEIGHTS: [[f64; 3]; 4] = [
    [1.0, 1.0, 1.0],
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
];

/// A plate of the experiment: its name (as in the tables) and its scenario file.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plate {
    pub name: String,
    pub scenario: PathBuf,
}

/// A goal-distribution figure: which weights, and whether the obstacle is in the workspace.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GoalFigure {
    /// The paper's figure it reproduces: "8", "9", "10a", "10b".
    pub figure: &'static str,
    pub weights: [f64; 3],
    pub obstacle: bool,
}

/// Figs. 8, 9, 10 (a: no obstacle, b: an obstacle at the centre of the workspace).
pub const GOAL_FIGURES: [GoalFigure; 4] = [
    GoalFigure {
        figure: "8",
        weights: [1.0, 0.0, 0.0],
        obstacle: false,
    },
    GoalFigure {
        figure: "9",
        weights: [0.0, 1.0, 0.0],
        obstacle: false,
    },
    GoalFigure {
        figure: "10a",
        weights: [0.0, 0.0, 1.0],
        obstacle: false,
    },
    GoalFigure {
        figure: "10b",
        weights: [0.0, 0.0, 1.0],
        obstacle: true,
    },
];

/// An axis-aligned box in the robot's workspace (mm), like a scenario's `obstacles:` entry.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ObstacleBox {
    pub center_mm: [f64; 3],
    pub size_mm: [f64; 3],
}

impl ObstacleBox {
    /// The obstacle of Fig. 10b: a 150 × 350 × 150 mm block across the robot's centre line,
    /// 100–250 mm in front of the arms' bases and 1375–1525 mm high — where the goals with
    /// ω = [0, 0, 1] go without it (the arms are most dexterous there), below the rope's grasp
    /// points.
    pub const PAPER: ObstacleBox = ObstacleBox {
        center_mm: [175.0, 0.0, 1450.0],
        size_mm: [150.0, 350.0, 150.0],
    };

    /// The `--set` assignment that puts this box (alone) in a scenario.
    pub fn assignment(&self) -> String {
        let [x, y, z] = self.center_mm;
        let [a, b, c] = self.size_mm;
        format!("obstacles=[{{center_mm: [{x}, {y}, {z}], size_mm: [{a}, {b}, {c}]}}]")
    }
}

/// One simulator run.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RunSpec {
    /// File-name-safe, unique: `acrylic_w111_s1`, `acrylic_w001_obstacle_s3`.
    pub id: String,
    pub plate: String,
    pub scenario: PathBuf,
    pub weights: [f64; 3],
    pub obstacle: bool,
    pub seed: u64,
}

/// `w111` for ω = [1, 1, 1]; other values are written out (`w0.5_1_0`).
pub fn weights_tag(w: [f64; 3]) -> String {
    if w.iter().all(|x| *x == 0.0 || *x == 1.0) {
        format!("w{}{}{}", w[0], w[1], w[2])
    } else {
        format!("w{}_{}_{}", w[0], w[1], w[2])
    }
}

/// `[1, 0, 0]`.
pub fn weights_label(w: [f64; 3]) -> String {
    format!("[{}, {}, {}]", w[0], w[1], w[2])
}

impl RunSpec {
    pub fn new(plate: &Plate, weights: [f64; 3], obstacle: bool, seed: u64) -> RunSpec {
        let obstacle_tag = if obstacle { "_obstacle" } else { "" };
        RunSpec {
            id: format!(
                "{}_{}{obstacle_tag}_s{seed}",
                plate.name,
                weights_tag(weights)
            ),
            plate: plate.name.clone(),
            scenario: plate.scenario.clone(),
            weights,
            obstacle,
            seed,
        }
    }
}

/// How big the experiment is.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Design {
    /// Table II's plates, in table order.
    pub plates: Vec<Plate>,
    /// Runs (seeds) per Table II cell; the cell shows their mean.
    pub table_runs: usize,
    /// The plate of the goal-distribution figures.
    pub figure_plate: Plate,
    /// Runs (seeds) per goal-distribution figure (the paper: 15).
    pub figure_runs: usize,
    /// Seeds are `first_seed`, `first_seed + 1`, ...
    pub first_seed: u64,
    pub obstacle: ObstacleBox,
}

impl Design {
    /// The seeds of `n` runs.
    pub fn seeds(&self, n: usize) -> impl Iterator<Item = u64> + use<> {
        let first = self.first_seed;
        (0..n as u64).map(move |i| first + i)
    }

    /// The runs of Table II's cell (plate, weights).
    pub fn table_cell(&self, plate: &Plate, weights: [f64; 3]) -> Vec<RunSpec> {
        self.seeds(self.table_runs)
            .map(|s| RunSpec::new(plate, weights, false, s))
            .collect()
    }

    /// The runs of a goal-distribution figure.
    pub fn figure(&self, fig: &GoalFigure) -> Vec<RunSpec> {
        self.seeds(self.figure_runs)
            .map(|s| RunSpec::new(&self.figure_plate, fig.weights, fig.obstacle, s))
            .collect()
    }

    /// Every run, each once, in a stable order (Table II first, then the figures).
    pub fn runs(&self) -> Vec<RunSpec> {
        let mut all: BTreeMap<String, (usize, RunSpec)> = BTreeMap::new();
        let table = self
            .plates
            .iter()
            .flat_map(|p| TABLE_WEIGHTS.iter().flat_map(|w| self.table_cell(p, *w)));
        let figures = GOAL_FIGURES.iter().flat_map(|f| self.figure(f));
        for spec in table.chain(figures) {
            let next = all.len();
            all.entry(spec.id.clone()).or_insert((next, spec));
        }
        let mut runs: Vec<(usize, RunSpec)> = all.into_values().collect();
        runs.sort_by_key(|(i, _)| *i);
        runs.into_iter().map(|(_, s)| s).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plate(name: &str) -> Plate {
        Plate {
            name: name.into(),
            scenario: PathBuf::from(format!("scenarios/{name}.yaml")),
        }
    }

    #[test]
    fn shared_runs_run_once() {
        let d = Design {
            plates: vec![plate("acrylic"), plate("plywood")],
            table_runs: 2,
            figure_plate: plate("acrylic"),
            figure_runs: 3,
            first_seed: 1,
            obstacle: ObstacleBox::PAPER,
        };
        let runs = d.runs();
        // Table II: 2 plates × 4 settings × 2 seeds = 16; figures: 4 × 3 = 12, of which the
        // acrylic w100, w010 and w001 runs with seeds 1 and 2 are Table II's (6).
        assert_eq!(runs.len(), 16 + 12 - 6);
        let ids: std::collections::BTreeSet<&str> = runs.iter().map(|r| r.id.as_str()).collect();
        assert_eq!(ids.len(), runs.len());
        assert!(ids.contains("acrylic_w001_obstacle_s3"));
        assert!(ids.contains("plywood_w111_s2"));
        assert_eq!(runs[0].id, "acrylic_w111_s1");
    }

    #[test]
    fn the_obstacle_is_a_scenario_assignment() {
        let a = ObstacleBox::PAPER.assignment();
        let (path, value) = crate::scenario::overrides::parse_assignment(&a).unwrap();
        assert_eq!(path, vec!["obstacles".to_owned()]);
        assert_eq!(value[0]["size_mm"][1].as_f64(), Some(350.0));
        assert_eq!(weights_tag([0.0, 1.0, 0.0]), "w010");
        assert_eq!(weights_tag([0.5, 1.0, 0.0]), "w0.5_1_0");
    }
}
