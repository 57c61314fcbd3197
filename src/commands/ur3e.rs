//! `hoist ur3e fake-controller`: a fake UR3e controller on the given host and ports.
//!
//! Faults are injected through a side channel on standard input, one command a line (see
//! [`hoist_ur3e::fake::FakeController::side_channel`]); each reply goes to standard output.

use std::io::BufRead;
use std::net::IpAddr;

use hoist_ur3e::fake::{FakeController, FakeSettings};

use crate::cli::{Ur3eArgs, Ur3eCommand};
use crate::exit::Outcome;

pub fn run(args: Ur3eArgs) -> Outcome {
    match args.what {
        Ur3eCommand::FakeController {
            host,
            port_offset,
            object_mm,
        } => fake_controller(&host, port_offset, object_mm),
    }
}

fn fake_controller(host: &str, port_offset: u16, object_mm: Option<f64>) -> Outcome {
    let host: IpAddr = match host.parse() {
        Ok(h) => h,
        Err(_) => {
            eprintln!("error: --host '{host}' is not an IP address");
            return Outcome::BadInput;
        }
    };
    let settings = FakeSettings {
        host,
        port_offset: Some(port_offset),
        ..FakeSettings::default()
    };
    let fake = match FakeController::start(settings) {
        Ok(f) => f,
        Err(e) => {
            eprintln!(
                "error: cannot start the fake controller on {host} (port offset {port_offset}): {e}"
            );
            return Outcome::BadInput;
        }
    };
    if let Some(mm) = object_mm {
        let reply = fake.side_channel(&format!("object {mm}"));
        if reply != "ok" {
            eprintln!(
                "error: --object-mm {mm}: {}",
                reply.trim_start_matches("error: ")
            );
            return Outcome::BadInput;
        }
    }
    let p = fake.ports();
    println!(
        "fake UR3e controller on {host}: rtde {}, secondary {}, realtime {}, dashboard {}, gripper {}",
        p.rtde, p.secondary, p.realtime, p.dashboard, p.gripper
    );
    println!(
        "side channel on stdin: pstop | estop | release-estop | drop [S] | freeze | unfreeze | object MM | no-object | force FX FY FZ | state | <dashboard command>"
    );
    for line in std::io::stdin().lock().lines() {
        let Ok(line) = line else { break };
        let reply = fake.side_channel(&line);
        if !reply.is_empty() {
            println!("{reply}");
        }
    }
    // Standard input closed (e.g. started in the background): serve until killed.
    loop {
        std::thread::park();
    }
}
