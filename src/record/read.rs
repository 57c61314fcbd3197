//! [`Recording`]: a recording read back with rerun's own decoder (the one the viewer loads files
//! with) into its chunks, to check what a run wrote — the tests do. `rerun rrd verify FILE`
//! (the CLI of `pip install rerun-sdk`) checks a file the same way from the shell.

use std::collections::BTreeSet;
use std::path::Path;

use re_sdk::external::re_log_encoding::DecoderApp;

use super::rr::{Chunk, Component, ComponentDescriptor, LogMsg, StoreKind, TimelineName};
use super::stream::TIMELINE;

/// The recording stored in a file.
pub struct Recording {
    /// The application id the viewer groups it under (`hoist`).
    pub application_id: String,
    chunks: Vec<Chunk>,
}

impl Recording {
    /// Decode `path`: one recording (a blueprint, if any, is left out).
    pub fn load(path: &Path) -> Result<Recording, String> {
        let what = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let file = std::fs::File::open(path).map_err(|e| what(&e))?;
        let mut store = None;
        let mut chunks = Vec::new();
        for msg in DecoderApp::decode_eager(std::io::BufReader::new(file)).map_err(|e| what(&e))? {
            let msg = msg.map_err(|e| what(&e))?;
            let id = msg.store_id().clone();
            if id.kind() != StoreKind::Recording {
                continue;
            }
            if store.get_or_insert_with(|| id.clone()) != &id {
                return Err(what(&"more than one recording in the file"));
            }
            if let LogMsg::ArrowMsg(_, arrow) = &msg {
                chunks.push(Chunk::from_arrow_msg(arrow).map_err(|e| what(&e))?);
            }
        }
        let store = store.ok_or_else(|| what(&"no recording in the file"))?;
        Ok(Recording {
            application_id: store.application_id().to_string(),
            chunks,
        })
    }

    /// Every entity with data, as `/a/b` strings.
    pub fn entity_paths(&self) -> BTreeSet<String> {
        self.chunks
            .iter()
            .map(|c| c.entity_path().to_string())
            .collect()
    }

    /// First and last time (s) of data on the back end's time line.
    pub fn time_range_s(&self) -> Option<(f64, f64)> {
        let timeline = TimelineName::from(TIMELINE);
        let times = self
            .chunks
            .iter()
            .filter_map(|c| c.timelines().get(&timeline))
            .flat_map(|t| t.times_raw().iter().copied());
        let (lo, hi) = times.fold((i64::MAX, i64::MIN), |(lo, hi), t| (lo.min(t), hi.max(t)));
        (lo <= hi).then_some((lo as f64 * 1e-9, hi as f64 * 1e-9))
    }

    /// How many times `entity` was logged on the time line.
    pub fn rows(&self, entity: &str) -> usize {
        let timeline = TimelineName::from(TIMELINE);
        self.of(entity)
            .filter_map(|c| c.timelines().get(&timeline))
            .map(|t| t.times_raw().len())
            .sum()
    }

    /// The last value of `component` at `entity` on the time line, or its static value.
    pub fn latest<C: Component>(
        &self,
        entity: &str,
        component: &ComponentDescriptor,
    ) -> Option<Vec<C>> {
        let timeline = TimelineName::from(TIMELINE);
        let mut best: Option<(i64, Vec<C>)> = None;
        for c in self.of(entity) {
            let times: Vec<i64> = match c.timelines().get(&timeline) {
                Some(t) => t.times_raw().to_vec(),
                None if c.is_static() => vec![i64::MIN; c.num_rows()],
                None => continue,
            };
            for (row, t) in times.into_iter().enumerate() {
                // A row that logged other components holds none of this one.
                let Some(Ok(v)) = c.component_batch::<C>(component.component, row) else {
                    continue;
                };
                if !v.is_empty() && best.as_ref().is_none_or(|(bt, _)| t >= *bt) {
                    best = Some((t, v));
                }
            }
        }
        best.map(|(_, v)| v)
    }

    fn of<'a>(&'a self, entity: &'a str) -> impl Iterator<Item = &'a Chunk> + 'a {
        self.chunks
            .iter()
            .filter(move |c| c.entity_path().to_string() == entity)
    }
}
