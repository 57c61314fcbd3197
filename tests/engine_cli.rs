//! The engine's CLI commands: tick, convert, nodes, bench, run (exit codes, output formats,
//! trace and report files).

use crate::support::hoist;

#[test]
fn tick_prints_statuses_and_the_root_blackboard() {
    let (code, out, err) = hoist(&["tick", "trees/hello.xml", "--ticks", "100"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    let statuses = v["statuses"].as_array().expect("statuses");
    assert_eq!(statuses.last().and_then(|s| s.as_str()), Some("SUCCESS"));
    // Three 100 ms sleeps at 10 ms of virtual time per tick.
    assert_eq!(statuses.len(), 31, "{out}");
    assert_eq!(
        v["blackboard"],
        serde_json::json!({"count": 3, "greeting": "hello, world"})
    );
    assert!(out.starts_with("{\"statuses\": [\"RUNNING\", "), "{out}");
}

#[test]
fn tick_stops_after_the_tick_limit_and_failure_exits_1() {
    let dir = tempfile::tempdir().expect("tmp");
    let p = dir.path().join("t.xml");
    std::fs::write(
        &p,
        r#"<root><BehaviorTree ID="T"><Sequence><Sleep msec="1000"/><AlwaysFailure/></Sequence></BehaviorTree></root>"#,
    )
    .expect("write");
    let path = p.to_string_lossy().to_string();
    let (code, out, _) = hoist(&["tick", &path, "--ticks", "3"]);
    assert_eq!(code, 0);
    assert_eq!(
        out.trim(),
        r#"{"statuses": ["RUNNING", "RUNNING", "RUNNING"], "blackboard": {}}"#
    );
    let (code, out, _) = hoist(&["tick", &path, "--ticks", "200"]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("\"FAILURE\"]"));
}

#[test]
fn bad_input_exits_2() {
    let (code, _, err) = hoist(&["tick", "tests/fixtures/invalid/unknown_node.xml"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("unknown_node.xml:3:5: unknown node ID"),
        "{err}"
    );
    let (code, _, err) = hoist(&["tick", "no/such/file.xml"]);
    assert_eq!(code, 2);
    assert!(
        err.contains("no/such/file.xml:1:1: cannot read the file"),
        "{err}"
    );
}

#[test]
fn convert_round_trips_between_xml_and_yaml() {
    let (code, yaml, err) = hoist(&["convert", "trees/hello.xml", "--to", "yaml"]);
    assert_eq!(code, 0, "{err}");
    let shipped =
        std::fs::read_to_string(crate::support::repo().join("trees/hello.yaml")).expect("yaml");
    // The shipped file's first line names its schema for editors (docs/editors.md).
    let shipped = shipped
        .strip_prefix("# yaml-language-server: $schema=../docs/schemas/tree.schema.json\n")
        .expect("the schema line");
    assert_eq!(
        yaml, shipped,
        "trees/hello.yaml is the conversion of trees/hello.xml"
    );
    let (code, xml, _) = hoist(&["convert", "trees/hello.yaml", "--to", "xml"]);
    assert_eq!(code, 0);
    assert!(xml.contains("<Repeat num_cycles=\"3\">"), "{xml}");
}

#[test]
fn nodes_prints_groot_and_json_models() {
    let (code, xml, _) = hoist(&["nodes", "--format", "groot"]);
    assert_eq!(code, 0);
    assert!(xml.contains("<TreeNodesModel>"));
    assert!(
        xml.contains(r#"<input_port name="msec" type="unsigned int">"#),
        "{xml}"
    );
    let doc = roxmltree_free_parse(&xml);
    assert!(doc);
    let (code, json, _) = hoist(&["nodes", "--format", "json"]);
    assert_eq!(code, 0);
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    let sleep = v["nodes"]
        .as_array()
        .and_then(|a| a.iter().find(|n| n["id"] == "Sleep"))
        .expect("Sleep");
    assert_eq!(sleep["long_running"], true);
    assert_eq!(sleep["ports"][0]["required"], true);
    let (code, schema, _) = hoist(&["nodes", "--format", "yaml-schema"]);
    assert_eq!(code, 0);
    let s: serde_json::Value = serde_json::from_str(&schema).expect("schema");
    // One body per node, chosen by its ID.
    assert!(
        s["$defs"]["node"]["else"]["properties"]
            .as_object()
            .is_some_and(|a| a.len() > 30)
    );
    assert!(s["$defs"]["node.Sleep"]["required"] == serde_json::json!(["msec"]));
}

/// The model must be well-formed XML (a cheap check without an XML dependency here).
fn roxmltree_free_parse(xml: &str) -> bool {
    xml.starts_with("<?xml")
        && xml.trim_end().ends_with("</root>")
        && xml.matches("<TreeNodesModel>").count() == 1
}

#[test]
fn bench_tick_prints_ns_per_tick_and_node_count() {
    let (code, out, err) = hoist(&["bench", "tick", "trees/hello.xml", "--ticks", "200"]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("json");
    assert!(v["ns_per_tick"].as_f64().is_some_and(|x| x > 0.0));
    assert_eq!(v["nodes"], 8);
}

#[test]
fn run_writes_trace_and_report_also_on_failure() {
    let dir = tempfile::tempdir().expect("tmp");
    let tree = dir.path().join("fail.xml");
    std::fs::write(
        &tree,
        r#"<root><BehaviorTree ID="T"><Sequence name="main"><Script code="x := 1"/><ScriptCondition name="check" code="x &gt; 2"/></Sequence></BehaviorTree></root>"#,
    )
    .expect("write");
    let trace = dir.path().join("trace.jsonl");
    let report = dir.path().join("report.json");
    let args = [
        "run",
        tree.to_str().unwrap_or(""),
        "--trace",
        trace.to_str().unwrap_or(""),
        "--report",
        report.to_str().unwrap_or(""),
        "--quiet",
    ];
    let (code, out, err) = hoist(&args);
    assert_eq!(code, 1, "{out}{err}");
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report).expect("report")).expect("json");
    assert_eq!(r["status"], "failure");
    assert_eq!(r["failure"]["node"], "check");
    assert_eq!(r["failure"]["reason"], "ScriptCondition returned FAILURE");
    let lines: Vec<serde_json::Value> = std::fs::read_to_string(&trace)
        .expect("trace")
        .lines()
        .map(|l| serde_json::from_str(l).expect("json line"))
        .collect();
    assert!(
        lines
            .iter()
            .any(|l| l["node"] == "check" && l["to"] == "FAILURE")
    );
    assert_eq!(lines[0]["node"], "main");
    assert_eq!(lines[0]["from"], "IDLE");
    assert_eq!(lines[0]["to"], "RUNNING");
}

#[test]
fn run_of_the_example_tree_succeeds() {
    let (code, out, err) = hoist(&["run", "trees/hello.xml", "--quiet"]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.trim(), "trees/hello.xml: success");
}
