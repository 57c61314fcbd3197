//! The web monitor's HTTP server (tiny_http, blocking, a thread per page): the page and its
//! script and style (embedded in the binary), the tree's picture, and `/events`, the run as
//! server-sent events.

use std::io::{self, Write};
use std::sync::Arc;
use std::sync::atomic::Ordering;
use std::thread::JoinHandle;
use std::time::Duration;

use tiny_http::{Header, Response, Server};

use super::feed::{Cursor, Feed};

const INDEX: &str = include_str!("assets/index.html");
const APP: &str = include_str!("assets/app.js");
const STYLE: &str = include_str!("assets/style.css");

/// Pages served at once; more get 503.
const MAX_PAGES: usize = 16;

/// The server: its thread stops when the server is dropped (and the feed closed).
pub struct WebServer {
    server: Arc<Server>,
    pub port: u16,
    thread: Option<JoinHandle<()>>,
}

impl Drop for WebServer {
    fn drop(&mut self) {
        self.server.unblock();
        if let Some(t) = self.thread.take() {
            let _ = t.join();
        }
    }
}

fn header(k: &str, v: &str) -> Header {
    Header::from_bytes(k.as_bytes(), v.as_bytes()).expect("static header")
}

/// Counts a page as connected while it streams.
struct Connected(Arc<Feed>);

impl Drop for Connected {
    fn drop(&mut self) {
        self.0.clients.fetch_sub(1, Ordering::Relaxed);
    }
}

/// Stream the feed to one page until the run is over or the page goes away. Written by hand
/// on the raw connection (no chunking buffer), flushed after every batch, so each event
/// reaches the page when it happens.
fn stream(mut out: Box<dyn Write + Send>, feed: Arc<Feed>) -> io::Result<()> {
    let _connected = Connected(feed.clone());
    out.write_all(
        b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-cache\r\nConnection: close\r\n\r\n",
    )?;
    out.flush()?;
    let mut cursor = Cursor::default();
    while let Some(batch) = cursor.next(&feed, Duration::from_secs(10)) {
        out.write_all(batch.as_bytes())?;
        out.flush()?;
    }
    Ok(())
}

/// Serve `feed` and the tree's picture on `host:port` (0: a free port).
pub fn start(
    host: &str,
    port: u16,
    feed: Arc<Feed>,
    title: String,
    svg: String,
) -> io::Result<WebServer> {
    let addr = if host.contains(':') {
        format!("[{host}]:{port}")
    } else {
        format!("{host}:{port}")
    };
    let server = Server::http(&addr).map_err(|e| {
        io::Error::new(
            io::ErrorKind::AddrInUse,
            format!("cannot serve the monitor on {addr}: {e}"),
        )
    })?;
    let port = server.server_addr().to_ip().map_or(port, |a| a.port());
    let server = Arc::new(server);
    let index = INDEX.replace("{{TITLE}}", &super::html_escape(&title));
    let s = server.clone();
    let thread = std::thread::Builder::new()
        .name("monitor-http".into())
        .spawn(move || {
            for req in s.incoming_requests() {
                let path = req.url().split('?').next().unwrap_or("").to_string();
                let page = |body: &str, ty: &str| {
                    Response::from_string(body).with_header(header("Content-Type", ty))
                };
                let _ = match path.as_str() {
                    "/" | "/index.html" => req.respond(page(&index, "text/html; charset=utf-8")),
                    "/app.js" => req.respond(page(APP, "text/javascript; charset=utf-8")),
                    "/style.css" => req.respond(page(STYLE, "text/css; charset=utf-8")),
                    "/tree.svg" => req.respond(page(&svg, "image/svg+xml")),
                    "/events" if feed.clients.load(Ordering::Relaxed) >= MAX_PAGES => {
                        req.respond(Response::from_string("too many pages").with_status_code(503))
                    }
                    "/events" => {
                        feed.clients.fetch_add(1, Ordering::Relaxed);
                        let (out, feed) = (req.into_writer(), feed.clone());
                        // Each page's stream blocks on the feed: a thread of its own.
                        let _ = std::thread::Builder::new()
                            .name("monitor-sse".into())
                            .spawn(move || stream(out, feed));
                        Ok(())
                    }
                    _ => req.respond(Response::from_string("not found").with_status_code(404)),
                };
            }
        })?;
    Ok(WebServer {
        server,
        port,
        thread: Some(thread),
    })
}
