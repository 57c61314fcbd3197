//! Load-time validation: every kind of problem is reported with its message and
//! FILE:LINE:COL, and a file with several problems reports all of them
//! (malformed examples in tests/fixtures/invalid/).

use hoist_engine::{Problem, Registry, TreeBuilder, TreeFiles};

use crate::support::{fixture, hoist};

/// The diagnostics of a file as `LINE:COL: message` (file name stripped).
fn problems(name: &str) -> Vec<String> {
    let path = fixture(&format!("invalid/{name}"));
    let registry = Registry::new();
    let diags = match TreeFiles::load(&path) {
        Ok(files) => TreeBuilder::new(&registry).validate(&files),
        Err(d) => d,
    };
    diags
        .iter()
        .map(|d| {
            let s = d.to_string();
            let file = d.location.file.display().to_string();
            s.strip_prefix(&format!("{file}:"))
                .unwrap_or(&s)
                .to_string()
        })
        .collect()
}

fn one(name: &str) -> String {
    let p = problems(name);
    assert_eq!(p.len(), 1, "{name}: {p:#?}");
    p.into_iter().next().unwrap_or_default()
}

#[test]
fn malformed_xml_points_at_the_bad_tag() {
    assert_eq!(
        one("malformed_xml.xml"),
        "5:3: malformed XML: expected 'Sequence' tag, not 'BehaviorTree'"
    );
}

#[test]
fn malformed_yaml_points_at_the_bad_line() {
    let p = one("malformed_yaml.yaml");
    assert!(p.starts_with("6:8: malformed YAML:"), "{p}");
}

#[test]
fn unknown_node_suggests_the_closest_id() {
    assert_eq!(
        one("unknown_node.xml"),
        "3:5: unknown node ID \"Sequense\"; did you mean \"Sequence\"? [at Sequense::1]"
    );
}

#[test]
fn missing_required_port() {
    assert_eq!(
        one("missing_port.xml"),
        "3:5: node Repeat is missing the required port \"num_cycles\" (it has no default) [at Repeat::1]"
    );
}

#[test]
fn unknown_attribute_points_at_its_name() {
    assert_eq!(
        one("unknown_attribute.xml"),
        "3:21: node Sleep has no port or attribute \"mesc\"; did you mean \"msec\"? [at Sleep::1]"
    );
}

#[test]
fn literal_that_does_not_convert_points_at_the_value() {
    assert_eq!(
        one("bad_literal.xml"),
        "3:18: port \"msec\" of Sleep: \"ten\" is not a valid unsigned int: \"ten\" is not an integer [at Sleep::1]"
    );
}

#[test]
fn ports_of_different_types_on_one_entry() {
    let p = one("type_mismatch.xml");
    assert!(
        p.starts_with("5:27: blackboard entry \"wait\" is connected to ports of different types: unsigned int (port \"msec\" at "),
        "{p}"
    );
    assert!(
        p.ends_with("type_mismatch.xml:4:20) and int (port \"num_cycles\") [at Repeat::3]"),
        "{p}"
    );
}

#[test]
fn subtree_cycle_names_the_cycle() {
    assert_eq!(one("subtree_cycle.xml"), "7:7: subtree cycle: A -> B -> A");
}

#[test]
fn wrong_child_count() {
    assert_eq!(
        one("wrong_child_count.xml"),
        "3:5: Inverter needs exactly 1 child but has 2 [at Inverter::1]"
    );
}

#[test]
fn unknown_subtree_suggests_a_tree() {
    assert_eq!(
        one("unknown_subtree.xml"),
        "3:5: unknown subtree \"Gret\"; did you mean \"Greet\"? [at Gret::1]"
    );
}

#[test]
fn duplicate_tree_ids_across_included_files() {
    let path = fixture("invalid/duplicate_main.xml");
    let files = TreeFiles::load(&path).expect("parses");
    let diags = TreeBuilder::new(&Registry::new()).validate(&files);
    assert_eq!(diags.len(), 1, "{diags}");
    let d = &diags.0[0];
    assert!(d.location.file.ends_with("duplicate_lib.xml"));
    assert_eq!((d.location.pos.line, d.location.pos.col), (2, 3));
    match &d.problem {
        Problem::DuplicateTree { id, first_at } => {
            assert_eq!(id, "Shared");
            assert!(first_at.ends_with("duplicate_main.xml:6:3"), "{first_at}");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn script_syntax_errors_point_into_the_script() {
    assert_eq!(
        problems("script_syntax.xml"),
        vec![
            "4:26: script syntax error in port \"code\" of Script: expected an operand, found the end of the script [at Script::2]",
            "5:36: script syntax error in _skipIf: expected an operand, found the end of the script [at AlwaysSuccess::3]",
        ]
    );
}

#[test]
fn yaml_problems_have_positions_too() {
    assert_eq!(
        problems("unknown_node.yaml"),
        vec![
            "5:11: unknown node ID \"AlwaysSucess\"; did you mean \"AlwaysSuccess\"? [at AlwaysSucess::2]",
            "6:29: node Sleep has no port or attribute \"mesc\"; did you mean \"msec\"? [at Sleep::3]",
        ]
    );
}

#[test]
fn a_file_with_several_problems_reports_all_of_them() {
    let p = problems("several_errors.xml");
    let starts: Vec<&str> = p
        .iter()
        .map(|s| s.split(": ").next().unwrap_or(""))
        .collect();
    assert_eq!(
        starts,
        ["4:7", "5:20", "6:7", "7:28", "8:7", "9:26"],
        "{p:#?}"
    );
    assert!(p[0].contains("unknown node ID \"Sequense\""));
    assert!(p[1].contains("out of range for unsigned int"));
    assert!(p[2].contains("Repeat needs exactly 1 child but has 0"));
    assert!(p[3].contains("expected ')'"));
    assert!(p[4].contains("unknown subtree \"Missing\""));
    assert!(p[5].contains("did you mean \"msec\""));
}

#[test]
fn validate_command_exits_2_and_prints_file_line_col() {
    let (code, _out, err) = hoist(&["validate", "tests/fixtures/invalid/several_errors.xml"]);
    assert_eq!(code, 2);
    assert!(
        err.lines()
            .next()
            .unwrap_or("")
            .starts_with("tests/fixtures/invalid/several_errors.xml:4:7: unknown node ID"),
        "{err}"
    );
    assert!(err.contains("6 problems"), "{err}");
}

#[test]
fn a_crane_skill_with_a_misspelt_arm_fails_validation_at_the_value() {
    let path = fixture("invalid/crane_arm_typo.xml");
    let (code, _, err) = hoist(&["validate", &path.to_string_lossy()]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("crane_arm_typo.xml:5:16:") && err.contains("lfet"),
        "{err}"
    );
}
