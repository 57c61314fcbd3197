//! Integration tests of hoist-ur3e: the Backend against two fake controllers on loopback
//! (ephemeral ports, so tests run in parallel), and the protocols against the fake.

mod common;
mod faults;
mod hostile_scripts;
mod long_lines;
mod motion;
mod protocols;
