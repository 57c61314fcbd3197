//! Trees whose subtrees expand past what a build can hold (issue 16, case 3): 5000 chained
//! SubTrees (not a cycle) overflowed `validate`'s stack; a 2 KB file of 20 levels of two
//! SubTrees each needed 3 GB and 15 s, 22 levels aborted. The expanded depth and size are now
//! computed from the files before anything is built, and a tree past a limit is refused with
//! the position where it crosses it.

use std::sync::Arc;
use std::time::{Duration, Instant};

use hoist_engine::builder::{MAX_TREE_DEPTH, MAX_TREE_NODES};
use hoist_engine::{Format, ManualClock, Registry, TreeBuilder, TreeFiles};

fn problems(xml: &str) -> String {
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).expect("parses");
    let reg = Registry::new();
    match TreeBuilder::new(&reg)
        .clock(Arc::new(ManualClock::new()))
        .build(&files)
    {
        Ok(_) => String::new(),
        Err(d) => d.to_string(),
    }
}

/// `T0` → `T1` → … → `T{n-1}` → AlwaysSuccess, one tree per line after the first.
fn chain(n: usize) -> String {
    let mut xml = String::from("<root BTCPP_format=\"4\" main_tree_to_execute=\"T0\">\n");
    for i in 0..n {
        let body = if i + 1 < n {
            format!("<SubTree ID=\"T{}\"/>", i + 1)
        } else {
            "<AlwaysSuccess/>".to_owned()
        };
        xml.push_str(&format!(
            "<BehaviorTree ID=\"T{i}\">{body}</BehaviorTree>\n"
        ));
    }
    xml + "</root>\n"
}

#[test]
fn a_long_chain_of_subtrees_is_refused_where_it_crosses_the_depth_limit() {
    let text = problems(&chain(5000));
    assert!(
        text.contains("levels deep, more than the"),
        "{}",
        &text[..text.len().min(300)]
    );
    // At the innermost SubTree that crosses it: line 2 + (limit - 1) (each tree adds a
    // SubTree level and its root level).
    assert_eq!(text.lines().count(), 1, "{text}");
    let line: usize = text.split(':').nth(1).unwrap().parse().unwrap();
    assert!(line > 100 && line < 5000, "{text}");
    // A chain within the limit builds.
    assert_eq!(problems(&chain(MAX_TREE_DEPTH / 2 - 2)), "");
}

#[test]
fn a_small_file_that_expands_to_millions_of_nodes_is_refused_quickly() {
    let mut xml = String::from("<root BTCPP_format=\"4\" main_tree_to_execute=\"L0\">\n");
    for i in 0..22 {
        xml.push_str(&format!(
            "<BehaviorTree ID=\"L{i}\"><Sequence><SubTree ID=\"L{j}\"/><SubTree ID=\"L{j}\"/></Sequence></BehaviorTree>\n",
            j = i + 1
        ));
    }
    xml.push_str("<BehaviorTree ID=\"L22\"><AlwaysSuccess/></BehaviorTree>\n</root>\n");
    assert!(xml.len() < 4096);
    let start = Instant::now();
    let text = problems(&xml);
    assert!(
        start.elapsed() < Duration::from_secs(2),
        "{:?}",
        start.elapsed()
    );
    assert!(
        text.contains(&format!("more than the {MAX_TREE_NODES} a tree may have")),
        "{text}"
    );
}
