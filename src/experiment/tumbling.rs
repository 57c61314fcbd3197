//! The tumbling ablations of Figs. 12–14, planned offline with the tumbling planner
//! ([`hoist_skills::tumbling::optimiser`]) as the paper does: one column per plate (its scenario's model,
//! placement and threshold tilt as the start), one row per variant of the constraints or the
//! parameters.
//!
//! - Fig. 12: (a) both trajectory constraints, (b) speed only, (c) direction only, (d) neither;
//!   v_max = 30 mm/s and γ = 20° where used.
//! - Fig. 13: (a, b) v_max changed with γ = 20° — 45/50/60 mm/s and 60/70/75 mm/s for the
//!   paper's three plates; (c, d) γ changed — 40/30/40° and 60/50/60° with v_max 30/30/45 mm/s.
//!   The paper's figure caption swaps the two halves; its text (followed here) gives the values.
//! - Fig. 14: (a) μ1 = 0.05, (b) μ1 = 0.6, (c) the centre of mass at r_g2 (a quarter of the
//!   height), (d) the hook at r_h2 (top right).
//!
//! A plate other than the paper's three (acrylic, stainless, plywood, in that column order)
//! takes the first column's values of Fig. 13.

use std::time::Instant;

use hoist_skills::support::{ComPosition, HookCorner, PlateModel};
use hoist_skills::tumbling::optimiser::{TumblePlan, TumblePlanner, TumbleSettings, TumbleSite};
use serde::Serialize;

use crate::run::{plate_knowledge, plate_model};
use crate::scenario::Scenario;

/// A plate column: its name, model, site and start tilt (rad).
#[derive(Clone, Debug)]
pub struct TumblePlate {
    pub name: String,
    pub model: PlateModel,
    pub site: TumbleSite,
    pub start_tilt: f64,
    /// The scenario's planner settings for tumbling.
    pub settings: TumbleSettings,
}

impl TumblePlate {
    /// The plate of a loaded scenario, where the simulator would place it.
    pub fn from_scenario(name: &str, s: &Scenario) -> Result<TumblePlate, String> {
        let layout = s.layout();
        let known = plate_knowledge(&s.sim.plate, layout, None);
        let site = TumbleSite::new(known.pivot_mid, known.toward_hook, layout.pulley_pin)
            .map_err(|e| format!("{name}: {e}"))?;
        let p = &s.planner;
        let settings = TumbleSettings {
            tilt_step: p.tilt_step_deg.to_radians(),
            weights: p.tumble_weights,
            push_force_max: p.push_force_max_n,
            v_max: p.v_max_mm_s * 1e-3,
            gamma: p.gamma_deg.to_radians(),
            // The experiment runs its plans in parallel already.
            threads: 1,
            ..TumbleSettings::default()
        };
        Ok(TumblePlate {
            name: name.to_owned(),
            model: plate_model(&s.sim.plate),
            site,
            start_tilt: p.threshold_deg.to_radians(),
            settings,
        })
    }

    /// The paper's column of this plate (0, 1, 2).
    fn paper_column(&self) -> usize {
        match self.name.as_str() {
            "stainless" => 1,
            "plywood" => 2,
            _ => 0,
        }
    }
}

/// What a panel changes from the plate's own settings.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Variant {
    pub speed: bool,
    pub direction: bool,
    pub v_max_mm_s: f64,
    pub gamma_deg: f64,
    /// μ1, if changed.
    pub mu_finger: Option<f64>,
    pub com_quarter: bool,
    pub hook_top_right: bool,
}

impl Variant {
    const BASE: Variant = Variant {
        speed: true,
        direction: true,
        v_max_mm_s: 30.0,
        gamma_deg: 20.0,
        mu_finger: None,
        com_quarter: false,
        hook_top_right: false,
    };

    fn describe(&self) -> String {
        let mut parts = Vec::new();
        match (self.speed, self.direction) {
            (true, true) => {}
            (true, false) => parts.push("speed only".to_owned()),
            (false, true) => parts.push("direction only".to_owned()),
            (false, false) => parts.push("no trajectory constraint".to_owned()),
        }
        if self.speed {
            parts.push(format!("v_max {} mm/s", self.v_max_mm_s));
        }
        if self.direction {
            parts.push(format!("γ {}°", self.gamma_deg));
        }
        if let Some(mu) = self.mu_finger {
            parts.push(format!("μ1 {mu}"));
        }
        if self.com_quarter {
            parts.push("com r_g2".into());
        }
        if self.hook_top_right {
            parts.push("hook r_h2".into());
        }
        parts.join(", ")
    }
}

/// One panel's numbers (what the paper reads off its figures).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PanelSummary {
    /// `a.1`, `b.3`, ...
    pub label: String,
    pub plate: String,
    pub variant: Variant,
    pub description: String,
    /// Why the planner found no plan (`null` when it did).
    pub error: Option<String>,
    pub instants: usize,
    /// Largest distance between consecutive pushing points (mm).
    pub max_step_mm: Option<f64>,
    /// Largest and mean turn of the push direction between steps (deg).
    pub max_turn_deg: Option<f64>,
    pub mean_turn_deg: Option<f64>,
    /// Times the pushing point reverses its direction along the face (oscillation).
    pub reversals: usize,
    /// Where the push starts on the face and where it is on average in the second half of the
    /// push (mm from the pivot edge along the face): the paper's "biased downward / upward".
    pub start_face_u_mm: Option<f64>,
    pub second_half_face_u_mm: Option<f64>,
    pub max_push_force_n: Option<f64>,
    pub total_cost: Option<f64>,
    pub planning_s: f64,
}

/// One panel: its summary and the plan, if there is one.
pub struct Panel {
    pub summary: PanelSummary,
    pub plan: Option<TumblePlan>,
}

/// One figure: rows of panels, one per plate.
pub struct AblationFigure {
    pub figure: &'static str,
    pub title: &'static str,
    pub file_stem: &'static str,
    /// Each row: its description and its panels (one per plate).
    pub rows: Vec<(String, Vec<Panel>)>,
}

fn plan(plate: &TumblePlate, v: &Variant, label: String) -> Panel {
    let mut model = plate.model.clone();
    if let Some(mu) = v.mu_finger {
        model.mu_finger = mu;
    }
    if v.com_quarter {
        model.com = ComPosition::Quarter;
    }
    if v.hook_top_right {
        model.hook = HookCorner::TopRight;
    }
    let settings = TumbleSettings {
        enforce_speed: v.speed,
        enforce_direction: v.direction,
        v_max: v.v_max_mm_s * 1e-3,
        gamma: v.gamma_deg.to_radians(),
        ..plate.settings.clone()
    };
    let began = Instant::now();
    let result = TumblePlanner::new(settings)
        .and_then(|mut p| p.plan(&model, &plate.site, plate.start_tilt))
        .map_err(|e| e.to_string());
    let planning_s = began.elapsed().as_secs_f64();
    let (plan, error) = match result {
        Ok(p) => (Some(p), None),
        Err(e) => (None, Some(e)),
    };
    let summary = summarise(plate, v, label, plan.as_ref(), error, planning_s);
    Panel { summary, plan }
}

fn summarise(
    plate: &TumblePlate,
    v: &Variant,
    label: String,
    plan: Option<&TumblePlan>,
    error: Option<String>,
    planning_s: f64,
) -> PanelSummary {
    let fold_max = |xs: &[f64]| xs.iter().copied().reduce(f64::max);
    let steps = plan.map(|p| p.step_lengths()).unwrap_or_default();
    let turns = plan.map(|p| p.turns()).unwrap_or_default();
    let us: Vec<f64> = plan
        .map(|p| p.instants.iter().map(|i| i.face_u * 1e3).collect())
        .unwrap_or_default();
    let reversals = us
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| d.abs() > 1e-9)
        .collect::<Vec<_>>()
        .windows(2)
        .filter(|d| d[0].signum() != d[1].signum())
        .count();
    let half = &us[us.len() / 2..];
    PanelSummary {
        label,
        plate: plate.name.clone(),
        variant: *v,
        description: v.describe(),
        error,
        instants: plan.map_or(0, |p| p.instants.len()),
        max_step_mm: fold_max(&steps).map(|x| x * 1e3),
        max_turn_deg: fold_max(&turns).map(f64::to_degrees),
        mean_turn_deg: (!turns.is_empty())
            .then(|| turns.iter().sum::<f64>() / turns.len() as f64)
            .map(f64::to_degrees),
        reversals,
        start_face_u_mm: us.first().copied(),
        second_half_face_u_mm: (!half.is_empty())
            .then(|| half.iter().sum::<f64>() / half.len() as f64),
        max_push_force_n: plan.map(|p| p.max_push_force),
        total_cost: plan.map(|p| p.total_cost),
        planning_s,
    }
}

/// A row: its description and the variant for each paper column.
type Row = (&'static str, [Variant; 3]);

fn same(v: Variant) -> [Variant; 3] {
    [v; 3]
}

fn v_max(values: [f64; 3]) -> [Variant; 3] {
    values.map(|x| Variant {
        v_max_mm_s: x,
        ..Variant::BASE
    })
}

fn gamma(values: [f64; 3], v_maxes: [f64; 3]) -> [Variant; 3] {
    [0, 1, 2].map(|i| Variant {
        gamma_deg: values[i],
        v_max_mm_s: v_maxes[i],
        ..Variant::BASE
    })
}

fn figure_rows(figure: &str) -> Vec<Row> {
    let b = Variant::BASE;
    match figure {
        "12" => vec![
            ("(a) both constraints", same(b)),
            (
                "(b) speed constraint only",
                same(Variant {
                    direction: false,
                    ..b
                }),
            ),
            (
                "(c) direction constraint only",
                same(Variant { speed: false, ..b }),
            ),
            (
                "(d) neither constraint",
                same(Variant {
                    speed: false,
                    direction: false,
                    ..b
                }),
            ),
        ],
        "13" => vec![
            ("(a) v_max raised, γ 20°", v_max([45.0, 50.0, 60.0])),
            ("(b) v_max raised more, γ 20°", v_max([60.0, 70.0, 75.0])),
            (
                "(c) γ raised",
                gamma([40.0, 30.0, 40.0], [30.0, 30.0, 45.0]),
            ),
            (
                "(d) γ raised more",
                gamma([60.0, 50.0, 60.0], [30.0, 30.0, 45.0]),
            ),
        ],
        _ => vec![
            (
                "(a) μ1 = 0.05",
                same(Variant {
                    mu_finger: Some(0.05),
                    ..b
                }),
            ),
            (
                "(b) μ1 = 0.6",
                same(Variant {
                    mu_finger: Some(0.6),
                    ..b
                }),
            ),
            (
                "(c) centre of mass r_g2",
                same(Variant {
                    com_quarter: true,
                    ..b
                }),
            ),
            (
                "(d) hook r_h2",
                same(Variant {
                    hook_top_right: true,
                    ..b
                }),
            ),
        ],
    }
}

/// Figs. 12, 13 and 14 for `plates`.
pub fn ablations(plates: &[TumblePlate]) -> Vec<AblationFigure> {
    let figs = [
        (
            "12",
            "Fig. 12: necessity of the trajectory constraints",
            "fig12_tumble_constraints",
        ),
        (
            "13",
            "Fig. 13: influence of v_max and γ",
            "fig13_tumble_vmax_gamma",
        ),
        (
            "14",
            "Fig. 14: friction μ1, centre of mass and hook position",
            "fig14_tumble_mu_com_hook",
        ),
    ];
    figs.into_iter()
        .map(|(figure, title, file_stem)| {
            let rows = figure_rows(figure)
                .into_iter()
                .enumerate()
                .map(|(r, (name, variants))| {
                    let row = (b'a' + r as u8) as char;
                    let panels = plates
                        .iter()
                        .enumerate()
                        .map(|(c, plate)| {
                            let v = variants[plate.paper_column()];
                            plan(plate, &v, format!("{row}.{}", c + 1))
                        })
                        .collect();
                    (name.to_owned(), panels)
                })
                .collect();
            AblationFigure {
                figure,
                title,
                file_stem,
                rows,
            }
        })
        .collect()
}

/// The summaries of every panel, for JSON.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FigureSummary {
    pub figure: String,
    pub title: String,
    pub file: String,
    pub rows: Vec<RowSummary>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RowSummary {
    pub row: String,
    pub panels: Vec<PanelSummary>,
}

impl AblationFigure {
    pub fn summary(&self) -> FigureSummary {
        FigureSummary {
            figure: self.figure.to_owned(),
            title: self.title.to_owned(),
            file: format!("{}.svg", self.file_stem),
            rows: self
                .rows
                .iter()
                .map(|(row, panels)| RowSummary {
                    row: row.clone(),
                    panels: panels.iter().map(|p| p.summary.clone()).collect(),
                })
                .collect(),
        }
    }
}

fn num(x: Option<f64>, digits: usize) -> String {
    x.map_or_else(|| "–".to_owned(), |v| format!("{v:.digits$}"))
}

/// The panels' numbers as Markdown.
pub fn tumbling_markdown(figs: &[FigureSummary]) -> String {
    use std::fmt::Write as _;
    let mut s = String::from(
        "## Figs. 12–14 — tumbling ablations (planner only)\n\nPer panel: the largest step \
         between pushing points, the largest and mean turn of the push direction, reversals of \
         the pushing point along the face (oscillation), where the push starts and where it \
         stays in the second half (mm from the pivot edge along the face), and the largest \
         fingertip force.\n",
    );
    for f in figs {
        let _ = writeln!(
            s,
            "\n### {} ([{}]({}))\n\n| Panel | Plate | Variant | Instants | Max step (mm) | Max turn (°) | Mean turn (°) | Reversals | Start u (mm) | 2nd-half u (mm) | Max push (N) |\n|---|---|---|---|---|---|---|---|---|---|---|",
            f.title, f.file, f.file
        );
        for r in &f.rows {
            for p in &r.panels {
                if let Some(e) = &p.error {
                    let _ = writeln!(
                        s,
                        "| {} | {} | {} | no plan: {} | | | | | | | |",
                        p.label,
                        p.plate,
                        p.description,
                        e.replace('|', "/")
                    );
                    continue;
                }
                let _ = writeln!(
                    s,
                    "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
                    p.label,
                    p.plate,
                    p.description,
                    p.instants,
                    num(p.max_step_mm, 1),
                    num(p.max_turn_deg, 1),
                    num(p.mean_turn_deg, 1),
                    p.reversals,
                    num(p.start_face_u_mm, 0),
                    num(p.second_half_face_u_mm, 0),
                    num(p.max_push_force_n, 2)
                );
            }
        }
    }
    s
}
