//! What a sweep found, from its worlds' results: the success rate over the worlds the
//! feasibility check accepts (Wilson 95 % interval), the outcome counts, the failure taxonomy
//! (node + failure class, counted), rope drops, invariant violations, clean failures, and the
//! success rate against each drawn parameter (the plots' data). Nothing here depends on wall
//! time or on how the sweep was split into shards: merged shards give the same summary.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::distribution::{Com, Distribution, Hook};
use super::outcome::{OutcomeClass, RunResult};
use super::stats::Rate;
use super::world::World;

/// What identifies a sweep: two shards merge only if these are equal.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepHeader {
    pub seed: u64,
    pub n: u64,
    pub tree: String,
    pub distribution: Distribution,
    /// `--set` assignments applied to every world.
    pub overrides: Vec<String>,
    pub hoist_version: String,
}

/// One entry of the taxonomy.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Taxon {
    pub node: String,
    pub class: String,
    pub count: u64,
    /// The worlds, by id.
    pub worlds: Vec<String>,
}

/// One bin or category of a parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bin {
    /// `0.80–0.87`, `stainless`, `quarter`.
    pub label: String,
    /// The bin's range for a continuous parameter.
    pub range: Option<[f64; 2]>,
    pub success: Rate,
}

/// Success against one parameter.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ParameterBins {
    pub name: String,
    pub bins: Vec<Bin>,
}

/// A world's line in the summary.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WorldLine {
    pub id: String,
    #[serde(flatten)]
    pub result: RunResult,
}

/// The sweep's findings (`summary.json`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepSummary {
    pub sweep: SweepHeader,
    pub worlds: u64,
    pub counts: BTreeMap<String, u64>,
    /// Succeeded over the worlds not rejected by the feasibility check.
    pub success: Rate,
    /// Rejected by the feasibility check, over all worlds.
    pub rejected: Rate,
    pub rope_drops: u64,
    pub runs_with_rope_drops: u64,
    /// Invariant → runs that violated it.
    pub invariant_violations: BTreeMap<String, u64>,
    pub runs_with_violations: u64,
    /// Failures that ended cleanly (exit 1, report, rope held, no drop), of all failures.
    pub clean_failures: Rate,
    pub taxonomy: Vec<Taxon>,
    pub parameters: Vec<ParameterBins>,
    pub results: Vec<WorldLine>,
}

/// Bins per continuous parameter.
const BINS: usize = 6;

fn counted(results: &[(&World, &RunResult)]) -> Rate {
    let accepted: Vec<_> = results
        .iter()
        .filter(|(_, r)| r.outcome != OutcomeClass::Rejected)
        .collect();
    let ok = accepted
        .iter()
        .filter(|(_, r)| r.outcome == OutcomeClass::Succeeded)
        .count();
    Rate::new(ok as u64, accepted.len() as u64)
}

fn continuous(
    name: &str,
    range: [f64; 2],
    results: &[(&World, &RunResult)],
    value: impl Fn(&World) -> f64,
) -> ParameterBins {
    let [lo, hi] = range;
    let n = if hi > lo { BINS } else { 1 };
    let width = (hi - lo) / n as f64;
    let bins = (0..n)
        .map(|b| {
            let (a, z) = (lo + width * b as f64, lo + width * (b + 1) as f64);
            let inside: Vec<(&World, &RunResult)> = results
                .iter()
                .filter(|(w, _)| {
                    let v = value(w);
                    let k = if width > 0.0 {
                        (((v - lo) / width).floor() as isize).clamp(0, n as isize - 1) as usize
                    } else {
                        0
                    };
                    k == b
                })
                .copied()
                .collect();
            Bin {
                label: format!("{a:.3}–{z:.3}"),
                range: Some([a, z]),
                success: counted(&inside),
            }
        })
        .collect();
    ParameterBins {
        name: name.to_owned(),
        bins,
    }
}

fn categorical(
    name: &str,
    labels: &[String],
    results: &[(&World, &RunResult)],
    label: impl Fn(&World) -> String,
) -> ParameterBins {
    let bins = labels
        .iter()
        .map(|l| {
            let inside: Vec<_> = results
                .iter()
                .filter(|(w, _)| &label(w) == l)
                .copied()
                .collect();
            Bin {
                label: l.clone(),
                range: None,
                success: counted(&inside),
            }
        })
        .collect();
    ParameterBins {
        name: name.to_owned(),
        bins,
    }
}

fn strings(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| (*s).to_owned()).collect()
}

impl SweepSummary {
    /// The summary of `results` (in world order).
    pub fn new(header: SweepHeader, results: &[(World, RunResult)]) -> SweepSummary {
        let pairs: Vec<(&World, &RunResult)> = results.iter().map(|(w, r)| (w, r)).collect();
        let mut counts = BTreeMap::new();
        for c in [
            OutcomeClass::Succeeded,
            OutcomeClass::Failed,
            OutcomeClass::Rejected,
            OutcomeClass::Crashed,
        ] {
            let k = results.iter().filter(|(_, r)| r.outcome == c).count();
            counts.insert(c.as_str().to_owned(), k as u64);
        }
        let rejected = counts["rejected"];
        let mut taxa: BTreeMap<(String, String), Vec<String>> = BTreeMap::new();
        for (w, r) in results {
            if let Some(t) = r.taxon() {
                taxa.entry(t).or_default().push(w.id.clone());
            }
        }
        let mut taxonomy: Vec<Taxon> = taxa
            .into_iter()
            .map(|((node, class), worlds)| Taxon {
                node,
                class,
                count: worlds.len() as u64,
                worlds,
            })
            .collect();
        taxonomy.sort_by(|a, b| b.count.cmp(&a.count).then(a.class.cmp(&b.class)));
        let mut invariant_violations = BTreeMap::new();
        for (_, r) in results {
            let mut seen: Vec<&String> = r.violations.iter().collect();
            seen.dedup();
            for v in seen {
                *invariant_violations.entry(v.clone()).or_insert(0) += 1;
            }
        }
        let failures: Vec<&RunResult> = results
            .iter()
            .map(|(_, r)| r)
            .filter(|r| matches!(r.outcome, OutcomeClass::Failed | OutcomeClass::Crashed))
            .collect();
        let d = &header.distribution;
        let parameters = vec![
            categorical("plate", &d.plates, &pairs, |w| w.plate.clone()),
            continuous("h_scale", d.size_scale, &pairs, |w| w.draw.h_scale),
            continuous("l_scale", d.size_scale, &pairs, |w| w.draw.l_scale),
            continuous("w_scale", d.size_scale, &pairs, |w| w.draw.w_scale),
            continuous("mass_scale", d.mass_scale, &pairs, |w| w.draw.mass_scale),
            continuous("mu_table", d.mu_table, &pairs, |w| w.draw.mu_table),
            continuous("mu_finger", d.mu_finger, &pairs, |w| w.draw.mu_finger),
            continuous("camera_noise_mm", d.camera_noise_mm, &pairs, |w| {
                w.draw.camera_noise_mm
            }),
            continuous("camera_dropout", d.camera_dropout, &pairs, |w| {
                w.draw.camera_dropout
            }),
            categorical("com", &strings(&["center", "quarter"]), &pairs, |w| {
                match w.draw.com {
                    Com::Center => "center",
                    Com::Quarter => "quarter",
                }
                .to_owned()
            }),
            categorical("hook", &strings(&["top_left", "top_right"]), &pairs, |w| {
                match w.draw.hook {
                    Hook::TopLeft => "top_left",
                    Hook::TopRight => "top_right",
                }
                .to_owned()
            }),
            categorical("obstacle", &strings(&["none", "box"]), &pairs, |w| {
                if w.draw.obstacle.is_some() {
                    "box"
                } else {
                    "none"
                }
                .to_owned()
            }),
        ];
        SweepSummary {
            worlds: results.len() as u64,
            success: counted(&pairs),
            rejected: Rate::new(rejected, results.len() as u64),
            rope_drops: results.iter().filter_map(|(_, r)| r.rope_drops).sum(),
            runs_with_rope_drops: results
                .iter()
                .filter(|(_, r)| r.rope_drops.unwrap_or(0) > 0)
                .count() as u64,
            runs_with_violations: results
                .iter()
                .filter(|(_, r)| !r.violations.is_empty())
                .count() as u64,
            invariant_violations,
            clean_failures: Rate::new(
                failures.iter().filter(|r| r.clean).count() as u64,
                failures.len() as u64,
            ),
            counts,
            taxonomy,
            parameters,
            results: results
                .iter()
                .map(|(w, r)| WorldLine {
                    id: w.id.clone(),
                    result: r.clone(),
                })
                .collect(),
            sweep: header,
        }
    }

    /// The summary as Markdown (`summary.md`).
    pub fn markdown(&self) -> String {
        let h = &self.sweep;
        let mut s = format!(
            "# Sweep: {} worlds of `{}`, seed {}\n\n",
            self.worlds, h.tree, h.seed
        );
        s.push_str(&format!(
            "- **success**: {} of the worlds the feasibility check accepts\n",
            self.success.describe()
        ));
        s.push_str(&format!(
            "- rejected by the feasibility check: {}\n",
            self.rejected.describe()
        ));
        let c = &self.counts;
        s.push_str(&format!(
            "- outcomes: {} succeeded, {} failed, {} rejected, {} crashed\n",
            c["succeeded"], c["failed"], c["rejected"], c["crashed"]
        ));
        s.push_str(&format!(
            "- rope drops: {} in {} runs; runs with an invariant violated: {}",
            self.rope_drops, self.runs_with_rope_drops, self.runs_with_violations
        ));
        if !self.invariant_violations.is_empty() {
            let v: Vec<String> = self
                .invariant_violations
                .iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect();
            s.push_str(&format!(" ({})", v.join(", ")));
        }
        s.push_str(&format!(
            "\n- clean failures (exit 1, report, rope held): {}\n\n",
            self.clean_failures.describe()
        ));
        s.push_str(
            "## Failure taxonomy\n\n| count | node | class | worlds |\n|---:|---|---|---|\n",
        );
        for t in &self.taxonomy {
            let shown: Vec<&str> = t.worlds.iter().take(6).map(String::as_str).collect();
            let more = if t.worlds.len() > 6 { ", …" } else { "" };
            s.push_str(&format!(
                "| {} | `{}` | {} | {}{more} |\n",
                t.count,
                t.node,
                t.class,
                shown.join(", ")
            ));
        }
        s.push_str("\n## Success against each parameter\n\n");
        for p in &self.parameters {
            s.push_str(&format!(
                "**{}** (plot `plots/success_{}.svg`): ",
                p.name, p.name
            ));
            let cells: Vec<String> = p
                .bins
                .iter()
                .map(|b| format!("{} {}/{}", b.label, b.success.k, b.success.n))
                .collect();
            s.push_str(&cells.join(" · "));
            s.push_str("\n\n");
        }
        s
    }
}
