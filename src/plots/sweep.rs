//! A sweep's success rate against one parameter: a dot per bin (or category) at its rate,
//! with its Wilson 95 % interval as an error bar and the bin's count of worlds above it.

use plotters::prelude::*;

use super::PlotError;
use crate::experiment::sweep::summary::ParameterBins;

fn draw_error(e: &dyn std::fmt::Display) -> PlotError {
    PlotError::Draw {
        reason: e.to_string(),
    }
}

/// The plot of `p` as an SVG document, under `title`.
pub fn success_svg(p: &ParameterBins, title: &str) -> Result<String, PlotError> {
    let n = p.bins.len().max(1);
    let colour = RGBColor(30, 80, 200);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 420)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| draw_error(&e))?;
        let mut chart = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(45)
            .y_label_area_size(55)
            .build_cartesian_2d(-0.5f64..(n as f64 - 0.5), 0f64..1.1f64)
            .map_err(|e| draw_error(&e))?;
        let labels: Vec<String> = p.bins.iter().map(|b| b.label.clone()).collect();
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .x_labels(n)
            .x_label_formatter(&|x| {
                let k = x.round();
                if (x - k).abs() < 1e-6 && k >= 0.0 {
                    labels.get(k as usize).cloned().unwrap_or_default()
                } else {
                    String::new()
                }
            })
            .y_labels(6)
            .y_label_formatter(&|y| format!("{:.0} %", y * 100.0))
            .x_desc(p.name.as_str())
            .y_desc("success (95 % CI)")
            .draw()
            .map_err(|e| draw_error(&e))?;
        let with_runs = p.bins.iter().enumerate().filter(|(_, b)| b.success.n > 0);
        chart
            .draw_series(with_runs.clone().map(|(i, b)| {
                let s = &b.success;
                ErrorBar::new_vertical(
                    i as f64,
                    s.ci95[0],
                    s.rate,
                    s.ci95[1],
                    colour.stroke_width(2),
                    10,
                )
            }))
            .map_err(|e| draw_error(&e))?;
        chart
            .draw_series(
                with_runs
                    .clone()
                    .map(|(i, b)| Circle::new((i as f64, b.success.rate), 4, colour.filled())),
            )
            .map_err(|e| draw_error(&e))?;
        chart
            .draw_series(p.bins.iter().enumerate().map(|(i, b)| {
                Text::new(
                    format!("{}/{}", b.success.k, b.success.n),
                    (i as f64 - 0.12, 1.08),
                    ("sans-serif", 12).into_font(),
                )
            }))
            .map_err(|e| draw_error(&e))?;
        root.present().map_err(|e| draw_error(&e))?;
    }
    Ok(svg)
}
