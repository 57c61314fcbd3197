//! A tumbling trajectory in the style of the paper's Figs. 12–14: the plate's outline at every
//! instant in the tumbling plane, the pushing points joined in time order, and the forces of
//! the rope-held state drawn as arrows to one scale — F1 (fingertip) ending at the pushing
//! point, T (rope) starting at the hook, F0 (table) ending at each touching edge — plus the
//! fingertip force of the loosened state, the push that alone holds the plate.

use std::path::Path;

use hoist_skills::tumbling::optimiser::{ContactEdge, PlatePose, TumblePlan};
use nalgebra::Vector2;
use plotters::prelude::*;

use super::PlotError;

/// Forces smaller than this (N) get no arrow: a zero-length arrow has no direction.
pub const ARROW_MIN_N: f64 = 0.05;

/// Colours of the plot's elements; each kind has its own, so a reader (or a test) can tell
/// them apart in the SVG.
#[derive(Clone, Copy, Debug)]
pub struct TumbleStyle {
    pub outline: RGBColor,
    pub push: RGBColor,
    pub loosened_push: RGBColor,
    pub tension: RGBColor,
    pub table: RGBColor,
}

impl TumbleStyle {
    pub const DEFAULT: TumbleStyle = TumbleStyle {
        outline: RGBColor(110, 110, 110),
        push: RGBColor(200, 30, 30),
        loosened_push: RGBColor(240, 150, 20),
        tension: RGBColor(30, 80, 200),
        table: RGBColor(20, 140, 60),
    };
}

/// An arrow from `tail` to `tip` (plane, mm) as one polyline: shaft, then both barbs.
fn arrow(tail: Vector2<f64>, tip: Vector2<f64>, head_mm: f64) -> Vec<(f64, f64)> {
    let d = tip - tail;
    let len = d.norm();
    let back = -d / len * head_mm.min(0.4 * len);
    let side = Vector2::new(-back.y, back.x) * 0.5;
    let (b1, b2) = (tip + back + side, tip + back - side);
    [tail, tip, b1, tip, b2]
        .iter()
        .map(|p| (p.x, p.y))
        .collect()
}

/// What a plot of one plan draws, in plane millimetres.
struct Scene {
    outlines: Vec<Vec<(f64, f64)>>,
    arrows: Vec<(Vec<(f64, f64)>, RGBColor)>,
    points: Vec<(f64, f64)>,
    /// x0, x1, y0, y1 around everything drawn, padded.
    bounds: (f64, f64, f64, f64),
    /// Millimetres per newton of the arrows.
    scale: f64,
}

fn scene(plan: &TumblePlan) -> Scene {
    let style = TumbleStyle::DEFAULT;
    let plate = &plan.plate;
    let mm = |v: Vector2<f64>| v * 1e3;
    let poses: Vec<PlatePose> = plan
        .instants
        .iter()
        .map(|p| PlatePose::new(plate, p.tilt))
        .collect();
    let outlines: Vec<Vec<(f64, f64)>> = poses
        .iter()
        .map(|pose| {
            let corners = pose.outline(plate).map(mm);
            corners
                .iter()
                .chain(std::iter::once(&corners[0]))
                .map(|c| (c.x, c.y))
                .collect()
        })
        .collect();

    // One scale for every force: the largest spans a third of the plate's height.
    let largest = plan
        .instants
        .iter()
        .flat_map(|p| {
            let loose = p.loosened.as_ref().map_or(0.0, |s| s.f1.norm());
            [p.held.f1.norm(), loose, p.held.tension, p.held.f0().norm()]
        })
        .fold(ARROW_MIN_N, f64::max);
    let scale = plate.h * 1e3 / 3.0 / largest; // mm per N
    let head = plate.h * 1e3 / 40.0;
    let mut arrows: Vec<(Vec<(f64, f64)>, RGBColor)> = Vec::new();
    for (p, pose) in plan.instants.iter().zip(&poses) {
        let state = &p.held;
        let point = mm(p.point_plane);
        if state.f1.norm() >= ARROW_MIN_N {
            arrows.push((arrow(point - state.f1 * scale, point, head), style.push));
        }
        if let Some(loose) = p.loosened.as_ref().filter(|s| s.f1.norm() >= ARROW_MIN_N) {
            arrows.push((
                arrow(point - loose.f1 * scale, point, head),
                style.loosened_push,
            ));
        }
        if state.tension >= ARROW_MIN_N {
            let hook = mm(p.hook_plane);
            arrows.push((
                arrow(hook, hook + state.tension_force() * scale, head),
                style.tension,
            ));
        }
        let edges = [(pose.first_edge(), 0), (pose.second_edge(), 1)];
        for (edge, k) in edges {
            let touching = match p.contact {
                ContactEdge::First => k == 0,
                ContactEdge::Both => true,
                ContactEdge::Second => k == 1,
            };
            let f0 = state.f0_edges[k];
            if touching && f0.norm() >= ARROW_MIN_N {
                let at = mm(edge);
                arrows.push((arrow(at - f0 * scale, at, head), style.table));
            }
        }
    }
    let points: Vec<(f64, f64)> = plan
        .instants
        .iter()
        .map(|p| (p.point_plane.x * 1e3, p.point_plane.y * 1e3))
        .collect();

    // Equal axes around everything drawn.
    let all = outlines
        .iter()
        .flatten()
        .chain(arrows.iter().flat_map(|a| &a.0));
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in all {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let pad = 0.05 * (x1 - x0).max(y1 - y0);
    Scene {
        outlines,
        arrows,
        points,
        bounds: (x0 - pad, x1 + pad, y0 - pad, y1 + pad),
        scale,
    }
}

/// Grows `bounds` in one direction so that a plot area of `w × h` pixels shows millimetres
/// equally on both axes.
fn fit_aspect(bounds: (f64, f64, f64, f64), w: f64, h: f64) -> (f64, f64, f64, f64) {
    let (x0, x1, y0, y1) = bounds;
    let (dx, dy) = (x1 - x0, y1 - y0);
    if dx / dy > w / h {
        let grow = (dx * h / w - dy) / 2.0;
        (x0, x1, y0 - grow, y1 + grow)
    } else {
        let grow = (dy * w / h - dx) / 2.0;
        (x0 - grow, x1 + grow, y0, y1)
    }
}

fn draw_error(e: &dyn std::fmt::Display) -> PlotError {
    PlotError::Draw {
        reason: e.to_string(),
    }
}

/// Draws `scene` in `bounds` on `area` under `caption`.
fn draw_scene<DB: DrawingBackend>(
    area: &DrawingArea<DB, plotters::coord::Shift>,
    scene: &Scene,
    bounds: (f64, f64, f64, f64),
    caption: String,
    font: u32,
    axis_names: bool,
) -> Result<(), PlotError> {
    let style = TumbleStyle::DEFAULT;
    let (x0, x1, y0, y1) = bounds;
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", font))
        .margin(10)
        .x_label_area_size(if axis_names { 40 } else { 25 })
        .y_label_area_size(if axis_names { 50 } else { 40 })
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| draw_error(&e))?;
    let mut mesh = chart.configure_mesh();
    mesh.light_line_style(WHITE);
    if axis_names {
        mesh.x_desc("a (mm): horizontal, toward the hooked edge's side")
            .y_desc("z (mm) above the table");
    }
    mesh.draw().map_err(|e| draw_error(&e))?;
    // The table top.
    chart
        .draw_series(std::iter::once(PathElement::new(
            vec![(x0, 0.0), (x1, 0.0)],
            BLACK.stroke_width(2),
        )))
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(
            scene
                .outlines
                .iter()
                .map(|o| PathElement::new(o.clone(), style.outline.stroke_width(1))),
        )
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(std::iter::once(PathElement::new(
            scene.points.clone(),
            style.push.mix(0.5).stroke_width(1),
        )))
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(
            scene
                .points
                .iter()
                .map(|&p| Circle::new(p, 3, style.push.filled())),
        )
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(
            scene
                .arrows
                .iter()
                .map(|(a, colour)| PathElement::new(a.clone(), colour.stroke_width(2))),
        )
        .map_err(|e| draw_error(&e))?;
    Ok(())
}

fn legend(scale: Option<f64>) -> String {
    let scale = scale.map_or_else(String::new, |s| format!("; 1 N = {s:.1} mm"));
    format!(
        "rope held: red F1 (fingertip), blue T (rope), green F0 (table); rope loosened: orange \
         F1{scale}"
    )
}

/// The plot as an SVG document.
pub fn tumble_svg(plan: &TumblePlan) -> Result<String, PlotError> {
    let plate = &plan.plate;
    let scene = scene(plan);
    let (x0, x1, y0, y1) = scene.bounds;
    let width = 900u32;
    let plot_w = f64::from(width - 80);
    let legend_h = 30;
    let height = ((plot_w * (y1 - y0) / (x1 - x0)) as u32 + 110 + legend_h).clamp(300, 1400);

    let title = format!(
        "tumbling {:.0}×{:.0} mm, {:.1} kg, μ0 {:.2}, μ1 {:.2}: {} instants, max push {:.1} N",
        plate.h * 1e3,
        plate.w * 1e3,
        plate.mass,
        plate.mu_table,
        plate.mu_finger,
        plan.instants.len(),
        plan.max_push_force
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(&e))?;
        let (upper, lower) = root.split_vertically(height - legend_h);
        draw_scene(&upper, &scene, scene.bounds, title, 16, true)?;
        lower
            .draw(&Text::new(
                legend(Some(scene.scale)),
                (60, 8),
                ("sans-serif", 13).into_font(),
            ))
            .map_err(|e| draw_error(&e))?;
        root.present().map_err(|e| draw_error(&e))?;
    }
    Ok(svg)
}

/// One panel of a grid of tumbling plots: a plan, or why there is none.
pub struct GridPanel<'a> {
    pub caption: String,
    pub plan: Result<&'a TumblePlan, String>,
}

/// Panel size of [`tumble_grid_svg`] (px).
const PANEL_W: u32 = 440;
const PANEL_H: u32 = 340;

/// Plans side by side, a row per variant and a column per plate, as the paper's Figs. 12–14:
/// `rows` are (row title, panels). Each panel has its own force scale and equal axes.
pub fn tumble_grid_svg(
    title: &str,
    rows: &[(String, Vec<GridPanel<'_>>)],
) -> Result<String, PlotError> {
    let columns = rows.iter().map(|(_, p)| p.len()).max().unwrap_or(1).max(1) as u32;
    let row_title_h = 24;
    let (top, bottom) = (40, 30);
    // Wide enough for the legend even with one column.
    let width = (columns * PANEL_W).max(900);
    let height = top + rows.len() as u32 * (PANEL_H + row_title_h) + bottom;
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(&e))?;
        root.draw(&Text::new(
            title.to_owned(),
            (10, 10),
            ("sans-serif", 20).into_font(),
        ))
        .map_err(|e| draw_error(&e))?;
        for (r, (row_title, panels)) in rows.iter().enumerate() {
            let y = top + r as u32 * (PANEL_H + row_title_h);
            root.draw(&Text::new(
                row_title.clone(),
                (10, y as i32 + 4),
                ("sans-serif", 15).into_font(),
            ))
            .map_err(|e| draw_error(&e))?;
            for (c, panel) in panels.iter().enumerate() {
                let x = c as u32 * PANEL_W;
                let area = root
                    .clone()
                    .shrink((x, y + row_title_h), (PANEL_W, PANEL_H));
                match &panel.plan {
                    Ok(plan) => {
                        let scene = scene(plan);
                        // The chart's plot area inside the caption, margins and labels.
                        let (w, h) = (f64::from(PANEL_W - 60), f64::from(PANEL_H - 70));
                        let bounds = fit_aspect(scene.bounds, w, h);
                        draw_scene(&area, &scene, bounds, panel.caption.clone(), 12, false)?;
                    }
                    Err(why) => {
                        area.draw(&Text::new(
                            panel.caption.clone(),
                            (10, 10),
                            ("sans-serif", 12).into_font(),
                        ))
                        .map_err(|e| draw_error(&e))?;
                        let mut line = String::from("no plan: ");
                        let mut k = 0;
                        for word in why.split_whitespace() {
                            if line.len() + word.len() > 60 {
                                area.draw(&Text::new(
                                    line.clone(),
                                    (10, 40 + 16 * k),
                                    ("sans-serif", 12).into_font().color(&RED),
                                ))
                                .map_err(|e| draw_error(&e))?;
                                line.clear();
                                k += 1;
                            }
                            line.push_str(word);
                            line.push(' ');
                        }
                        area.draw(&Text::new(
                            line,
                            (10, 40 + 16 * k),
                            ("sans-serif", 12).into_font().color(&RED),
                        ))
                        .map_err(|e| draw_error(&e))?;
                    }
                }
            }
        }
        root.draw(&Text::new(
            legend(None),
            (10, height as i32 - bottom as i32 + 8),
            ("sans-serif", 13).into_font(),
        ))
        .map_err(|e| draw_error(&e))?;
        root.present().map_err(|e| draw_error(&e))?;
    }
    Ok(svg)
}

/// Writes the plot of `plan` to `path`.
pub fn write_tumble_svg(plan: &TumblePlan, path: &Path) -> Result<(), PlotError> {
    super::write_svg(&tumble_svg(plan)?, path)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hoist_skills::support::PlateModel;
    use hoist_skills::tumbling::optimiser::{TumblePlanner, TumbleSettings, TumbleSite};
    use nalgebra::Point3;

    fn colour(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    /// Writes the plywood board's plot and reads it back as XML: one outline per instant, one
    /// F1 arrow per instant and per loosened state, one T arrow per held state with tension,
    /// one F0 arrow per touching edge, and a pushing-point marker per instant.
    #[test]
    fn the_plot_is_an_svg_with_every_instant_and_force() {
        let plate = PlateModel::plywood();
        let site = TumbleSite::hooked_edge_under_pin(Point3::new(0.58, 0.37, 2.5), 1.094, plate.h)
            .unwrap();
        let plan = TumblePlanner::new(TumbleSettings::default())
            .unwrap()
            .plan(&plate, &site, 57f64.to_radians())
            .unwrap();
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("tumble.svg");
        write_tumble_svg(&plan, &path).unwrap();
        if let Some(keep) = std::env::var_os("HOIST_KEEP_PLOT") {
            std::fs::copy(&path, keep).unwrap();
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
        assert_eq!(doc.root_element().tag_name().name(), "svg");
        let count = |tag: &str, stroke: RGBColor, width: &str| {
            doc.descendants()
                .filter(|n| n.tag_name().name() == tag)
                .filter(|n| n.attribute("stroke") == Some(colour(stroke).as_str()))
                .filter(|n| n.attribute("stroke-width") == Some(width))
                .count()
        };
        let style = TumbleStyle::DEFAULT;
        let n = plan.instants.len();
        let with_tension = plan
            .instants
            .iter()
            .filter(|p| p.held.tension >= ARROW_MIN_N)
            .count();
        let touching: usize = plan.instants.iter().map(|p| p.contact.count()).sum();
        assert!(n >= 10 && with_tension >= 4 && with_tension < n);
        assert_eq!(count("polyline", style.outline, "1"), n);
        assert_eq!(count("polyline", style.push, "2"), n);
        let loosened = plan
            .instants
            .iter()
            .filter(|p| p.loosened.is_some())
            .count();
        assert!(loosened >= 5);
        assert_eq!(count("polyline", style.loosened_push, "2"), loosened);
        assert_eq!(count("polyline", style.tension, "2"), with_tension);
        assert_eq!(count("polyline", style.table, "2"), touching);
        let markers = doc
            .descendants()
            .filter(|n| n.tag_name().name() == "circle")
            .filter(|n| n.attribute("fill") == Some(colour(style.push).as_str()))
            .count();
        assert_eq!(markers, n);
        assert!(text.contains("max push"));
    }

    #[test]
    fn an_unwritable_path_is_named() {
        let plate = PlateModel::acrylic();
        let site = TumbleSite::hooked_edge_under_pin(Point3::new(0.58, 0.37, 2.5), 1.094, plate.h)
            .unwrap();
        let plan = TumblePlanner::new(TumbleSettings::default())
            .unwrap()
            .plan(&plate, &site, 50f64.to_radians())
            .unwrap();
        let path = Path::new("/nonexistent-dir/tumble.svg");
        let err = write_tumble_svg(&plan, path).unwrap_err();
        assert!(
            err.to_string().contains("/nonexistent-dir/tumble.svg"),
            "{err}"
        );
    }
}
