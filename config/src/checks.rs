//! Range checks on a value read from a [`Document`], located at the checked key. A key that
//! holds a placeholder (its problem is already reported) is not checked again.

use crate::document::Document;
use crate::problem::{Problem, within};

/// Problems found by checking values, each at its key's position.
pub struct Checks<'d> {
    doc: &'d Document,
    placeholders: Vec<String>,
    pub problems: Vec<Problem>,
}

impl<'d> Checks<'d> {
    /// Checks of values read from `doc`, skipping the `placeholders` of its reading.
    pub fn new(doc: &'d Document, placeholders: &[String]) -> Checks<'d> {
        Checks {
            doc,
            placeholders: placeholders.to_vec(),
            problems: Vec::new(),
        }
    }

    /// The document checked.
    pub fn document(&self) -> &'d Document {
        self.doc
    }

    /// Whether `key` holds a placeholder (nothing to check there).
    pub fn is_placeholder(&self, key: &str) -> bool {
        self.placeholders.iter().any(|p| within(key, p))
    }

    /// Report `message` at `key`.
    pub fn fail(&mut self, key: &str, message: impl Into<String>) {
        if !self.is_placeholder(key) {
            self.problems.push(self.doc.problem(key, message));
        }
    }

    /// `v` must lie in `[lo, hi]` (written with `unit`, which may be empty).
    pub fn range(&mut self, key: &str, v: f64, lo: f64, hi: f64, unit: &str) -> f64 {
        if !(v >= lo && v <= hi) {
            self.fail(
                key,
                format!("must be from {lo} to {hi}{}, got {}", sp(unit), shown(v)),
            );
        }
        v
    }

    /// `v` must lie in `(lo, hi]`.
    pub fn above(&mut self, key: &str, v: f64, lo: f64, hi: f64, unit: &str) -> f64 {
        if !(v > lo && v <= hi) {
            self.fail(
                key,
                format!(
                    "must be above {lo} and at most {hi}{}, got {}",
                    sp(unit),
                    shown(v)
                ),
            );
        }
        v
    }

    /// Every item of `v` must lie in `[lo, hi]`.
    pub fn each<const N: usize>(
        &mut self,
        key: &str,
        v: [f64; N],
        lo: f64,
        hi: f64,
        unit: &str,
    ) -> [f64; N] {
        if let Some(bad) = v.iter().find(|x| !(**x >= lo && **x <= hi)) {
            self.fail(
                key,
                format!(
                    "every value must be from {lo} to {hi}{}, got {}",
                    sp(unit),
                    shown(*bad)
                ),
            );
        }
        v
    }
}

fn sp(unit: &str) -> String {
    if unit.is_empty() || unit.starts_with('°') {
        unit.to_owned()
    } else {
        format!(" {unit}")
    }
}

/// A number as a message shows it (NaN as NaN).
fn shown(v: f64) -> String {
    if v.is_nan() {
        "NaN".to_owned()
    } else if v.abs() >= 1e9 || (v != 0.0 && v.abs() < 1e-6) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
