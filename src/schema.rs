//! JSON Schemas (draft 2020-12) of the files people write, for editors and CI: scenario files
//! and robot files derived from their serde types (the same types that read them, so a key, a
//! type, an enum or a default cannot differ), with the ranges of `scenario::file::ranges` and
//! `hoist_ur3e::robot_file::ranges`; the YAML tree format from the node registry.
//!
//! The schemas only help editors: the file readers stay the judges (they also check what a
//! schema cannot say, such as a camera looking at its own position).

use hoist_engine::Registry;
use schemars::generate::SchemaSettings;
use serde_json::Value;

use crate::scenario::ScenarioFile;

/// Where a schema says it lives: `$id` is `{repository}/schemas/{name}.schema.json`.
pub fn schema_id(name: &str) -> String {
    format!(
        "{}/schemas/{name}.schema.json",
        env!("CARGO_PKG_REPOSITORY")
    )
}

fn derived<T: schemars::JsonSchema>(name: &str, title: &str) -> Value {
    let schema = SchemaSettings::draft2020_12()
        .into_generator()
        .into_root_schema_for::<T>();
    let mut v = schema.to_value();
    if let Some(m) = v.as_object_mut() {
        // `$schema` first, then `$id` and the title, as editors show them.
        let rest = std::mem::take(m);
        m.insert("$schema".into(), rest["$schema"].clone());
        m.insert("$id".into(), schema_id(name).into());
        m.insert("title".into(), title.into());
        m.extend(
            rest.into_iter()
                .filter(|(k, _)| k != "$schema" && k != "title"),
        );
    }
    v
}

/// The scenario file's schema (`hoist schema scenario`).
pub fn scenario() -> Value {
    derived::<ScenarioFile>("scenario", "hoist scenario file")
}

/// The robot file's schema (`hoist schema robot`).
pub fn robot() -> Value {
    derived::<hoist_ur3e::robot_file::RobotFileDoc>("robot", "hoist robot file")
}

/// The YAML tree format for the nodes of `registry` (`hoist schema tree`).
pub fn tree(registry: &Registry) -> Value {
    hoist_engine::models::yaml_schema(registry)
}
