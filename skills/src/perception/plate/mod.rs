//! The plate in a point cloud: its largest planar face ([`fit_plate`]) refined by its box turning
//! about the pivot edge ([`PlateBox`]).

mod fit;
mod model;

pub use fit::{Plane, PlateFit, PlateFitParams, Region, SeenFace, fit_plate, tilt_about_axis};
pub use model::{ModelFit, PlateBox};
