//! [`WatchRun`]: what `hoist run`'s `--groot`, `--btlog`, `--monitor` and `--pace` add to a run,
//! as one [`RunWatcher`] of the run loop.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use hoist_engine::{NodeStatus, Registry, Tree};
use hoist_robot::ArmId;

use super::web::{Sample, WebMonitor};
use super::{Btlog, HostPort, attach_groot, finish_btlog, open_btlog};
use crate::run::{RunWatcher, Session, World};

/// The flags.
#[derive(Clone, Debug, Default)]
pub struct WatchOptions {
    pub groot: Option<HostPort>,
    pub btlog: Option<PathBuf>,
    pub monitor: Option<HostPort>,
    /// Run at this many times real time (the simulator; the robot keeps its own pace).
    pub pace: Option<f64>,
}

impl WatchOptions {
    pub fn any(&self) -> bool {
        self.groot.is_some()
            || self.btlog.is_some()
            || self.monitor.is_some()
            || self.pace.is_some()
    }

    /// Bad values, before anything starts.
    pub fn check(&self) -> Result<(), String> {
        if let Some(p) = self.pace
            && !(p.is_finite() && p > 0.0)
        {
            return Err(format!("--pace {p}: must be a factor > 0 (1 = real time)"));
        }
        if let Some(p) = &self.btlog
            && p.extension().and_then(|e| e.to_str()) != Some("btlog")
        {
            return Err(format!(
                "{}: a replay log's name must end in .btlog (Groot2 opens only those)",
                p.display()
            ));
        }
        Ok(())
    }
}

pub struct WatchRun {
    opts: WatchOptions,
    registry: Registry,
    title: String,
    btlog: Option<Btlog>,
    web: Option<WebMonitor>,
    /// Wall time and run time when the first tick started (for `--pace`).
    pace_origin: Option<(Instant, f64)>,
    /// Problems to put in the report (a log that could not be written).
    errors: Vec<String>,
}

impl WatchRun {
    pub fn new(opts: WatchOptions, registry: Registry, title: String) -> WatchRun {
        WatchRun {
            opts,
            registry,
            title,
            btlog: None,
            web: None,
            pace_origin: None,
            errors: Vec::new(),
        }
    }
}

/// The plots' quantities now: the simulator's ground truth, the back end's wrist forces.
fn sample(session: &Session) -> Sample {
    let mut s = Sample::default();
    if let World::Sim(sim) = &session.world {
        let gt = sim.lock().unwrap_or_else(|e| e.into_inner()).ground_truth();
        s.tilt_deg = Some(gt.tilt_deg);
        s.hand_n = [Some(gt.hand_force_n[0]), Some(gt.hand_force_n[1])];
    }
    let mut b = session.backend.lock().unwrap_or_else(|e| e.into_inner());
    for (k, arm) in ArmId::BOTH.into_iter().enumerate() {
        s.push_n[k] = b.wrench(arm).ok().map(|w| w.force.norm());
    }
    if let World::Robot = session.world {
        s.hand_n = s.push_n;
    }
    s
}

impl RunWatcher for WatchRun {
    fn started(&mut self, _session: &Session, tree: &mut Tree, _time_s: f64) {
        if let Some(p) = &self.opts.btlog {
            match open_btlog(p, tree, &self.registry) {
                Ok(w) => self.btlog = Some(w),
                Err(e) => {
                    eprintln!("warning: {e}");
                    self.errors.push(e);
                }
            }
        }
        if let Some(at) = &self.opts.groot {
            attach_groot(tree, &self.registry, at);
        }
        if let Some(at) = &self.opts.monitor {
            match WebMonitor::start(at, tree, &self.title) {
                Ok(w) => {
                    eprintln!("monitor: {}", w.url());
                    self.web = Some(w);
                }
                Err(e) => eprintln!("warning: monitor: {e}; running without it"),
            }
        }
    }

    fn before_tick(&mut self, _session: &Session, time_s: f64) {
        let Some(pace) = self.opts.pace else { return };
        let (wall0, t0) = *self.pace_origin.get_or_insert((Instant::now(), time_s));
        let due = Duration::from_secs_f64(((time_s - t0) / pace).max(0.0));
        if let Some(wait) = due.checked_sub(wall0.elapsed()) {
            std::thread::sleep(wait);
        }
    }

    fn after_tick(&mut self, session: &Session, tree: &Tree, time_s: f64) {
        if let Some(w) = &mut self.web {
            w.observe(tree, time_s, || sample(session));
        }
    }

    fn finished(&mut self, session: &Session, tree: &Tree, time_s: f64) -> Result<(), String> {
        if let Some(w) = &mut self.web {
            let outcome = match tree.view().last(hoist_engine::NodeId(0)) {
                NodeStatus::Success => "SUCCESS",
                NodeStatus::Failure => "FAILURE",
                _ => "HALTED",
            };
            w.finish(tree, time_s, outcome, sample(session));
        }
        if let (Some(w), Some(p)) = (self.btlog.take(), &self.opts.btlog)
            && let Err(e) = finish_btlog(w, p)
        {
            self.errors.push(e);
        }
        match self.errors.is_empty() {
            true => Ok(()),
            false => Err(self.errors.join("; ")),
        }
    }
}
