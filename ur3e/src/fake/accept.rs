//! The fake's accept loop and read polling, shared by its servers: one thread per client until
//! the fake shuts down, and no clients while a fault refuses connections.

use std::net::{TcpListener, TcpStream};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

use crate::fake::state::Shared;

/// Clients one server serves at once; one more is closed at once (a real controller also
/// limits its clients), so a client opening connections in a loop cannot exhaust threads.
pub const MAX_CLIENTS: usize = 32;

/// Counts a client as served until dropped (when its thread ends, however it ends).
struct Served(Arc<AtomicUsize>);

impl Drop for Served {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Accept clients on `listener` until the fake shuts down, each served by `connection` in its
/// own thread named `thread_name`, which ends with the connection. While an injected fault
/// refuses connections (`refuse_until_s`), or [`MAX_CLIENTS`] are being served, a client is
/// dropped at once.
pub fn accept<F>(listener: TcpListener, shared: Arc<Shared>, thread_name: &str, connection: F)
where
    F: Fn(TcpStream, Arc<Shared>) + Send + Sync + 'static,
{
    let connection = Arc::new(connection);
    let clients = Arc::new(AtomicUsize::new(0));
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
        if clients.fetch_add(1, Ordering::SeqCst) >= MAX_CLIENTS {
            clients.fetch_sub(1, Ordering::SeqCst);
            continue;
        }
        let served = Served(Arc::clone(&clients));
        let shared = Arc::clone(&shared);
        let connection = Arc::clone(&connection);
        let _ = std::thread::Builder::new()
            .name(thread_name.into())
            .spawn(move || {
                let _served = served;
                connection(stream, shared)
            });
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
