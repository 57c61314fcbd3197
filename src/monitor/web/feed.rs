//! What the web monitor streams, kept between the run loop (which writes it) and the page's
//! connections (each reads it at its own pace): the latest state of the tree, the plot samples
//! and the log lines so far. Memory is bounded: one state, the last samples and lines.

use std::collections::VecDeque;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex, MutexGuard};
use std::time::Duration;

/// Samples kept for a page that connects late.
const MAX_SAMPLES: usize = 20_000;
/// Log lines kept.
const MAX_LINES: usize = 2_000;

#[derive(Default)]
pub struct FeedState {
    /// The latest tree state as JSON, and its version (0: none yet).
    pub state: String,
    pub state_version: u64,
    /// JSON samples; `samples_dropped` were pushed out of the front.
    pub samples: VecDeque<String>,
    pub samples_dropped: u64,
    pub lines: VecDeque<String>,
    pub lines_dropped: u64,
    /// The run is over: connections end once they have sent everything.
    pub closed: bool,
}

#[derive(Default)]
pub struct Feed {
    st: Mutex<FeedState>,
    cv: Condvar,
    /// Pages connected now: the run loop snapshots the tree only while one is.
    pub clients: AtomicUsize,
}

impl Feed {
    pub fn lock(&self) -> MutexGuard<'_, FeedState> {
        self.st.lock().unwrap_or_else(|e| e.into_inner())
    }

    pub fn connected(&self) -> bool {
        self.clients.load(Ordering::Relaxed) > 0
    }

    pub fn set_state(&self, json: String) {
        let mut st = self.lock();
        st.state = json;
        st.state_version += 1;
        self.cv.notify_all();
    }

    pub fn push_sample(&self, json: String) {
        let mut st = self.lock();
        st.samples.push_back(json);
        if st.samples.len() > MAX_SAMPLES {
            st.samples.pop_front();
            st.samples_dropped += 1;
        }
        self.cv.notify_all();
    }

    pub fn push_line(&self, json: String) {
        let mut st = self.lock();
        st.lines.push_back(json);
        if st.lines.len() > MAX_LINES {
            st.lines.pop_front();
            st.lines_dropped += 1;
        }
        self.cv.notify_all();
    }

    pub fn close(&self) {
        self.lock().closed = true;
        self.cv.notify_all();
    }
}

/// One page's position in the feed.
#[derive(Default)]
pub struct Cursor {
    state_version: u64,
    /// Absolute indices (counting dropped ones) of the next sample and line to send.
    sample: u64,
    line: u64,
}

impl Cursor {
    /// The events not sent yet, as SSE `data:` blocks; waits up to `wait` for some. `None`
    /// when the feed is closed and everything was sent.
    pub fn next(&mut self, feed: &Feed, wait: Duration) -> Option<String> {
        let mut st = feed.lock();
        loop {
            let mut out = String::new();
            let first = st.samples_dropped;
            for s in st
                .samples
                .iter()
                .skip(self.sample.saturating_sub(first) as usize)
            {
                out.push_str(&format!("data: {s}\n\n"));
            }
            self.sample = first + st.samples.len() as u64;
            let first = st.lines_dropped;
            for l in st
                .lines
                .iter()
                .skip(self.line.saturating_sub(first) as usize)
            {
                out.push_str(&format!("data: {l}\n\n"));
            }
            self.line = first + st.lines.len() as u64;
            if st.state_version != self.state_version {
                self.state_version = st.state_version;
                out.push_str(&format!("data: {}\n\n", st.state));
            }
            if !out.is_empty() {
                return Some(out);
            }
            if st.closed {
                return None;
            }
            let (g, timeout) = feed
                .cv
                .wait_timeout(st, wait)
                .unwrap_or_else(|e| e.into_inner());
            st = g;
            if timeout.timed_out() {
                // A comment keeps proxies and the browser from giving up on a quiet run.
                return Some(": still running\n\n".into());
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_late_page_gets_the_history_then_only_news() {
        let feed = Feed::default();
        feed.push_sample("{\"t\":0}".into());
        feed.set_state("{\"s\":1}".into());
        feed.set_state("{\"s\":2}".into());
        let mut c = Cursor::default();
        let first = c.next(&feed, Duration::from_millis(1)).unwrap();
        assert_eq!(first, "data: {\"t\":0}\n\ndata: {\"s\":2}\n\n");
        assert!(
            c.next(&feed, Duration::from_millis(1))
                .unwrap()
                .starts_with(':')
        );
        feed.push_line("{\"l\":1}".into());
        feed.close();
        assert_eq!(
            c.next(&feed, Duration::from_millis(1)).unwrap(),
            "data: {\"l\":1}\n\n"
        );
        assert_eq!(c.next(&feed, Duration::from_millis(1)), None);
    }
}
