//! Perception for the crane skills: the rope and the plate found in a depth point cloud.
//!
//! One folder per thing fitted: [`rope`] (line pieces from the guide sheave down) and [`plate`]
//! (its largest planar face, refined by its box); `pca` and `ransac` are what both share.
//!
//! Pure algorithms on world-frame points (no back end, no behaviour-tree node): the
//! DetectRope and DetectPlate skills call [`fit_rope`] and [`fit_plate`] on the cloud from
//! [`hoist_robot::Backend::point_cloud`]. Every randomised step takes a seed.

pub use error::PerceptionError;
pub use plate::{
    ModelFit, Plane, PlateBox, PlateFit, PlateFitParams, Region, SeenFace, fit_plate,
    tilt_about_axis,
};
pub use rope::{DetectedRope, RopeFitParams, RopeRegion, RopeSegment, fit_rope};

mod error;
mod pca;
pub mod plate;
mod ransac;
pub mod rope;
