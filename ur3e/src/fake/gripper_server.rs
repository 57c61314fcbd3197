//! The fake's Robotiq URCap socket (port 63352): `SET`/`GET` lines against the simulated
//! 2F-85 (see `crate::robotiq` for the protocol).

use std::net::TcpListener;
use std::sync::Arc;

use crate::fake::line_server::{self, Handler, Reply};
use crate::fake::state::Shared;

pub fn serve(listener: TcpListener, shared: Arc<Shared>) {
    let handler: Handler =
        Arc::new(|shared: &Arc<Shared>, line: &str| Reply::from(execute(shared, line)));
    line_server::serve(listener, shared, "fake-robotiq", None, handler);
}

/// The reply to one line.
pub fn execute(shared: &Shared, line: &str) -> String {
    let mut s = shared.lock();
    let words: Vec<&str> = line.split_whitespace().collect();
    match words.as_slice() {
        ["GET", var] => {
            if s.gripper.unreadable {
                return format!("{var} ?");
            }
            match s.gripper.get(var) {
                Some(v) => format!("{var} {v}"),
                None => format!("{var} ?"),
            }
        }
        ["SET", rest @ ..] if !rest.is_empty() && rest.len() % 2 == 0 => {
            let mut pairs = Vec::new();
            for kv in rest.chunks(2) {
                let Ok(v) = kv[1].parse::<i64>() else {
                    return "?".into();
                };
                pairs.push((kv[0], v));
            }
            for (k, v) in pairs {
                if !s.gripper.set(k, v) {
                    return "?".into();
                }
            }
            "ack".into()
        }
        _ => "?".into(),
    }
}
