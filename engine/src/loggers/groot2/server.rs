//! The server's thread: a ZMQ REP socket on PORT answering requests, a PUB socket on PORT+1
//! announcing breakpoints, and the heartbeat that disables every hook when no request came for
//! a while (Groot2 went away) and enables them again when one comes.
//!
//! ZMQ is the `zeromq` crate (pure Rust, ZMTP 3 over TCP, so Groot2's libzmq and pyzmq talk to
//! it) on a single-threaded tokio runtime.

use std::io;
use std::sync::Arc;
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use tokio::sync::mpsc::UnboundedReceiver;
use zeromq::{Socket, SocketRecv, SocketSend, ZmqMessage};

use super::requests::handle;
use super::shared::Shared;

/// The network thread; it ends when the sender of its PUB messages is dropped.
pub struct Server {
    pub port: u16,
    thread: Option<JoinHandle<()>>,
}

impl Drop for Server {
    fn drop(&mut self) {
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

/// What the thread needs.
pub struct Setup {
    pub shared: Arc<Shared>,
    pub tree_xml: String,
    pub tree_id: [u8; 16],
    pub host: String,
    /// 0: any free port whose successor is free too.
    pub port: u16,
    pub max_heartbeat_delay: Duration,
    /// Messages for the PUB socket (BREAKPOINT_REACHED), from the tick thread.
    pub publish: UnboundedReceiver<Vec<Vec<u8>>>,
}

fn message(parts: Vec<Vec<u8>>) -> ZmqMessage {
    let mut it = parts.into_iter();
    let mut m = ZmqMessage::from(it.next().unwrap_or_default());
    for p in it {
        m.push_back(p.into());
    }
    m
}

fn endpoint(host: &str, port: u16) -> String {
    if host.contains(':') {
        format!("tcp://[{host}]:{port}")
    } else {
        format!("tcp://{host}:{port}")
    }
}

async fn bind(host: &str, port: u16) -> io::Result<(zeromq::RepSocket, zeromq::PubSocket, u16)> {
    let in_use = |what: &str, p: u16, e: zeromq::ZmqError| {
        io::Error::new(
            io::ErrorKind::AddrInUse,
            format!("cannot serve Groot2 on {host}:{p} ({what}): {e}"),
        )
    };
    for attempt in 0..20 {
        let mut rep = zeromq::RepSocket::new();
        let bound = rep
            .bind(&endpoint(host, port))
            .await
            .map_err(|e| in_use("ZMQ REP", port, e))?;
        let p = match bound {
            zeromq::Endpoint::Tcp(_, p) => p,
            _ => port,
        };
        let Some(pub_port) = p.checked_add(1) else {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                "the Groot2 port must leave room for PORT+1 (the PUB socket)",
            ));
        };
        let mut publ = zeromq::PubSocket::new();
        match publ.bind(&endpoint(host, pub_port)).await {
            Ok(_) => return Ok((rep, publ, p)),
            // An ephemeral port whose successor is taken: try another.
            Err(_) if port == 0 && attempt < 19 => continue,
            Err(e) => return Err(in_use("ZMQ PUB, PORT+1", pub_port, e)),
        }
    }
    unreachable!("the loop returns on its last attempt")
}

/// Bind the sockets and start serving; an error (a port in use) comes back at once.
pub fn spawn(setup: Setup) -> io::Result<Server> {
    let (tx, rx) = std::sync::mpsc::channel();
    let thread = std::thread::Builder::new()
        .name("groot2".into())
        .spawn(move || {
            let rt = match tokio::runtime::Builder::new_current_thread()
                .enable_all()
                .build()
            {
                Ok(rt) => rt,
                Err(e) => {
                    let _ = tx.send(Err(e));
                    return;
                }
            };
            rt.block_on(async move {
                match bind(&setup.host, setup.port).await {
                    Ok((rep, publ, port)) => {
                        let _ = tx.send(Ok(port));
                        serve(setup, rep, publ).await;
                    }
                    Err(e) => {
                        let _ = tx.send(Err(e));
                    }
                }
            });
        })?;
    let port = rx
        .recv()
        .map_err(|_| io::Error::other("the Groot2 server thread ended before binding"))??;
    Ok(Server {
        port,
        thread: Some(thread),
    })
}

async fn serve(mut setup: Setup, mut rep: zeromq::RepSocket, mut publ: zeromq::PubSocket) {
    let shared = setup.shared.clone();
    let mut heartbeat = tokio::time::interval(Duration::from_millis(10));
    // As BT.CPP: the server starts "connected", so hooks are disabled once the first
    // heartbeat delay passes without a request.
    let started = Instant::now();
    let mut alive = true;
    loop {
        tokio::select! {
            biased;
            msg = setup.publish.recv() => match msg {
                Some(parts) => {
                    if publ.send(message(parts)).await.is_err() {
                        let mut st = shared.lock();
                        shared.warn_once(&mut st, "pub", "could not publish a breakpoint to Groot2");
                    }
                }
                None => break, // the publisher was dropped: stop serving
            },
            req = rep.recv() => match req {
                Ok(m) => {
                    let parts: Vec<&[u8]> = m.iter().map(|b| b.as_ref()).collect();
                    let reply = handle(&shared, &setup.tree_xml, &setup.tree_id, &parts);
                    if rep.send(message(reply)).await.is_err() {
                        let mut st = shared.lock();
                        shared.warn_once(
                            &mut st,
                            "vanished",
                            "a Groot2 client went away before its reply; serving on",
                        );
                    }
                }
                Err(e) => {
                    let mut st = shared.lock();
                    let msg = format!("a Groot2 client's connection failed ({e}); serving on");
                    shared.warn_once(&mut st, "recv", &msg);
                }
            },
            _ = heartbeat.tick() => {
                let mut st = shared.lock();
                let last = st.last_request.unwrap_or(started);
                let now_alive = last.elapsed() < setup.max_heartbeat_delay;
                if now_alive != alive {
                    alive = now_alive;
                    shared.enable_all(&mut st, alive);
                }
            }
        }
    }
    let mut st = shared.lock();
    st.hooks.clear();
    st.hooks_generation += 1;
    shared.cv.notify_all();
}
