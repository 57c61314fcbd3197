//! hoist-config: strict reading of the YAML files people write for hoist (scenario files, robot
//! files) into serde types, reporting **every** problem at once, each as
//! `FILE:LINE:COL: key.path: message`.
//!
//! Parsing is separated from meaning: [`Document`] is the YAML as written (a tree of positioned
//! nodes, built iteratively from saphyr-parser's events within [`limits`]); [`Document::read`]
//! deserializes it into any `serde::Deserialize` type and, where serde would stop at the first
//! wrong type, missing key or unknown key, records the problem, puts a placeholder in its place
//! and reads on, so a file with five mistakes yields five messages. Range checks on the typed
//! value ([`Checks`]) are located with [`Document::position`].
//!
//! The serde types stay the single description of a file's keys, types and defaults: nothing
//! here knows about scenarios or robots. It does not read trees (the engine's XML/YAML loader
//! does) and does not write YAML (serde-saphyr does).
//!
//! ```
//! #[derive(serde::Deserialize)]
//! #[allow(dead_code)]
//! struct Plate { h_mm: f64, mass_kg: f64 }
//! let doc = hoist_config::Document::parse("h_mm: .nan\nmas_kg: 3\n", "p.yaml").unwrap();
//! let problems = doc.read::<Plate>().problems;
//! let text: Vec<String> = problems.iter().map(ToString::to_string).collect();
//! assert_eq!(text, [
//!     "p.yaml:1:1: mass_kg: missing (a number is needed)",
//!     "p.yaml:1:7: h_mm: is NaN (not a number): a finite number is needed",
//!     "p.yaml:2:1: mas_kg: unknown key; did you mean `mass_kg`?",
//! ]);
//! ```

mod checks;
mod de;
mod document;
pub mod limits;
mod problem;

pub use checks::Checks;
pub use document::{Document, Node, NodeValue, read_text};
pub use problem::{Location, Problem, Problems, Reading};
