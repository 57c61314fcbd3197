//! One world of a sweep: a base plate's scenario with the drawn values put in, written as the
//! scenario file the world runs from — so the file is the world, and a failure's reproducer is
//! that file with how the run ended on its first line.

use serde::{Deserialize, Serialize};
use serde_json::Value;

use super::distribution::{Com, Draw, Hook, round_to};
use crate::scenario::file::{CameraFile, ComFile, ComName, HookFile, ObstacleFile, ScenarioFile};
use crate::scenario::overrides;

/// A base plate: its name and its scenario as parsed (not yet validated as a world).
#[derive(Clone, Debug)]
pub struct BasePlate {
    pub name: String,
    pub file: ScenarioFile,
}

/// A world's identity and what it is made of, as kept in the sweep's results.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct World {
    /// Its index in the sweep (0-based).
    pub index: u64,
    /// `w0007_stainless`: file-name-safe, unique in the sweep.
    pub id: String,
    /// The base plate's name.
    pub plate: String,
    pub draw: Draw,
    /// The values the world's scenario has (mm, kg).
    pub h_mm: f64,
    pub l_mm: f64,
    pub w_mm: f64,
    pub mass_kg: f64,
    /// The scenario file the world runs from (YAML).
    pub scenario_yaml: String,
}

/// `{k: v, ...}` / `[a, b]` for one section of the file.
fn flow(value: &Value) -> Result<String, String> {
    let text = match value {
        Value::Object(_) => serde_saphyr::to_string(&serde_saphyr::FlowMap(value)),
        Value::Array(_) => serde_saphyr::to_string(&serde_saphyr::FlowSeq(value)),
        _ => serde_saphyr::to_string(value),
    }
    .map_err(|e| format!("cannot write the scenario as YAML: {e}"))?;
    Ok(text.trim_end().to_owned())
}

/// The scenario file's text: one line per section, in flow style, as people write them.
pub fn scenario_yaml(file: &ScenarioFile) -> Result<String, String> {
    let doc = serde_json::to_value(file).map_err(|e| e.to_string())?;
    let Value::Object(sections) = doc else {
        return Err("a scenario is a mapping".into());
    };
    let mut out = String::new();
    for (key, value) in &sections {
        out.push_str(&format!("{key}: {}\n", flow(value)?));
    }
    Ok(out)
}

impl World {
    /// World `index` drawn as `draw` from `base`, with the sweep's `--set` assignments applied
    /// last. Fails when an assignment does not fit the file.
    pub fn new(
        index: u64,
        base: &BasePlate,
        draw: Draw,
        assignments: &[String],
    ) -> Result<World, String> {
        let id = format!("w{index:04}_{}", base.name);
        let mut f = base.file.clone();
        f.name = Some(id.clone());
        f.description = None;
        f.tree = None;
        f.expect = None;
        let p = &mut f.plate;
        p.h_mm = round_to(p.h_mm * draw.h_scale, 0.1);
        p.l_mm = round_to(p.l_mm * draw.l_scale, 0.1);
        p.w_mm = round_to(p.w_mm * draw.w_scale, 0.1);
        p.mass_kg = round_to(p.mass_kg * draw.mass_scale, 0.01);
        p.mu_table = Some(draw.mu_table);
        p.mu_finger = Some(draw.mu_finger);
        p.com = Some(ComFile::Named(match draw.com {
            Com::Center => ComName::Center,
            Com::Quarter => ComName::Quarter,
        }));
        p.hook = Some(match draw.hook {
            Hook::TopLeft => HookFile::TopLeft,
            Hook::TopRight => HookFile::TopRight,
        });
        let camera = f.camera.get_or_insert_with(CameraFile::default);
        camera.noise_mm = Some(draw.camera_noise_mm);
        camera.dropout = Some(draw.camera_dropout);
        if let Some(o) = &draw.obstacle {
            f.obstacles.push(ObstacleFile {
                center_mm: o.center_mm,
                size_mm: o.size_mm,
            });
        }
        f.planner.seed = draw.seed;
        if !assignments.is_empty() {
            let mut doc = serde_json::to_value(&f).map_err(|e| e.to_string())?;
            for a in assignments {
                let (path, value) =
                    overrides::parse_assignment(a).map_err(|e| format!("--set {a}: {e}"))?;
                overrides::apply(&mut doc, &path, value).map_err(|e| format!("--set {a}: {e}"))?;
            }
            f = serde_json::from_value(doc).map_err(|e| format!("--set: {e}"))?;
        }
        Ok(World {
            index,
            id,
            plate: base.name.clone(),
            draw,
            h_mm: f.plate.h_mm,
            l_mm: f.plate.l_mm,
            w_mm: f.plate.w_mm,
            mass_kg: f.plate.mass_kg,
            scenario_yaml: scenario_yaml(&f)?,
        })
    }

    /// The world's file: a comment saying where it comes from, then the scenario.
    pub fn file_text(&self, origin: &str) -> String {
        format!("# {origin}\n{}", self.scenario_yaml)
    }

    /// The reproducer of a failed world: how it ended on the first line, then how to rerun it.
    pub fn reproducer_text(&self, ended: &str, origin: &str, tree: &str) -> String {
        let ended = ended.replace('\n', " ");
        format!(
            "# It ended: {ended}\n# {origin}; rerun: hoist run {tree} --scenario THIS_FILE\n{}",
            self.scenario_yaml
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::sweep::distribution::Distribution;

    fn base() -> BasePlate {
        let text = std::fs::read_to_string("scenarios/stainless.yaml").unwrap();
        BasePlate {
            name: "stainless".into(),
            file: serde_saphyr::from_str(&text).unwrap(),
        }
    }

    #[test]
    fn a_world_is_a_scenario_that_loads_with_the_drawn_values() {
        let d = Distribution::default();
        let draw = d.sample(3, 11);
        let w = World::new(
            11,
            &base(),
            draw.clone(),
            &["planner.goal_samples=200".into()],
        )
        .unwrap();
        assert_eq!(w.id, "w0011_stainless");
        let s = crate::scenario::load_str(
            &w.file_text("test"),
            std::path::Path::new("w.yaml"),
            std::path::Path::new("."),
            &[],
        )
        .unwrap_or_else(|e| panic!("{e}\n{}", w.scenario_yaml));
        assert!(s.expect.is_none());
        assert_eq!(s.planner.seed, draw.seed);
        assert_eq!(s.planner.goal_samples, 200);
        assert!((s.sim.plate.h - w.h_mm * 1e-3).abs() < 1e-12);
        assert!((s.sim.plate.mu_finger - draw.mu_finger).abs() < 1e-12);
        // The base scenario's tuned settings stay: its threshold and pulley pin.
        assert!((s.planner.threshold_deg - 49.0).abs() < 1e-9);
        assert!((s.sim.layout.pulley_pin.y - 0.3).abs() < 1e-12);
        assert!(
            w.scenario_yaml.lines().any(|l| l.starts_with("plate: {")),
            "{}",
            w.scenario_yaml
        );
        // Values are written as they were rounded: no binary noise in the file.
        assert!(!w.scenario_yaml.contains("0000000"), "{}", w.scenario_yaml);
        let r = w.reproducer_text("failure at tumble: why", "world 11", "trees/flip_plate.xml");
        assert!(r.starts_with("# It ended: failure at tumble: why\n"));
    }
}
