//! A fake UR3e controller with a Robotiq 2F-85, speaking RTDE, the script ports, the dashboard
//! and the URCap gripper socket on loopback; it runs URScript on a kinematic arm at real speed
//! limits and can inject faults. It is the test double of [`crate::Ur3eBackend`] and accepts
//! UR's own RTDE clients.

mod accept;
mod controller;
mod dashboard_server;
mod gripper_server;
pub mod kinematics;
mod line_server;
mod program;
mod rtde_server;
mod script_server;
pub mod state;

pub use controller::{FakeController, FakeSettings, FakeView, Ports};
pub use script_server::ProgramSplitter;
