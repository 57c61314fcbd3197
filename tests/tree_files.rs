//! Shipped trees and conversions: every tree in trees/ loads and validates; every BT.CPP
//! fixture converted XML → YAML → XML gives the same document and the same ticks.

use std::path::Path;

use hoist::commands::tick;
use hoist_engine::document::{parse_yaml, to_xml, to_yaml};
use hoist_engine::{Document, Format, TreeBuilder, TreeFiles};

use crate::support::{fixture, registry_with_test_nodes, repo};

#[test]
fn every_shipped_tree_validates() {
    // What `hoist validate` checks them with: built-ins and the linked-in skills.
    let registry =
        hoist::commands::common::registry(&hoist::cli::PluginArgs::default()).expect("registry");
    let mut n = 0;
    for e in std::fs::read_dir(repo().join("trees")).expect("trees/") {
        let p = e.expect("entry").path();
        if !matches!(p.extension().and_then(|e| e.to_str()), Some("xml" | "yaml")) {
            continue;
        }
        let files = TreeFiles::load(&p).unwrap_or_else(|d| panic!("{d}"));
        let d = TreeBuilder::new(&registry).validate(&files);
        assert!(d.is_empty(), "{d}");
        n += 1;
    }
    assert!(n >= 2);
}

/// Convert a fixture to YAML in a temp dir next to copies of its includes, and back.
fn round_trip(xml_path: &Path, dir: &Path) -> (Document, Document, std::path::PathBuf) {
    let original = Document::read(xml_path).expect("fixture parses");
    let yaml = to_yaml(&original);
    let yaml_path = dir
        .join(xml_path.file_name().unwrap_or_default())
        .with_extension("yaml");
    let from_yaml = parse_yaml(&yaml, &yaml_path)
        .unwrap_or_else(|e| panic!("{}: {e}\n{yaml}", xml_path.display()));
    let xml = to_xml(&from_yaml);
    let back = Document::parse(&xml, xml_path, Format::Xml).expect("written XML parses");
    std::fs::write(&yaml_path, &yaml).expect("write yaml");
    (original, back, yaml_path)
}

#[test]
fn every_fixture_survives_xml_to_yaml_to_xml_with_the_same_ticks() {
    let dir = fixture("bt");
    let tmp = tempfile::tempdir().expect("tmp");
    // Includes are relative: give the YAML copies the same neighbours.
    let inc = dir.join("include");
    if inc.is_dir() {
        let to = tmp.path().join("include");
        std::fs::create_dir_all(&to).expect("mkdir");
        for e in std::fs::read_dir(&inc).expect("include/") {
            let p = e.expect("entry").path();
            std::fs::copy(&p, to.join(p.file_name().unwrap_or_default())).expect("copy");
        }
    }
    let mut checked = 0;
    for e in std::fs::read_dir(&dir).expect("fixtures") {
        let p = e.expect("entry").path();
        if p.extension().is_none_or(|x| x != "xml") {
            continue;
        }
        let Ok(doc) = Document::read(&p) else {
            continue;
        };
        // A YAML mapping cannot hold one tree ID twice (hoist refuses such files anyway).
        let mut ids: Vec<&str> = doc.trees.iter().map(|t| t.id.as_str()).collect();
        ids.sort();
        if ids.windows(2).any(|w| w[0] == w[1]) {
            continue;
        }
        let (original, back, yaml_path) = round_trip(&p, tmp.path());
        assert!(
            original.same_content(&back),
            "{}: XML → YAML → XML changed the tree",
            p.display()
        );
        // Same ticks: run the XML and the YAML (non-timing fixtures that load).
        let json: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(p.with_extension("json")).unwrap_or_default(),
        )
        .unwrap_or_default();
        if json.get("timing").is_some() || p.with_extension("subst.json").exists() {
            continue;
        }
        let mut registry = registry_with_test_nodes();
        if let Some(enums) = json.get("enums").and_then(|e| e.as_object()) {
            for (k, v) in enums {
                registry.register_enum(k, v.as_i64().unwrap_or(0));
            }
        }
        let ticks = json.get("ticks").and_then(|t| t.as_u64()).unwrap_or(20);
        let (Ok(mut a), Ok(mut b)) = (
            tick::build(&registry, &p, None),
            tick::build(&registry, &yaml_path, None),
        ) else {
            continue;
        };
        let (ra, rb) = (tick::tick(&mut a, ticks), tick::tick(&mut b, ticks));
        assert_eq!(ra.statuses, rb.statuses, "{}", p.display());
        assert_eq!(ra.blackboard, rb.blackboard, "{}", p.display());
        checked += 1;
    }
    assert!(checked >= 40, "only {checked} fixtures ticked both ways");
}
