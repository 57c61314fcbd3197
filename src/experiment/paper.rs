//! The paper's reference numbers (Tables II–IV), from the data file `paper_tables.yaml` next to
//! this module, which cites where each number comes from.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The data file, compiled in so the command works from any directory.
pub const PAPER_TABLES_YAML: &str = include_str!("paper_tables.yaml");

/// One value per arm, as the paper's "(L, R)" columns.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LeftRight<T> {
    pub left: T,
    pub right: T,
}

/// One plate's cell of Table II: `[left, right]` in the file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperCell {
    pub actions: [u32; 2],
    pub avg_distance_mm: [f64; 2],
    pub avg_force_n: [f64; 2],
}

/// The paper's "Total Average" row of one weight setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperAverage {
    pub actions: f64,
    pub avg_distance_mm: f64,
    pub avg_force_n: f64,
}

/// Table II for one weight setting.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperSetting {
    pub weights: [f64; 3],
    pub plates: BTreeMap<String, PaperCell>,
    pub total_average: PaperAverage,
}

/// One action of Table III.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperAction {
    pub arm: String,
    pub distance_mm: f64,
    pub force_n: f64,
    pub time_s: f64,
}

/// One plate's column pair of Table IV (s).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperTimes {
    pub initial_grasps_s: ArmTimes,
    pub init_goal_s: ArmTimes,
    pub motion_s: ArmTimes,
}

#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmTimes {
    pub right: f64,
    pub left: f64,
}

/// Everything the data file holds.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PaperTables {
    pub citation: String,
    pub table2: Vec<PaperSetting>,
    pub table3: BTreeMap<String, Vec<PaperAction>>,
    pub table4: BTreeMap<String, PaperTimes>,
}

impl PaperTables {
    /// The compiled-in data file.
    pub fn load() -> Result<PaperTables, String> {
        PaperTables::parse(PAPER_TABLES_YAML)
    }

    pub fn parse(text: &str) -> Result<PaperTables, String> {
        serde_saphyr::from_str(text)
            .map_err(|e| format!("src/experiment/paper_tables.yaml: {}", e.without_snippet()))
    }

    /// Table II of a weight setting, if the paper has it.
    pub fn setting(&self, weights: [f64; 3]) -> Option<&PaperSetting> {
        self.table2.iter().find(|s| s.weights == weights)
    }

    /// Table II's cell of `plate` under `weights`.
    pub fn cell(&self, weights: [f64; 3], plate: &str) -> Option<&PaperCell> {
        self.setting(weights).and_then(|s| s.plates.get(plate))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The transcription agrees with itself the way the paper's tables do: every "Total
    /// Average" is the mean of its six per-arm numbers (to the paper's two decimals), and Table
    /// III's actions give Table II's ω = [1,1,1] counts and averages.
    #[test]
    fn the_transcribed_tables_are_consistent_with_the_papers_averages() {
        let p = PaperTables::load().unwrap();
        assert_eq!(p.table2.len(), 4);
        for s in &p.table2 {
            assert_eq!(s.plates.len(), 3, "{:?}", s.weights);
            let n = 2.0 * s.plates.len() as f64;
            let mean =
                |f: &dyn Fn(&PaperCell) -> [f64; 2]| s.plates.values().flat_map(f).sum::<f64>() / n;
            let actions = mean(&|c| c.actions.map(f64::from));
            let dist = mean(&|c| c.avg_distance_mm);
            let force = mean(&|c| c.avg_force_n);
            let t = &s.total_average;
            assert!(
                (actions - t.actions).abs() < 0.006,
                "{:?}: {actions}",
                s.weights
            );
            assert!(
                (dist - t.avg_distance_mm).abs() < 0.006,
                "{:?}: {dist}",
                s.weights
            );
            assert!(
                (force - t.avg_force_n).abs() < 0.006,
                "{:?}: {force}",
                s.weights
            );
        }
        for (plate, actions) in &p.table3 {
            let cell = p.cell([1.0, 1.0, 1.0], plate).unwrap();
            for (i, arm) in ["left", "right"].iter().enumerate() {
                let mine: Vec<&PaperAction> = actions.iter().filter(|a| a.arm == *arm).collect();
                assert_eq!(mine.len() as u32, cell.actions[i], "{plate} {arm}");
                let d = mine.iter().map(|a| a.distance_mm).sum::<f64>() / mine.len() as f64;
                assert!(
                    (d - cell.avg_distance_mm[i]).abs() < 0.01,
                    "{plate} {arm}: {d}"
                );
            }
        }
        assert_eq!(p.table4.len(), 3);
        assert!((p.table4["plywood"].init_goal_s.left - 4.38).abs() < 1e-12);
        assert!(p.citation.contains("Hayakawa"));
    }

    #[test]
    fn a_malformed_file_is_named() {
        let err = PaperTables::parse("citation: x\ntable2: 3\n").unwrap_err();
        assert!(err.contains("paper_tables.yaml"), "{err}");
    }
}
