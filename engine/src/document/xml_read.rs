//! BehaviorTree.CPP v4 XML → [`Document`], with the line and column of every element and
//! attribute (roxmltree).

use std::path::Path;

use super::{Attr, Document, Element, Format, Include, ModelDef, ModelPort, TreeDef};
use crate::error::{Diagnostic, Pos, Problem};

/// Parse BT.CPP XML. Fails on malformed XML or a file that is not shaped like a tree file.
pub fn parse_xml(text: &str, file: &Path) -> Result<Document, Diagnostic> {
    let opts = roxmltree::ParsingOptions {
        allow_dtd: false,
        nodes_limit: 1 << 22,
        ..Default::default()
    };
    let xml = roxmltree::Document::parse_with_options(text, opts).map_err(|e| {
        let p = e.pos();
        Diagnostic::at(
            file,
            Pos::new(p.row, p.col),
            Problem::MalformedXml {
                reason: strip_position(&e.to_string()),
            },
        )
    })?;
    // roxmltree's `text_pos_at` scans from the start each time: index the lines once.
    let line_starts: Vec<usize> = std::iter::once(0)
        .chain(text.match_indices('\n').map(|(i, _)| i + 1))
        .collect();
    let pos = |offset: usize| {
        let line = line_starts.partition_point(|&s| s <= offset).max(1);
        let start = line_starts[line - 1];
        let col = text.get(start..offset).map_or(1, |t| t.chars().count() + 1);
        Pos::new(line as u32, col as u32)
    };
    let bad = |offset: usize, reason: String| {
        Diagnostic::at(file, pos(offset), Problem::BadStructure { reason })
    };

    let root = xml.root_element();
    if root.tag_name().name() != "root" {
        return Err(bad(
            root.range().start,
            format!(
                "the top element must be <root>, not <{}>",
                root.tag_name().name()
            ),
        ));
    }
    let mut doc = Document::empty(file, Format::Xml);
    doc.btcpp_format = root.attribute("BTCPP_format").map(str::to_string);
    if let Some(a) = root.attribute_node("main_tree_to_execute") {
        doc.main_tree = Some((a.value().to_string(), pos(a.range_value().start)));
    }
    for child in root.children().filter(|n| n.is_element()) {
        let at = child.range().start;
        match child.tag_name().name() {
            "BehaviorTree" => {
                let id = child
                    .attribute("ID")
                    .ok_or_else(|| bad(at, "<BehaviorTree> needs an ID attribute".into()))?;
                let mut roots = child.children().filter(|n| n.is_element());
                let (Some(first), None) = (roots.next(), roots.next()) else {
                    return Err(bad(
                        at,
                        format!("<BehaviorTree ID=\"{id}\"> must have exactly one child node"),
                    ));
                };
                if let Some(deep) = too_deep(first) {
                    return Err(bad(
                        deep.range().start,
                        format!(
                            "the tree is nested deeper than {MAX_DEPTH} levels: this element is past the limit"
                        ),
                    ));
                }
                doc.trees.push(TreeDef {
                    id: id.to_string(),
                    pos: pos(at),
                    root: element(first, &pos),
                });
            }
            "include" => {
                let path = child
                    .attribute("path")
                    .ok_or_else(|| bad(at, "<include> needs a path attribute".into()))?;
                if child.attribute("ros_pkg").is_some() {
                    return Err(bad(at, "<include ros_pkg=...> is not supported".into()));
                }
                doc.includes.push(Include {
                    path: path.to_string(),
                    pos: pos(at),
                });
            }
            "TreeNodesModel" => {
                for m in child.children().filter(|n| n.is_element()) {
                    doc.models.push(model(m, &pos, &bad)?);
                }
            }
            other => {
                return Err(bad(
                    at,
                    format!(
                        "unexpected <{other}> in <root> (expected <BehaviorTree>, <include> or <TreeNodesModel>)"
                    ),
                ));
            }
        }
    }
    Ok(doc)
}

/// Deeper trees are refused rather than risking the stack of every later stage.
pub(crate) const MAX_DEPTH: usize = 128;

/// The first element (in document order) past [`MAX_DEPTH`] levels below `node` (as the YAML
/// reader counts): where the limit is crossed, not the tree's root. Iterative, so that the check
/// itself cannot overflow.
fn too_deep<'a, 'i>(node: roxmltree::Node<'a, 'i>) -> Option<roxmltree::Node<'a, 'i>> {
    let mut stack = vec![(node, 0)];
    while let Some((n, d)) = stack.pop() {
        if d > MAX_DEPTH {
            return Some(n);
        }
        // Reversed, so that the first child is looked at first.
        let children: Vec<_> = n.children().filter(|c| c.is_element()).collect();
        stack.extend(children.into_iter().rev().map(|c| (c, d + 1)));
    }
    None
}

fn element(node: roxmltree::Node, pos: &dyn Fn(usize) -> Pos) -> Element {
    Element {
        tag: node.tag_name().name().to_string(),
        pos: pos(node.range().start),
        attrs: node
            .attributes()
            .map(|a| Attr {
                name: a.name().to_string(),
                value: a.value().to_string(),
                name_pos: pos(a.range_qname().start),
                value_pos: pos(a.range_value().start),
            })
            .collect(),
        children: node
            .children()
            .filter(|n| n.is_element())
            .map(|n| element(n, pos))
            .collect(),
    }
}

fn model(
    m: roxmltree::Node,
    pos: &dyn Fn(usize) -> Pos,
    bad: &dyn Fn(usize, String) -> Diagnostic,
) -> Result<ModelDef, Diagnostic> {
    let at = m.range().start;
    let kind = m.tag_name().name().to_string();
    if !super::GENERIC_TAGS.contains(&kind.as_str()) {
        return Err(bad(
            at,
            format!(
                "unexpected <{kind}> in <TreeNodesModel> (expected Action, Condition, Control, Decorator or SubTree)"
            ),
        ));
    }
    let id = m
        .attribute("ID")
        .ok_or_else(|| bad(at, format!("<{kind}> in <TreeNodesModel> needs an ID")))?;
    let mut ports = Vec::new();
    for p in m.children().filter(|n| n.is_element()) {
        let direction = p.tag_name().name();
        match direction {
            "input_port" | "output_port" | "inout_port" => {}
            "MetadataFields" | "description" => continue,
            other => {
                return Err(bad(
                    p.range().start,
                    format!("unexpected <{other}> in a node model"),
                ));
            }
        }
        let name = p.attribute("name").ok_or_else(|| {
            bad(
                p.range().start,
                format!("<{direction}> needs a name attribute"),
            )
        })?;
        ports.push(ModelPort {
            direction: direction.to_string(),
            name: name.to_string(),
            ty: p.attribute("type").map(str::to_string),
            default: p.attribute("default").map(str::to_string),
            description: p.text().unwrap_or("").trim().to_string(),
        });
    }
    Ok(ModelDef {
        kind,
        id: id.to_string(),
        pos: pos(at),
        ports,
    })
}

/// roxmltree appends "at 3:5" to its messages; the diagnostic carries the position already.
fn strip_position(msg: &str) -> String {
    match msg.rfind(" at ") {
        Some(i) if msg[i + 4..].chars().all(|c| c.is_ascii_digit() || c == ':') => {
            msg[..i].to_string()
        }
        _ => msg.to_string(),
    }
}
