//! What the fake's two text servers share — the dashboard (29999) and the Robotiq URCap socket
//! (63352): accept connections (refusing them while a dropped connection is being simulated),
//! then one request line in, one reply line out, until the client leaves, the fake shuts down
//! or a "drop connection" fault cuts every session opened before it.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::{TcpListener, TcpStream};
use std::sync::Arc;
use std::time::Duration;

use crate::fake::accept::{accept, is_timeout};
use crate::fake::state::Shared;

/// The longest request line the dashboard and the gripper socket take (bytes); a longer one
/// closes the session (their commands are a few dozen bytes).
pub const MAX_LINE_BYTES: usize = 4096;

/// The reply to one request line, and whether the server then closes the session.
pub struct Reply {
    pub text: String,
    pub close: bool,
}

impl From<String> for Reply {
    fn from(text: String) -> Reply {
        Reply { text, close: false }
    }
}

/// How a server answers one line.
pub type Handler = Arc<dyn Fn(&Arc<Shared>, &str) -> Reply + Send + Sync>;

/// Serve `listener` until the fake shuts down: each client in its own thread named
/// `thread_name`, greeted with `greeting` (if any), its lines answered by `handler`.
pub fn serve(
    listener: TcpListener,
    shared: Arc<Shared>,
    thread_name: &str,
    greeting: Option<&'static str>,
    handler: Handler,
) {
    accept(listener, shared, thread_name, move |stream, shared| {
        session(stream, &shared, greeting, &handler)
    });
}

fn session(stream: TcpStream, shared: &Arc<Shared>, greeting: Option<&str>, handler: &Handler) {
    // A short read timeout so the session notices a shutdown or a dropped connection.
    let _ = stream.set_read_timeout(Some(Duration::from_millis(50)));
    let _ = stream.set_nodelay(true);
    let Ok(mut writer) = stream.try_clone() else {
        return;
    };
    let generation = shared.lock().drop_gen;
    if let Some(g) = greeting
        && writer.write_all(format!("{g}\n").as_bytes()).is_err()
    {
        return;
    }
    let mut reader = BufReader::new(stream);
    let mut line = String::new();
    loop {
        {
            let s = shared.lock();
            if s.closes(generation) {
                let _ = writer.shutdown(std::net::Shutdown::Both);
                return;
            }
        }
        let room = (MAX_LINE_BYTES + 1).saturating_sub(line.len()) as u64;
        match reader.by_ref().take(room).read_line(&mut line) {
            Ok(0) if room > 0 => return,
            Ok(_) => {}
            Err(e) if is_timeout(&e) => continue,
            Err(_) => return,
        }
        if line.len() > MAX_LINE_BYTES {
            let _ = writer.write_all(
                format!("error: a line longer than {MAX_LINE_BYTES} bytes\n").as_bytes(),
            );
            return;
        }
        // A timeout can split a line: keep reading until its newline.
        if !line.ends_with('\n') {
            continue;
        }
        let reply = handler(shared, line.trim());
        line.clear();
        if writer
            .write_all(format!("{}\n", reply.text).as_bytes())
            .is_err()
            || reply.close
        {
            return;
        }
    }
}
