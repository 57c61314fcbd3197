//! Perception tests: rope and plate fitting on synthetic depth clouds rendered by the default
//! layout's camera (one binary; `scene` renders, the other modules test).

mod open3d;
mod plate;
mod properties;
mod rope;
mod scene;
