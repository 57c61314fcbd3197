//! A built tree written back as XML the way BT.CPP's `WriteTreeToXML(tree, true, true)` does:
//! one `<BehaviorTree ID _fullpath>` per subtree instance, every node with its `name` (a
//! SubTree with its `ID` and `_fullpath`), its `_uid`, its ports and its conditions, then the
//! `<TreeNodesModel>`. Groot2 reads it from FULLTREE replies and `.btlog` files, and matches
//! nodes to statuses by `_uid`.

use std::fmt::Write;

use crate::binding::PortBinding;
use crate::conditions::{POST_NAMES, PRE_NAMES};
use crate::models::{esc, write_model};
use crate::node_id::NodeId;
use crate::node_kind::NodeKind;
use crate::port::PortDirection;
use crate::registry::Registry;
use crate::state::{SubtreeInstance, TreeState};
use crate::tree::Tree;

/// Escape for an attribute value, as tinyxml2 does (`'` too). Line breaks stay as they are:
/// a reader turns them into spaces, as BT.CPP's parser did when it read the tree.
fn attr(s: &str) -> String {
    esc(s).replace('\'', "&apos;")
}

/// The nodes of one subtree instance in the order BT.CPP creates them (depth first, a SubTree
/// node included but not the tree it opens; also the children a substitution cut off, which
/// BT.CPP builds all the same): the nodes in the instance's blackboard scope.
pub fn instance_nodes(tree: &Tree, inst: &SubtreeInstance) -> Vec<NodeId> {
    let nodes = &tree.state().nodes;
    (0..nodes.len() as u32)
        .map(NodeId)
        .filter(|id| nodes[id.0 as usize].scope == inst.scope)
        .collect()
}

/// The tree's XML, with the models of every node type in `registry` (the one the tree was
/// built with: BT.CPP lists every registered type, sorted by ID).
pub fn tree_xml(tree: &Tree, registry: &Registry) -> String {
    let state = tree.state();
    let mut out = String::from("<root BTCPP_format=\"4\">\n");
    for inst in tree.subtrees() {
        let _ = writeln!(
            out,
            "    <BehaviorTree ID=\"{}\" _fullpath=\"{}\">",
            attr(&inst.tree_id),
            attr(&inst.name)
        );
        write_node(&mut out, state, registry, inst.root, 2);
        out.push_str("    </BehaviorTree>\n");
    }
    out.push_str("    <TreeNodesModel>\n");
    let mut models: Vec<_> = registry.manifests().collect();
    models.sort_by(|a, b| a.id.cmp(&b.id));
    for m in models {
        write_model(&mut out, m, 8, 4);
    }
    out.push_str("    </TreeNodesModel>\n</root>\n");
    out
}

fn write_node(out: &mut String, tree: &TreeState, reg: &Registry, id: NodeId, depth: usize) {
    let rec = &tree.nodes[id.0 as usize];
    let pad = "    ".repeat(depth);
    let _ = write!(out, "{pad}<{}", rec.registration_id);
    let subtree = (rec.kind == NodeKind::SubTree)
        .then(|| tree.subtrees.iter().find(|s| s.subtree_node == Some(id)))
        .flatten();
    match subtree {
        Some(inst) => {
            let _ = write!(
                out,
                " ID=\"{}\" _fullpath=\"{}\"",
                attr(&inst.tree_id),
                attr(&rec.path)
            );
        }
        None => {
            let _ = write!(out, " name=\"{}\"", attr(&rec.name));
        }
    }
    let _ = write!(out, " _uid=\"{}\"", rec.uid);
    match subtree {
        Some(inst) => {
            // The SubTree's remappings and constants: BT.CPP keeps the attributes that are
            // port names (a letter first; not `_autoremap` or a condition).
            for (k, v) in inst.attrs.iter() {
                if k.starts_with(|c: char| c.is_ascii_alphabetic()) {
                    let _ = write!(out, " {k}=\"{}\"", attr(v));
                }
            }
        }
        None => {
            let manifest = reg.get(&rec.registration_id);
            for (k, (name, b)) in rec.port_names.iter().zip(rec.ports.iter()).enumerate() {
                let value = match b {
                    PortBinding::Unset => continue,
                    PortBinding::Literal { raw, .. } => {
                        // BT.CPP fills in an output port's default only when it names an entry.
                        let def = manifest.and_then(|m| m.ports.get(k));
                        if def.is_some_and(|p| {
                            p.direction == PortDirection::Out && p.default == Some(&**raw)
                        }) {
                            continue;
                        }
                        raw.to_string()
                    }
                    PortBinding::Entry { key, .. } => format!("{{{key}}}"),
                };
                let _ = write!(out, " {name}=\"{}\"", attr(&value));
            }
        }
    }
    if let Some(c) = rec.conditions.as_deref() {
        let pre = PRE_NAMES.iter().zip(c.pre.iter());
        let post = POST_NAMES.iter().zip(c.post.iter());
        for (name, script) in pre.chain(post) {
            if let Some(s) = script {
                let _ = write!(out, " {name}=\"{}\"", attr(s.source()));
            }
        }
    }
    let children: &[NodeId] = if rec.kind == NodeKind::SubTree {
        &[]
    } else {
        &rec.children
    };
    if children.is_empty() {
        out.push_str("/>\n");
        return;
    }
    out.push_str(">\n");
    for &c in children {
        write_node(out, tree, reg, c, depth + 1);
    }
    let _ = writeln!(out, "{pad}</{}>", rec.registration_id);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, TreeBuilder, TreeFiles};

    fn build(xml: &str) -> Tree {
        let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
        TreeBuilder::new(&Registry::new()).build(&files).unwrap()
    }

    #[test]
    fn subtrees_are_written_apart_with_uids_in_build_order() {
        let tree = build(
            r#"<root BTCPP_format="4" main_tree_to_execute="Main">
            <BehaviorTree ID="Main"><Sequence name="seq"><Script code="x := 1"/>
              <SubTree ID="Sub" val="{x}"/><AlwaysSuccess name="ok" _skipIf="x &gt; 2"/></Sequence></BehaviorTree>
            <BehaviorTree ID="Sub"><Sequence><Script code="y := val + 1"/></Sequence></BehaviorTree>
            </root>"#,
        );
        let xml = tree_xml(&tree, &Registry::new());
        let expected_head = r#"<root BTCPP_format="4">
    <BehaviorTree ID="Main" _fullpath="">
        <Sequence name="seq" _uid="1">
            <Script name="Script" _uid="2" code="x := 1"/>
            <SubTree ID="Sub" _fullpath="Sub::3" _uid="3" val="{x}"/>
            <AlwaysSuccess name="ok" _uid="6" _skipIf="x &gt; 2"/>
        </Sequence>
    </BehaviorTree>
    <BehaviorTree ID="Sub" _fullpath="Sub::3">
        <Sequence name="Sequence" _uid="4">
            <Script name="Script" _uid="5" code="y := val + 1"/>
        </Sequence>
    </BehaviorTree>
    <TreeNodesModel>
"#;
        assert!(xml.starts_with(expected_head), "{xml}");
        assert!(xml.contains("<Action ID=\"Script\">"), "{xml}");
        assert!(roxmltree::Document::parse(&xml).is_ok());
        let order: Vec<Vec<u16>> = tree
            .subtrees()
            .iter()
            .map(|s| {
                instance_nodes(&tree, s)
                    .iter()
                    .map(|&n| tree.uid(n))
                    .collect()
            })
            .collect();
        assert_eq!(order, vec![vec![1, 2, 3, 6], vec![4, 5]]);
    }

    #[test]
    fn defaults_are_written_and_line_breaks_read_as_spaces() {
        let tree = build(
            "<root BTCPP_format=\"4\"><BehaviorTree ID=\"T\"><Sequence>\
             <Script code=\"a := 1;&#10;b := 2\"/><Repeat num_cycles=\"2\"><AlwaysSuccess/></Repeat>\
             <Parallel><AlwaysSuccess/></Parallel></Sequence></BehaviorTree></root>",
        );
        let xml = tree_xml(&tree, &Registry::new());
        let doc = roxmltree::Document::parse(&xml).unwrap();
        let script = doc
            .descendants()
            .find(|n| n.has_tag_name("Script"))
            .unwrap();
        assert_eq!(script.attribute("code"), Some("a := 1; b := 2"));
        let par = doc
            .descendants()
            .find(|n| n.has_tag_name("Parallel"))
            .unwrap();
        assert_eq!(par.attribute("failure_count"), Some("1"));
        assert_eq!(par.attribute("success_count"), Some("-1"));
    }
}
