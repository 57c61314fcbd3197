//! SubTree elements: the subtree's blackboard scope with its remapping (`port="{outer}"`),
//! constants (`port="literal"`), `_autoremap` and the defaults of its `<SubTree>` model;
//! then the subtree's own root is built inside that scope.

use std::collections::HashMap;
use std::sync::Arc;

use super::build::Build;
use super::build::Place;
use super::ports::{METADATA_ATTRS, blackboard_pointer};
use crate::binding::PortBinding;
use crate::blackboard::ScopeId;
use crate::document::{Document, Element};
use crate::error::Problem;
use crate::node_id::NodeId;
use crate::node_kind::NodeKind;
use crate::nodes::decorators::subtree::SubTreeNode;
use crate::registry::suggest;
use crate::state::{NodeRecord, SubtreeInstance};
use crate::status::NodeStatus;
use crate::value::Value;

/// How a SubTree instance connects its keys to the parent scope.
#[derive(Default)]
struct Remapping {
    /// Internal key → key in the parent scope.
    remap: HashMap<String, String>,
    /// Internal key → constant text, set in the subtree's own scope.
    constants: Vec<(String, String)>,
    autoremap: bool,
    /// `_autoremap` as the SubTree node's port.
    autoremap_binding: Option<PortBinding>,
}

impl Remapping {
    fn writes(&self, port: &str) -> bool {
        self.remap.contains_key(port) || self.constants.iter().any(|(n, _)| n == port)
    }

    /// A `{key}` value remaps, anything else is a constant.
    fn add(&mut self, port: &str, value: &str) {
        match blackboard_pointer(value) {
            Some(key) => {
                self.remap.insert(port.to_string(), key.to_string());
            }
            None => self.constants.push((port.to_string(), value.to_string())),
        }
    }
}

impl<'a> Build<'a> {
    /// A SubTree element: its node, its scope and (inside it) the subtree's root.
    pub(super) fn subtree(
        &mut self,
        doc: &'a Document,
        el: &'a Element,
        at: Place<'_>,
        uid: u32,
        path: String,
    ) -> Option<NodeId> {
        let target = el.attr("ID").map(|a| a.value.clone()).unwrap_or_default();
        if !el.children.is_empty() {
            let problem = Problem::WrongChildCount {
                node_id: format!("SubTree {target}"),
                expected: "no children (its tree is its child)".into(),
                found: el.children.len(),
            };
            self.push(doc, el.pos, Some(&path), problem);
        }
        let Some(&(sub_doc, sub_tree)) = self.trees.get(target.as_str()) else {
            let problem = Problem::UnknownSubtree {
                suggestion: suggest(&target, self.tree_ids()),
                id: target,
            };
            self.push(doc, el.pos, Some(&path), problem);
            return None;
        };
        if self.stack.contains(&target) || at.depth > super::MAX_TREE_DEPTH {
            // Reported by the cycle or the expansion check; do not recurse forever.
            return None;
        }
        let manifest = self.reg.get("SubTree").cloned()?;

        let mut remapping = self.remapping(doc, el, &target, &path);
        self.model_defaults(doc, el, &target, &path, &mut remapping);
        let conditions = self.conditions(doc, el, at.scope, &path);

        let mut inner_name = at.subtree_name.to_string();
        if !inner_name.is_empty() {
            inner_name.push('/');
        }
        match el.attr("name") {
            Some(n) => inner_name.push_str(&n.value),
            None => inner_name.push_str(&format!("{target}::{uid}")),
        }
        let autoremap_binding = remapping
            .autoremap_binding
            .take()
            .unwrap_or(PortBinding::Unset);
        let inner_scope = self.subtree_scope(at.scope, &inner_name, remapping);

        let id = NodeId(self.state.nodes.len() as u32);
        self.state.nodes.push(NodeRecord {
            kind: NodeKind::SubTree,
            registration_id: Arc::from(manifest.id.as_str()),
            long_running: manifest.long_running,
            name: Arc::from(el.instance_name()),
            path: Arc::from(path.as_str()),
            parent: at.parent,
            children: Box::new([]),
            port_names: manifest.ports.iter().map(|p| p.name).collect(),
            ports: vec![autoremap_binding].into_boxed_slice(),
            scope: at.scope,
            conditions,
            catch_panics: false,
            depth: at.depth as u16,
            uid: uid as u16,
            reason: None,
            idle_before_skip: NodeStatus::Idle,
        });
        self.behaviors.push(Some(SubTreeNode::boxed(&target)));

        self.state.subtrees.push(SubtreeInstance {
            tree_id: Arc::from(target.as_str()),
            name: Arc::from(inner_name.as_str()),
            root: NodeId(self.state.nodes.len() as u32),
            subtree_node: Some(id),
            scope: inner_scope,
            attrs: el
                .attrs
                .iter()
                .filter(|a| {
                    !matches!(a.name.as_str(), "ID" | "name")
                        && !METADATA_ATTRS.contains(&a.name.as_str())
                })
                .map(|a| (Arc::from(a.name.as_str()), Arc::from(a.value.as_str())))
                .collect(),
        });
        self.instantiated.insert(target.clone());
        self.stack.push(target.clone());
        let inner_prefix = format!("{inner_name}/");
        let inside = Place {
            scope: inner_scope,
            prefix: &inner_prefix,
            subtree_name: &inner_name,
            parent: Some(id),
            depth: at.depth + 1,
        };
        let child = self.element(sub_doc, &sub_tree.root, inside);
        self.stack.pop();
        if let Some(c) = child {
            self.state.nodes[id.0 as usize].children = vec![c].into_boxed_slice();
        }
        Some(id)
    }

    /// The SubTree element's attributes: remapped keys, constants and `_autoremap`.
    fn remapping(&mut self, doc: &Document, el: &Element, target: &str, path: &str) -> Remapping {
        let mut r = Remapping::default();
        for a in &el.attrs {
            let value = if a.value == "{=}" {
                format!("{{{}}}", a.name)
            } else {
                a.value.clone()
            };
            match a.name.as_str() {
                "ID" | "name" => {}
                "_autoremap" => match crate::value::parse_bool(&value) {
                    Ok(b) => {
                        r.autoremap = b;
                        r.autoremap_binding = Some(PortBinding::Literal {
                            raw: Arc::from(value.as_str()),
                            value: Some(Value::Bool(b)),
                        });
                    }
                    Err(reason) => {
                        let problem = Problem::BadLiteral {
                            node_id: "SubTree".into(),
                            port: "_autoremap".into(),
                            value: value.clone(),
                            ty: "bool".into(),
                            reason,
                        };
                        self.push(doc, a.value_pos, Some(path), problem);
                    }
                },
                n if Self::is_condition_attr(n) || super::ports::METADATA_ATTRS.contains(&n) => {}
                n if n.starts_with(|c: char| c.is_alphabetic()) => r.add(n, &value),
                _ => self.unknown_attr(doc, a, &format!("SubTree {target}"), Vec::new(), path),
            }
        }
        r
    }

    /// Ports of the subtree's `<SubTree>` model that the element does not set: their default
    /// (a `{key}` remaps, a literal is a constant), or a missing-port problem. With
    /// `_autoremap` every key reaches the parent already.
    fn model_defaults(
        &mut self,
        doc: &Document,
        el: &Element,
        target: &str,
        path: &str,
        r: &mut Remapping,
    ) {
        let Some(model) = self.models.get(target).copied() else {
            return;
        };
        for p in &model.ports {
            if r.writes(&p.name) || r.autoremap {
                continue;
            }
            match &p.default {
                Some(d) => r.add(&p.name, d),
                None => {
                    let problem = Problem::MissingPort {
                        node_id: format!("SubTree {target}"),
                        port: p.name.clone(),
                    };
                    self.push(doc, el.pos, Some(path), problem);
                }
            }
        }
    }

    /// The subtree instance's blackboard scope, with its remapping and constants.
    fn subtree_scope(&mut self, parent: ScopeId, name: &str, r: Remapping) -> ScopeId {
        let bb = &mut self.state.blackboard;
        // Remapped keys must exist in the parent scope to be found there.
        for outer in r.remap.values() {
            bb.resolve(parent, outer);
        }
        let inner = bb.add_scope(parent, name, r.remap, r.autoremap);
        for (k, v) in r.constants {
            bb.create_local(inner, &k, Value::str(&v));
        }
        inner
    }
}
