//! Scripts that validated, then aborted `tick`/`run` with a stack overflow and no report (issue
//! 16, case 3): a 20k-term `+` or `&&` chain parsed iteratively into a left-deep tree that the
//! evaluator (and the tree's drop) recursed through; 50k terms overflowed `validate` too. Chains
//! now count toward the parser's depth limit, so they are refused with a located message; and
//! doubling a string in a script ends in a FAILURE at the size limit, not out of memory.

use std::sync::Arc;

use hoist_engine::script::parser::{MAX_DEPTH, MAX_SCRIPT_BYTES};
use hoist_engine::script::{CompiledScript, Enums, parse};
use hoist_engine::{
    Blackboard, Format, ManualClock, NodeStatus, Registry, ScopeId, TreeBuilder, TreeFiles,
};

fn deep(text: &str) {
    let err = parse(text).expect_err("refused").to_string();
    assert!(
        err.contains("nested deeper than"),
        "{}",
        &err[..err.len().min(200)]
    );
}

#[test]
fn long_operator_chains_are_refused_at_parse_time() {
    deep(&format!("x := 1{}", " + 1".repeat(5_000)));
    deep(&format!("x := true{}", " && true".repeat(5_000)));
    deep(&format!("x := 'a'{}", " .. 'a'".repeat(5_000)));
    deep(&format!("x := 1{}", " | 1".repeat(5_000)));
    deep(&format!("x := 1{}", " * 1".repeat(5_000)));
    deep(&format!("x := {}1{}", "(".repeat(5_000), ")".repeat(5_000)));
    // The issue's 20k and 50k terms pass the size limit first.
    for n in [20_000, 50_000] {
        let err = parse(&format!("x := 1{}", " + 1".repeat(n)))
            .unwrap_err()
            .to_string();
        assert!(err.contains("longer than"), "{err}");
    }
}

#[test]
fn chains_within_the_limit_evaluate() {
    let text = format!("x := 1{}", " + 1".repeat(MAX_DEPTH / 2));
    let script = parse(&text).unwrap();
    let mut bb = Blackboard::new();
    let c = CompiledScript::compile(&script, &Enums::new(), &mut |k| {
        bb.resolve(ScopeId::ROOT, k)
    });
    let v = c.eval(&mut bb).unwrap().unwrap();
    assert_eq!(
        v.to_text().parse::<f64>().unwrap(),
        (MAX_DEPTH / 2 + 1) as f64
    );
}

#[test]
fn an_overlong_script_is_refused() {
    let text = format!("x := '{}'", "a".repeat(MAX_SCRIPT_BYTES));
    assert!(
        parse(&text)
            .unwrap_err()
            .to_string()
            .contains("longer than")
    );
}

fn tree(xml: &str) -> hoist_engine::Tree {
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let reg = Registry::new();
    TreeBuilder::new(&reg)
        .clock(Arc::new(ManualClock::new()))
        .build(&files)
        .unwrap()
}

#[test]
fn a_chain_in_a_tree_fails_validation_with_its_position() {
    let xml = format!(
        r#"<root BTCPP_format="4"><BehaviorTree ID="M"><Script code="x := 1{}"/></BehaviorTree></root>"#,
        " + 1".repeat(5_000)
    );
    let files = TreeFiles::from_text(&xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let reg = Registry::new();
    let Err(d) = TreeBuilder::new(&reg)
        .clock(Arc::new(ManualClock::new()))
        .build(&files)
    else {
        panic!("the tree was accepted");
    };
    let text = d.to_string();
    assert!(
        text.contains("t.xml:1:") && text.contains("nested deeper than"),
        "{}",
        &text[..text.len().min(300)]
    );
}

#[test]
fn doubling_a_string_fails_the_node_at_the_size_limit() {
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="M"><Sequence>
        <Script code="s := 'ab'"/>
        <Repeat num_cycles="64"><Script code="s := s .. s"/></Repeat>
    </Sequence></BehaviorTree></root>"#;
    let mut t = tree(xml);
    let mut status = NodeStatus::Running;
    for _ in 0..1000 {
        status = t.tick_once();
        if status != NodeStatus::Running {
            break;
        }
    }
    assert_eq!(status, NodeStatus::Failure);
    let why = t.last_failure().expect("a reason").reason.clone();
    assert!(why.contains("longer than"), "{why}");
}
