//! [`RunWatcher`]: something that follows a run from the run loop — the rerun recorder
//! (`hoist run --record`) — and [`Attach`]: what it hooks into the back end and the skills
//! before the run is assembled.

use hoist_engine::Tree;
use hoist_robot::SharedBackend;
use hoist_skills::viz::Viz;

use super::session::Session;

/// Told by the run loop where the run is, on the back end's clock (s).
pub trait RunWatcher {
    /// The tree is built (observers may be added) and about to be ticked first.
    fn started(&mut self, session: &Session, tree: &mut Tree, time_s: f64);
    /// A tick is about to start.
    fn before_tick(&mut self, session: &Session, time_s: f64);
    /// A tick is over.
    fn after_tick(&mut self, _session: &Session, _tree: &Tree, _time_s: f64) {}
    /// The run is over, however it ended. An error becomes a warning of the report.
    fn finished(&mut self, session: &Session, tree: &Tree, time_s: f64) -> Result<(), String>;
}

/// Attached to a run's back end and skill context when the session is made; the default
/// attaches nothing.
#[derive(Default)]
pub struct Attach {
    /// Wraps the back end that the skills and the clock use (the simulator's ground truth is
    /// still read unwrapped).
    pub backend: Option<Box<dyn FnOnce(SharedBackend) -> SharedBackend>>,
    /// The planners' sink ([`hoist_skills::support::SkillContext::viz`]).
    pub viz: Viz,
}

impl Attach {
    pub(super) fn wrap(&mut self, backend: SharedBackend) -> SharedBackend {
        match self.backend.take() {
            Some(f) => f(backend),
            None => backend,
        }
    }
}
