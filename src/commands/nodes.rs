//! `hoist nodes [--format groot|json|yaml-schema]`: the models of every registered node.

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
    match args.format {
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
