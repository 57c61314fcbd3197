//! `hoist experiment sweep`, reduced: a few worlds of the default distribution, run once whole
//! and once as two shards merged. Checks what holds whatever the worlds' outcomes: the merged
//! shards equal the whole sweep (so the same seed gave the same worlds and outcomes in other
//! processes), every world ended by itself with a report, every failure is clean (exit 1, a
//! report, the rope held, no drop) and has its reproducer, and the plots are SVG. The success
//! rate is not asserted here (docs/sweep.md has the measured one).

use std::path::Path;

use serde_json::Value;

use crate::support::hoist;

/// Worlds in the reduced sweep (each runs twice: whole and sharded).
const N: &str = "8";
const SEED: &str = "3";

fn sweep(out: &Path, extra: &[&str]) -> (i32, String, String) {
    let mut args = vec![
        "experiment",
        "sweep",
        "--n",
        N,
        "--seed",
        SEED,
        "--jobs",
        "2",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(extra);
    hoist(&args)
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn a_reduced_sweep_is_reproducible_and_its_shards_merge_to_it() {
    let dir = tempfile::tempdir().expect("tmp");
    let whole = dir.path().join("whole");
    let (code, stdout, stderr) = sweep(&whole, &[]);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert!(stdout.contains("success: "), "{stdout}");
    assert!(stderr.contains(&format!("[{N}/{N}] ")), "{stderr}");

    let mut shards = Vec::new();
    for i in 0..2 {
        let d = dir.path().join(format!("shard{i}"));
        let (code, stdout, stderr) = sweep(&d, &["--shard", &format!("{i}/2"), "--quiet"]);
        assert_eq!(code, 0, "{stdout}{stderr}");
        assert!(stdout.contains(&format!("shard {i}/2: ")), "{stdout}");
        assert!(d.join("shard.json").is_file() && !d.join("summary.json").exists());
        shards.push(d);
    }
    let merged = dir.path().join("merged");
    let mut args = vec!["experiment", "merge", "--out", merged.to_str().unwrap()];
    args.extend(shards.iter().map(|d| d.to_str().unwrap()));
    let (code, stdout, stderr) = hoist(&args);
    assert_eq!(code, 0, "{stdout}{stderr}");
    assert_eq!(
        read(&whole.join("summary.json")),
        read(&merged.join("summary.json")),
        "the merged shards differ from the whole sweep"
    );

    let summary: Value = serde_json::from_str(&read(&whole.join("summary.json"))).unwrap();
    assert_eq!(summary["worlds"], 8);
    assert_eq!(summary["counts"]["crashed"], 0, "{summary:#}");
    let results = summary["results"].as_array().unwrap();
    for r in results {
        let id = r["id"].as_str().unwrap();
        assert!(r["report"].as_bool().unwrap(), "{id}: no report");
        assert_eq!(r["rope_drops"], 0, "{id}: {r:#}");
        assert!(
            r["violations"].as_array().unwrap().is_empty(),
            "{id}: {r:#}"
        );
        match r["outcome"].as_str().unwrap() {
            "succeeded" => assert_eq!(r["exit"]["code"], 0),
            "failed" => {
                assert_eq!(r["exit"]["code"], 1, "{id}");
                assert!(r["clean"].as_bool().unwrap(), "{id}: {r:#}");
                for out in [&whole, &merged] {
                    let text = read(&out.join("failures").join(format!("{id}.yaml")));
                    let first = text.lines().next().unwrap();
                    assert!(first.starts_with("# It ended: failed at "), "{first}");
                    // The reproducer is a scenario that loads.
                    hoist::scenario::load_str(&text, Path::new(id), Path::new("."), &[])
                        .unwrap_or_else(|e| panic!("{id}: {e}"));
                }
            }
            other => panic!("{id}: {other}"),
        }
    }
    let taxonomy: u64 = summary["taxonomy"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t["count"].as_u64().unwrap())
        .sum();
    assert_eq!(taxonomy, summary["counts"]["failed"].as_u64().unwrap());
    for p in summary["parameters"].as_array().unwrap() {
        let name = p["name"].as_str().unwrap();
        let n: u64 = p["bins"]
            .as_array()
            .unwrap()
            .iter()
            .map(|b| b["success"]["n"].as_u64().unwrap())
            .sum();
        assert_eq!(n, 8, "{name}: every world in one bin");
        let svg = read(&whole.join("plots").join(format!("success_{name}.svg")));
        let doc = roxmltree::Document::parse(&svg).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(doc.root_element().tag_name().name(), "svg");
    }
}

#[test]
fn bad_sweep_options_are_refused_before_any_run() {
    let dir = tempfile::tempdir().expect("tmp");
    let out = dir.path().join("o");
    let (code, _, stderr) = sweep(
        &out,
        &[
            "--shard",
            "2/2",
            "--dist",
            "mu_finger=[0.6, 0.1]",
            "--dist",
            "plates=[granite]",
        ],
    );
    assert_eq!(code, 2, "{stderr}");
    assert!(
        stderr.contains("index 2 is not below the count 2"),
        "{stderr}"
    );
    assert!(
        stderr.contains("mu_finger: [0.6, 0.1] is not a range"),
        "{stderr}"
    );
    let (code, _, stderr) = sweep(&out, &["--dist", "plates=[granite]"]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("plate 'granite'"), "{stderr}");
    assert!(!out.join("worlds").exists());
    let (code, _, stderr) = hoist(&["experiment", "merge", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{stderr}");
    assert!(stderr.contains("shard.json"), "{stderr}");
    let (code, stdout, _) = hoist(&[
        "experiment",
        "sweep",
        "--show-distribution",
        "--dist",
        "obstacle.probability=0",
    ]);
    assert_eq!(code, 0);
    assert!(
        stdout.contains("mu_table:") && stdout.contains("probability: 0"),
        "{stdout}"
    );
}
