//! The watch outputs from the command line: `hoist draw` in its three formats, `hoist tick
//! --btlog` read back by `hoist replay`, and bad input — a Groot2 port in use, a log that is not
//! one, a wrong extension — said once, with the run going on or exit 2, never a panic.

use std::net::TcpListener;
use std::process::{Command, Output};

use crate::support::repo;

fn hoist(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hoist"))
        .current_dir(repo())
        .args(args)
        .output()
        .expect("hoist runs")
}

fn text(o: &Output) -> (String, String) {
    (
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

#[test]
fn draw_writes_dot_mermaid_and_svg() {
    let dot = hoist(&["draw", "trees/hello.xml", "--format", "dot"]);
    let (out, err) = text(&dot);
    assert!(dot.status.success(), "{err}");
    assert!(out.starts_with("digraph behavior_tree {"), "{out}");
    assert!(
        out.contains("label=\"Hello\"") && out.contains("label=\"Greet\""),
        "{out}"
    );
    assert!(
        out.contains("style=dashed"),
        "the SubTree links to its tree: {out}"
    );

    let mermaid = hoist(&["draw", "trees/hello.xml", "--format", "mermaid", "--expand"]);
    let (out, _) = text(&mermaid);
    assert!(out.starts_with("flowchart TD\n"), "{out}");
    assert!(out.contains("[[\"SubTree Greet\"]]"), "{out}");
    assert!(
        !out.contains("-.->"),
        "expanded: no links between trees: {out}"
    );

    let dir = tempfile::tempdir().unwrap();
    let svg_path = dir.path().join("flip.svg");
    let svg = hoist(&[
        "draw",
        "trees/flip_plate.xml",
        "--format",
        "svg",
        "--expand",
        "-o",
        svg_path.to_str().unwrap(),
    ]);
    assert!(svg.status.success(), "{}", text(&svg).1);
    let s = std::fs::read_to_string(&svg_path).unwrap();
    let doc = roxmltree::Document::parse(&s).expect("the SVG is XML");
    assert!(doc.descendants().filter(|n| n.has_tag_name("rect")).count() > 10);

    let bad = hoist(&["draw", "no/such.xml"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn tick_writes_a_btlog_that_replay_reads() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("hello.btlog");
    let t = hoist(&["tick", "trees/hello.xml", "--btlog", log.to_str().unwrap()]);
    assert!(t.status.success(), "{}", text(&t).1);
    let r = hoist(&["replay", log.to_str().unwrap()]);
    let (out, err) = text(&r);
    assert!(r.status.success(), "{err}");
    assert!(out.contains("hello (Sequence): IDLE -> RUNNING"), "{out}");
    assert!(out.contains("transitions over 0.300 s"), "{out}");
    let tree = hoist(&["replay", log.to_str().unwrap(), "--tree"]);
    assert!(
        text(&tree).0.contains("[RUNNING ]   Repeat"),
        "{}",
        text(&tree).0
    );

    let wrong = dir.path().join("hello.log");
    let t = hoist(&[
        "tick",
        "trees/hello.xml",
        "--btlog",
        wrong.to_str().unwrap(),
    ]);
    assert_eq!(t.status.code(), Some(2));
    assert!(text(&t).1.contains("must end in .btlog"));
    std::fs::write(&wrong, "not a log").unwrap();
    let r = hoist(&["replay", wrong.to_str().unwrap()]);
    assert_eq!(r.status.code(), Some(2));
    assert!(text(&r).1.contains("not a .btlog file"), "{}", text(&r).1);
}

#[test]
fn a_groot_port_in_use_is_said_once_and_the_run_goes_on() {
    let taken = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = taken.local_addr().unwrap().port().to_string();
    let t = hoist(&["tick", "trees/hello.xml", "--groot", &port]);
    let (out, err) = text(&t);
    assert!(t.status.success(), "{err}");
    assert!(out.contains("\"count\": 3"), "{out}");
    assert_eq!(err.matches("warning: groot2:").count(), 1, "{err}");
    assert!(err.contains("running without it"), "{err}");
    let bad = hoist(&["tick", "trees/hello.xml", "--groot", "localhost:99999"]);
    assert_eq!(bad.status.code(), Some(2));
}
