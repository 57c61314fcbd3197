//! 1000 clients connecting and leaving leave the fake's threads and memory flat (issue 16,
//! case 6). The RTDE server once kept two threads and a socket per connection forever: its
//! sender thread only stopped on a shutdown, and the connection's thread waited for it. After
//! ~1000 connections the idle fake ran 2080 threads at 181 % CPU and streamed a third of its
//! packages. Its own test binary, so no other test's threads are counted.

use std::io::Write;
use std::net::{IpAddr, SocketAddr, TcpStream};
use std::time::{Duration, Instant};

use hoist_ur3e::rtde::RtdeClient;
use hoist_ur3e::{FakeController, FakeSettings};

/// The tests count the process's threads: one at a time.
static ALONE: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn threads() -> usize {
    std::fs::read_dir("/proc/self/task").map_or(0, |d| d.count())
}

/// Resident memory (bytes).
fn rss() -> u64 {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap_or_default();
    let pages: u64 = statm
        .split_whitespace()
        .nth(1)
        .and_then(|p| p.parse().ok())
        .unwrap_or(0);
    pages * 4096
}

/// Wait (up to 5 s) until at most `n` threads run.
fn settle(n: usize) -> usize {
    let deadline = Instant::now() + Duration::from_secs(5);
    while threads() > n && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(10));
    }
    threads()
}

#[test]
fn a_thousand_connections_leave_threads_and_memory_flat() {
    let _alone = ALONE.lock().unwrap_or_else(|e| e.into_inner());
    let f = FakeController::start(FakeSettings::default()).unwrap();
    let host = IpAddr::from([127, 0, 0, 1]);
    let rtde = SocketAddr::new(host, f.ports().rtde);
    let t = Duration::from_secs(2);
    // Warm up (allocator arenas, the first client's buffers).
    for _ in 0..50 {
        drop(RtdeClient::connect(rtde, t).unwrap());
    }
    let base_threads = settle(threads());
    let base_rss = rss();
    for i in 0..1000 {
        let mut c = RtdeClient::connect(rtde, t).unwrap_or_else(|e| panic!("client {i}: {e}"));
        if i % 10 == 0 {
            // Some of them stream, then leave mid-stream.
            c.setup_outputs(&["timestamp", "actual_q"], 500.0).unwrap();
            c.start().unwrap();
            c.receive(t).unwrap();
        }
    }
    // And the text ports: the dashboard and the gripper socket, and the script port.
    for port in [f.ports().dashboard, f.ports().gripper, f.ports().secondary] {
        for _ in 0..100 {
            let mut s = TcpStream::connect(SocketAddr::new(host, port)).unwrap();
            let _ = s.write_all(b"GET ACT\n");
        }
    }
    let after = settle(base_threads);
    assert!(
        after <= base_threads,
        "{base_threads} threads before, {after} after"
    );
    let grown = rss().saturating_sub(base_rss);
    assert!(grown < 16 << 20, "resident memory grew by {grown} bytes");
    // And the fake still streams at its rate: 100 packages at 500 Hz in well under a second.
    let mut c = RtdeClient::connect(rtde, t).unwrap();
    c.setup_outputs(&["timestamp"], 500.0).unwrap();
    c.start().unwrap();
    let start = Instant::now();
    for _ in 0..100 {
        c.receive(t).unwrap().unwrap();
    }
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "{:?}",
        start.elapsed()
    );
}

#[test]
fn more_clients_than_the_limit_are_turned_away_not_served_by_new_threads() {
    let _alone = ALONE.lock().unwrap_or_else(|e| e.into_inner());
    let f = FakeController::start(FakeSettings::default()).unwrap();
    let addr = SocketAddr::new(IpAddr::from([127, 0, 0, 1]), f.ports().dashboard);
    let base = threads();
    let held: Vec<TcpStream> = (0..3 * hoist_ur3e::fake::MAX_CLIENTS)
        .filter_map(|_| TcpStream::connect(addr).ok())
        .collect();
    std::thread::sleep(Duration::from_millis(200));
    let during = threads();
    assert!(
        during <= base + hoist_ur3e::fake::MAX_CLIENTS,
        "{base} threads before, {during} with {} clients",
        held.len()
    );
    drop(held);
    assert!(settle(base) <= base);
}
