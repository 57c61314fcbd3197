//! The fake's accept loop and read polling, shared by its servers: one thread per client until
//! the fake shuts down, and no clients while a fault refuses connections.

use std::net::{TcpListener, TcpStream};
use std::sync::Arc;

use crate::fake::state::Shared;

/// Accept clients on `listener` until the fake shuts down, each served by `connection` in its
/// own thread named `thread_name`. While an injected fault refuses connections
/// (`refuse_until_s`), a client is dropped at once.
pub fn accept<F>(listener: TcpListener, shared: Arc<Shared>, thread_name: &str, connection: F)
where
    F: Fn(TcpStream, Arc<Shared>) + Send + Sync + 'static,
{
    let connection = Arc::new(connection);
    for stream in listener.incoming() {
        let Ok(stream) = stream else { continue };
        {
            let s = shared.lock();
            if s.shutdown {
                return;
            }
            if s.time_s < s.refuse_until_s {
                continue;
            }
        }
        let shared = Arc::clone(&shared);
        let connection = Arc::clone(&connection);
        let _ = std::thread::Builder::new()
            .name(thread_name.into())
            .spawn(move || connection(stream, shared));
    }
}

/// A read that timed out (the servers poll with read timeouts to notice shutdowns and dropped
/// connections), not a failed one.
pub fn is_timeout(e: &std::io::Error) -> bool {
    matches!(
        e.kind(),
        std::io::ErrorKind::WouldBlock | std::io::ErrorKind::TimedOut
    )
}
