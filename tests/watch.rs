//! Watching trees, against BT.CPP: hoist's Groot2 server gives the same FULLTREE structure and
//! uids, STATUS and BLACKBOARD replies as BT.CPP's Groot2Publisher, and hoist's `.btlog` files
//! the same transitions as its FileLogger2, for the reference fixtures after the same ticks
//! (tests/peers/btcpp_watch.py is BT.CPP's side and the Groot2 client); BT.CPP's logs read back
//! in hoist; a breakpoint a client inserts holds the tree until the client unlocks it.
//!
//! The Python peers need behaviortreepy, pyzmq and msgpack (`.ci/run` installs them); without
//! them these tests say so and pass.

use std::io::{BufRead, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use hoist::commands::tick;
use hoist_engine::loggers::btlog::{Btlog, BtlogWriter};
use hoist_engine::loggers::groot2::{Groot2Options, Groot2Publisher};
use hoist_engine::{NodeStatus, Registry, Shared, SubstitutionRules, Tree};
use serde_json::{Value as J, json};

use crate::support::{fixture, registry_with_test_nodes, repo};

/// Python with the peers' packages, or why not.
fn python_peer(script: &str, args: &[&str]) -> Option<Child> {
    let child = Command::new("python3")
        .arg(repo().join("tests/peers").join(script))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn();
    match child {
        Ok(c) => Some(c),
        Err(e) => {
            eprintln!("skipped: python3 not runnable ({e})");
            None
        }
    }
}

/// Serve the trees (they keep answering) until the peer ends; its stdout and exit code.
fn serve_until_done(trees: &mut [Tree], mut child: Child) -> (String, Option<i32>) {
    let start = Instant::now();
    loop {
        for t in trees.iter_mut() {
            t.inspect();
        }
        if let Ok(Some(_)) = child.try_wait() {
            break;
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            break;
        }
        std::thread::sleep(Duration::from_millis(2));
    }
    let out = child.wait_with_output().expect("peer output");
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        out.status.code(),
    )
}

fn quiet() -> Groot2Options {
    Groot2Options {
        port: 0,
        ..Groot2Options::default()
    }
}

/// The fixtures BT.CPP ran to the end: no timing, no error, nothing hoist may do otherwise.
fn comparable_fixtures() -> Vec<(PathBuf, J)> {
    let mut out = Vec::new();
    let mut xmls: Vec<PathBuf> = std::fs::read_dir(fixture("bt"))
        .expect("fixtures")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "xml"))
        .collect();
    xmls.sort();
    for xml in xmls {
        let Ok(text) = std::fs::read_to_string(xml.with_extension("json")) else {
            continue;
        };
        let expected: J = serde_json::from_str(&text).expect("fixture JSON");
        let skip = ["timing", "error", "not_normative", "hoist_may_reject"];
        let set = |k: &str| {
            expected
                .get(k)
                .is_some_and(|v| !v.is_null() && v != &J::Bool(false))
        };
        if skip.iter().any(|k| set(k)) {
            continue;
        }
        out.push((xml, expected));
    }
    out
}

fn registry_for(expected: &J) -> Registry {
    let mut r = registry_with_test_nodes();
    if let Some(enums) = expected.get("enums").and_then(J::as_object) {
        for (k, v) in enums {
            r.register_enum(k, v.as_i64().unwrap_or(0));
        }
    }
    r
}

#[test]
fn groot2_replies_and_btlogs_agree_with_btcpp() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut trees = Vec::new();
    let mut cases = Vec::new();
    for (xml, expected) in comparable_fixtures() {
        let name = xml.file_stem().unwrap().to_string_lossy().into_owned();
        let registry = registry_for(&expected);
        let subst = xml.with_extension("subst.json");
        let rules = subst
            .exists()
            .then(|| SubstitutionRules::load(&subst).expect("rules"));
        let mut tree = tick::build(&registry, &xml, rules).expect("fixture builds");
        let log_path = dir.path().join(format!("{name}.btlog"));
        let file = std::io::BufWriter::new(std::fs::File::create(&log_path).unwrap());
        let log = Shared::new(BtlogWriter::new(file, &tree, &registry).unwrap());
        tree.add_observer(Box::new(log.clone()));
        let groot = Groot2Publisher::start(&tree, &registry, quiet()).expect("binds");
        let port = groot.port();
        tree.set_inspector(Box::new(groot));
        let ticks = expected.get("ticks").and_then(J::as_u64).unwrap_or(20);
        tick::tick(&mut tree, ticks);
        log.take().unwrap().finish().unwrap();
        cases.push(json!({
            "name": name, "xml": xml, "ticks": ticks, "port": port, "btlog": log_path,
            "subst": subst.exists().then_some(subst), "enums": expected.get("enums"),
        }));
        trees.push(tree);
    }
    assert!(
        cases.len() > 100,
        "only {} comparable fixtures",
        cases.len()
    );
    let spec = dir.path().join("cases.json");
    std::fs::write(
        &spec,
        json!({"cases": cases, "out_dir": dir.path()}).to_string(),
    )
    .unwrap();
    let Some(child) = python_peer("btcpp_watch.py", &[spec.to_str().unwrap()]) else {
        return;
    };
    let (out, code) = serve_until_done(&mut trees, child);
    if code == Some(77) {
        eprintln!("{out}");
        return;
    }
    assert_eq!(code, Some(0), "hoist and BT.CPP differ:\n{out}");

    // hoist reads BT.CPP's logs: the same transitions as its own.
    for c in &cases {
        let name = c["name"].as_str().unwrap();
        let theirs = dir.path().join(format!("{name}.btcpp.btlog"));
        let theirs = Btlog::parse(&std::fs::read(&theirs).unwrap()).expect("BT.CPP's log parses");
        let ours = Btlog::parse(&std::fs::read(c["btlog"].as_str().unwrap()).unwrap()).unwrap();
        let key = |l: &Btlog| -> Vec<(u16, NodeStatus)> {
            l.transitions.iter().map(|t| (t.uid, t.status)).collect()
        };
        assert_eq!(key(&theirs), key(&ours), "{name}");
        assert!(!theirs.nodes().expect("BT.CPP's tree XML reads").is_empty());
    }
}

/// A tree that counts for a while, then a node to stop at, then one whose result the client
/// replaces (without the hook the Inverter fails the sequence).
const BREAKPOINT_TREE: &str = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sequence>
    <Repeat num_cycles="30"><Sequence><Script code="n += 1"/><Sleep msec="10"/></Sequence></Repeat>
    <Script name="stop_here" code="done := true"/>
    <Inverter><AlwaysSuccess name="fake"/></Inverter>
  </Sequence>
</BehaviorTree></root>"#;

#[test]
fn a_breakpoint_holds_the_tree_until_the_client_unlocks_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let xml = dir.path().join("bp.xml");
    std::fs::write(&xml, BREAKPOINT_TREE).unwrap();
    let registry = Registry::new();
    let mut tree = tick::build(&registry, &xml, None).unwrap();
    tree.set("n", 0i64).unwrap();
    let groot = Groot2Publisher::start(&tree, &registry, quiet()).expect("binds");
    let port = groot.port().to_string();
    tree.set_inspector(Box::new(groot));
    let Some(mut child) = python_peer("groot2_breakpoint.py", &[&port]) else {
        return;
    };
    // The client inserts its hooks, then says "ready" and the tree starts.
    let mut lines = BufReader::new(child.stdout.take().unwrap()).lines();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        for l in lines.by_ref().map_while(Result::ok) {
            let _ = tx.send(l);
        }
    });
    let mut said = Vec::new();
    let start = Instant::now();
    while !said
        .iter()
        .any(|l: &String| l == "ready" || l.starts_with("skipped"))
    {
        tree.inspect();
        said.extend(rx.try_iter());
        assert!(
            start.elapsed() < Duration::from_secs(20),
            "peer said {said:?}"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    if said.iter().any(|l| l.starts_with("skipped")) {
        eprintln!("{said:?}");
        return;
    }
    let ticking = Instant::now();
    let run = tick::tick_paced(&mut tree, 500, Duration::from_millis(10), true);
    let took = ticking.elapsed();
    drop(child.stdin.take());
    let status = child.wait().unwrap();
    said.extend(rx.try_iter());
    assert!(status.success(), "client: {said:?}");
    // The replacing hook made AlwaysSuccess fail, so the Inverter and the sequence succeeded.
    assert_eq!(run.statuses.last(), Some(&NodeStatus::Success), "{said:?}");
    assert_eq!(tree.get("done").and_then(|v| v.as_f64()), Some(1.0));
    assert_eq!(tree.get("n").and_then(|v| v.as_f64()), Some(30.0));
    // 30 cycles of 10 ms, and the client held the tree 800 ms at the breakpoint.
    assert!(took > Duration::from_millis(1000), "ticking took {took:?}");
}

/// Clients that send raw bytes, a short header, a wrong protocol id, an unknown request,
/// malformed JSON, or vanish before their reply (tests/peers/groot2_bad_clients.py): each is
/// answered or dropped, said once, and the tree and the server go on.
#[test]
fn bad_groot2_clients_are_said_once_and_the_tree_goes_on() {
    let dir = tempfile::tempdir().expect("temp dir");
    let xml = dir.path().join("count.xml");
    std::fs::write(&xml, BREAKPOINT_TREE).unwrap();
    let registry = Registry::new();
    let mut tree = tick::build(&registry, &xml, None).unwrap();
    tree.set("n", 0i64).unwrap();
    let said = std::sync::Arc::new(std::sync::Mutex::new(Vec::<String>::new()));
    let sink = said.clone();
    let groot = Groot2Publisher::start(
        &tree,
        &registry,
        Groot2Options {
            port: 0,
            warn: Box::new(move |m| sink.lock().unwrap().push(m.to_string())),
            ..Groot2Options::default()
        },
    )
    .expect("binds");
    let port = groot.port().to_string();
    tree.set_inspector(Box::new(groot));
    let Some(child) = python_peer("groot2_bad_clients.py", &[&port]) else {
        return;
    };
    let (out, code) = serve_until_done(std::slice::from_mut(&mut tree), child);
    if code == Some(77) {
        eprintln!("{out}");
        return;
    }
    assert_eq!(code, Some(0), "the server did not serve on:\n{out}");
    let run = tick::tick(&mut tree, 1000);
    assert_eq!(run.statuses.last(), Some(&NodeStatus::Failure), "{out}");
    assert_eq!(tree.get("n").and_then(|v| v.as_f64()), Some(30.0));
    let said = said.lock().unwrap().clone();
    let mut unique = said.clone();
    unique.sort();
    unique.dedup();
    assert_eq!(unique.len(), said.len(), "a warning said twice: {said:#?}");
    for what in ["header", "protocol 1", "cannot answer"] {
        assert!(
            said.iter().any(|m| m.contains(what)),
            "nothing said about {what:?}: {said:#?}"
        );
    }
}
