//! The distribution a sweep draws its worlds from: which of the paper's plates a world starts
//! from, and the ranges of everything that is perturbed around it. Read from YAML (`--distribution
//! FILE`), changed key by key (`--dist KEY=VALUE`), range-checked with every problem named by its
//! key; [`Distribution::sample`] draws world `index` of a sweep from its own random stream, so a
//! shard draws its worlds without drawing the others'.

use rand::{Rng, RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::experiment::design::ObstacleBox;

/// A closed range `[lo, hi]` (the bounds may be equal: the value is fixed).
pub type Range = [f64; 2];

/// Where a world's obstacle goes when it has one: the paper's Fig. 10b box, moved by a shift
/// drawn per axis from these ranges (mm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ObstacleDistribution {
    /// Probability that a world has the obstacle.
    pub probability: f64,
    pub center_mm: [f64; 3],
    pub size_mm: [f64; 3],
    pub shift_x_mm: Range,
    pub shift_y_mm: Range,
    pub shift_z_mm: Range,
}

/// The sweep's distribution (mm, kg, deg; scales are factors on the base plate's value). In a
/// file every key is optional: what it leaves out keeps its default.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Distribution {
    /// Base plates, drawn with equal probability: names of `scenarios/NAME.yaml` or scenario
    /// files. A world keeps everything of its base scenario that is not drawn here (pulley,
    /// table, camera pose, planner settings such as `threshold_deg`).
    pub plates: Vec<String>,
    /// h, l and w are each multiplied by a factor drawn from this range, independently.
    pub size_scale: Range,
    pub mass_scale: Range,
    /// μ0, plate–table.
    pub mu_table: Range,
    /// μ1, plate–fingertip.
    pub mu_finger: Range,
    pub camera_noise_mm: Range,
    pub camera_dropout: Range,
    /// Probability of the centre of mass at the quarter point (paper r_g2), else central.
    pub com_quarter_probability: f64,
    /// Probability of the hook at the top-right corner (paper r_h2), else top-left.
    pub hook_top_right_probability: f64,
    pub obstacle: ObstacleDistribution,
    /// The planner's (and simulator's) seed, drawn uniformly from these integers.
    pub planner_seed: [u64; 2],
}

impl Default for Distribution {
    /// Around the paper's three plates (Table I): sizes ±20 %, masses ±30 %, μ0 0.4–0.8,
    /// μ1 0.1–0.6, camera noise 1–5 mm, either centre of mass and hook corner with equal
    /// probability, the Fig. 10b obstacle in one world of four.
    fn default() -> Self {
        Distribution {
            plates: vec!["acrylic".into(), "stainless".into(), "plywood".into()],
            size_scale: [0.8, 1.2],
            mass_scale: [0.7, 1.3],
            mu_table: [0.4, 0.8],
            mu_finger: [0.1, 0.6],
            camera_noise_mm: [1.0, 5.0],
            camera_dropout: [0.005, 0.04],
            com_quarter_probability: 0.5,
            hook_top_right_probability: 0.5,
            obstacle: ObstacleDistribution {
                probability: 0.25,
                center_mm: ObstacleBox::PAPER.center_mm,
                size_mm: ObstacleBox::PAPER.size_mm,
                shift_x_mm: [-50.0, 0.0],
                shift_y_mm: [-50.0, 50.0],
                shift_z_mm: [-50.0, 50.0],
            },
            planner_seed: [1, 999_999],
        }
    }
}

impl Default for ObstacleDistribution {
    fn default() -> Self {
        Distribution::default().obstacle
    }
}

impl Distribution {
    /// The distribution of a YAML file (`--distribution`): the defaults with the file's keys.
    pub fn from_yaml(text: &str, path: &std::path::Path) -> Result<Distribution, String> {
        // Read as scenario files are: every problem at once, located, in plain words.
        let doc = hoist_config::Document::parse(text, &path.display().to_string())
            .map_err(|p| p.to_string())?;
        let r = doc.read::<Distribution>();
        match r.value {
            Some(d) if r.problems.is_empty() => Ok(d),
            _ => Err(hoist_config::Problems(r.problems).to_string()),
        }
    }

    /// This distribution with `--dist KEY=VALUE` assignments (dotted keys, YAML values).
    pub fn with_assignments(&self, assignments: &[String]) -> Result<Distribution, String> {
        let mut doc = serde_json::to_value(self).map_err(|e| e.to_string())?;
        for a in assignments {
            let (path, value) = crate::scenario::overrides::parse_assignment(a)
                .map_err(|e| format!("--dist {a}: {e}"))?;
            crate::scenario::overrides::apply(&mut doc, &path, value)
                .map_err(|e| format!("--dist {a}: {e}"))?;
            serde_json::from_value::<Distribution>(doc.clone())
                .map_err(|e| format!("--dist {a}: {e}"))?;
        }
        serde_json::from_value(doc).map_err(|e| format!("--dist: {e}"))
    }

    /// The distribution as YAML (what `--show-distribution` prints).
    pub fn to_yaml(&self) -> String {
        serde_saphyr::to_string(self).unwrap_or_default()
    }
}

/// Centre of mass of a world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Com {
    Center,
    Quarter,
}

/// Hook corner of a world.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hook {
    TopLeft,
    TopRight,
}

/// What was drawn for one world (the base plate's values are multiplied by the scales and
/// rounded to what the scenario file shows: 0.1 mm, 0.01 kg, 0.01, 0.1 mm, 0.001).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Draw {
    /// Index of the base plate in [`Distribution::plates`].
    pub plate: usize,
    pub h_scale: f64,
    pub l_scale: f64,
    pub w_scale: f64,
    pub mass_scale: f64,
    pub mu_table: f64,
    pub mu_finger: f64,
    pub camera_noise_mm: f64,
    pub camera_dropout: f64,
    pub com: Com,
    pub hook: Hook,
    pub obstacle: Option<ObstacleBox>,
    pub seed: u64,
}

/// `x` rounded to a multiple of `step` (a power of ten), as the nearest f64 to its decimal
/// text, so that it is written back as that text (355.4, not 355.40000000000003).
pub fn round_to(x: f64, step: f64) -> f64 {
    let decimals = (-step.log10()).round().max(0.0) as usize;
    let r = (x / step).round() * step;
    format!("{r:.decimals$}").parse().unwrap_or(r)
}

/// A value drawn uniformly from `r` (its lower bound when the range is a point).
fn uniform(rng: &mut impl Rng, r: Range) -> f64 {
    if r[1] > r[0] {
        rng.random_range(r[0]..=r[1])
    } else {
        r[0]
    }
}

impl Distribution {
    /// Every problem with the distribution, each naming its key.
    pub fn problems(&self) -> Vec<String> {
        let mut p = Vec::new();
        if self.plates.is_empty() {
            p.push("plates: needs at least one plate".to_owned());
        }
        let mut range = |key: &str, r: Range, min: f64, max: f64| {
            if !(r[0].is_finite() && r[1].is_finite()) || r[0] > r[1] {
                p.push(format!(
                    "{key}: [{}, {}] is not a range [low, high]",
                    r[0], r[1]
                ));
            } else if r[0] < min || r[1] > max {
                p.push(format!(
                    "{key}: [{}, {}] must lie within [{min}, {max}]",
                    r[0], r[1]
                ));
            }
        };
        range("size_scale", self.size_scale, 0.1, 10.0);
        range("mass_scale", self.mass_scale, 0.1, 10.0);
        range("mu_table", self.mu_table, 0.0, 2.0);
        range("mu_finger", self.mu_finger, 0.0, 2.0);
        range("camera_noise_mm", self.camera_noise_mm, 0.0, 50.0);
        range("camera_dropout", self.camera_dropout, 0.0, 0.9);
        let o = &self.obstacle;
        range("obstacle.shift_x_mm", o.shift_x_mm, -1e4, 1e4);
        range("obstacle.shift_y_mm", o.shift_y_mm, -1e4, 1e4);
        range("obstacle.shift_z_mm", o.shift_z_mm, -1e4, 1e4);
        for (key, v) in [
            ("com_quarter_probability", self.com_quarter_probability),
            (
                "hook_top_right_probability",
                self.hook_top_right_probability,
            ),
            ("obstacle.probability", o.probability),
        ] {
            if !(0.0..=1.0).contains(&v) {
                p.push(format!("{key}: {v} is not a probability in [0, 1]"));
            }
        }
        if o.size_mm.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
            p.push("obstacle.size_mm: every side must be a positive length".to_owned());
        }
        if self.planner_seed[0] > self.planner_seed[1] {
            p.push(format!(
                "planner_seed: [{}, {}] is not a range [low, high]",
                self.planner_seed[0], self.planner_seed[1]
            ));
        }
        p
    }

    /// World `index` of the sweep seeded `seed`: its own ChaCha8 stream, so the same seed
    /// and index always draw the same world, whatever else is drawn.
    pub fn sample(&self, seed: u64, index: u64) -> Draw {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        rng.set_stream(index);
        // Drawn in a fixed order, every value every time (a probability that is 0 still
        // consumes its draw), so changing one range leaves the other values of a world alone.
        let plate = rng.random_range(0..self.plates.len().max(1));
        let h_scale = round_to(uniform(&mut rng, self.size_scale), 1e-4);
        let l_scale = round_to(uniform(&mut rng, self.size_scale), 1e-4);
        let w_scale = round_to(uniform(&mut rng, self.size_scale), 1e-4);
        let mass_scale = round_to(uniform(&mut rng, self.mass_scale), 1e-4);
        let mu_table = round_to(uniform(&mut rng, self.mu_table), 0.01);
        let mu_finger = round_to(uniform(&mut rng, self.mu_finger), 0.01);
        let camera_noise_mm = round_to(uniform(&mut rng, self.camera_noise_mm), 0.1);
        let camera_dropout = round_to(uniform(&mut rng, self.camera_dropout), 0.001);
        let com = if rng.random_bool(self.com_quarter_probability) {
            Com::Quarter
        } else {
            Com::Center
        };
        let hook = if rng.random_bool(self.hook_top_right_probability) {
            Hook::TopRight
        } else {
            Hook::TopLeft
        };
        let o = &self.obstacle;
        let has_obstacle = rng.random_bool(o.probability);
        let shift = [o.shift_x_mm, o.shift_y_mm, o.shift_z_mm].map(|r| uniform(&mut rng, r));
        let obstacle = has_obstacle.then(|| ObstacleBox {
            center_mm: [0, 1, 2].map(|i| round_to(o.center_mm[i] + shift[i], 1.0)),
            size_mm: o.size_mm,
        });
        let seed = rng.random_range(self.planner_seed[0]..=self.planner_seed[1]);
        Draw {
            plate,
            h_scale,
            l_scale,
            w_scale,
            mass_scale,
            mu_table,
            mu_finger,
            camera_noise_mm,
            camera_dropout,
            com,
            hook,
            obstacle,
            seed,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_world_is_drawn_from_its_own_stream_within_the_ranges() {
        let d = Distribution::default();
        assert!(d.problems().is_empty());
        let a = d.sample(7, 3);
        assert_eq!(a, d.sample(7, 3));
        assert_ne!(a, d.sample(7, 4));
        assert_ne!(a, d.sample(8, 3));
        let worlds: Vec<Draw> = (0..400).map(|i| d.sample(1, i)).collect();
        for w in &worlds {
            for s in [w.h_scale, w.l_scale, w.w_scale] {
                assert!((0.8..=1.2).contains(&s), "{s}");
            }
            assert!((0.4..=0.8).contains(&w.mu_table) && (0.1..=0.6).contains(&w.mu_finger));
            assert!((1.0..=5.0).contains(&w.camera_noise_mm));
        }
        // Every category shows up: the three plates, both centres of mass and hooks, obstacles.
        for p in 0..3 {
            assert!(worlds.iter().any(|w| w.plate == p));
        }
        assert!(worlds.iter().any(|w| w.com == Com::Quarter));
        assert!(worlds.iter().any(|w| w.hook == Hook::TopRight));
        let obstacles = worlds.iter().filter(|w| w.obstacle.is_some()).count();
        assert!((60..140).contains(&obstacles), "{obstacles} of 400");
    }

    #[test]
    fn files_and_assignments_change_only_what_they_name() {
        let path = std::path::Path::new("d.yaml");
        let d =
            Distribution::from_yaml("mu_finger: [0.05, 0.1]\nobstacle: {probability: 0}\n", path)
                .unwrap();
        assert_eq!(d.mu_finger, [0.05, 0.1]);
        assert_eq!(d.obstacle.probability, 0.0);
        assert_eq!(d.mu_table, Distribution::default().mu_table);
        let e = Distribution::from_yaml("mu_fingers: [0, 1]\n", path).unwrap_err();
        assert!(e.starts_with("d.yaml:1:"), "{e}");
        let d = d
            .with_assignments(&["plates=[acrylic]".into(), "size_scale=[1, 1]".into()])
            .unwrap();
        assert_eq!(d.plates, vec!["acrylic".to_owned()]);
        assert_eq!(d.size_scale, [1.0, 1.0]);
        assert!(
            d.with_assignments(&["mu_table=high".into()])
                .unwrap_err()
                .contains("--dist mu_table=high")
        );
        let back = Distribution::from_yaml(&Distribution::default().to_yaml(), path).unwrap();
        assert_eq!(back, Distribution::default());
    }

    #[test]
    fn bad_ranges_are_named() {
        let mut d = Distribution {
            mu_finger: [0.6, 0.1],
            plates: Vec::new(),
            ..Distribution::default()
        };
        d.obstacle.probability = 1.5;
        let p = d.problems().join("\n");
        assert!(p.contains("mu_finger: [0.6, 0.1]"), "{p}");
        assert!(p.contains("obstacle.probability: 1.5"), "{p}");
        assert!(p.contains("plates: needs at least one"), "{p}");
    }
}
