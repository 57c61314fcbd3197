//! The element pass: one element of a tree becomes one node of the table — its identity and
//! path, its ports (`ports.rs`), a substitution rule if one matches, its children, and its
//! behaviour made by the node type's factory. SubTree elements go to `subtree.rs`.

use std::sync::Arc;

use super::build::{Build, Place};
use crate::blackboard::ScopeId;
use crate::build_context::BuildContext;
use crate::document::{Attr, Document, Element};
use crate::error::Problem;
use crate::node::Node;
use crate::node_id::NodeId;
use crate::nodes::actions::test_node::TestNode;
use crate::registry::NodeManifest;
use crate::script::CompiledScript;
use crate::state::NodeRecord;
use crate::status::NodeStatus;
use crate::substitution::{Substitute, TestNodeConfig};

/// What a substitution rule (tests) makes of a node.
struct Substitution {
    /// The node type whose behaviour is built (the written one unless a rule replaces it).
    behavior: Arc<NodeManifest>,
    /// A rule's test node instead of any factory.
    test: Option<TestNodeConfig>,
    /// Whether the element's children become the node's children.
    attach_children: bool,
}

impl<'a> Build<'a> {
    /// Build one element and (recursively) its children; `None` if it could not be built
    /// (its problems are recorded and its children still checked).
    pub(super) fn element(
        &mut self,
        doc: &'a Document,
        el: &'a Element,
        at: Place<'_>,
    ) -> Option<NodeId> {
        let uid = self.next_uid();
        let node_id = el.node_id();
        let name = el.instance_name();
        let mut path = format!("{}{name}", at.prefix);
        if name == node_id {
            path.push_str(&format!("::{uid}"));
        }
        if el.is_generic() && el.attr("ID").is_none() {
            let problem = Problem::BadStructure {
                reason: format!("<{}> needs an ID attribute", el.tag),
            };
            self.push(doc, el.pos, Some(&path), problem);
            self.orphans(doc, el, at);
            return None;
        }
        if el.is_subtree() {
            return self.subtree(doc, el, at, uid, path);
        }
        let Some(manifest) = self.reg.get(node_id).cloned() else {
            let problem = Problem::UnknownNode {
                id: node_id.to_string(),
                suggestion: self.reg.suggest(node_id),
            };
            self.push(doc, el.pos, Some(&path), problem);
            self.orphans(doc, el, at);
            return None;
        };

        let (bindings, scripts) = self.bind_attributes(doc, el, &manifest, at.scope, &path);
        let conditions = self.conditions(doc, el, at.scope, &path);
        let sub = self.substitution(doc, el, &manifest, &path);

        let id = NodeId(self.state.nodes.len() as u32);
        self.state.nodes.push(NodeRecord {
            kind: sub.behavior.kind,
            registration_id: Arc::from(manifest.id.as_str()),
            long_running: manifest.long_running,
            name: Arc::from(name),
            path: Arc::from(path.as_str()),
            parent: at.parent,
            children: Box::new([]),
            port_names: manifest.ports.iter().map(|p| p.name).collect(),
            ports: bindings.into_boxed_slice(),
            scope: at.scope,
            conditions,
            catch_panics: sub.behavior.catch_panics,
            depth: at.depth as u16,
            uid: uid as u16,
            reason: None,
            idle_before_skip: NodeStatus::Idle,
        });
        self.behaviors.push(None);

        let mut children = Vec::with_capacity(el.children.len());
        let below = Place {
            parent: sub.attach_children.then_some(id),
            depth: at.depth + 1,
            ..at
        };
        for c in &el.children {
            if let Some(cid) = self.element(doc, c, below) {
                children.push(cid);
            }
        }
        if sub.attach_children {
            self.state.nodes[id.0 as usize].children = children.into_boxed_slice();
        }

        let behavior = match &sub.test {
            Some(cfg) => Some(self.test_node(doc, el, at.scope, &path, cfg)),
            None => self.make_behavior(doc, el, id, &manifest, &sub.behavior, &scripts, at, &path),
        };
        self.behaviors[id.0 as usize] = behavior;
        Some(id)
    }

    /// Apply a substitution rule (tests): the node is checked as written, then replaced.
    /// Checks the child count of a node no rule replaces.
    fn substitution(
        &mut self,
        doc: &Document,
        el: &Element,
        manifest: &Arc<NodeManifest>,
        path: &str,
    ) -> Substitution {
        let rule = self
            .opts
            .rules
            .and_then(|r| r.find(el.instance_name(), el.node_id(), path))
            .cloned();
        let (behavior, test) = match &rule {
            None => (manifest.clone(), None),
            Some(Substitute::Test(_, cfg)) => (manifest.clone(), Some(cfg.clone())),
            Some(Substitute::Node(other)) => match self.reg.get(other) {
                Some(m) => (m.clone(), None),
                None => {
                    let problem = Problem::UnknownNode {
                        id: other.clone(),
                        suggestion: self.reg.suggest(other),
                    };
                    self.push(doc, el.pos, Some(path), problem);
                    (manifest.clone(), None)
                }
            },
        };
        let n = el.children.len();
        let attach_children = test.is_none() && (rule.is_none() || behavior.children.accepts(n));
        if rule.is_none() && !manifest.children.accepts(n) {
            let problem = Problem::WrongChildCount {
                node_id: el.node_id().to_string(),
                expected: manifest.children.describe(),
                found: n,
            };
            self.push(doc, el.pos, Some(path), problem);
        }
        Substitution {
            behavior,
            test,
            attach_children,
        }
    }

    /// Call the factory of `behavior` for node `id`; a factory error is a problem.
    #[allow(clippy::too_many_arguments)]
    fn make_behavior(
        &mut self,
        doc: &Document,
        el: &Element,
        id: NodeId,
        manifest: &NodeManifest,
        behavior: &NodeManifest,
        scripts: &[Option<CompiledScript>],
        at: Place<'_>,
        path: &str,
    ) -> Option<Box<dyn Node>> {
        let node_id = el.node_id();
        let scope = at.scope;
        let crate::state::TreeState {
            nodes, blackboard, ..
        } = &mut self.state;
        let mut resolve = |k: &str| blackboard.resolve(scope, k);
        let mut ctx = BuildContext {
            id: node_id,
            name: el.instance_name(),
            path,
            ports: &manifest.ports,
            bindings: &nodes[id.0 as usize].ports,
            scripts,
            resources: self.opts.resources,
            resolve: &mut resolve,
            enums: self.reg.enums(),
        };
        match (behavior.factory)(&mut ctx) {
            Ok(b) => Some(b),
            Err(e) => {
                let problem = Problem::BadStructure {
                    reason: format!("{node_id}: {e}"),
                };
                self.push(doc, el.pos, Some(path), problem);
                None
            }
        }
    }

    /// The test node a substitution rule asks for, with its scripts compiled.
    fn test_node(
        &mut self,
        doc: &Document,
        el: &Element,
        scope: ScopeId,
        path: &str,
        cfg: &TestNodeConfig,
    ) -> Box<dyn Node> {
        let mut compile = |s: &Option<String>, what: &str| -> Option<CompiledScript> {
            let s = s.as_ref()?;
            let attr = Attr {
                name: what.into(),
                value: s.clone(),
                name_pos: el.pos,
                value_pos: el.pos,
            };
            self.compile_script(doc, &attr, what, scope, path)
        };
        let ok = compile(&cfg.success_script, "success_script");
        let fail = compile(&cfg.failure_script, "failure_script");
        let post = compile(&cfg.post_script, "post_script");
        TestNode::boxed(cfg.clone(), ok, fail, post)
    }

    /// Check the children of an element that could not be built.
    pub(super) fn orphans(&mut self, doc: &'a Document, el: &'a Element, at: Place<'_>) {
        let below = Place {
            parent: None,
            depth: at.depth + 1,
            ..at
        };
        for c in &el.children {
            self.element(doc, c, below);
        }
    }
}
