//! The documentation is checked, not trusted: the skills' port tables are generated from
//! `hoist nodes --format json` (regenerate with `HOIST_BLESS=1 cargo test --test tests docs::`),
//! the README stays short, and no guide points outside the repository.

use std::fmt::Write as _;
use std::path::Path;

use crate::support::{hoist, repo};

const PORTS_DOC: &str = "docs/skills-ports.md";

/// Markdown for every node that is not an engine built-in, in `hoist nodes`' order.
fn render_skill_ports(models: &serde_json::Value) -> String {
    let cell = |v: &serde_json::Value| match v {
        serde_json::Value::Null => String::new(),
        serde_json::Value::String(s) => s.replace('|', "\\|"),
        other => other.to_string().replace('|', "\\|"),
    };
    let mut out = String::from(
        "# Skill ports\n\n\
         Generated from `hoist nodes --format json` by `tests/docs.rs` (`HOIST_BLESS=1 cargo test \
         --test tests docs::` rewrites it; the test fails when it is stale). What each skill does: \
         [skills.md](skills.md).\n",
    );
    let nodes = models["nodes"].as_array().map(Vec::as_slice).unwrap_or(&[]);
    for n in nodes.iter().filter(|n| n["source"] != "built-in") {
        let _ = write!(
            out,
            "\n## {}\n\n{} ({}{}).\n",
            cell(&n["id"]),
            cell(&n["description"]).trim_end_matches('.'),
            cell(&n["kind"]),
            if n["long_running"] == true {
                ", long-running"
            } else {
                ""
            }
        );
        let ports = n["ports"].as_array().map(Vec::as_slice).unwrap_or(&[]);
        if ports.is_empty() {
            out.push_str("\nNo ports.\n");
            continue;
        }
        out.push_str("\n| port | direction | type | default | what |\n|---|---|---|---|---|\n");
        for p in ports {
            let default = match (&p["default"], p["required"] == true) {
                (serde_json::Value::Null, true) => "required".to_string(),
                (d, _) => cell(d),
            };
            let _ = writeln!(
                out,
                "| `{}` | {} | `{}` | {} | {} |",
                cell(&p["name"]),
                cell(&p["direction"]),
                cell(&p["type"]),
                default,
                cell(&p["description"])
            );
        }
    }
    out
}

#[test]
fn skill_port_tables_are_generated_from_hoist_nodes() {
    let (code, json, err) = hoist(&["nodes", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let models: serde_json::Value = serde_json::from_str(&json).expect("json");
    let want = render_skill_ports(&models);
    let path = repo().join(PORTS_DOC);
    if std::env::var_os("HOIST_BLESS").is_some() {
        std::fs::write(&path, &want).expect("write the port tables");
    }
    let have = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        have == want,
        "{PORTS_DOC} is stale: regenerate it with `HOIST_BLESS=1 cargo test --test tests docs::`"
    );
}

fn guides() -> Vec<std::path::PathBuf> {
    let mut files = vec![repo().join("README.md")];
    let mut dirs = vec![repo().join("docs")];
    while let Some(d) = dirs.pop() {
        for e in std::fs::read_dir(&d).expect("docs/").flatten() {
            let p = e.path();
            if p.is_dir() {
                dirs.push(p);
            } else if p.extension().is_some_and(|x| x == "md") {
                files.push(p);
            }
        }
    }
    files.sort();
    files
}

/// Relative link targets of a markdown file: `](target)` without a scheme or an anchor only.
fn relative_links(text: &str) -> Vec<&str> {
    text.match_indices("](")
        .filter_map(|(i, _)| {
            let rest = &text[i + 2..];
            let end = rest.find(')')?;
            let target = rest[..end].split('#').next()?;
            (!target.is_empty() && !target.contains("://")).then_some(target)
        })
        .collect()
}

#[test]
fn the_readme_is_short_and_the_guides_stay_inside_the_repository() {
    let readme = std::fs::read_to_string(repo().join("README.md")).expect("README.md");
    assert!(readme.lines().count() <= 200, "README.md is over 200 lines");
    assert!(
        readme.starts_with(
            "# hoist\n\n```sh\ncargo run --release -- run trees/flip_plate.xml\ncargo test --workspace\n```"
        ),
        "README.md must open with the two set-up commands"
    );
    for file in guides() {
        let text = std::fs::read_to_string(&file).expect("read");
        let shown = file
            .strip_prefix(repo())
            .unwrap_or(&file)
            .display()
            .to_string();
        for bad in ["../shared", "/work/", "SPEC", "notes/"] {
            assert!(
                !text.contains(bad),
                "{shown} refers outside the repository: {bad:?}"
            );
        }
        let dir = file.parent().unwrap_or(Path::new("."));
        for link in relative_links(&text) {
            let target = dir.join(link);
            assert!(
                target.exists(),
                "{shown} links to {link}, which does not exist"
            );
            let canon = target.canonicalize().expect("canonicalize");
            assert!(
                canon.starts_with(repo().canonicalize().expect("repo")),
                "{shown} links outside the repository: {link}"
            );
        }
    }
}
