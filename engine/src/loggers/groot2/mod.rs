//! A Groot2 server: BT.CPP's `Groot2Publisher` protocol (version 2) over ZMQ — a REP socket
//! on PORT for requests, a PUB socket on PORT+1 for breakpoint notices. [`Groot2Publisher`] is
//! the part the tree holds (an [`Inspector`](crate::Inspector)); the network runs on a thread
//! of its own.

pub mod protocol;
#[cfg(feature = "groot2")]
mod publisher;
#[cfg(feature = "groot2")]
mod requests;
#[cfg(feature = "groot2")]
mod server;
#[cfg(feature = "groot2")]
mod shared;

#[cfg(feature = "groot2")]
pub use publisher::{Groot2Options, Groot2Publisher};
