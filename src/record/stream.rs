//! [`Stream`]: the rerun recording stream of one run, with the back end's time line and the
//! first logging error kept for the end of the run.

use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicU64, Ordering};

use super::rr::{AsComponents, EntityPath, RecordingStream, RecordingStreamBuilder};

/// The time line everything is logged on: the back end's clock (virtual time in the simulator,
/// the robot's monotonic clock on the real robot), in seconds.
pub const TIMELINE: &str = "backend_time";

/// The application id the viewer groups recordings by.
pub const APP_ID: &str = "hoist";

pub struct Stream {
    rec: RecordingStream,
    /// Back-end time (ns) of the tick in progress, for what carries no time of its own (the
    /// planners' calls): the clock moves only between ticks.
    now_ns: AtomicU64,
    error: Mutex<Option<String>>,
}

impl Stream {
    /// Create `path` (now: a bad path fails before the run starts) and stream into it.
    pub fn create(path: &Path, name: &str) -> Result<Stream, String> {
        let rec = RecordingStreamBuilder::new(APP_ID)
            .recording_name(name)
            // `--record` asked for it: not turned off by a RERUN=off in the environment.
            .enabled(true)
            .save(path)
            .map_err(|e| format!("cannot record to {}: {e}", path.display()))?;
        Ok(Stream {
            rec,
            now_ns: AtomicU64::new(0),
            error: Mutex::new(None),
        })
    }

    pub fn set_now(&self, time_s: f64) {
        self.now_ns
            .store((time_s.max(0.0) * 1e9).round() as u64, Ordering::SeqCst);
    }

    pub fn now_s(&self) -> f64 {
        self.now_ns.load(Ordering::SeqCst) as f64 * 1e-9
    }

    /// Log `what` at `path` at back-end time `time_s`. The time is set on this thread's view of
    /// the stream, so calls from several threads do not mix their times.
    pub fn log_at(&self, time_s: f64, path: impl Into<EntityPath>, what: &impl AsComponents) {
        self.rec.set_duration_secs(TIMELINE, time_s);
        let r = self.rec.log(path, what);
        self.keep(r);
    }

    /// Log `what` at the current tick's time.
    pub fn log_now(&self, path: impl Into<EntityPath>, what: &impl AsComponents) {
        self.log_at(self.now_s(), path, what);
    }

    /// Log `what` for the whole recording (geometry that never changes).
    pub fn log_static(&self, path: impl Into<EntityPath>, what: &impl AsComponents) {
        let r = self.rec.log_static(path, what);
        self.keep(r);
    }

    fn keep<E: std::fmt::Display>(&self, r: Result<(), E>) {
        if let Err(e) = r {
            self.error
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .get_or_insert_with(|| e.to_string());
        }
    }

    /// Write everything out and close the file (later calls go nowhere); the first error of
    /// the run, if any.
    pub fn close(&self) -> Result<(), String> {
        let flushed = self.rec.flush_blocking().map_err(|e| e.to_string());
        // Swapping the file sink out drops it, which finishes the file.
        self.rec.disconnect();
        let logged = self.error.lock().unwrap_or_else(|e| e.into_inner()).take();
        match (logged, flushed) {
            (Some(e), _) | (None, Err(e)) => Err(e),
            (None, Ok(())) => Ok(()),
        }
    }
}
