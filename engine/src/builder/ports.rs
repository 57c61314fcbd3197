//! Ports and conditions of one element: each attribute bound to its port (a literal
//! converted once, or a blackboard entry whose type is checked against the entry's first
//! typed port), defaults, missing required ports, scripts compiled, unknown attributes.

use std::sync::Arc;

use super::build::Build;
use crate::binding::PortBinding;
use crate::blackboard::{EntryId, ScopeId};
use crate::conditions::{Conditions, POST_NAMES, PRE_NAMES};
use crate::document::{Attr, Document, Element};
use crate::error::{Location, Pos, Problem};
use crate::port::{PortDef, ScriptCode};
use crate::registry::{NodeManifest, suggest};
use crate::script::{self, CompiledScript};
use crate::value::Value;

/// Attributes Groot2 writes that carry no meaning for execution.
pub(crate) const METADATA_ATTRS: &[&str] = &["_description", "_uid", "_fullpath"];

/// `{key}` → `key` (BT.CPP trims spaces around the braces).
pub(crate) fn blackboard_pointer(s: &str) -> Option<&str> {
    let t = s.trim_matches(' ');
    (t.len() >= 3 && t.starts_with('{') && t.ends_with('}')).then(|| &t[1..t.len() - 1])
}

impl Build<'_> {
    pub(super) fn compile_script(
        &mut self,
        doc: &Document,
        attr: &Attr,
        what: &str,
        scope: ScopeId,
        path: &str,
    ) -> Option<CompiledScript> {
        match script::parse(&attr.value) {
            Ok(s) => {
                let bb = &mut self.state.blackboard;
                Some(CompiledScript::compile(&s, self.reg.enums(), &mut |k| {
                    bb.resolve(scope, k)
                }))
            }
            Err(e) => {
                let pos = Pos::new(attr.value_pos.line, attr.value_pos.col + e.col as u32);
                let problem = Problem::ScriptSyntax {
                    attribute: what.to_string(),
                    reason: e.message,
                };
                self.push(doc, pos, Some(path), problem);
                None
            }
        }
    }

    /// Connect a port to an entry, checking its type against the entry's first typed port.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn bind_entry(
        &mut self,
        doc: &Document,
        scope: ScopeId,
        key: &str,
        port: &PortDef,
        pos: Pos,
        path: &str,
        declare: bool,
    ) -> EntryId {
        let id = self.state.blackboard.resolve(scope, key);
        if declare {
            // BT.CPP creates the entry of every port written in the tree at build time.
            self.state.blackboard.entry_mut(id).exists = true;
        }
        if !port.ty.strongly_typed {
            return id;
        }
        let here = Location {
            file: doc.file.clone(),
            pos,
        };
        match self.typed.get(&id) {
            None => {
                self.typed
                    .insert(id, (port.ty, port.name.to_string(), here));
                self.state.blackboard.entry_mut(id).ty = Some(port.ty);
            }
            Some((first, first_port, first_at)) => {
                if !first.compatible_with(&port.ty) {
                    let problem = Problem::TypeMismatch {
                        key: key.to_string(),
                        first_type: first.name.to_string(),
                        first_port: first_port.clone(),
                        first_at: first_at.to_string(),
                        second_type: port.ty.name.to_string(),
                        second_port: port.name.to_string(),
                    };
                    self.push(doc, pos, Some(path), problem);
                }
            }
        }
        id
    }

    /// Bind one port from its attribute (or its default).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn bind_port(
        &mut self,
        doc: &Document,
        scope: ScopeId,
        port: &PortDef,
        value: &str,
        pos: Pos,
        path: &str,
        node_id: &str,
        from_tree: bool,
    ) -> (PortBinding, Option<CompiledScript>) {
        let is_script = port.ty.id == std::any::TypeId::of::<ScriptCode>();
        if let Some(key) = blackboard_pointer(value) {
            let key = if key == "=" { port.name } else { key };
            let id = self.bind_entry(doc, scope, key, port, pos, path, from_tree);
            let mut script = None;
            if is_script {
                // BT.CPP reads a script port once, when the node is built: the entry must
                // hold the script then (a SubTree's constant port).
                match self
                    .state
                    .blackboard
                    .get(id)
                    .and_then(Value::as_str)
                    .map(str::to_string)
                {
                    Some(code) if !code.is_empty() => {
                        let attr = Attr {
                            name: port.name.to_string(),
                            value: code,
                            name_pos: pos,
                            value_pos: pos,
                        };
                        let what = format!("port \"{}\" of {node_id} (from {{{key}}})", port.name);
                        script = self.compile_script(doc, &attr, &what, scope, path);
                    }
                    Some(_) => {}
                    None => {
                        let problem = Problem::BadStructure {
                            reason: format!(
                                "port \"{}\" of {node_id} reads its script from {{{key}}}, which has no value when the tree is built",
                                port.name
                            ),
                        };
                        self.push(doc, pos, Some(path), problem);
                    }
                }
            }
            return (
                PortBinding::Entry {
                    id,
                    key: Arc::from(key),
                },
                script,
            );
        }
        let raw: Arc<str> = Arc::from(value);
        if is_script && value.trim().is_empty() {
            return (PortBinding::Literal { raw, value: None }, None);
        }
        if is_script {
            let attr = Attr {
                name: port.name.to_string(),
                value: value.to_string(),
                name_pos: pos,
                value_pos: pos,
            };
            let what = format!("port \"{}\" of {node_id}", port.name);
            let script = self.compile_script(doc, &attr, &what, scope, path);
            return (PortBinding::Literal { raw, value: None }, script);
        }
        let converted = if port.ty.strongly_typed {
            match port.ty.parse(value) {
                Ok(v) => Some(v),
                Err(reason) => {
                    let problem = Problem::BadLiteral {
                        node_id: node_id.to_string(),
                        port: port.name.to_string(),
                        value: value.to_string(),
                        ty: port.ty.name.to_string(),
                        reason,
                    };
                    self.push(doc, pos, Some(path), problem);
                    None
                }
            }
        } else {
            None
        };
        (
            PortBinding::Literal {
                raw,
                value: converted,
            },
            None,
        )
    }

    pub(super) fn conditions(
        &mut self,
        doc: &Document,
        el: &Element,
        scope: ScopeId,
        path: &str,
    ) -> Option<Box<Conditions>> {
        let mut conds = Conditions::default();
        let mut any = false;
        for a in &el.attrs {
            if let Some(k) = PRE_NAMES.iter().position(|n| *n == a.name) {
                conds.pre[k] = self.compile_script(doc, a, &a.name, scope, path);
                any = true;
            } else if let Some(k) = POST_NAMES.iter().position(|n| *n == a.name) {
                conds.post[k] = self.compile_script(doc, a, &a.name, scope, path);
                any = true;
            }
        }
        any.then(|| Box::new(conds))
    }

    pub(super) fn is_condition_attr(name: &str) -> bool {
        PRE_NAMES.contains(&name) || POST_NAMES.contains(&name)
    }

    pub(super) fn unknown_attr(
        &mut self,
        doc: &Document,
        a: &Attr,
        node_id: &str,
        known: Vec<&str>,
        path: &str,
    ) {
        let mut candidates = known;
        candidates.extend(PRE_NAMES);
        candidates.extend(POST_NAMES);
        candidates.push("name");
        let problem = Problem::UnknownAttribute {
            node_id: node_id.to_string(),
            attribute: a.name.clone(),
            suggestion: suggest(&a.name, candidates.into_iter()),
        };
        self.push(doc, a.name_pos, Some(path), problem);
    }

    /// Bind every port of `manifest` from the element's attributes, else its default;
    /// report unknown attributes and missing required ports.
    pub(super) fn bind_attributes(
        &mut self,
        doc: &Document,
        el: &Element,
        manifest: &NodeManifest,
        scope: ScopeId,
        path: &str,
    ) -> (Vec<PortBinding>, Vec<Option<CompiledScript>>) {
        let node_id = el.node_id();
        let generic = el.is_generic();
        let mut bindings = vec![PortBinding::Unset; manifest.ports.len()];
        let mut scripts: Vec<Option<CompiledScript>> = vec![None; manifest.ports.len()];
        for a in &el.attrs {
            if a.name == "name"
                || (generic && a.name == "ID")
                || Self::is_condition_attr(&a.name)
                || METADATA_ATTRS.contains(&a.name.as_str())
            {
                continue;
            }
            match manifest.ports.iter().position(|p| p.name == a.name) {
                Some(k) => {
                    let port = &manifest.ports[k];
                    let (b, s) = self.bind_port(
                        doc,
                        scope,
                        port,
                        &a.value,
                        a.value_pos,
                        path,
                        node_id,
                        true,
                    );
                    bindings[k] = b;
                    scripts[k] = s;
                }
                None => {
                    let known = manifest.ports.iter().map(|p| p.name).collect();
                    self.unknown_attr(doc, a, node_id, known, path);
                }
            }
        }
        for (k, port) in manifest.ports.iter().enumerate() {
            if !matches!(bindings[k], PortBinding::Unset) {
                continue;
            }
            if let Some(default) = port.default {
                let (b, s) =
                    self.bind_port(doc, scope, port, default, el.pos, path, node_id, false);
                bindings[k] = b;
                scripts[k] = s;
            } else if port.required {
                let problem = Problem::MissingPort {
                    node_id: node_id.to_string(),
                    port: port.name.to_string(),
                };
                self.push(doc, el.pos, Some(path), problem);
            }
        }
        (bindings, scripts)
    }
}
