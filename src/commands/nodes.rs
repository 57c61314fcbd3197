//! `hoist nodes [--format table|groot|json|yaml-schema]`: the models of every registered
//! node; a table on a terminal, Groot2's XML in a pipe unless `--format` says otherwise.

use std::io::IsTerminal;

use comfy_table::{ContentArrangement, Table};
use hoist_engine::Registry;
use hoist_engine::models::{models_json, tree_nodes_model_xml, yaml_schema};

use crate::cli::{NodesArgs, NodesFormat};
use crate::commands::common::NodeSources;
use crate::exit::Outcome;

pub fn run(args: &NodesArgs) -> Outcome {
    let loaded = NodeSources::from_args(&args.plugins, &[]).and_then(|s| s.registry());
    let (registry, plugins) = match loaded {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    let format = args.format.unwrap_or(if std::io::stdout().is_terminal() {
        NodesFormat::Table
    } else {
        NodesFormat::Groot
    });
    match format {
        NodesFormat::Table => print!("{}", table(&registry)),
        NodesFormat::Groot => print!("{}", tree_nodes_model_xml(&registry, true)),
        NodesFormat::Json => {
            // The node models, and what each plugin's header said about its build.
            let mut v = models_json(&registry);
            v["plugins"] = plugins
                .iter()
                .map(|p| {
                    let i = p.info();
                    serde_json::json!({
                        "path": p.path().display().to_string(),
                        "hoist_version": i.hoist_version,
                        "rustc_version": i.rustc_version,
                        "target": i.target,
                        "debug_build": i.debug_build,
                        "same_build": i.same_build,
                    })
                })
                .collect();
            println!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
        }
        NodesFormat::YamlSchema => println!(
            "{}",
            serde_json::to_string_pretty(&yaml_schema(&registry)).unwrap_or_default()
        ),
    }
    Outcome::Success
}

/// One row per node: ID, kind, where it comes from, its children and its ports (`name:type`,
/// `?` optional, `=default`, `->` output, `<->` in and out).
pub fn table(registry: &Registry) -> String {
    let mut t = Table::new();
    t.load_style(comfy_table::presets::UTF8_FULL_CONDENSED)
        .set_content_arrangement(ContentArrangement::Dynamic)
        .set_header(["ID", "kind", "source", "children", "ports"]);
    if let Some((w, _)) = terminal_width() {
        t.set_width(w);
    }
    for m in registry.manifests() {
        let ports: Vec<String> = m
            .ports
            .iter()
            .map(|p| {
                let arrow = match p.direction {
                    hoist_engine::PortDirection::In => "",
                    hoist_engine::PortDirection::Out => "-> ",
                    hoist_engine::PortDirection::InOut => "<-> ",
                };
                let mut s = format!("{arrow}{}: {}", p.name, p.ty.name);
                if let Some(d) = p.default {
                    s.push_str(&format!(" = {d}"));
                } else if !p.required && p.direction.is_input() {
                    s.push_str(" (optional)");
                }
                s
            })
            .collect();
        let children = match m.children {
            hoist_engine::ChildCount::None => "-".to_owned(),
            c => c.describe(),
        };
        t.add_row([
            m.id.clone(),
            m.kind.as_str().to_owned(),
            m.source.clone(),
            children,
            ports.join("\n"),
        ]);
    }
    format!("{t}\n")
}

/// Columns of the terminal, from `COLUMNS` (comfy-table is built without terminal queries).
fn terminal_width() -> Option<(u16, u16)> {
    let w = std::env::var("COLUMNS").ok()?.parse().ok()?;
    Some((w, 0))
}
