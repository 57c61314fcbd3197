//! The rope in a point cloud: RANSAC line pieces from the guide sheave down.

mod fit;

pub use fit::{DetectedRope, RopeFitParams, RopeRegion, RopeSegment, fit_rope};
