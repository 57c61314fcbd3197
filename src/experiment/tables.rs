//! Tables II–IV from the runs' reports, with the paper's numbers beside ours, as JSON values
//! (serde) and as Markdown.

use std::fmt::Write as _;

use hoist_robot::ArmId;
use serde::Serialize;

use super::design::{Design, Plate, TABLE_WEIGHTS, weights_label};
use super::paper::{PaperAction, PaperCell, PaperTables, PaperTimes};
use super::runner::RunRecord;
use crate::report::{PerArm, PullKind, PullRecord};

/// A run's pulling actions (regrips are not actions, as in the paper).
fn pulls(r: &RunRecord) -> impl Iterator<Item = &PullRecord> {
    r.report.pulls.iter().filter(|p| p.kind == PullKind::Pull)
}

fn mean(xs: impl IntoIterator<Item = f64>) -> Option<f64> {
    let (n, sum) = xs
        .into_iter()
        .fold((0usize, 0.0), |(n, s), x| (n + 1, s + x));
    (n > 0).then(|| sum / n as f64)
}

fn per_arm<T>(mut f: impl FnMut(ArmId) -> T) -> PerArm<T> {
    PerArm {
        left: f(ArmId::Left),
        right: f(ArmId::Right),
    }
}

/// Our numbers of one Table II cell, over its runs.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CellNumbers {
    /// Mean number of pulling actions per run.
    pub actions: PerArm<f64>,
    /// Mean rope pulled per action over all the runs' actions (mm); `null`: the arm never pulled.
    pub avg_distance_mm: PerArm<Option<f64>>,
    /// Mean of each action's largest hand force (N).
    pub avg_force_n: PerArm<Option<f64>>,
    /// Mean number of regrips per run.
    pub regrips: PerArm<f64>,
    /// The largest hand force any run measured (N).
    pub max_hand_force_n: Option<f64>,
}

impl CellNumbers {
    pub fn of(runs: &[&RunRecord]) -> CellNumbers {
        let n = runs.len().max(1) as f64;
        let count = |arm: ArmId, kind: PullKind| {
            runs.iter()
                .map(|r| {
                    r.report
                        .pulls
                        .iter()
                        .filter(|p| p.arm == arm && p.kind == kind)
                        .count() as f64
                })
                .sum::<f64>()
                / n
        };
        let pooled = |arm: ArmId, f: fn(&PullRecord) -> f64| {
            mean(
                runs.iter()
                    .flat_map(|r| pulls(r))
                    .filter(|p| p.arm == arm)
                    .map(f),
            )
        };
        CellNumbers {
            actions: per_arm(|a| count(a, PullKind::Pull)),
            avg_distance_mm: per_arm(|a| pooled(a, |p| p.distance_mm)),
            avg_force_n: per_arm(|a| pooled(a, |p| p.force_n)),
            regrips: per_arm(|a| count(a, PullKind::Regrip)),
            max_hand_force_n: runs
                .iter()
                .filter_map(|r| r.report.summary.max_hand_force_n)
                .reduce(f64::max),
        }
    }
}

/// One plate's row of Table II under one weight setting.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table2Row {
    pub plate: String,
    pub runs: usize,
    /// Runs whose tree succeeded (the plate reached the threshold tilt).
    pub reached: usize,
    pub run_ids: Vec<String>,
    pub ours: CellNumbers,
    pub paper: Option<PaperCell>,
}

/// The "Total Average" row: the mean over plates and arms, as the paper computes it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Average {
    pub actions: Option<f64>,
    pub avg_distance_mm: Option<f64>,
    pub avg_force_n: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table2Setting {
    pub weights: [f64; 3],
    pub rows: Vec<Table2Row>,
    pub total_average: Average,
    pub paper_total_average: Option<Average>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table2 {
    pub citation: String,
    pub runs_per_cell: usize,
    pub settings: Vec<Table2Setting>,
}

fn find<'a>(records: &'a [RunRecord], ids: &[String]) -> Vec<&'a RunRecord> {
    ids.iter()
        .filter_map(|id| records.iter().find(|r| &r.spec.id == id))
        .collect()
}

pub fn table2(design: &Design, records: &[RunRecord], paper: &PaperTables) -> Table2 {
    let settings = TABLE_WEIGHTS
        .iter()
        .map(|&w| {
            let rows: Vec<Table2Row> = design
                .plates
                .iter()
                .map(|plate| {
                    let ids: Vec<String> = design
                        .table_cell(plate, w)
                        .into_iter()
                        .map(|s| s.id)
                        .collect();
                    let runs = find(records, &ids);
                    Table2Row {
                        plate: plate.name.clone(),
                        runs: runs.len(),
                        reached: runs.iter().filter(|r| r.succeeded()).count(),
                        run_ids: ids,
                        ours: CellNumbers::of(&runs),
                        paper: paper.cell(w, &plate.name).cloned(),
                    }
                })
                .collect();
            let both = |f: &dyn Fn(&CellNumbers) -> [Option<f64>; 2]| {
                mean(rows.iter().flat_map(|r| f(&r.ours)).flatten())
            };
            let total_average = Average {
                actions: both(&|c| [Some(c.actions.left), Some(c.actions.right)]),
                avg_distance_mm: both(&|c| [c.avg_distance_mm.left, c.avg_distance_mm.right]),
                avg_force_n: both(&|c| [c.avg_force_n.left, c.avg_force_n.right]),
            };
            let paper_total_average = paper.setting(w).map(|s| Average {
                actions: Some(s.total_average.actions),
                avg_distance_mm: Some(s.total_average.avg_distance_mm),
                avg_force_n: Some(s.total_average.avg_force_n),
            });
            Table2Setting {
                weights: w,
                rows,
                total_average,
                paper_total_average,
            }
        })
        .collect();
    Table2 {
        citation: paper.citation.clone(),
        runs_per_cell: design.table_runs,
        settings,
    }
}

/// One pulling action of Table III.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Action {
    pub arm: ArmId,
    pub distance_mm: f64,
    pub force_n: f64,
    /// Planning time of the action (s): initial grasps + init-goal pairs + motion.
    pub planning_s: f64,
    pub tilt_after_deg: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table3Plate {
    pub plate: String,
    pub run_id: String,
    pub reached: bool,
    pub final_tilt_deg: Option<f64>,
    pub regrips: usize,
    pub actions: Vec<Action>,
    pub paper: Vec<PaperAction>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table3 {
    pub citation: String,
    pub weights: [f64; 3],
    pub plates: Vec<Table3Plate>,
}

/// Table III: the actions of each plate's first ω = [1, 1, 1] run.
pub fn table3(design: &Design, records: &[RunRecord], paper: &PaperTables) -> Table3 {
    let w = TABLE_WEIGHTS[0];
    let plates = design
        .plates
        .iter()
        .filter_map(|plate| {
            let spec = design.table_cell(plate, w).into_iter().next()?;
            let r = records.iter().find(|r| r.spec.id == spec.id)?;
            Some(Table3Plate {
                plate: plate.name.clone(),
                run_id: spec.id,
                reached: r.succeeded(),
                final_tilt_deg: r.report.plate.final_tilt_deg,
                regrips: r
                    .report
                    .pulls
                    .iter()
                    .filter(|p| p.kind == PullKind::Regrip)
                    .count(),
                actions: pulls(r)
                    .map(|p| Action {
                        arm: p.arm,
                        distance_mm: p.distance_mm,
                        force_n: p.force_n,
                        planning_s: p.planning_s.total(),
                        tilt_after_deg: p.tilt_after_deg,
                    })
                    .collect(),
                paper: paper.table3.get(&plate.name).cloned().unwrap_or_default(),
            })
        })
        .collect();
    Table3 {
        citation: paper.citation.clone(),
        weights: w,
        plates,
    }
}

/// Mean planning time of each part of one arm's pulling actions (s).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PartTimes {
    pub pulls: usize,
    pub initial_grasps_s: Option<f64>,
    pub init_goal_s: Option<f64>,
    pub motion_s: Option<f64>,
    pub total_s: Option<f64>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table4Plate {
    pub plate: String,
    pub ours: PerArm<PartTimes>,
    pub paper: Option<PaperTimes>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Table4 {
    pub citation: String,
    pub weights: [f64; 3],
    pub plates: Vec<Table4Plate>,
    /// Mean planning time of a whole pulling action over every plate and arm (s), ours.
    pub mean_action_s: Option<f64>,
    /// The paper's range of a whole action's planning (sum of its three rows, per column).
    pub paper_action_range_s: Option<[f64; 2]>,
}

/// Table IV: over every ω = [1, 1, 1] run of each plate.
pub fn table4(design: &Design, records: &[RunRecord], paper: &PaperTables) -> Table4 {
    let w = TABLE_WEIGHTS[0];
    let mut all = Vec::new();
    let plates = design
        .plates
        .iter()
        .map(|plate: &Plate| {
            let ids: Vec<String> = design
                .table_cell(plate, w)
                .into_iter()
                .map(|s| s.id)
                .collect();
            let runs = find(records, &ids);
            let ours = per_arm(|arm| {
                let mine: Vec<&PullRecord> = runs
                    .iter()
                    .flat_map(|r| pulls(r))
                    .filter(|p| p.arm == arm)
                    .collect();
                all.extend(mine.iter().map(|p| p.planning_s.total()));
                let m = |f: fn(&PullRecord) -> f64| mean(mine.iter().map(|p| f(p)));
                PartTimes {
                    pulls: mine.len(),
                    initial_grasps_s: m(|p| p.planning_s.initial_grasps),
                    init_goal_s: m(|p| p.planning_s.init_goal),
                    motion_s: m(|p| p.planning_s.motion),
                    total_s: m(|p| p.planning_s.total()),
                }
            });
            Table4Plate {
                plate: plate.name.clone(),
                ours,
                paper: paper.table4.get(&plate.name).cloned(),
            }
        })
        .collect();
    let sums: Vec<f64> = paper
        .table4
        .values()
        .flat_map(|t| {
            [
                t.initial_grasps_s.right + t.init_goal_s.right + t.motion_s.right,
                t.initial_grasps_s.left + t.init_goal_s.left + t.motion_s.left,
            ]
        })
        .collect();
    let range = (!sums.is_empty()).then(|| {
        [
            sums.iter().copied().fold(f64::MAX, f64::min),
            sums.iter().copied().fold(f64::MIN, f64::max),
        ]
    });
    Table4 {
        citation: paper.citation.clone(),
        weights: w,
        plates,
        mean_action_s: mean(all),
        paper_action_range_s: range,
    }
}

// ---- Markdown ----

fn num(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "–".to_owned(), |v| format!("{v:.digits$}"))
}

fn pair(l: Option<f64>, r: Option<f64>, digits: usize) -> String {
    format!("({}, {})", num(l, digits), num(r, digits))
}

fn actions(l: f64, r: f64) -> String {
    let f = |x: f64| {
        if x.fract() == 0.0 {
            format!("{x:.0}")
        } else {
            format!("{x:.1}")
        }
    };
    format!("L{}, R{}", f(l), f(r))
}

pub fn table2_markdown(t: &Table2) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Table II — pulling actions under different weights\n\nOurs: the simulator, mean \
         over {} run(s) per cell (seeds from the first seed on); paper: the real robot. \
         Distances and forces are the mean per action of each arm (L, R). \"Reached\": runs \
         whose plate reached the threshold tilt.\n\nPaper: {}\n",
        t.runs_per_cell, t.citation
    );
    for set in &t.settings {
        let _ = writeln!(s, "### ω = {}\n", weights_label(set.weights));
        let _ = writeln!(
            s,
            "| Plate | # Actn. | paper | Avg. dist. (L, R) (mm) | paper | Forces (L, R) (N) | \
             paper | Reached |\n|---|---|---|---|---|---|---|---|"
        );
        for row in &set.rows {
            let o = &row.ours;
            let (pa, pd, pf) = row.paper.as_ref().map_or_else(
                || ("–".to_owned(), "–".to_owned(), "–".to_owned()),
                |p| {
                    (
                        actions(f64::from(p.actions[0]), f64::from(p.actions[1])),
                        pair(Some(p.avg_distance_mm[0]), Some(p.avg_distance_mm[1]), 2),
                        pair(Some(p.avg_force_n[0]), Some(p.avg_force_n[1]), 2),
                    )
                },
            );
            let _ = writeln!(
                s,
                "| {} | {} | {pa} | {} | {pd} | {} | {pf} | {}/{} |",
                row.plate,
                actions(o.actions.left, o.actions.right),
                pair(o.avg_distance_mm.left, o.avg_distance_mm.right, 2),
                pair(o.avg_force_n.left, o.avg_force_n.right, 2),
                row.reached,
                row.runs
            );
        }
        let a = &set.total_average;
        let p = set.paper_total_average.as_ref();
        let _ = writeln!(
            s,
            "| **Total average** | {} | {} | {} | {} | {} | {} | |\n",
            num(a.actions, 2),
            num(p.and_then(|p| p.actions), 2),
            num(a.avg_distance_mm, 2),
            num(p.and_then(|p| p.avg_distance_mm), 2),
            num(a.avg_force_n, 2),
            num(p.and_then(|p| p.avg_force_n), 2),
        );
    }
    s
}

fn arm_name(a: ArmId) -> &'static str {
    match a {
        ArmId::Left => "Lft",
        ArmId::Right => "Rgt",
    }
}

pub fn table3_markdown(t: &Table3) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Table III — every pulling action with ω = {}\n\nOurs: each plate's first run; \
         time = planning time of the action. Paper: the real robot, time as its Table III.\n\n\
         Paper: {}\n",
        weights_label(t.weights),
        t.citation
    );
    for p in &t.plates {
        let n = p.actions.len().max(p.paper.len());
        let outcome = if p.reached {
            "reached the threshold"
        } else {
            "did not reach the threshold"
        };
        let _ = writeln!(
            s,
            "### {} (run `{}`: {outcome}, final tilt {}°, {} regrip(s))\n",
            p.plate,
            p.run_id,
            num(p.final_tilt_deg, 1),
            p.regrips
        );
        let mut header = "| Item |".to_owned();
        let mut rule = "|---|".to_owned();
        for i in 1..=n {
            let _ = write!(header, " {i} |");
            rule.push_str("---|");
        }
        let _ = writeln!(s, "{header}\n{rule}");
        let row = |name: &str, cell: &dyn Fn(usize) -> Option<String>| {
            let mut r = format!("| {name} |");
            for i in 0..n {
                let _ = write!(r, " {} |", cell(i).unwrap_or_else(|| "–".into()));
            }
            r
        };
        let ours = |i: usize| p.actions.get(i);
        let paper = |i: usize| p.paper.get(i);
        let lines = [
            row("Actn. arm", &|i| ours(i).map(|a| arm_name(a.arm).into())),
            row("paper", &|i| {
                paper(i).map(|a| if a.arm == "left" { "Lft" } else { "Rgt" }.into())
            }),
            row("Distance (mm)", &|i| {
                ours(i).map(|a| format!("{:.2}", a.distance_mm))
            }),
            row("paper", &|i| {
                paper(i).map(|a| format!("{:.2}", a.distance_mm))
            }),
            row("Force (N)", &|i| {
                ours(i).map(|a| format!("{:.2}", a.force_n))
            }),
            row("paper", &|i| paper(i).map(|a| format!("{:.2}", a.force_n))),
            row("Time (s)", &|i| {
                ours(i).map(|a| format!("{:.3}", a.planning_s))
            }),
            row("paper", &|i| paper(i).map(|a| format!("{:.2}", a.time_s))),
            row("Tilt after (°)", &|i| {
                ours(i).map(|a| num(a.tilt_after_deg, 1))
            }),
        ];
        for l in lines {
            let _ = writeln!(s, "{l}");
        }
        s.push('\n');
    }
    s
}

pub fn table4_markdown(t: &Table4) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "## Table IV — planning time of each part of a pulling action (ω = {})\n\nOurs: mean \
         wall-clock planning time per action over the plate's runs (this machine, one \
         thread per run); paper: Python on an i9-9900K. Mean whole action, ours: {} s; \
         paper: {} s.\n\nPaper: {}\n",
        weights_label(t.weights),
        num(t.mean_action_s, 4),
        t.paper_action_range_s
            .map_or_else(|| "–".into(), |[a, b]| format!("{a:.2}–{b:.2}")),
        t.citation
    );
    let mut header = "| Item |".to_owned();
    let mut rule = "|---|".to_owned();
    for p in &t.plates {
        for arm in ["Rgt", "Lft"] {
            let _ = write!(header, " {} {arm} | paper |", p.plate);
            rule.push_str("---|---|");
        }
    }
    let _ = writeln!(s, "{header}\n{rule}");
    type Part = (fn(&PartTimes) -> Option<f64>, fn(&PaperTimes) -> [f64; 2]);
    let rows: [(&str, Part); 4] = [
        (
            "Initial grasps (s)",
            (
                |o| o.initial_grasps_s,
                |p| [p.initial_grasps_s.right, p.initial_grasps_s.left],
            ),
        ),
        (
            "Init-goal pairs (s)",
            (
                |o| o.init_goal_s,
                |p| [p.init_goal_s.right, p.init_goal_s.left],
            ),
        ),
        (
            "QP + RRT (s)",
            (|o| o.motion_s, |p| [p.motion_s.right, p.motion_s.left]),
        ),
        (
            "Whole action (s)",
            (
                |o| o.total_s,
                |p| {
                    [
                        p.initial_grasps_s.right + p.init_goal_s.right + p.motion_s.right,
                        p.initial_grasps_s.left + p.init_goal_s.left + p.motion_s.left,
                    ]
                },
            ),
        ),
    ];
    for (name, (ours, paper)) in rows {
        let mut r = format!("| {name} |");
        for p in &t.plates {
            let theirs = p.paper.as_ref().map(paper);
            for (k, o) in [&p.ours.right, &p.ours.left].into_iter().enumerate() {
                let _ = write!(
                    r,
                    " {} | {} |",
                    num(ours(o), 4),
                    num(theirs.map(|t| t[k]), 2)
                );
            }
        }
        let _ = writeln!(s, "{r}");
    }
    let mut r = "| Pulls measured |".to_owned();
    for p in &t.plates {
        let _ = write!(r, " {} | | {} | |", p.ours.right.pulls, p.ours.left.pulls);
    }
    let _ = writeln!(s, "{r}");
    s
}
