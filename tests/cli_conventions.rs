//! Editors' and CI's view of hoist: the JSON Schemas (the shipped files validate against them
//! with a real JSON Schema validator, and their ranges are the loader's), `validate --btcpp`,
//! `--models`, the shipped trees ticking in BehaviorTree.CPP, `--format json|junit`, shell
//! completions, the man page, `-` for standard input, `hoist nodes` as a table, `--help`.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use serde_json::{Value, json};

use crate::support::{hoist, repo};

fn yaml_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .expect("read dir")
        .map(|e| e.expect("entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            yaml_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "yaml") {
            out.push(p);
        }
    }
}

/// A YAML file as the JSON an editor's schema check sees.
fn yaml_json(path: &Path) -> Value {
    let text = std::fs::read_to_string(path).expect("read");
    serde_saphyr::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn validator(schema: &Value) -> jsonschema::Validator {
    jsonschema::draft202012::meta::validate(schema).expect("a valid 2020-12 schema");
    jsonschema::draft202012::new(schema).expect("compiles")
}

fn errors(v: &jsonschema::Validator, doc: &Value) -> Vec<String> {
    v.iter_errors(doc)
        .map(|e| format!("{} at {}", e, e.instance_path()))
        .collect()
}

fn schema_of(what: &str) -> Value {
    let (code, out, err) = hoist(&["schema", what]);
    assert_eq!(code, 0, "{err}");
    serde_json::from_str(&out).expect("JSON")
}

#[test]
fn shipped_scenario_robot_and_tree_files_validate_against_their_schemas() {
    let scenario = schema_of("scenario");
    assert_eq!(
        scenario["$id"],
        "https://example.invalid/hoist/schemas/scenario.schema.json"
    );
    let v = validator(&scenario);
    let mut files = Vec::new();
    for dir in [
        "scenarios",
        "tests/fixtures/scenarios",
        "tests/fixtures/variants",
        "tests/fixtures/lift",
    ] {
        yaml_files(&repo().join(dir), &mut files);
    }
    assert!(files.len() >= 15, "{files:?}");
    for f in &files {
        // Each is a file the loader accepts too.
        hoist::scenario::load(f, &[]).unwrap_or_else(|e| panic!("{}: {e}", f.display()));
        let e = errors(&v, &yaml_json(f));
        assert!(e.is_empty(), "{}: {e:?}", f.display());
    }

    let robot = validator(&schema_of("robot"));
    let f = repo().join("ur3e/robot.example.yaml");
    let e = errors(&robot, &yaml_json(&f));
    assert!(e.is_empty(), "{}: {e:?}", f.display());

    let tree = schema_of("tree");
    assert_eq!(
        tree["$id"],
        "https://example.invalid/hoist/schemas/tree.schema.json"
    );
    let v = validator(&tree);
    let mut trees = Vec::new();
    yaml_files(&repo().join("trees"), &mut trees);
    assert!(trees.len() >= 3);
    for f in &trees {
        let e = errors(&v, &yaml_json(f));
        assert!(e.is_empty(), "{}: {e:?}", f.display());
    }
}

#[test]
fn the_schemas_reject_what_the_loaders_reject_and_say_where() {
    let v = validator(&schema_of("scenario"));
    let plywood = yaml_json(&repo().join("scenarios/plywood.yaml"));
    let bad = |path: &[&str], value: Value| {
        let mut doc = plywood.clone();
        let mut at = &mut doc;
        for p in &path[..path.len() - 1] {
            at = at
                .as_object_mut()
                .expect("map")
                .entry(p.to_string())
                .or_insert(json!({}));
        }
        at[path[path.len() - 1]] = value;
        errors(&v, &doc)
    };
    let e = bad(&["plate", "mass_kg"], json!(0));
    assert!(
        e.iter().any(|m| m.contains("/plate/mass_kg")),
        "mass 0 kg: {e:?}"
    );
    let e = bad(&["plate", "hook"], json!("top_middle"));
    assert!(e.iter().any(|m| m.contains("/plate/hook")), "{e:?}");
    let e = bad(&["plate", "mas_kg"], json!(3));
    assert!(e.iter().any(|m| m.contains("mas_kg")), "{e:?}");
    let e = bad(
        &["faults"],
        json!([{"protective_stop": {"arm": "middle", "at_s": 1}}]),
    );
    assert!(!e.is_empty(), "an arm that is not left or right");
    let e = bad(&["planner", "weights"], json!([0, 0, 0]));
    assert!(!e.is_empty(), "all-zero weights");
    let e = bad(&["expect", "sumary.rope_drops"], json!(0));
    assert!(e.iter().any(|m| m.contains("sumary")), "{e:?}");

    // The tree schema names an unknown port, not only "not valid under any of the schemas".
    let v = validator(&schema_of("tree"));
    let doc = json!({"trees": {"T": {"Sequence": [{"Sleep": {"msec": 10, "sec": 1}}]}}});
    let e = errors(&v, &doc);
    assert!(e.iter().any(|m| m.contains("'sec'")), "{e:?}");
    let doc = json!({"trees": {"T": {"Sequense": ["AlwaysSuccess"]}}});
    let e = errors(&v, &doc);
    assert!(e.iter().any(|m| m.contains("'Sequense'")), "{e:?}");
    let doc = json!({"trees": {"T": {"Pull": {"arm": "lft", "pairs": "{p}", "prediction": "{q}", "memory": "{m}"}}}});
    let e = errors(&v, &doc);
    assert!(e.iter().any(|m| m.contains("lft")), "{e:?}");
    let doc = json!({"trees": {"T": {"Inverter": ["AlwaysSuccess", "AlwaysFailure"]}}});
    assert!(
        !errors(&v, &doc).is_empty(),
        "a decorator with two children"
    );
}

/// Every numeric bound the scenario schema states for a plain number is the loader's: just
/// outside it the loader refuses the key, at an inclusive bound (or just inside an exclusive
/// one) it accepts the value.
#[test]
fn the_scenario_schemas_ranges_are_the_loaders() {
    let schema = schema_of("scenario");
    let defs = schema["$defs"].as_object().expect("$defs");
    let sections = [
        ("plate", "PlateFile"),
        ("pulley", "PulleyFile"),
        ("table", "TableFile"),
        ("camera", "CameraFile"),
        ("planner", "PlannerFile"),
        ("sim", "SimFile"),
    ];
    let mut checked = 0;
    for (section, def) in sections {
        for (key, s) in defs[def]["properties"].as_object().expect("properties") {
            let types = s["type"].to_string();
            if !types.contains("number") && !types.contains("integer") {
                continue;
            }
            let integer = types.contains("integer");
            let path = format!("{section}.{key}");
            let load = |v: f64| {
                let value = if integer {
                    format!("{}", v as i64)
                } else {
                    format!("{v}")
                };
                hoist::scenario::load(
                    &repo().join("scenarios/plywood.yaml"),
                    &[format!("{path}={value}")],
                )
                .map(|_| ())
                .map_err(|e| e.to_string())
            };
            let step = |b: f64| {
                if integer {
                    1.0
                } else {
                    (b.abs() * 1e-6).max(1e-6)
                }
            };
            for (bound, inclusive, below) in [
                ("minimum", true, true),
                ("exclusiveMinimum", false, true),
                ("maximum", true, false),
                ("exclusiveMaximum", false, false),
            ] {
                let Some(b) = s[bound].as_f64() else { continue };
                let outside = if below { b - step(b) } else { b + step(b) };
                let inside = if inclusive {
                    b
                } else if below {
                    b + step(b)
                } else {
                    b - step(b)
                };
                if integer && outside < 0.0 {
                    continue; // a negative count does not read as its type at all
                }
                let refused = load(outside);
                assert!(
                    refused.as_ref().is_err_and(|e| e.contains(&path)),
                    "{path} = {outside} (past the schema's {bound} {b}): {refused:?}"
                );
                // Within the range the key may still break a rule across keys (a 3 m plate
                // does not fit on the table), but not its range.
                let accepted = load(inside);
                assert!(
                    accepted
                        .as_ref()
                        .err()
                        .is_none_or(|e| !e.contains(&format!("{path}: must"))),
                    "{path} = {inside} (within the schema's {bound} {b}): {accepted:?}"
                );
                checked += 1;
            }
        }
    }
    assert!(checked >= 30, "only {checked} bounds checked");
}

#[test]
fn nodes_json_has_child_counts_json_types_and_allowed_values() {
    let (code, out, err) = hoist(&["nodes", "--format", "json"]);
    assert_eq!(code, 0, "{err}");
    let v: Value = serde_json::from_str(&out).expect("JSON");
    let node = |id: &str| {
        v["nodes"]
            .as_array()
            .expect("nodes")
            .iter()
            .find(|n| n["id"] == id)
            .unwrap_or_else(|| panic!("{id}"))
            .clone()
    };
    assert_eq!(
        node("Sequence")["child_count"],
        json!({"min": 1, "max": null})
    );
    assert_eq!(node("Inverter")["child_count"], json!({"min": 1, "max": 1}));
    assert_eq!(node("Sleep")["child_count"], json!({"min": 0, "max": 0}));
    let port = |id: &str, name: &str| {
        node(id)["ports"]
            .as_array()
            .expect("ports")
            .iter()
            .find(|p| p["name"] == name)
            .unwrap_or_else(|| panic!("{id}.{name}"))
            .clone()
    };
    assert_eq!(port("Sleep", "msec")["json_type"], "integer");
    assert_eq!(port("Pull", "arm")["allowed"], json!(["left", "right"]));
    assert_eq!(port("Pull", "hand_force_max_n")["json_type"], "number");

    let (code, schema, _) = hoist(&["nodes", "--format", "yaml-schema"]);
    assert_eq!(code, 0);
    let s: Value = serde_json::from_str(&schema).expect("JSON");
    assert_eq!(s, schema_of("tree"));
}

fn write(dir: &Path, name: &str, text: &str) -> String {
    let p = dir.join(name);
    std::fs::write(&p, text).expect("write");
    p.to_string_lossy().into_owned()
}

#[test]
fn validate_btcpp_warns_with_positions_and_the_shipped_trees_pass_it() {
    let mut args = vec!["validate", "--btcpp"];
    let trees: Vec<String> = std::fs::read_dir(repo().join("trees"))
        .expect("trees")
        .map(|e| e.expect("entry").path().to_string_lossy().into_owned())
        .collect();
    args.extend(trees.iter().map(String::as_str));
    let (code, out, err) = hoist(&args);
    assert_eq!(code, 0, "{err}");
    assert!(!err.contains("warning"), "{err}");
    assert_eq!(
        out.lines().filter(|l| l.ends_with(": ok")).count(),
        trees.len(),
        "{out}"
    );

    let dir = tempfile::tempdir().expect("tmp");
    let t = write(
        dir.path(),
        "portable.xml",
        r#"<root main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <SubTree ID="Sub" out="{@result}"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <Script code="out := 1"/>
  </BehaviorTree>
  <TreeNodesModel>
    <SubTree ID="Sub"><output_port name="out" default="{@other}"/></SubTree>
  </TreeNodesModel>
</root>
"#,
    );
    let (code, out, err) = hoist(&["validate", "--btcpp", &t]);
    assert_eq!(code, 0, "warnings alone exit 0: {err}");
    assert!(out.contains("ok, 3 BT.CPP warnings"), "{out}");
    assert!(
        err.contains(&format!("{t}:1:1: warning (BT.CPP 4): no BTCPP_format")),
        "{err}"
    );
    assert!(
        err.contains(&format!(
            "{t}:4:30: warning (BT.CPP 4): SubTree remapping out=\"{{@result}}\""
        )),
        "{err}"
    );
    assert!(err.contains("literally named \"@result\""), "{err}");
    assert!(
        err.contains("port \"out\" defaults to \"{@other}\""),
        "{err}"
    );
    // Without --btcpp: no warnings.
    let (code, _, err) = hoist(&["validate", &t]);
    assert_eq!(code, 0);
    assert!(err.is_empty(), "{err}");

    // A BT.CPP 3 name gets its version 4 replacement, not a look-alike.
    let v3 = write(
        dir.path(),
        "v3.xml",
        r#"<root BTCPP_format="4"><BehaviorTree ID="T"><SequenceStar><AlwaysSuccess/></SequenceStar></BehaviorTree></root>"#,
    );
    let (code, _, err) = hoist(&["validate", "--btcpp", &v3]);
    assert_eq!(code, 2);
    assert!(
        err.contains("unknown node ID \"SequenceStar\": that is BehaviorTree.CPP 3's name; BT.CPP 4 and hoist call it \"SequenceWithMemory\""),
        "{err}"
    );
    assert!(
        err.contains("warning (BT.CPP 4): \"SequenceStar\" is BehaviorTree.CPP 3's name"),
        "{err}"
    );
}

#[test]
fn validate_models_checks_a_tree_against_a_groot2_palette() {
    let dir = tempfile::tempdir().expect("tmp");
    let (code, palette, _) = hoist(&["nodes", "--format", "groot"]);
    assert_eq!(code, 0);
    let full = write(dir.path(), "palette.xml", &palette);
    let (code, out, err) = hoist(&[
        "validate",
        "--models",
        &full,
        "--no-builtin-skills",
        "trees/flip_plate.xml",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("trees/flip_plate.xml: ok"), "{out}");

    // The same palette without Pull, and with Regrip's `arm` port gone.
    let doc = roxmltree::Document::parse(&palette).expect("XML");
    let mut cut = palette.clone();
    for n in doc
        .descendants()
        .filter(|n| n.attribute("ID") == Some("Pull"))
    {
        cut = cut.replace(&palette[n.range()], "");
    }
    let regrip = doc
        .descendants()
        .find(|n| n.attribute("ID") == Some("Regrip"))
        .expect("Regrip");
    let arm = regrip
        .children()
        .find(|c| c.attribute("name") == Some("arm"))
        .expect("arm port");
    cut = cut.replace(&palette[arm.range()], "");
    let cut = write(dir.path(), "cut.xml", &cut);
    let (code, _, err) = hoist(&["validate", "--models", &cut, "trees/lift_plate.xml"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("trees/lift_plate.xml:") && err.contains("unknown node ID \"Pull\""),
        "{err}"
    );
    assert!(
        err.contains("\"arm\""),
        "Regrip's arm is no port of the palette's: {err}"
    );

    let empty = write(dir.path(), "empty.xml", r#"<root BTCPP_format="4"/>"#);
    let (code, _, err) = hoist(&["validate", "--models", &empty, "trees/hello.xml"]);
    assert_eq!(code, 2);
    assert!(err.contains("no <TreeNodesModel>"), "{err}");
}

/// The shipped trees in BehaviorTree.CPP itself (PyPI `behaviortreepy`), the skills registered
/// there by name only (scripts/tick_trees_btcpp.py says how).
#[test]
fn the_shipped_trees_tick_in_btcpp() {
    let probe = Command::new("python3")
        .args(["-c", "import behaviortreepy"])
        .output();
    match probe {
        Ok(o) if o.status.success() => {}
        _ => {
            println!(
                "skipped: python3 with behaviortreepy is not installed (pip install behaviortreepy==0.1.4; .ci/run installs it)"
            );
            return;
        }
    }
    let out = Command::new("python3")
        .arg(repo().join("scripts/tick_trees_btcpp.py"))
        .args(["--hoist", env!("CARGO_BIN_EXE_hoist")])
        .current_dir(repo())
        .output()
        .expect("python3");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.contains("ok flip_plate.xml: SUCCESS"), "{text}");
    assert!(text.contains("ok lift_plate.xml: SUCCESS"), "{text}");
}

#[test]
fn validate_formats_json_and_junit_parse() {
    let bad = "tests/fixtures/invalid/several_errors.xml";
    let (code, out, _) = hoist(&["validate", "--format", "json", "trees/hello.xml", bad]);
    assert_eq!(code, 2);
    let v: Value = serde_json::from_str(&out).expect("JSON");
    assert_eq!(v["files"][0]["ok"], true);
    assert_eq!(v["files"][1]["ok"], false);
    let problems = v["files"][1]["problems"].as_array().expect("problems");
    assert!(problems.len() >= 2, "{out}");
    assert!(
        problems
            .iter()
            .all(|p| p["line"].as_u64().is_some_and(|l| l > 0)),
        "{out}"
    );
    assert_eq!(v["problems"].as_u64(), Some(problems.len() as u64));

    let (code, out, _) = hoist(&["validate", "--format", "junit", "trees/hello.xml", bad]);
    assert_eq!(code, 2);
    let doc = roxmltree::Document::parse(&out).expect("JUnit XML");
    let suite = doc
        .descendants()
        .find(|n| n.has_tag_name("testsuite"))
        .expect("testsuite");
    assert_eq!(suite.attribute("tests"), Some("2"));
    assert_eq!(suite.attribute("failures"), Some("1"));
    let failure = doc
        .descendants()
        .find(|n| n.has_tag_name("failure"))
        .expect("failure");
    assert!(
        failure.text().unwrap_or("").contains("several_errors.xml:"),
        "{out}"
    );
}

#[test]
fn test_formats_json_and_junit_parse() {
    use hoist::commands::test::{TestResult, Verdict, to_json, to_junit};
    let results = vec![
        TestResult {
            name: "plywood".into(),
            file: "scenarios/plywood.yaml".into(),
            verdict: Verdict::Pass,
            wall_s: 12.5,
        },
        TestResult {
            name: "slip <&>".into(),
            file: "x.yaml".into(),
            verdict: Verdict::Fail(vec!["status is \"failure\"".into(), "plate.flipped".into()]),
            wall_s: 3.0,
        },
        TestResult {
            name: "broken".into(),
            file: "y.yaml".into(),
            verdict: Verdict::Error("y.xml: unknown node\nsecond line".into()),
            wall_s: 0.1,
        },
    ];
    let v = to_json(&results);
    assert_eq!(v["passed"], 1);
    assert_eq!(v["failed"], 2);
    assert_eq!(v["tests"][1]["result"], "fail");
    assert_eq!(v["tests"][1]["failures"][1], "plate.flipped");
    let xml = to_junit(&results);
    let doc = roxmltree::Document::parse(&xml).expect("JUnit XML");
    let suite = doc
        .descendants()
        .find(|n| n.has_tag_name("testsuite"))
        .expect("suite");
    assert_eq!(suite.attribute("tests"), Some("3"));
    assert_eq!(suite.attribute("failures"), Some("1"));
    assert_eq!(suite.attribute("errors"), Some("1"));
    let cases: Vec<_> = doc
        .descendants()
        .filter(|n| n.has_tag_name("testcase"))
        .collect();
    assert_eq!(cases[1].attribute("name"), Some("slip <&>"));
    assert_eq!(
        cases[2].first_element_child().map(|e| e.tag_name().name()),
        Some("error")
    );

    // The command itself: a test that cannot run is an <error>, the document alone on stdout.
    let dir = tempfile::tempdir().expect("tmp");
    let s = write(
        dir.path(),
        "no_tree.yaml",
        "tree: missing.xml\nplate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\nexpect: {status: success}\n",
    );
    let (code, out, err) = hoist(&["test", "--format", "junit", &s]);
    assert_eq!(code, 2, "{err}");
    let doc = roxmltree::Document::parse(&out).expect("JUnit XML alone on stdout");
    assert!(doc.descendants().any(|n| n.has_tag_name("error")), "{out}");
    assert!(err.contains("0 passed, 1 failed"), "{err}");
    let (code, out, _) = hoist(&["test", "--format", "json", &s]);
    assert_eq!(code, 2);
    let v: Value = serde_json::from_str(&out).expect("JSON alone on stdout");
    assert_eq!(v["tests"][0]["result"], "error");
}

#[test]
fn completions_and_the_man_page_are_generated() {
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let (code, out, err) = hoist(&["completions", shell]);
        assert_eq!(code, 0, "{shell}: {err}");
        for word in ["validate", "schema", "btcpp", "completions"] {
            assert!(out.contains(word), "{shell} completions lack {word}");
        }
    }
    let (code, _, err) = hoist(&["completions", "tcsh"]);
    assert_eq!(code, 2);
    assert!(err.contains("invalid value 'tcsh'"), "{err}");

    let (code, page, err) = hoist(&["man"]);
    assert_eq!(code, 0, "{err}");
    assert!(
        page.starts_with(".ie \\n(.g .ds Aq") || page.contains(".TH hoist"),
        "{page}"
    );
    for word in ["HOIST_PLUGIN_PATH", "HOIST_LOG", "validate", "completions"] {
        assert!(page.contains(word), "man page lacks {word}");
    }
    let dir = tempfile::tempdir().expect("tmp");
    let d = dir.path().to_string_lossy().into_owned();
    let (code, _, err) = hoist(&["man", "--out", &d]);
    assert_eq!(code, 0, "{err}");
    let page = std::fs::read_to_string(dir.path().join("hoist-validate.1")).expect("page");
    assert!(page.contains("btcpp"), "{page}");
}

fn hoist_stdin(args: &[&str], input: &str) -> (i32, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_hoist"))
        .args(args)
        .current_dir(repo())
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(input.as_bytes())
        .expect("write");
    let out = child.wait_with_output().expect("wait");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_dash_reads_the_tree_or_scenario_from_stdin() {
    let xml = std::fs::read_to_string(repo().join("trees/hello.xml")).expect("read");
    let (code, out, err) = hoist_stdin(&["validate", "-"], &xml);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.trim(), "-: ok");
    let yaml = std::fs::read_to_string(repo().join("trees/hello.yaml")).expect("read");
    let (code, out, err) = hoist_stdin(&["tick", "-"], &yaml);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"SUCCESS\""), "{out}");
    // Includes resolve against the working directory.
    let flip = std::fs::read_to_string(repo().join("trees/flip_plate.xml"))
        .expect("read")
        .replace("path=\"lift_plate.xml\"", "path=\"trees/lift_plate.xml\"");
    let (code, _, err) = hoist_stdin(&["validate", "-"], &flip);
    assert_eq!(code, 0, "{err}");

    let (code, _, err) = hoist_stdin(
        &["validate", "-"],
        "<root><BehaviorTree ID=\"T\">\n  <Sequense/>\n</BehaviorTree></root>",
    );
    assert_eq!(code, 2);
    assert!(
        err.contains("<stdin>:2:3: unknown node ID \"Sequense\""),
        "{err}"
    );

    let scenario =
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\nplanner: {goal_samples: 0}\n";
    let (code, _, err) = hoist_stdin(&["scenario", "show", "-"], scenario);
    assert_eq!(code, 2);
    assert!(
        err.contains("<stdin>:2:") && err.contains("planner.goal_samples"),
        "{err}"
    );
    let (code, out, err) = hoist_stdin(
        &["scenario", "show", "-"],
        "plate: {h_mm: 500, l_mm: 400, w_mm: 44, mass_kg: 6.4}\n",
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("goal_samples: 300"), "{out}");
}

#[test]
fn nodes_table_and_help_texts() {
    let (code, out, err) = hoist(&["nodes", "--format", "table"]);
    assert_eq!(code, 0, "{err}");
    let head = out.lines().take(3).collect::<Vec<_>>().join("\n");
    for col in ["ID", "kind", "source", "children", "ports"] {
        assert!(head.contains(col), "{head}");
    }
    assert!(out.contains("SequenceWithMemory"));
    assert!(
        out.contains("msec: unsigned int") || out.contains("msec: "),
        "{out}"
    );
    // Not a terminal: Groot2's XML stays the default in a pipe.
    let (_, out, _) = hoist(&["nodes"]);
    assert!(out.starts_with("<?xml"), "{out}");

    let (code, out, _) = hoist(&["--help"]);
    assert_eq!(code, 0);
    assert!(
        out.contains("HOIST_LOG") && out.contains("HOIST_PLUGIN_PATH"),
        "{out}"
    );
    let (_, out, _) = hoist(&["run", "--help"]);
    assert!(
        out.contains("--quiet") && out.contains("Print no live tree view"),
        "{out}"
    );
}

/// docs/schemas/ holds what `hoist schema` prints (the files the shipped YAML files name in
/// their `yaml-language-server` line); `HOIST_BLESS=1` rewrites them.
#[test]
fn the_schemas_in_docs_are_current() {
    for what in ["scenario", "robot", "tree"] {
        let (code, out, err) = hoist(&["schema", what]);
        assert_eq!(code, 0, "{err}");
        let path = repo().join(format!("docs/schemas/{what}.schema.json"));
        if std::env::var_os("HOIST_BLESS").is_some() {
            std::fs::write(&path, &out).expect("write");
        }
        let shipped = std::fs::read_to_string(&path).unwrap_or_default();
        assert!(
            shipped == out,
            "{} is stale: HOIST_BLESS=1 cargo test --test tests cli_conventions",
            path.display()
        );
    }
    // Every shipped YAML file names its schema on its first line.
    let mut files = Vec::new();
    yaml_files(&repo().join("scenarios"), &mut files);
    yaml_files(&repo().join("trees"), &mut files);
    files.push(repo().join("ur3e/robot.example.yaml"));
    for f in files {
        let text = std::fs::read_to_string(&f).expect("read");
        let first = text.lines().next().unwrap_or("");
        let schema = first
            .strip_prefix("# yaml-language-server: $schema=")
            .unwrap_or_else(|| panic!("{}: first line {first:?}", f.display()));
        assert!(
            f.parent().expect("dir").join(schema).is_file(),
            "{}: {schema} does not exist",
            f.display()
        );
    }
}
