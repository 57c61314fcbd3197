//! Runs one world as its own `hoist run` process, so that a world which crashes, aborts or
//! hangs costs that world only: the process's output goes to a log next to its report, and a
//! run still going after the wall-clock bound is killed (on top of the scenario's own
//! simulated-time limit, which ends a run that loops in virtual time).

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::Value;

use super::outcome::Exit;
use crate::cli::PluginArgs;

/// How each world's process is started.
#[derive(Clone, Debug)]
pub struct Launcher {
    /// The `hoist` executable.
    pub exe: PathBuf,
    pub tree: PathBuf,
    pub plugins: PluginArgs,
    /// Wall-clock bound of one run (s).
    pub timeout_s: u64,
}

/// What one run left behind.
pub struct Ran {
    pub exit: Exit,
    pub report: Option<Value>,
    pub wall_s: f64,
}

impl Launcher {
    /// Run the world in `scenario`, writing `report` and the process's output to `log`.
    pub fn run(&self, scenario: &Path, report: &Path, log: &Path) -> Ran {
        let began = Instant::now();
        let _ = std::fs::remove_file(report);
        let exit = self.spawn_and_wait(scenario, report, log);
        let report = std::fs::read_to_string(report)
            .ok()
            .and_then(|t| serde_json::from_str(&t).ok());
        Ran {
            exit,
            report,
            wall_s: began.elapsed().as_secs_f64(),
        }
    }

    fn spawn_and_wait(&self, scenario: &Path, report: &Path, log: &Path) -> Exit {
        let out = match std::fs::File::create(log) {
            Ok(f) => f,
            Err(e) => {
                return Exit::NotStarted {
                    error: format!("cannot write {}: {e}", log.display()),
                };
            }
        };
        let err = match out.try_clone() {
            Ok(f) => f,
            Err(e) => {
                return Exit::NotStarted {
                    error: e.to_string(),
                };
            }
        };
        let mut cmd = Command::new(&self.exe);
        cmd.arg("run")
            .arg(&self.tree)
            .arg("--scenario")
            .arg(scenario)
            .arg("--report")
            .arg(report)
            .arg("--quiet");
        for p in &self.plugins.plugins {
            cmd.arg("--plugin").arg(p);
        }
        if self.plugins.no_builtin_skills {
            cmd.arg("--no-builtin-skills");
        }
        cmd.stdin(Stdio::null()).stdout(out).stderr(err);
        let mut child = match cmd.spawn() {
            Ok(c) => c,
            Err(e) => {
                return Exit::NotStarted {
                    error: format!("{}: {e}", self.exe.display()),
                };
            }
        };
        let limit = Duration::from_secs(self.timeout_s);
        let began = Instant::now();
        loop {
            match child.try_wait() {
                Ok(Some(status)) => {
                    return match status.code() {
                        Some(code) => Exit::Code { code },
                        None => Exit::Signal,
                    };
                }
                Ok(None) if began.elapsed() >= limit => {
                    let _ = child.kill();
                    let _ = child.wait();
                    return Exit::Timeout {
                        after_s: self.timeout_s,
                    };
                }
                Ok(None) => std::thread::sleep(Duration::from_millis(20)),
                Err(e) => {
                    let _ = child.kill();
                    return Exit::NotStarted {
                        error: e.to_string(),
                    };
                }
            }
        }
    }
}
