//! [`BackendClock`]: the tree's clock is the back end's — virtual time in the simulator, the
//! robot's monotonic clock on the real robot.

use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Duration;

use hoist_engine::Clock;
use hoist_robot::{BackendError, SharedBackend};

/// Reads time from a [`hoist_robot::Backend`]; sleeping on it lets the back end advance (the
/// simulator steps its physics, the real back end waits while its streams run).
///
/// `now` is the back end's time as of the last sleep, kept in an atomic: skills read the clock
/// while they may hold the back end's lock, so reading it must not lock. Only the run loop
/// sleeps (between ticks), and only it moves time. An error from the back end while advancing
/// is kept for the run loop ([`BackendClock::take_error`]).
pub struct BackendClock {
    backend: SharedBackend,
    now_ns: AtomicU64,
    error: Mutex<Option<BackendError>>,
}

fn nanos(s: f64) -> u64 {
    (s.max(0.0) * 1e9).round() as u64
}

impl BackendClock {
    pub fn new(backend: SharedBackend) -> BackendClock {
        let now = backend.lock().unwrap_or_else(|e| e.into_inner()).now_s();
        BackendClock {
            backend,
            now_ns: AtomicU64::new(nanos(now)),
            error: Mutex::new(None),
        }
    }

    /// The back end's time (s) as of the last sleep.
    pub fn now_s(&self) -> f64 {
        self.now_ns.load(Ordering::SeqCst) as f64 * 1e-9
    }

    /// The error the back end gave while advancing, if any (taken once).
    pub fn take_error(&self) -> Option<BackendError> {
        self.error.lock().unwrap_or_else(|e| e.into_inner()).take()
    }
}

impl Clock for BackendClock {
    fn now(&self) -> Duration {
        Duration::from_nanos(self.now_ns.load(Ordering::SeqCst))
    }

    fn sleep(&self, d: Duration) {
        let mut b = self.backend.lock().unwrap_or_else(|e| e.into_inner());
        if let Err(e) = b.advance(d.as_secs_f64()) {
            self.error
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .get_or_insert(e);
        }
        self.now_ns.store(nanos(b.now_s()), Ordering::SeqCst);
    }
}
