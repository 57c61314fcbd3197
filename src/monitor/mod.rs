//! Watching a run from outside: Groot2 (BT.CPP's protocol, served by the engine), `.btlog`
//! files, and the flags' `[HOST:]PORT` addresses. Every output is listed in docs/outputs.md.

pub mod address;
pub mod watch;
pub mod web;

use std::fs::File;
use std::io::BufWriter;
use std::path::Path;
use std::time::{Duration, Instant};

use hoist_engine::loggers::btlog::BtlogWriter;
use hoist_engine::loggers::groot2::{Groot2Options, Groot2Publisher};
use hoist_engine::{Registry, Shared, Tree};

pub use address::HostPort;

/// A `.btlog` writer the tree owns and the command finishes.
pub type Btlog = Shared<BtlogWriter<BufWriter<File>>>;

/// Start writing `tree`'s transitions to `path` (it must end in `.btlog`, as Groot2 and BT.CPP
/// require).
pub fn open_btlog(path: &Path, tree: &mut Tree, registry: &Registry) -> Result<Btlog, String> {
    if path.extension().and_then(|e| e.to_str()) != Some("btlog") {
        return Err(format!(
            "{}: a replay log's name must end in .btlog (Groot2 opens only those)",
            path.display()
        ));
    }
    let f = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let w = BtlogWriter::new(BufWriter::new(f), tree, registry)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let w = Shared::new(w);
    tree.add_observer(Box::new(w.clone()));
    Ok(w)
}

/// Flush a `.btlog` writer; a write error names the file.
pub fn finish_btlog(w: Btlog, path: &Path) -> Result<(), String> {
    match w.take() {
        Some(w) => w
            .finish()
            .map(|_| ())
            .map_err(|e| format!("{}: {e}", path.display())),
        None => Ok(()),
    }
}

/// Serve `tree` to Groot2 at `at` and say where on stderr. A port that cannot be bound is
/// said once and the run goes on without it.
pub fn attach_groot(tree: &mut Tree, registry: &Registry, at: &HostPort) -> Option<u16> {
    let opts = Groot2Options {
        host: at.host.clone(),
        port: at.port,
        ..Groot2Options::default()
    };
    match Groot2Publisher::start(tree, registry, opts) {
        Ok(g) => {
            let port = g.port();
            let shown = HostPort {
                host: at.host.clone(),
                port,
            };
            eprintln!(
                "groot2: serving the tree on {shown} (PUB on port {})",
                port + 1
            );
            tree.set_inspector(Box::new(g));
            Some(port)
        }
        Err(e) => {
            eprintln!("warning: groot2: {e}; running without it");
            None
        }
    }
}

/// Keep a served tree answering for `d` (nothing is ticked).
pub fn serve_for(tree: &mut Tree, d: Duration) {
    let end = Instant::now() + d;
    while Instant::now() < end {
        tree.inspect();
        std::thread::sleep(
            Duration::from_millis(5).min(end.saturating_duration_since(Instant::now())),
        );
    }
    tree.inspect();
}
