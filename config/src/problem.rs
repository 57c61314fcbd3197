//! A located problem in a file, and what a reading returns.

use std::fmt;

/// Where a node is: a source (a file, or a `--set KEY=VALUE`) and, in a file, its 1-based line
/// and column.
#[derive(Clone, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Location {
    /// The file name as given, or `--set KEY=VALUE`.
    pub source: String,
    /// 1-based line and column; `None` where the source is not a file (a `--set`).
    pub line_col: Option<(usize, usize)>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.source)?;
        if let Some((l, c)) = self.line_col {
            write!(f, ":{l}:{c}")?;
        }
        Ok(())
    }
}

/// One problem: where, which key (dotted path, list items as `[i]`; empty for the whole file),
/// and what is wrong.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Problem {
    pub at: Location,
    pub key: String,
    pub message: String,
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.key.is_empty() {
            write!(f, "{}: {}", self.at, self.message)
        } else {
            write!(f, "{}: {}: {}", self.at, self.key, self.message)
        }
    }
}

/// Every problem of a file, in file order, one per line when displayed.
#[derive(Clone, Debug, Default, PartialEq, Eq, thiserror::Error)]
#[error("{}", lines(.0))]
pub struct Problems(pub Vec<Problem>);

fn lines(p: &[Problem]) -> String {
    p.iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

impl Problems {
    /// In file order (sources in the order given, then line and column), duplicates dropped,
    /// at most [`crate::limits::MAX_PROBLEMS`] with a last line counting the rest.
    pub fn sorted(mut problems: Vec<Problem>, sources: &[String]) -> Problems {
        let rank = |p: &Problem| {
            (
                sources
                    .iter()
                    .position(|s| *s == p.at.source)
                    .unwrap_or(usize::MAX),
                p.at.line_col,
            )
        };
        problems.sort_by_key(|p| rank(p));
        problems.dedup();
        let max = crate::limits::MAX_PROBLEMS;
        if problems.len() > max {
            let more = problems.len() - max;
            let at = problems[max].at.clone();
            problems.truncate(max);
            problems.push(Problem {
                at,
                key: String::new(),
                message: format!("and {more} more problems"),
            });
        }
        Problems(problems)
    }

    pub fn is_empty(&self) -> bool {
        self.0.is_empty()
    }

    pub fn len(&self) -> usize {
        self.0.len()
    }

    pub fn iter(&self) -> std::slice::Iter<'_, Problem> {
        self.0.iter()
    }
}

/// What [`crate::Document::read`] gives: the value (with placeholders where the file was wrong;
/// `None` if not even a placeholder could be made), every problem found, and the key paths that
/// hold placeholders — checks of the value should say nothing about those.
#[derive(Debug)]
pub struct Reading<T> {
    pub value: Option<T>,
    pub problems: Vec<Problem>,
    pub placeholders: Vec<String>,
}

impl<T> Reading<T> {
    /// Whether `key` is, or lies under, a placeholder.
    pub fn is_placeholder(&self, key: &str) -> bool {
        self.placeholders.iter().any(|p| within(key, p))
    }
}

/// Whether key path `key` is `prefix` or lies under it.
pub(crate) fn within(key: &str, prefix: &str) -> bool {
    prefix.is_empty()
        || key == prefix
        || key
            .strip_prefix(prefix)
            .is_some_and(|rest| rest.starts_with('.') || rest.starts_with('['))
}
