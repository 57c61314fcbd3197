//! Reading YAML into serde types: every problem at once, located; hostile documents stopped by
//! the limits with a message.

use hoist_config::{Document, limits};
use serde::Deserialize;

#[derive(Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct File {
    plate: Plate,
    #[serde(default)]
    falls: Option<u32>,
    #[serde(default)]
    faults: Vec<Fault>,
    #[serde(default)]
    hook: Option<Hook>,
    #[serde(default)]
    pin_mm: Option<[f64; 3]>,
    #[serde(default)]
    name: Option<String>,
}

#[derive(Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
struct Plate {
    h_mm: f64,
    mass_kg: f64,
}

#[derive(Debug, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case")]
enum Hook {
    TopLeft,
    TopRight,
}

#[derive(Debug, Deserialize, PartialEq)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
enum Fault {
    RopeLost { at_s: f64 },
    Stop { arm: Hook },
}

fn problems(text: &str) -> Vec<String> {
    let doc = Document::parse(text, "f.yaml")
        .map_err(|p| p.to_string())
        .unwrap();
    doc.read::<File>()
        .problems
        .iter()
        .map(ToString::to_string)
        .collect()
}

#[test]
fn a_good_file_reads_without_problems() {
    let doc = Document::parse(
        "plate: {h_mm: 500, mass_kg: 6.4}\nfalls: 4\nfaults: [{rope_lost: {at_s: 2}}]\nhook: top_left\npin_mm: [1, 2, 3e3]\nname: \"x\"\n",
        "f.yaml",
    )
    .unwrap();
    let r = doc.read::<File>();
    assert!(r.problems.is_empty(), "{:?}", r.problems);
    let f = r.value.unwrap();
    assert_eq!(f.plate.h_mm, 500.0);
    assert_eq!(f.faults, [Fault::RopeLost { at_s: 2.0 }]);
    assert_eq!(f.pin_mm, Some([1.0, 2.0, 3000.0]));
}

#[test]
fn five_mistakes_give_five_located_messages() {
    let p = problems(
        "plate:\n  h_mm: heavy\n  mass_kgs: 3\nfalls: -1\nhook: top_middle\npin_mm: [1, 2]\n",
    );
    assert_eq!(
        p,
        [
            "f.yaml:2:3: plate.mass_kg: missing (a number is needed)",
            "f.yaml:2:9: plate.h_mm: expected a number, got `heavy`",
            "f.yaml:3:3: plate.mass_kgs: unknown key; did you mean `mass_kg`?",
            "f.yaml:4:8: falls: must be a whole number from 0 to 4294967295, got -1",
            "f.yaml:5:7: hook: unknown value; did you mean `top_left`?",
            "f.yaml:6:9: pin_mm: expected a list of 3, got 2 items",
        ]
    );
}

#[test]
fn numbers_are_strict() {
    let p = problems("plate: {h_mm: .nan, mass_kg: \"6.4\"}\nfalls: 0x3\n");
    assert!(p[0].contains("plate.h_mm: is NaN"), "{p:?}");
    assert!(
        p[1].contains("plate.mass_kg: expected a number, got the text \"6.4\""),
        "{p:?}"
    );
    assert!(p[2].contains("falls: expected a whole number"), "{p:?}");
    let p = problems("plate: {h_mm: -.inf, mass_kg: 1e999}\nfalls: 1.5\n");
    assert!(p[0].contains("is infinite"), "{p:?}");
    assert!(p[1].contains("too large"), "{p:?}");
    assert!(p[2].contains("whole number"), "{p:?}");
    let p = problems("plate: {h_mm: 1, mass_kg: 1}\nfalls: 18446744073709551615\n");
    assert_eq!(
        p,
        [
            "f.yaml:2:8: falls: must be a whole number from 0 to 4294967295, got 18446744073709551615"
        ]
    );
}

#[test]
fn wrong_kinds_of_fault_and_their_fields() {
    let p = problems(
        "plate: {h_mm: 1, mass_kg: 1}\nfaults:\n  - rope_lots: {at_s: 1}\n  - rope_lost: {at: 1}\n  - stop: {arm: 3}\n",
    );
    assert_eq!(
        p,
        [
            "f.yaml:3:5: faults[0].rope_lots: unknown kind; did you mean `rope_lost`?",
            "f.yaml:4:16: faults[1].rope_lost.at_s: missing (a number is needed)",
            "f.yaml:4:17: faults[1].rope_lost.at: unknown key; did you mean `at_s`?",
            "f.yaml:5:17: faults[2].stop.arm: unknown value `3`; expected one of `top_left`, `top_right`",
        ]
    );
}

#[test]
fn duplicate_keys_and_syntax_errors_are_located() {
    let p = problems("plate: {h_mm: 1, mass_kg: 1, h_mm: 2}\n");
    assert_eq!(
        p,
        ["f.yaml:1:30: plate.h_mm: duplicate key (first at line 1); the first is kept"]
    );
    let e = Document::parse("plate: {h_mm: 1\nfalls: [\n", "f.yaml").unwrap_err();
    assert_eq!(e.len(), 1);
    assert!(e.to_string().starts_with("f.yaml:"), "{e}");
    assert!(Document::parse("a: 1\n---\nb: 2\n", "f.yaml").is_err());
    let p = problems("");
    assert_eq!(p, ["f.yaml:1:1: expected a mapping, got nothing (null)"]);
}

#[test]
fn hostile_documents_stop_at_the_limits() {
    let deep = format!("{}1{}", "[".repeat(100_000), "]".repeat(100_000));
    let e = Document::parse(&deep, "f.yaml").unwrap_err().to_string();
    assert!(
        e.contains(&format!("deeper than {}", limits::MAX_DEPTH)),
        "{e}"
    );
    let mut bomb = String::from("a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n");
    for i in 1..10 {
        let j = i - 1;
        bomb.push_str(&format!(
            "a{i}: &a{i} [*a{j}, *a{j}, *a{j}, *a{j}, *a{j}, *a{j}, *a{j}, *a{j}, *a{j}, *a{j}]\n"
        ));
    }
    let e = Document::parse(&bomb, "f.yaml").unwrap_err().to_string();
    assert!(
        e.contains(&format!("more than {}", limits::MAX_NODES)),
        "{e}"
    );
}

#[test]
fn set_values_are_read_as_from_their_own_source() {
    let mut doc = Document::parse("plate: {h_mm: 1, mass_kg: 1}\n", "f.yaml").unwrap();
    doc.set("falls", "1e9").unwrap();
    doc.set("plate.mass_kg", "2").unwrap();
    let r = doc.read::<File>();
    let p: Vec<String> = r.problems.iter().map(ToString::to_string).collect();
    assert_eq!(
        p,
        ["--set falls=1e9: falls: expected a whole number from 0 to 4294967295, got `1e9`"]
    );
    assert_eq!(r.value.unwrap().plate.mass_kg, 2.0);
    assert!(doc.set("plate.h_mm.x", "1").is_err());
    assert!(doc.set("faults.0", "1").is_err());
    assert!(doc.set("a..b", "1").is_err());
}

#[test]
fn untyped_values_keep_yaml_types() {
    #[derive(Deserialize)]
    struct Any {
        v: serde_json::Value,
    }
    let doc = Document::parse("v: {a: 1, b: [true, x, 2.5, ~, \"3\"]}\n", "f.yaml").unwrap();
    let r = doc.read::<Any>();
    assert!(r.problems.is_empty());
    assert_eq!(
        r.value.unwrap().v,
        serde_json::json!({"a": 1, "b": [true, "x", 2.5, null, "3"]})
    );
}

#[test]
fn bad_utf8_is_located() {
    let dir = std::env::temp_dir().join(format!("hoist-config-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("bad.yaml");
    std::fs::write(&f, b"plate:\n  h_mm: \xff\n").unwrap();
    let e = hoist_config::read_text(&f).unwrap_err().to_string();
    assert!(e.ends_with("bad.yaml:2:9: not UTF-8 text"), "{e}");
    let e = hoist_config::read_text(&dir).unwrap_err().to_string();
    assert!(e.contains("not a regular file"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
