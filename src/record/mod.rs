//! [`Recorder`]: a whole run as a rerun.io recording (`hoist run --record FILE.rrd`), to replay
//! in the rerun viewer (`rerun FILE.rrd`). Compiled only with the `rerun` feature.
//!
//! Everything is on one time line, `backend_time`: the back end's clock (s). The entities:
//!
//! | entity | what | when |
//! |---|---|---|
//! | `world` | z-up view coordinates | static |
//! | `world/table`, `world/obstacles`, `world/robot/frame/*` | boxes, frame primitives | static |
//! | `world/pulley`, `world/camera` | pulley pin and guide sheave; the camera (pinhole) | static |
//! | `world/robot/{left,right}/<link>` | world ← link (FK of the measured joints and gripper) | each step |
//! | `world/robot/{left,right}/<link>/<k>` | the link's URDF collision primitives | static |
//! | `world/plate`, `world/plate/box` | the plate's pose (simulator) and box | each step / static |
//! | `world/rope/pulling`, `world/rope/tackle` | the rope: guide to end; pin to hook to plate (simulator) | each step |
//! | `world/point_cloud` | each depth-camera frame a skill took | at the frame's time |
//! | `world/planner/goals/<arm>` | sampled goals coloured by Q | when planned |
//! | `world/planner/init_goal/<arm>` | the chosen init-goal pair (arrow) | when planned |
//! | `world/planner/push/{trajectory,forces}` | the planned push and its forces (1 cm/N) | when planned |
//! | `tree/<i>_<node>/...` | each node's status (state time line) | each transition |
//! | `tree_log` | every transition as text | each transition |
//! | `plots/...` | plate tilt, hook tension, hand forces (simulator); wrist forces (robot) | each step |
//!
//! A step is recorded every [`STATE_PERIOD_S`] of back-end time, and at the start and the end.
//! The recorder reads the back end between ticks and sees the camera frames the skills take
//! ([`camera::CameraTap`]); it takes no frames and draws no random numbers of its own, so a
//! recorded run is the same run as an unrecorded one.

mod camera;
mod convert;
mod planner;
mod read;
mod rr;
mod scene;
mod state;
mod stream;
mod tree;

#[cfg(test)]
mod tests;

use std::path::Path;
use std::sync::Arc;

use hoist_engine::Tree;
use hoist_skills::viz::Viz;

pub use camera::POINT_CLOUD;
pub use planner::FORCE_SCALE_M_PER_N;
pub use read::Recording;
pub use stream::{APP_ID, TIMELINE};
pub use tree::{TREE, TREE_LOG, node_entities};

use crate::run::{Attach, RunWatcher, Session, World};
use planner::PlanRecorder;
use stream::Stream;
use tree::TreeTimeline;

/// Back-end time between recorded steps (s): 20 Hz, smooth in the viewer and a few MB for a
/// minute-long run.
pub const STATE_PERIOD_S: f64 = 0.05;

/// Records one run into an `.rrd` file.
pub struct Recorder {
    stream: Arc<Stream>,
    last_step_s: Option<f64>,
}

impl Recorder {
    /// Create the file (a bad path is an error now, before the run) and name the recording.
    pub fn create(path: &Path, name: &str) -> Result<Recorder, String> {
        Ok(Recorder {
            stream: Arc::new(Stream::create(path, name)?),
            last_step_s: None,
        })
    }

    /// What the session needs: the camera tap on its back end and the planners' sink.
    pub fn attach(&self) -> Attach {
        let stream = self.stream.clone();
        Attach {
            backend: Some(Box::new(move |b| camera::CameraTap::wrap(b, stream))),
            viz: Viz::attached(Arc::new(PlanRecorder {
                stream: self.stream.clone(),
            })),
        }
    }

    fn step(&mut self, session: &Session, time_s: f64) {
        self.stream.set_now(time_s);
        state::log_state(&self.stream, session, time_s);
        self.last_step_s = Some(time_s);
    }
}

impl RunWatcher for Recorder {
    fn started(&mut self, session: &Session, tree: &mut Tree, time_s: f64) {
        scene::log_scene(&self.stream, &session.context);
        if let World::Sim(sim) = &session.world {
            let half = sim
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .plate_geometry()
                .half;
            scene::log_plate(&self.stream, &half);
        }
        let timeline = TreeTimeline::new(self.stream.clone(), tree);
        tree.add_observer(Box::new(timeline));
        self.step(session, time_s);
    }

    fn before_tick(&mut self, session: &Session, time_s: f64) {
        self.stream.set_now(time_s);
        if self
            .last_step_s
            .is_none_or(|last| time_s - last >= STATE_PERIOD_S - 1e-9)
        {
            self.step(session, time_s);
        }
    }

    fn finished(&mut self, session: &Session, _tree: &Tree, time_s: f64) -> Result<(), String> {
        if self.last_step_s != Some(time_s) {
            self.step(session, time_s);
        }
        self.stream
            .close()
            .map_err(|e| format!("the recording is incomplete: {e}"))
    }
}
