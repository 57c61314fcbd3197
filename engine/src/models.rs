//! Node models for editors: BT.CPP's `<TreeNodesModel>` XML (Groot2 imports it), the same
//! content as JSON, and a JSON Schema of the YAML tree format for the registered nodes.

use std::fmt::Write;

use crate::builder::METADATA_ATTRS;
use crate::conditions::{POST_NAMES, PRE_NAMES};
use crate::registry::{ChildCount, NodeManifest, Registry};

pub(crate) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Built-ins Groot2 knows already; BT.CPP's own model export leaves them out too.
fn is_builtin(m: &NodeManifest) -> bool {
    m.source == "built-in"
}

/// `<root BTCPP_format="4"><TreeNodesModel>...</TreeNodesModel></root>`, written as BT.CPP's
/// `writeTreeNodesModelXML` writes it: one element per node named after its kind, one
/// `input_port`/`output_port`/`inout_port` per port (name, type, default; the description as
/// text), and `<MetadataFields>` with one `<Metadata key="value"/>` per entry (`description`,
/// `long_running`).
pub fn tree_nodes_model_xml(reg: &Registry, include_builtins: bool) -> String {
    let mut out = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<root BTCPP_format=\"4\">\n  <TreeNodesModel>\n",
    );
    for m in reg.manifests() {
        if !include_builtins && is_builtin(m) {
            continue;
        }
        write_model(&mut out, m, 4, 2);
    }
    out.push_str("  </TreeNodesModel>\n</root>\n");
    out
}

/// One node's model element (`<Action ID="..">` with its ports and metadata), indented by
/// `indent` spaces and its children by `step` more: the format of [`tree_nodes_model_xml`],
/// shared with the tree XML Groot2 and `.btlog` files carry.
pub(crate) fn write_model(out: &mut String, m: &NodeManifest, indent: usize, step: usize) {
    let (i0, i1, i2) = (
        " ".repeat(indent),
        " ".repeat(indent + step),
        " ".repeat(indent + 2 * step),
    );
    let _ = writeln!(out, "{i0}<{} ID=\"{}\">", m.kind.as_str(), esc(&m.id));
    for p in &m.ports {
        let _ = write!(
            out,
            "{i1}<{} name=\"{}\" type=\"{}\"",
            p.direction.model_tag(),
            esc(p.name),
            esc(p.ty.name)
        );
        if let Some(d) = p.default {
            let _ = write!(out, " default=\"{}\"", esc(d));
        }
        if p.description.is_empty() {
            out.push_str("/>\n");
        } else {
            let _ = writeln!(out, ">{}</{}>", esc(p.description), p.direction.model_tag());
        }
    }
    let _ = writeln!(out, "{i1}<MetadataFields>");
    if !m.description.is_empty() {
        let _ = writeln!(
            out,
            "{i2}<Metadata description=\"{}\"/>",
            esc(&m.description)
        );
    }
    let _ = writeln!(out, "{i2}<Metadata long_running=\"{}\"/>", m.long_running);
    let _ = writeln!(out, "{i1}</MetadataFields>");
    let _ = writeln!(out, "{i0}</{}>", m.kind.as_str());
}

/// The same content as JSON: `{"nodes": [{"id", "kind", "long_running", "description",
/// "source", "children", "ports": [{"name", "direction", "type", "default", "required",
/// "description"}]}]}` — plus `source` (`"built-in"`, `"hoist-skills"`, a plugin's path),
/// `children` (how many it takes) and `required` (an input without a default), which the XML
/// has no place for.
pub fn models_json(reg: &Registry) -> serde_json::Value {
    let nodes: Vec<serde_json::Value> = reg
        .manifests()
        .map(|m| {
            serde_json::json!({
                "id": m.id,
                "kind": m.kind.as_str(),
                "long_running": m.long_running,
                "description": m.description,
                "source": m.source,
                "children": m.children.describe(),
                "ports": m.ports.iter().map(|p| serde_json::json!({
                    "name": p.name,
                    "direction": p.direction,
                    "type": p.ty.name,
                    "default": p.default,
                    "required": p.required,
                    "description": p.description,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({ "nodes": nodes })
}

/// The JSON types a YAML scalar may have for a port of BT.CPP type `ty` (a string is always
/// allowed: `{key}` blackboard pointers and expressions are strings).
fn scalar_types(ty: &str) -> serde_json::Value {
    match ty {
        "bool" => serde_json::json!(["boolean", "string"]),
        "int" | "unsigned int" | "long" | "unsigned long" | "size_t" | "double" | "float" => {
            serde_json::json!(["number", "string"])
        }
        _ => serde_json::json!(["string", "number", "boolean"]),
    }
}

/// A JSON Schema (2020-12) of the YAML tree format for the registered nodes, so YAML editors
/// complete node IDs and their ports and flag unknown attributes, missing required ports and
/// children where a node takes none.
///
/// A node is `ID` alone (only for nodes without required ports), or `{ID: body}` where the
/// body is empty or a list of children (again only without required ports; the list only for
/// nodes that take children), or a mapping of attributes — `name`, the pre/post conditions,
/// Groot2's metadata, the node's ports (typed; required ones required; with their defaults)
/// and `children` where the node takes them. `SubTree` also takes any remapping attribute.
pub fn yaml_schema(reg: &Registry) -> serde_json::Value {
    let bare: Vec<&str> = reg
        .manifests()
        .filter(|m| !m.ports.iter().any(|p| p.required))
        .map(|m| m.id.as_str())
        .collect();
    let mut variants = vec![serde_json::json!({
        "type": "string",
        "enum": bare,
        "description": "a node without attributes",
    })];
    for m in reg.manifests() {
        let mut props = serde_json::Map::new();
        props.insert(
            "name".into(),
            serde_json::json!({"type": "string", "description": "instance name"}),
        );
        for c in PRE_NAMES.iter().chain(POST_NAMES.iter()) {
            props.insert(
                (*c).into(),
                serde_json::json!({"type": "string", "description": "script"}),
            );
        }
        for a in METADATA_ATTRS {
            props.insert(
                (*a).into(),
                serde_json::json!({"type": ["string", "number"], "description": "Groot2 metadata"}),
            );
        }
        for p in &m.ports {
            let mut port = serde_json::json!({
                "type": scalar_types(p.ty.name),
                "description": format!("{} ({}) {}", p.direction.model_tag(), p.ty.name, p.description),
            });
            if let Some(d) = p.default {
                port["default"] = d.into();
            }
            props.insert(p.name.into(), port);
        }
        let takes_children = m.children != ChildCount::None;
        if takes_children {
            props.insert(
                "children".into(),
                serde_json::json!({"type": "array", "items": {"$ref": "#/$defs/node"}}),
            );
        }
        let required: Vec<&str> = m
            .ports
            .iter()
            .filter(|p| p.required)
            .map(|p| p.name)
            .collect();
        let mut bodies = vec![serde_json::json!({
            "type": "object",
            "properties": props,
            "required": required,
            "additionalProperties": m.id == "SubTree",
        })];
        if required.is_empty() {
            bodies.push(serde_json::json!({"type": "null"}));
            if takes_children {
                bodies
                    .push(serde_json::json!({"type": "array", "items": {"$ref": "#/$defs/node"}}));
            }
        }
        variants.push(serde_json::json!({
            "type": "object",
            "additionalProperties": false,
            "properties": { m.id.clone(): {
                "description": m.description,
                "anyOf": bodies,
            }},
            "required": [m.id.clone()],
        }));
    }
    let port_model = serde_json::json!({
        "type": "object",
        "properties": {
            "input_port": {"type": "string"}, "output_port": {"type": "string"},
            "inout_port": {"type": "string"}, "type": {"type": "string"},
            "default": {"type": ["string", "number", "boolean"]}, "description": {"type": "string"},
        },
        "additionalProperties": false,
    });
    serde_json::json!({
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "hoist YAML behaviour tree",
        "type": "object",
        "properties": {
            "BTCPP_format": {"type": ["string", "number"]},
            "main_tree_to_execute": {"type": "string"},
            "include": {"type": "array", "items": {"type": "string"}},
            "trees": {"type": "object", "additionalProperties": {"$ref": "#/$defs/node"}},
            "models": {"type": "array", "items": {
                "type": "object",
                "properties": {
                    "kind": {"enum": ["Action", "Condition", "Control", "Decorator", "SubTree"]},
                    "ID": {"type": "string"},
                    "ports": {"type": "array", "items": port_model},
                },
                "required": ["kind", "ID"],
                "additionalProperties": false,
            }},
        },
        "additionalProperties": false,
        "$defs": {"node": {"oneOf": variants}}
    })
}
