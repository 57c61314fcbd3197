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

/// `{min, max}` of a child count (`max` null: no upper bound).
fn child_range(c: ChildCount) -> (usize, Option<usize>) {
    match c {
        ChildCount::None => (0, Some(0)),
        ChildCount::Exactly(k) => (k, Some(k)),
        ChildCount::AtLeast(k) => (k, None),
        ChildCount::Between(a, b) => (a, Some(b)),
    }
}

/// The JSON type of a port's value once converted (`"number"`, `"integer"`, `"boolean"`,
/// `"string"`), or null for structured and untyped ports. In a tree file every port may also
/// be a `{key}` string.
fn json_type(ty: &str) -> Option<&'static str> {
    match ty {
        "bool" => Some("boolean"),
        "int" | "unsigned int" | "long" | "unsigned long" | "size_t" | "int64_t" | "uint64_t" => {
            Some("integer")
        }
        "double" | "float" => Some("number"),
        "std::string" | "BT::NodeStatus" => Some("string"),
        _ => None,
    }
}

/// The same content as JSON: `{"nodes": [{"id", "kind", "long_running", "description",
/// "source", "children", "child_count", "ports": [{"name", "direction", "type", "json_type",
/// "allowed", "default", "required", "description"}]}]}` — plus what the XML has no place for:
/// `source` (`"built-in"`, `"hoist-skills"`, a plugin's path), `children` (how many it takes,
/// in words) and `child_count` (`{min, max}`, `max` null when unbounded), each port's
/// `json_type` (`number`, `integer`, `boolean`, `string`; null for structured or untyped
/// ports), `allowed` (the literals it accepts when they are a fixed set; else empty) and
/// `required` (an input without a default).
pub fn models_json(reg: &Registry) -> serde_json::Value {
    let nodes: Vec<serde_json::Value> = reg
        .manifests()
        .map(|m| {
            let (min, max) = child_range(m.children);
            serde_json::json!({
                "id": m.id,
                "kind": m.kind.as_str(),
                "long_running": m.long_running,
                "description": m.description,
                "source": m.source,
                "children": m.children.describe(),
                "child_count": {"min": min, "max": max},
                "ports": m.ports.iter().map(|p| serde_json::json!({
                    "name": p.name,
                    "direction": p.direction,
                    "type": p.ty.name,
                    "json_type": json_type(p.ty.name),
                    "allowed": p.ty.allowed,
                    "default": p.default,
                    "required": p.required,
                    "description": p.description,
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({ "nodes": nodes })
}

/// The schema of one port's YAML scalar. A string is always allowed where the type has no
/// fixed set of values (`{key}` blackboard pointers and expressions are strings); with one,
/// the value is either a `{key}` pointer or one of them.
fn port_schema(p: &crate::port::PortDef) -> serde_json::Value {
    let desc = format!(
        "{} ({}){}{}",
        p.direction.model_tag(),
        p.ty.name,
        if p.description.is_empty() { "" } else { ": " },
        p.description
    );
    let mut port = if p.ty.allowed.is_empty() {
        let types = match json_type(p.ty.name) {
            Some("boolean") => serde_json::json!(["boolean", "string"]),
            Some("integer") => serde_json::json!(["integer", "string"]),
            Some("number") => serde_json::json!(["number", "string"]),
            Some(_) => serde_json::json!(["string", "number", "boolean"]),
            None => serde_json::json!(["string", "number", "boolean"]),
        };
        serde_json::json!({"type": types})
    } else {
        serde_json::json!({
            "type": "string",
            "if": {"pattern": "^\\{.*\\}$"},
            "else": {"enum": p.ty.allowed},
        })
    };
    port["description"] = desc.into();
    if let Some(d) = p.default {
        port["default"] = d.into();
    }
    port
}

/// A JSON Schema (2020-12) of the YAML tree format for the registered nodes, so YAML editors
/// complete node IDs and their ports and flag unknown attributes, missing required ports and
/// wrong numbers of children.
///
/// A node is `ID` alone (only for nodes without required ports that need no children), or
/// `{ID: body}` where the body is empty or a list of children (again only without required
/// ports; the list only for nodes that take children, as many as they take), or a mapping of
/// attributes — `name`, the pre/post conditions, Groot2's metadata, the node's ports (typed;
/// required ones required; with their defaults) and `children` where the node takes them.
/// `SubTree` also takes any remapping attribute. Each node's body is `$defs/node.ID`, and the
/// choice between the forms is made by `if`/`then`/`else` on the value's type, so a validator
/// reports an unknown port as such ("additional properties ... 'sec' was unexpected") rather
/// than as "not valid under any of the given schemas".
pub fn yaml_schema(reg: &Registry) -> serde_json::Value {
    let bare: Vec<&str> = reg
        .manifests()
        .filter(|m| !m.ports.iter().any(|p| p.required) && child_range(m.children).0 == 0)
        .map(|m| m.id.as_str())
        .collect();
    let mut defs = serde_json::Map::new();
    let mut ids = serde_json::Map::new();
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
            props.insert(p.name.into(), port_schema(p));
        }
        let (min, max) = child_range(m.children);
        let mut children = serde_json::json!({
            "type": "array",
            "items": {"$ref": "#/$defs/node"},
            "minItems": min,
            "description": m.children.describe(),
        });
        if let Some(max) = max {
            children["maxItems"] = max.into();
        }
        let takes_children = max != Some(0);
        if takes_children {
            props.insert("children".into(), children.clone());
        }
        let required: Vec<&str> = m
            .ports
            .iter()
            .filter(|p| p.required)
            .map(|p| p.name)
            .collect();
        let mut types = vec!["object"];
        if required.is_empty() {
            if min == 0 {
                types.push("null");
            }
            if takes_children {
                types.push("array");
            }
        }
        // One schema for every form: `properties` and friends apply to a mapping only,
        // `items` to a list only.
        let mut body = serde_json::json!({
            "description": m.description,
            "type": types,
            "properties": props,
            "required": required,
            "additionalProperties": m.id == "SubTree",
        });
        if takes_children {
            body["items"] = children["items"].clone();
            body["minItems"] = min.into();
            if let Some(max) = max {
                body["maxItems"] = max.into();
            }
        }
        let def = format!("node.{}", m.id);
        ids.insert(
            m.id.clone(),
            serde_json::json!({"$ref": format!("#/$defs/{def}")}),
        );
        defs.insert(def, body);
    }
    defs.insert(
        "node".into(),
        serde_json::json!({
            "description": "a node: its ID, or {ID: attributes, or a list of children}",
            "if": {"type": "string"},
            "then": {"enum": bare},
            "else": {
                "type": "object",
                "properties": ids,
                "additionalProperties": false,
                "minProperties": 1,
                "maxProperties": 1,
            },
        }),
    );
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
        "$id": format!("{}/schemas/tree.schema.json", env!("CARGO_PKG_REPOSITORY")),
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
        "$defs": defs,
    })
}
