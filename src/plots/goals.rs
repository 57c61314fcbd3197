//! The pulling goals chosen over many runs, in the style of the paper's Figs. 8–10: each arm's
//! goals as dots in a top view (x–y) and a front view (y–z), with the guide sheave where the
//! rope comes down, each arm's goal-sampling region and any obstacle.

use hoist_robot::ArmId;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::PlotError;

/// Colours of the goal plot's elements.
#[derive(Clone, Copy, Debug)]
pub struct GoalStyle {
    pub left: RGBColor,
    pub right: RGBColor,
    pub region: RGBColor,
    pub obstacle: RGBColor,
    pub guide: RGBColor,
}

impl GoalStyle {
    pub const DEFAULT: GoalStyle = GoalStyle {
        left: RGBColor(30, 80, 200),
        right: RGBColor(200, 30, 30),
        region: RGBColor(150, 150, 150),
        obstacle: RGBColor(140, 60, 170),
        guide: RGBColor(0, 0, 0),
    };

    pub fn arm(&self, arm: ArmId) -> RGBColor {
        match arm {
            ArmId::Left => self.left,
            ArmId::Right => self.right,
        }
    }
}

/// An axis-aligned box (mm).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoxMm {
    pub min: [f64; 3],
    pub max: [f64; 3],
}

/// What a goal plot shows (world mm).
#[derive(Clone, Debug, Default)]
pub struct GoalPlot {
    pub title: String,
    pub goals: Vec<(ArmId, [f64; 3])>,
    pub guide_mm: [f64; 3],
    /// Each arm's goal-sampling region.
    pub regions: Vec<(ArmId, BoxMm)>,
    pub obstacles: Vec<BoxMm>,
}

fn draw_error(e: &dyn std::fmt::Display) -> PlotError {
    PlotError::Draw {
        reason: e.to_string(),
    }
}

/// One view: the world axes `(h, v)` it shows, with names.
struct View {
    caption: &'static str,
    axes: (usize, usize),
    names: (&'static str, &'static str),
}

fn rect(b: &BoxMm, (h, v): (usize, usize)) -> [(f64, f64); 2] {
    [(b.min[h], b.min[v]), (b.max[h], b.max[v])]
}

fn draw_view<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    plot: &GoalPlot,
    view: &View,
) -> Result<(), PlotError> {
    let style = GoalStyle::DEFAULT;
    let (h, v) = view.axes;
    // Bounds over everything drawn, padded.
    let mut xs: Vec<f64> = vec![plot.guide_mm[h]];
    let mut ys: Vec<f64> = vec![plot.guide_mm[v]];
    for (_, g) in &plot.goals {
        xs.push(g[h]);
        ys.push(g[v]);
    }
    for b in plot.regions.iter().map(|(_, b)| b).chain(&plot.obstacles) {
        xs.extend([b.min[h], b.max[h]]);
        ys.extend([b.min[v], b.max[v]]);
    }
    let range = |vals: &[f64]| {
        let lo = vals.iter().copied().fold(f64::MAX, f64::min);
        let hi = vals.iter().copied().fold(f64::MIN, f64::max);
        let pad = 0.06 * (hi - lo).max(100.0);
        (lo - pad)..(hi + pad)
    };
    let mut chart = ChartBuilder::on(area)
        .caption(view.caption, ("sans-serif", 15))
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(55)
        .build_cartesian_2d(range(&xs), range(&ys))
        .map_err(|e| draw_error(&e))?;
    chart
        .configure_mesh()
        .light_line_style(WHITE)
        .x_desc(view.names.0)
        .y_desc(view.names.1)
        .draw()
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(
            plot.regions
                .iter()
                .map(|(_, b)| Rectangle::new(rect(b, view.axes), style.region.stroke_width(1))),
        )
        .map_err(|e| draw_error(&e))?;
    chart
        .draw_series(
            plot.obstacles
                .iter()
                .map(|b| Rectangle::new(rect(b, view.axes), style.obstacle.mix(0.5).filled())),
        )
        .map_err(|e| draw_error(&e))?;
    for arm in ArmId::BOTH {
        let colour = style.arm(arm);
        chart
            .draw_series(
                plot.goals
                    .iter()
                    .filter(|(a, _)| *a == arm)
                    .map(|(_, g)| Circle::new((g[h], g[v]), 4, colour.mix(0.8).filled())),
            )
            .map_err(|e| draw_error(&e))?;
    }
    chart
        .draw_series(std::iter::once(Cross::new(
            (plot.guide_mm[h], plot.guide_mm[v]),
            6,
            style.guide.stroke_width(2),
        )))
        .map_err(|e| draw_error(&e))?;
    Ok(())
}

/// The plot as an SVG document: top view left, front view right, legend below.
pub fn goals_svg(plot: &GoalPlot) -> Result<String, PlotError> {
    let (width, height, legend_h, title_h) = (1100u32, 560u32, 30u32, 34u32);
    let views = [
        View {
            caption: "top view",
            axes: (1, 0),
            names: (
                "y (mm): + is the left arm's side",
                "x (mm): away from the robot",
            ),
        },
        View {
            caption: "front view (seen from the robot)",
            axes: (1, 2),
            names: ("y (mm): + is the left arm's side", "z (mm)"),
        },
    ];
    let count = |arm: ArmId| plot.goals.iter().filter(|(a, _)| *a == arm).count();
    let legend = format!(
        "blue: left arm's goals ({}), red: right arm's ({}); grey boxes: goal-sampling regions; \
         purple: obstacle; ×: guide sheave (the rope comes down from it)",
        count(ArmId::Left),
        count(ArmId::Right)
    );
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(&e))?;
        let (head, rest) = root.split_vertically(title_h);
        head.draw(&Text::new(
            plot.title.clone(),
            (10, 8),
            ("sans-serif", 18).into_font(),
        ))
        .map_err(|e| draw_error(&e))?;
        let (body, foot) = rest.split_vertically(height - title_h - legend_h);
        let panes = body.split_evenly((1, 2));
        for (pane, view) in panes.iter().zip(&views) {
            draw_view(pane, plot, view)?;
        }
        foot.draw(&Text::new(legend, (10, 6), ("sans-serif", 13).into_font()))
            .map_err(|e| draw_error(&e))?;
        root.present().map_err(|e| draw_error(&e))?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn colour(c: RGBColor) -> String {
        format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
    }

    /// Every goal is a dot of its arm's colour in both views; the obstacle is a filled box in
    /// both.
    #[test]
    fn every_goal_appears_in_both_views() {
        let plot = GoalPlot {
            title: "test".into(),
            goals: vec![
                (ArmId::Left, [300.0, 200.0, 1300.0]),
                (ArmId::Left, [250.0, 150.0, 1400.0]),
                (ArmId::Right, [350.0, -200.0, 1250.0]),
            ],
            guide_mm: [250.0, 0.0, 2500.0],
            regions: vec![(
                ArmId::Left,
                BoxMm {
                    min: [100.0, -50.0, 1194.0],
                    max: [500.0, 450.0, 1694.0],
                },
            )],
            obstacles: vec![BoxMm {
                min: [225.0, -75.0, 1275.0],
                max: [375.0, 75.0, 1425.0],
            }],
        };
        let text = goals_svg(&plot).unwrap();
        let doc = roxmltree::Document::parse(&text).expect("well-formed XML");
        let style = GoalStyle::DEFAULT;
        let dots = |c: RGBColor| {
            doc.descendants()
                .filter(|n| n.tag_name().name() == "circle")
                .filter(|n| n.attribute("fill") == Some(colour(c).as_str()))
                .count()
        };
        assert_eq!(dots(style.left), 4);
        assert_eq!(dots(style.right), 2);
        let boxes = doc
            .descendants()
            .filter(|n| n.tag_name().name() == "rect")
            .filter(|n| n.attribute("fill") == Some(colour(style.obstacle).as_str()))
            .count();
        assert_eq!(boxes, 2);
        assert!(
            text.contains("left arm&apos;s goals (2)") || text.contains("left arm's goals (2)")
        );
    }
}
