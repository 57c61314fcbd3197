//! A line without a newline once grew the fake's buffer without bound (issue 16, case 6: a
//! 200 MB unclosed line cost 1.44 GB). The dashboard and gripper sockets now close a session
//! whose line passes `MAX_LINE_BYTES`, saying why; the fake keeps serving others.

use std::io::{BufRead, BufReader, Write};
use std::net::{IpAddr, SocketAddr, TcpStream};
use std::time::Duration;

use hoist_ur3e::fake::MAX_LINE_BYTES;

use crate::common::{LOCALHOST, fake};

fn endless_line(port: u16) -> String {
    let mut s = TcpStream::connect(SocketAddr::new(IpAddr::from(LOCALHOST), port)).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(5))).unwrap();
    s.set_write_timeout(Some(Duration::from_secs(5))).unwrap();
    let chunk = vec![b'x'; 64 * 1024];
    for _ in 0..64 {
        if s.write_all(&chunk).is_err() {
            break;
        }
    }
    // Skip the dashboard's greeting, keep the error.
    BufReader::new(s)
        .lines()
        .map_while(Result::ok)
        .find(|l| l.starts_with("error"))
        .unwrap_or_default()
}

#[test]
fn an_endless_line_closes_its_session_with_a_reason() {
    let f = fake();
    for port in [f.ports().dashboard, f.ports().gripper] {
        let reply = endless_line(port);
        assert!(
            reply.contains(&format!("longer than {MAX_LINE_BYTES}")),
            "port {port}: {reply:?}"
        );
    }
    assert!(
        f.dashboard("robotmode").contains("Robotmode"),
        "still serving"
    );
}
