//! The blackboards of a tree as BT.CPP's `ExportBlackboardToJSON` writes them, one object per
//! subtree instance: what Groot2's BLACKBOARD request shows.
//!
//! BT.CPP's rules, kept here: a scope lists only its own entries (a remapped key belongs to the
//! scope it is remapped to), every entry that exists even without a value (`null`), keys sorted;
//! integers, doubles and strings as themselves, and a boolean as the integer its `Any` stores
//! (0 or 1). Types BT.CPP has no converter for (a queue) are `null`; hoist's own structured
//! types, which a BT.CPP tree cannot hold, are written as their JSON.

use serde_json::{Map, Value as J};

use crate::blackboard::{Blackboard, EntryId, ScopeId};
use crate::inspector::TreeView;
use crate::state::SubtreeInstance;
use crate::value::Value;

/// One entry's value as BT.CPP exports it.
pub fn export_value(v: Option<&Value>) -> J {
    match v {
        None | Some(Value::Queue(_)) => J::Null,
        Some(Value::Bool(b)) => J::from(i64::from(*b)),
        Some(v) => v.to_json(),
    }
}

/// The entries of one scope, sorted by key.
pub fn scope_json(bb: &Blackboard, scope: ScopeId) -> Map<String, J> {
    let mut entries: Vec<(&str, J)> = (0..bb.len() as u32)
        .map(|i| bb.entry(EntryId(i)))
        .filter(|e| e.scope == scope && e.exists)
        .map(|e| (&*e.key, export_value(e.value.as_ref())))
        .collect();
    entries.sort_by(|a, b| a.0.cmp(b.0));
    entries
        .into_iter()
        .map(|(k, v)| (k.to_string(), v))
        .collect()
}

/// The name Groot2 asks a subtree instance's blackboard by: its instance name, or the tree's
/// ID for the main tree (whose instance name is empty).
pub fn blackboard_name(inst: &SubtreeInstance) -> &str {
    if inst.name.is_empty() {
        &inst.tree_id
    } else {
        &inst.name
    }
}

/// Every subtree instance's blackboard, by [`blackboard_name`]; an empty one is `null`, as
/// BT.CPP's `nlohmann::json` with nothing put in it.
pub fn all_blackboards(tree: &TreeView<'_>) -> Map<String, J> {
    tree.subtrees()
        .iter()
        .map(|s| {
            let entries = scope_json(tree.blackboard(), s.scope);
            let v = if entries.is_empty() {
                J::Null
            } else {
                J::Object(entries)
            };
            (blackboard_name(s).to_string(), v)
        })
        .collect()
}

/// A BLACKBOARD request's answer: the `;`-separated names that exist, each with its
/// blackboard; `null` when none does (as BT.CPP's empty `nlohmann::json`).
pub fn select(all: &Map<String, J>, names: &str) -> J {
    let mut out = Map::new();
    for n in names.split(';') {
        if let Some(v) = all.get(n) {
            out.insert(n.to_string(), v.clone());
        }
    }
    if out.is_empty() {
        J::Null
    } else {
        // BT.CPP's json object is a std::map: keys sorted.
        out.sort_keys();
        J::Object(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, Registry, TreeBuilder, TreeFiles};

    #[test]
    fn scopes_hold_their_own_entries_as_btcpp_exports_them() {
        let xml = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
            <BehaviorTree ID="Main"><Sequence><Script code="i := 1; d := 2.5; t := true; s := 'x'"/>
              <SetBlackboard value="7" output_key="sb"/>
              <SubTree ID="Sub" val="{i}" k="5"/><SubTree ID="Sub" name="second" val="{d}"/>
            </Sequence></BehaviorTree>
            <BehaviorTree ID="Sub"><Script code="y := val + 1"/></BehaviorTree></root>"#;
        let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
        let mut tree = TreeBuilder::new(&Registry::new()).build(&files).unwrap();
        tree.tick_once();
        let all = all_blackboards(&tree.view());
        assert_eq!(
            J::Object(all.clone()),
            serde_json::json!({
                "Main": {"d": 2.5, "i": 1, "s": "x", "sb": "7", "t": 1},
                "Sub::4": {"k": "5", "y": 2.0},
                "second": {"y": 3.5},
            })
        );
        assert_eq!(
            select(&all, "second;nothing"),
            serde_json::json!({"second": {"y": 3.5}})
        );
        assert_eq!(select(&all, ""), J::Null);
    }
}
