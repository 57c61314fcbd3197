//! `hoist experiment paper`: the paper's §V experiments in the simulator (Hayakawa et al.,
//! Tables II–IV, Figs. 8–10 and 12–14), with the paper's numbers beside ours.
//!
//! - Table II: every plate × the four weight settings ω; each cell is one or more seeded runs
//!   of the lifting tree ([`design`]). Table III: the actions of each plate's first ω = \[1,1,1\]
//!   run. Table IV: the planning time of each part of a pulling action over the ω = \[1,1,1\]
//!   runs. Markdown and JSON ([`tables`]); the paper's numbers come from the data file
//!   `paper_tables.yaml` ([`paper`]).
//! - Figs. 8–10: the goals every pulling action chose over `figure_runs` runs per weight
//!   setting, with and without an obstacle at the centre ([`goals`], plotted by
//!   [`crate::plots::goals_svg`]).
//! - Figs. 12–14: the tumbling planner's trajectories with and without its constraints and with
//!   other parameters, planned offline as the paper does ([`tumbling`]).
//!
//! Runs are independent and seeded, spread over `jobs` threads ([`runner`]); every run's report
//! is kept in `DIR/runs/`. This module decides what to run and writes the files; it does not
//! plan or simulate anything itself.

pub mod design;
pub mod goals;
pub mod paper;
pub mod runner;
pub mod sweep;
pub mod tables;
pub mod tumbling;

use std::path::{Path, PathBuf};
use std::time::Instant;

use hoist_robot::ArmId;
use hoist_skills::lifting::GoalRegion;
use serde::Serialize;

use crate::plots::{self, BoxMm, GoalPlot, GridPanel};
use crate::scenario::{self, Scenario};
use design::{Design, GOAL_FIGURES, RunSpec};
use goals::GoalDistribution;
use paper::PaperTables;
use runner::{RunRecord, RunSettings};
use tables::{Table2, Table3, Table4};
use tumbling::{AblationFigure, FigureSummary, TumblePlate};

/// Everything `hoist experiment paper` was asked for.
#[derive(Clone, Debug)]
pub struct PaperConfig {
    pub out: PathBuf,
    pub design: Design,
    pub run: RunSettings,
}

/// Why the experiment could not run or write its files (exit 2).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ExperimentError(pub String);

/// What the experiment produced.
pub struct PaperResult {
    pub records: Vec<RunRecord>,
    pub table2: Table2,
    pub table3: Table3,
    pub table4: Table4,
    pub goals: Vec<GoalDistribution>,
    pub tumbling: Vec<FigureSummary>,
    /// Every file written, in order.
    pub files: Vec<PathBuf>,
    pub wall_s: f64,
}

impl PaperResult {
    pub fn failed_runs(&self) -> usize {
        self.records.iter().filter(|r| !r.succeeded()).count()
    }
}

/// A run's entry in `experiment.json`.
#[derive(Serialize)]
struct RunEntry<'a> {
    #[serde(flatten)]
    spec: &'a RunSpec,
    status: &'static str,
    failure: Option<String>,
    actions: [u32; 2],
    final_tilt_deg: Option<f64>,
    max_hand_force_n: Option<f64>,
    sim_time_s: f64,
    wall_s: f64,
    report: String,
}

#[derive(Serialize)]
struct ExperimentIndex<'a> {
    citation: &'a str,
    tree: String,
    overrides: &'a [String],
    jobs: usize,
    design: &'a Design,
    wall_s: f64,
    runs: Vec<RunEntry<'a>>,
    files: Vec<String>,
}

struct Writer<'a> {
    out: &'a Path,
    files: Vec<PathBuf>,
}

impl Writer<'_> {
    fn text(&mut self, name: &str, text: &str) -> Result<(), ExperimentError> {
        let path = self.out.join(name);
        std::fs::write(&path, text)
            .map_err(|e| ExperimentError(format!("cannot write {}: {e}", path.display())))?;
        self.files.push(path);
        Ok(())
    }

    fn json(&mut self, name: &str, value: &impl Serialize) -> Result<(), ExperimentError> {
        let text = serde_json::to_string_pretty(value)
            .map_err(|e| ExperimentError(format!("cannot serialise {name}: {e}")))?;
        self.text(name, &(text + "\n"))
    }

    fn svg(
        &mut self,
        name: &str,
        svg: Result<String, plots::PlotError>,
    ) -> Result<(), ExperimentError> {
        let path = self.out.join(name);
        svg.and_then(|s| plots::write_svg(&s, &path))
            .map_err(|e| ExperimentError(format!("{name}: {e}")))?;
        self.files.push(path);
        Ok(())
    }
}

/// Load every scenario the runs use, with the shared overrides (and the obstacle for the
/// figure plate), so bad input stops the experiment before any run.
fn check_inputs(config: &PaperConfig) -> Result<Vec<(String, Scenario)>, ExperimentError> {
    let d = &config.design;
    let mut problems = Vec::new();
    if !config.run.tree.is_file() {
        problems.push(format!("{}: no such tree file", config.run.tree.display()));
    }
    let mut loaded = Vec::new();
    let plates = d.plates.iter().chain(std::iter::once(&d.figure_plate));
    for plate in plates {
        if loaded.iter().any(|(n, _)| n == &plate.name) {
            continue;
        }
        match scenario::load(&plate.scenario, &config.run.overrides) {
            Ok(s) => loaded.push((plate.name.clone(), s)),
            Err(e) => problems.push(e.to_string()),
        }
    }
    let mut with_obstacle = config.run.overrides.clone();
    with_obstacle.push(d.obstacle.assignment());
    if let Err(e) = scenario::load(&d.figure_plate.scenario, &with_obstacle) {
        problems.push(format!("the obstacle of Fig. 10b: {e}"));
    }
    if problems.is_empty() {
        Ok(loaded)
    } else {
        Err(ExperimentError(problems.join("\n")))
    }
}

fn goal_plot(dist: &GoalDistribution, figure_scenario: &Scenario) -> GoalPlot {
    let layout = figure_scenario.layout();
    let mm = |p: nalgebra::Point3<f64>| [p.x * 1e3, p.y * 1e3, p.z * 1e3];
    GoalPlot {
        title: dist.title(),
        goals: dist.goals.iter().map(|g| (g.arm, g.goal_mm)).collect(),
        guide_mm: mm(layout.guide_sheave),
        regions: ArmId::BOTH
            .iter()
            .map(|&arm| {
                let r = GoalRegion::for_arm(layout, arm);
                (
                    arm,
                    BoxMm {
                        min: mm(r.min),
                        max: mm(r.max),
                    },
                )
            })
            .collect(),
        obstacles: dist
            .obstacle
            .iter()
            .map(|o| BoxMm {
                min: [0, 1, 2].map(|i| o.center_mm[i] - o.size_mm[i] / 2.0),
                max: [0, 1, 2].map(|i| o.center_mm[i] + o.size_mm[i] / 2.0),
            })
            .collect(),
    }
}

fn tumble_grid(fig: &AblationFigure) -> Result<String, plots::PlotError> {
    let rows: Vec<(String, Vec<GridPanel<'_>>)> = fig
        .rows
        .iter()
        .map(|(name, panels)| {
            let cells = panels
                .iter()
                .map(|p| {
                    let s = &p.summary;
                    let caption = match (s.max_step_mm, s.max_push_force_n) {
                        (Some(step), Some(push)) => format!(
                            "({}) {}, {}: max step {step:.0} mm, push ≤ {push:.1} N",
                            s.label, s.plate, s.description
                        ),
                        _ => format!("({}) {}, {}", s.label, s.plate, s.description),
                    };
                    GridPanel {
                        caption,
                        plan: p
                            .plan
                            .as_ref()
                            .ok_or_else(|| s.error.clone().unwrap_or_default()),
                    }
                })
                .collect();
            (name.clone(), cells)
        })
        .collect();
    plots::tumble_grid_svg(fig.title, &rows)
}

/// Run the experiment and write its files into `config.out`.
pub fn run_paper(config: &PaperConfig) -> Result<PaperResult, ExperimentError> {
    let began = Instant::now();
    let paper = PaperTables::load().map_err(ExperimentError)?;
    let scenarios = check_inputs(config)?;
    let scenario_of = |name: &str| {
        scenarios
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, s)| s)
            .ok_or_else(|| ExperimentError(format!("no scenario for plate {name}")))
    };
    let out = &config.out;
    std::fs::create_dir_all(out)
        .map_err(|e| ExperimentError(format!("cannot create {}: {e}", out.display())))?;
    let design = &config.design;

    // The tumbling ablations first: they take milliseconds and need no simulator.
    let plates: Vec<TumblePlate> = design
        .plates
        .iter()
        .map(|p| {
            TumblePlate::from_scenario(&p.name, scenario_of(&p.name)?).map_err(ExperimentError)
        })
        .collect::<Result<_, _>>()?;
    let ablations = tumbling::ablations(&plates);

    let specs = design.runs();
    let records = runner::run_all(&config.run, &specs).map_err(ExperimentError)?;
    if let Some(bad) = records
        .iter()
        .find(|r| r.outcome == crate::exit::Outcome::BadInput)
    {
        return Err(ExperimentError(format!(
            "run {} could not start: {}",
            bad.spec.id,
            bad.message.as_deref().unwrap_or("bad input")
        )));
    }

    let mut w = Writer {
        out,
        files: Vec::new(),
    };
    let table2 = tables::table2(design, &records, &paper);
    let table3 = tables::table3(design, &records, &paper);
    let table4 = tables::table4(design, &records, &paper);
    let (md2, md3, md4) = (
        tables::table2_markdown(&table2),
        tables::table3_markdown(&table3),
        tables::table4_markdown(&table4),
    );
    w.text("table2.md", &md2)?;
    w.json("table2.json", &table2)?;
    w.text("table3.md", &md3)?;
    w.json("table3.json", &table3)?;
    w.text("table4.md", &md4)?;
    w.json("table4.json", &table4)?;

    let figure_scenario = scenario_of(&design.figure_plate.name)?;
    let goals: Vec<GoalDistribution> = GOAL_FIGURES
        .iter()
        .map(|f| goals::distribution(design, f, &records, figure_scenario.layout()))
        .collect();
    let mut figure_links = Vec::new();
    for g in &goals {
        let name = format!("{}.svg", g.file_stem());
        w.svg(&name, plots::goals_svg(&goal_plot(g, figure_scenario)))?;
        figure_links.push((g.title(), name));
    }
    let goals_md = goals::goals_markdown(&goals);
    w.text("goals.md", &goals_md)?;
    w.json("goals.json", &goals)?;

    let tumbling: Vec<FigureSummary> = ablations.iter().map(|f| f.summary()).collect();
    for f in &ablations {
        let name = format!("{}.svg", f.file_stem);
        w.svg(&name, tumble_grid(f))?;
        figure_links.push((f.title.to_owned(), name));
    }
    let tumbling_md = tumbling::tumbling_markdown(&tumbling);
    w.text("tumbling.md", &tumbling_md)?;
    w.json("tumbling.json", &tumbling)?;

    let wall_s = began.elapsed().as_secs_f64();
    let failed = records.iter().filter(|r| !r.succeeded()).count();
    let mut report = format!(
        "# The paper's experiments in the simulator\n\n`hoist experiment paper`: {} runs of \
         `{}` ({} did not reach the threshold), {} jobs, {:.1} s wall. Paper: {}\n\n## \
         Figures\n\n",
        records.len(),
        config.run.tree.display(),
        failed,
        config.run.jobs,
        wall_s,
        paper.citation
    );
    for (title, file) in &figure_links {
        report.push_str(&format!("- [{title}]({file})\n"));
    }
    for part in [&md2, &md3, &md4, &goals_md, &tumbling_md] {
        report.push('\n');
        report.push_str(part);
    }
    w.text("report.md", &report)?;

    let entries = records
        .iter()
        .map(|r| RunEntry {
            spec: &r.spec,
            status: if r.succeeded() { "success" } else { "failure" },
            failure: r
                .report
                .failure
                .as_ref()
                .map(|f| format!("{}: {}", f.node, f.reason)),
            actions: [
                r.report.summary.actions.left,
                r.report.summary.actions.right,
            ],
            final_tilt_deg: r.report.plate.final_tilt_deg,
            max_hand_force_n: r.report.summary.max_hand_force_n,
            sim_time_s: r.report.summary.sim_time_s,
            wall_s: r.wall_s,
            report: runner::relative(&r.report_file, out),
        })
        .collect();
    let mut files: Vec<String> = w.files.iter().map(|f| runner::relative(f, out)).collect();
    files.push("experiment.json".into());
    let index = ExperimentIndex {
        citation: &paper.citation,
        tree: config.run.tree.display().to_string(),
        overrides: &config.run.overrides,
        jobs: config.run.jobs,
        design,
        wall_s,
        runs: entries,
        files,
    };
    w.json("experiment.json", &index)?;

    Ok(PaperResult {
        records,
        table2,
        table3,
        table4,
        goals,
        tumbling,
        files: w.files,
        wall_s,
    })
}
