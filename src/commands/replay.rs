//! `hoist replay FILE.btlog [--speed F] [--tree]`: a recorded run (hoist's `--btlog` or BT.CPP's
//! FileLogger2) in the terminal — one line per transition, or the whole tree at each moment —
//! at F times the recorded speed (0: at once).

use std::collections::HashMap;
use std::io::Write;
use std::time::{Duration, Instant};

use hoist_engine::NodeStatus;
use hoist_engine::loggers::btlog::{Btlog, LoggedNode};

use crate::cli::ReplayArgs;
use crate::exit::Outcome;

fn tree_view(nodes: &[LoggedNode], status: &HashMap<u16, NodeStatus>) -> String {
    let mut out = String::new();
    for n in nodes {
        let s = status.get(&n.uid).copied().unwrap_or_default();
        let name = if n.name == n.id {
            String::new()
        } else {
            format!(" \"{}\"", n.name)
        };
        out.push_str(&format!(
            "[{:<8}] {}{}{name}\n",
            s.as_str(),
            "  ".repeat(n.depth),
            n.id
        ));
    }
    out
}

pub fn run(args: &ReplayArgs) -> Outcome {
    let shown = args.log.display();
    if !args.speed.is_finite() || args.speed < 0.0 {
        eprintln!("error: --speed must be a number ≥ 0");
        return Outcome::BadInput;
    }
    let bytes = match std::fs::read(&args.log) {
        Ok(b) => b,
        Err(e) => {
            eprintln!("error: {shown}: {e}");
            return Outcome::BadInput;
        }
    };
    let log = match Btlog::parse(&bytes) {
        Ok(l) => l,
        Err(e) => {
            eprintln!("error: {shown}: {e}");
            return Outcome::BadInput;
        }
    };
    let nodes = match log.nodes() {
        Ok(n) => n,
        Err(e) => {
            eprintln!("error: {shown}: {e}");
            return Outcome::BadInput;
        }
    };
    if log.trailing_bytes > 0 {
        eprintln!(
            "warning: {shown}: {} bytes after the last whole transition (the log was cut short)",
            log.trailing_bytes
        );
    }
    let by_uid: HashMap<u16, &LoggedNode> = nodes.iter().map(|n| (n.uid, n)).collect();
    let mut status: HashMap<u16, NodeStatus> = HashMap::new();
    let start = Instant::now();
    let mut out = std::io::stdout().lock();
    let mut i = 0;
    while i < log.transitions.len() {
        let at = log.transitions[i].usec;
        if args.speed > 0.0 {
            let due = Duration::from_secs_f64(at as f64 / 1e6 / args.speed);
            if let Some(wait) = due.checked_sub(start.elapsed()) {
                let _ = out.flush();
                std::thread::sleep(wait);
            }
        }
        // Every transition of this moment.
        while i < log.transitions.len() && log.transitions[i].usec == at {
            let t = log.transitions[i];
            let from = status.insert(t.uid, t.status).unwrap_or_default();
            if !args.tree {
                let (id, name) = by_uid
                    .get(&t.uid)
                    .map(|n| (n.id.as_str(), n.name.as_str()))
                    .unwrap_or(("?", "?"));
                let label = if id == name {
                    id.to_string()
                } else {
                    format!("{name} ({id})")
                };
                let _ = writeln!(
                    out,
                    "{:>12.6} s  uid {:<4} {label}: {from} -> {}",
                    at as f64 / 1e6,
                    t.uid,
                    t.status
                );
            }
            i += 1;
        }
        if args.tree {
            let _ = writeln!(out, "--- {:.6} s", at as f64 / 1e6);
            let _ = write!(out, "{}", tree_view(&nodes, &status));
        }
    }
    let _ = writeln!(
        out,
        "{shown}: {} transitions over {:.3} s",
        log.transitions.len(),
        log.transitions.last().map_or(0.0, |t| t.usec as f64 / 1e6)
    );
    Outcome::Success
}
