//! SVG plots of what a run decided, written next to its report (plotters' SVG backend: no
//! system fonts needed).

mod goals;
mod sweep;
mod tumble;

pub use goals::{BoxMm, GoalPlot, GoalStyle, goals_svg};
pub use sweep::success_svg;
pub use tumble::{
    ARROW_MIN_N, GridPanel, TumbleStyle, tumble_grid_svg, tumble_svg, write_tumble_svg,
};

use std::path::{Path, PathBuf};

use thiserror::Error;

/// Why a plot could not be drawn or written.
#[derive(Debug, Error)]
pub enum PlotError {
    #[error("cannot draw the plot: {reason}")]
    Draw { reason: String },
    #[error("cannot write the plot to {path}: {source}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
}

/// Writes an SVG document to `path`.
pub fn write_svg(svg: &str, path: &Path) -> Result<(), PlotError> {
    std::fs::write(path, svg).map_err(|source| PlotError::Write {
        path: path.to_path_buf(),
        source,
    })
}
