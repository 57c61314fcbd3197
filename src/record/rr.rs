//! The rerun SDK's names the recorder uses, in one place: the logging SDK (`re_sdk`) and its
//! types (`re_sdk_types`), which the `rerun` facade crate re-exports under the same names.

pub use re_sdk::log::{Chunk, LogMsg};
pub use re_sdk::{
    AsComponents, Component, ComponentDescriptor, EntityPath, EntityPathPart, RecordingStream,
    RecordingStreamBuilder, StoreKind, TimelineName,
};
pub use re_sdk_types::archetypes::{
    Arrows3D, Boxes3D, Capsules3D, Cylinders3D, Ellipsoids3D, LineStrips3D, Pinhole, Points3D,
    Scalars, StateChange, StateConfiguration, TextLog, Transform3D, ViewCoordinates,
};
#[cfg(test)]
pub use re_sdk_types::components::{Color, Position3D, Vector3D};
pub use re_sdk_types::components::{FillMode, TextLogLevel};
pub use re_sdk_types::datatypes::{Quaternion, Rgba32};
