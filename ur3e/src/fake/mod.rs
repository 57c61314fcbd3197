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

pub use accept::MAX_CLIENTS;
pub use controller::{FakeController, FakeSettings, FakeView, Ports};
pub use line_server::MAX_LINE_BYTES;
pub use program::PROGRAM_STACK_BYTES;
pub use rtde_server::MAX_UNSENT_BYTES;
pub use script_server::{MAX_PROGRAM_BYTES, ProgramSplitter};
