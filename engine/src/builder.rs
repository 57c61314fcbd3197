//! Building a [`Tree`] from parsed files against a [`Registry`]: the second stage of loading.
//!
//! Every check runs here and every problem is collected (not just the first): unknown node
//! IDs and subtrees, unknown attributes, missing required ports, literals that do not convert,
//! type clashes between ports sharing an entry, wrong child counts, subtree cycles, duplicate
//! tree IDs, script syntax. Trees not reachable from the main tree are checked too.

use std::collections::{HashMap, HashSet};
use std::sync::Arc;

use crate::blackboard::{EntryId, ScopeId};
use crate::clock::{Clock, SystemClock};
use crate::document::{Attr, Document, Element, GENERIC_TAGS, ModelDef, TreeDef};
use crate::error::{Diagnostic, Diagnostics, Location, Pos, Problem};
use crate::files::TreeFiles;
use crate::node::{BuildContext, Node, NodeId, NodeKind};
use crate::nodes::actions::test_node::TestNode;
use crate::port::{PortDef, ScriptCode};
use crate::registry::{Registry, suggest};
use crate::resources::Resources;
use crate::script::{self, CompiledScript};
use crate::substitution::{Substitute, SubstitutionRules};
use crate::tree::{Conditions, NodeRecord, POST_NAMES, PRE_NAMES, PortBinding, Tree};
use crate::value::{PortType, Value};

/// Attributes Groot2 writes that carry no meaning for execution.
pub(crate) const METADATA_ATTRS: &[&str] = &["_description", "_uid", "_fullpath"];

/// Builds trees: registry + host resources + clock (+ substitution rules for tests).
pub struct TreeBuilder<'r> {
    registry: &'r Registry,
    resources: Resources,
    clock: Arc<dyn Clock>,
    rules: Option<SubstitutionRules>,
}

impl<'r> TreeBuilder<'r> {
    pub fn new(registry: &'r Registry) -> Self {
        TreeBuilder {
            registry,
            resources: Resources::new(),
            clock: Arc::new(SystemClock::new()),
            rules: None,
        }
    }

    /// Resources node factories may ask for (the robot back end, settings...).
    pub fn resources(mut self, r: Resources) -> Self {
        self.resources = r;
        self
    }

    /// The tree's clock (default: the system clock).
    pub fn clock(mut self, c: Arc<dyn Clock>) -> Self {
        self.clock = c;
        self
    }

    /// Replace nodes as the rules say (BT.CPP's substitution rules).
    pub fn substitutions(mut self, rules: SubstitutionRules) -> Self {
        self.rules = Some(rules);
        self
    }

    /// Build the main tree (`main_tree_to_execute`, or the only tree). Fails with every
    /// problem found in any tree of the files.
    pub fn build(&self, files: &TreeFiles) -> Result<Tree, Diagnostics> {
        self.build_impl(files, None)
    }

    /// Build a named tree of the files.
    pub fn build_tree(&self, files: &TreeFiles, id: &str) -> Result<Tree, Diagnostics> {
        self.build_impl(files, Some(id))
    }

    /// Every problem of the files (empty when the main tree builds).
    pub fn validate(&self, files: &TreeFiles) -> Diagnostics {
        match self.build(files) {
            Ok(_) => Diagnostics::default(),
            Err(d) => d,
        }
    }

    fn build_impl(&self, files: &TreeFiles, id: Option<&str>) -> Result<Tree, Diagnostics> {
        let mut b = Build::new(self, files);
        b.check_duplicates();
        b.check_cycles();
        let main = match id {
            Some(id) => match b.trees.get(id) {
                Some(_) => Some(id.to_string()),
                None => {
                    let top = files.top();
                    b.diags.push(diag_at(
                        &top.file,
                        Pos::new(1, 1),
                        Problem::UnknownSubtree {
                            id: id.to_string(),
                            suggestion: suggest(id, b.tree_ids()),
                        },
                    ));
                    None
                }
            },
            None => b.main_tree_id(),
        };
        let mut used = HashSet::new();
        if let Some(main) = &main {
            b.build_root(main, "");
            used.extend(b.instantiated.drain());
        }
        // Trees nothing instantiates are still checked, each on its own scratch tree.
        let mut others: Vec<String> = files
            .docs
            .iter()
            .flat_map(|d| d.trees.iter().map(|t| t.id.clone()))
            .filter(|t| !used.contains(t))
            .collect();
        others.dedup();
        let tree = std::mem::replace(
            &mut b.tree,
            Tree::new(self.clock.clone(), self.resources.clone()),
        );
        for other in others {
            if used.contains(&other) {
                continue;
            }
            b.tree = Tree::new(self.clock.clone(), self.resources.clone());
            b.typed.clear();
            b.uid = 0;
            b.build_root(&other, &format!("{other}/"));
            used.extend(b.instantiated.drain());
        }
        let mut diags = b.diags;
        diags.normalize();
        if diags.is_empty() {
            let mut tree = tree;
            tree.finish();
            Ok(tree)
        } else {
            Err(diags)
        }
    }
}

fn diag_at(file: &std::path::Path, pos: Pos, problem: Problem) -> Diagnostic {
    Diagnostic {
        location: Location {
            file: file.to_path_buf(),
            pos,
        },
        node_path: None,
        problem,
    }
}

/// `{key}` → `key` (BT.CPP trims spaces around the braces).
pub(crate) fn blackboard_pointer(s: &str) -> Option<&str> {
    let t = s.trim_matches(' ');
    (t.len() >= 3 && t.starts_with('{') && t.ends_with('}')).then(|| &t[1..t.len() - 1])
}

struct Build<'a> {
    reg: &'a Registry,
    opts: &'a TreeBuilder<'a>,
    files: &'a TreeFiles,
    trees: HashMap<&'a str, (&'a Document, &'a TreeDef)>,
    models: HashMap<&'a str, &'a ModelDef>,
    diags: Diagnostics,
    tree: Tree,
    uid: u32,
    typed: HashMap<EntryId, (PortType, String, Location)>,
    stack: Vec<String>,
    instantiated: HashSet<String>,
}

impl<'a> Build<'a> {
    fn new(opts: &'a TreeBuilder<'a>, files: &'a TreeFiles) -> Self {
        let mut trees = HashMap::new();
        let mut models = HashMap::new();
        for d in &files.docs {
            for t in &d.trees {
                trees.entry(t.id.as_str()).or_insert((d, t));
            }
            for m in &d.models {
                if m.kind == "SubTree" {
                    models.entry(m.id.as_str()).or_insert(m);
                }
            }
        }
        Build {
            reg: opts.registry,
            opts,
            files,
            trees,
            models,
            diags: Diagnostics::default(),
            tree: Tree::new(opts.clock.clone(), opts.resources.clone()),
            uid: 0,
            typed: HashMap::new(),
            stack: Vec::new(),
            instantiated: HashSet::new(),
        }
    }

    fn tree_ids(&self) -> impl Iterator<Item = &str> {
        self.trees.keys().copied()
    }

    fn push(&mut self, doc: &Document, pos: Pos, path: Option<&str>, problem: Problem) {
        self.diags.push(Diagnostic {
            location: Location {
                file: doc.file.clone(),
                pos,
            },
            node_path: path.map(str::to_string),
            problem,
        });
    }

    fn check_duplicates(&mut self) {
        let mut first: HashMap<&str, Location> = HashMap::new();
        let files = self.files;
        for d in &files.docs {
            for t in &d.trees {
                let here = Location {
                    file: d.file.clone(),
                    pos: t.pos,
                };
                match first.get(t.id.as_str()) {
                    Some(loc) => {
                        let problem = Problem::DuplicateTree {
                            id: t.id.clone(),
                            first_at: loc.to_string(),
                        };
                        self.push(d, t.pos, None, problem);
                    }
                    None => {
                        first.insert(&t.id, here);
                    }
                }
            }
        }
    }

    fn main_tree_id(&mut self) -> Option<String> {
        let top = self.files.top();
        if let Some((id, pos)) = &top.main_tree {
            if self.trees.contains_key(id.as_str()) {
                return Some(id.clone());
            }
            let problem = Problem::UnknownSubtree {
                id: id.clone(),
                suggestion: suggest(id, self.tree_ids()),
            };
            self.push(top, *pos, None, problem);
            return None;
        }
        if top.trees.len() == 1 {
            return Some(top.trees[0].id.clone());
        }
        let all: Vec<&str> = self
            .files
            .docs
            .iter()
            .flat_map(|d| d.trees.iter().map(|t| t.id.as_str()))
            .collect();
        match all.as_slice() {
            [one] => Some(one.to_string()),
            [] => {
                let problem = Problem::BadStructure {
                    reason: "the file defines no <BehaviorTree>".into(),
                };
                self.push(top, Pos::new(1, 1), None, problem);
                None
            }
            many => {
                let problem = Problem::NoMainTree {
                    ids: many.iter().map(|s| s.to_string()).collect(),
                };
                self.push(top, Pos::new(1, 1), None, problem);
                None
            }
        }
    }

    /// Report every subtree cycle once, at the SubTree element that closes it.
    fn check_cycles(&mut self) {
        fn refs<'e>(e: &'e Element, out: &mut Vec<(&'e str, Pos)>) {
            if let Some(id) = e.attr("ID").filter(|_| e.is_subtree()) {
                out.push((&id.value, e.pos));
            }
            e.children.iter().for_each(|c| refs(c, out));
        }
        let mut graph: Graph = HashMap::new();
        for (id, (doc, t)) in &self.trees {
            let mut out = Vec::new();
            refs(&t.root, &mut out);
            graph.insert(id, (doc, out));
        }
        let mut done: HashSet<&str> = HashSet::new();
        let mut reported: HashSet<Vec<String>> = HashSet::new();
        let mut ids: Vec<&str> = graph.keys().copied().collect();
        ids.sort();
        let mut found = Vec::new();
        for start in ids {
            let mut stack: Vec<&str> = Vec::new();
            dfs(
                start,
                &graph,
                &mut stack,
                &mut done,
                &mut |cycle, doc, pos| {
                    let mut key: Vec<String> = cycle.iter().map(|s| s.to_string()).collect();
                    key.sort();
                    if reported.insert(key) {
                        found.push((doc.file.clone(), pos, cycle));
                    }
                },
            );
        }
        for (file, pos, cycle) in found {
            self.diags.push(Diagnostic {
                location: Location { file, pos },
                node_path: None,
                problem: Problem::SubtreeCycle { cycle },
            });
        }

        type Graph<'g> = HashMap<&'g str, (&'g Document, Vec<(&'g str, Pos)>)>;
        fn dfs<'g>(
            id: &'g str,
            graph: &Graph<'g>,
            stack: &mut Vec<&'g str>,
            done: &mut HashSet<&'g str>,
            report: &mut dyn FnMut(Vec<String>, &'g Document, Pos),
        ) {
            if done.contains(id) {
                return;
            }
            let Some((doc, edges)) = graph.get(id) else {
                return;
            };
            stack.push(id);
            for (to, pos) in edges {
                if let Some(i) = stack.iter().position(|s| s == to) {
                    let mut cycle: Vec<String> = stack[i..].iter().map(|s| s.to_string()).collect();
                    cycle.push(to.to_string());
                    report(cycle, doc, *pos);
                } else {
                    dfs(to, graph, stack, done, report);
                }
            }
            stack.pop();
            done.insert(id);
        }
    }

    fn build_root(&mut self, tree_id: &str, prefix: &str) {
        let Some(&(doc, t)) = self.trees.get(tree_id) else {
            return;
        };
        self.instantiated.insert(tree_id.to_string());
        self.stack.push(tree_id.to_string());
        self.element(doc, &t.root, ScopeId::ROOT, prefix, "", None, 0);
        self.stack.pop();
    }

    fn next_uid(&mut self) -> u32 {
        self.uid += 1;
        self.uid
    }

    fn compile_script(
        &mut self,
        doc: &Document,
        attr: &Attr,
        what: &str,
        scope: ScopeId,
        path: &str,
    ) -> Option<CompiledScript> {
        match script::parse(&attr.value) {
            Ok(s) => {
                let bb = &mut self.tree.blackboard;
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
    fn bind_entry(
        &mut self,
        doc: &Document,
        scope: ScopeId,
        key: &str,
        port: &PortDef,
        pos: Pos,
        path: &str,
        declare: bool,
    ) -> EntryId {
        let id = self.tree.blackboard.resolve(scope, key);
        if declare {
            // BT.CPP creates the entry of every port written in the tree at build time.
            self.tree.blackboard.entry_mut(id).exists = true;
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
                self.tree.blackboard.entry_mut(id).ty = Some(port.ty);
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
    fn bind_port(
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
                    .tree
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

    fn conditions(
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

    fn is_condition_attr(name: &str) -> bool {
        PRE_NAMES.contains(&name) || POST_NAMES.contains(&name)
    }

    fn unknown_attr(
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

    /// Build one element and (recursively) its children; `None` if it could not be built
    /// (its problems are recorded and its children still checked).
    #[allow(clippy::too_many_arguments)]
    fn element(
        &mut self,
        doc: &'a Document,
        el: &'a Element,
        scope: ScopeId,
        prefix: &str,
        subtree_name: &str,
        parent: Option<NodeId>,
        depth: usize,
    ) -> Option<NodeId> {
        let uid = self.next_uid();
        let generic = GENERIC_TAGS.contains(&el.tag.as_str());
        let node_id = el.node_id().to_string();
        let name = el.instance_name().to_string();
        let mut path = format!("{prefix}{name}");
        if name == node_id {
            path.push_str(&format!("::{uid}"));
        }
        if generic && el.attr("ID").is_none() {
            let problem = Problem::BadStructure {
                reason: format!("<{}> needs an ID attribute", el.tag),
            };
            self.push(doc, el.pos, Some(&path), problem);
            self.orphans(doc, el, scope, prefix, subtree_name, depth);
            return None;
        }
        if el.is_subtree() {
            return self.subtree(doc, el, scope, subtree_name, parent, depth, uid, path);
        }
        let Some(manifest) = self.reg.get(&node_id).cloned() else {
            let suggestion = self.reg.suggest(&node_id);
            let problem = Problem::UnknownNode {
                id: node_id.clone(),
                suggestion,
            };
            self.push(doc, el.pos, Some(&path), problem);
            self.orphans(doc, el, scope, prefix, subtree_name, depth);
            return None;
        };

        // Attributes: ports, conditions, the rest is unknown.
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
                    let port = manifest.ports[k].clone();
                    let (b, s) = self.bind_port(
                        doc,
                        scope,
                        &port,
                        &a.value,
                        a.value_pos,
                        &path,
                        &node_id,
                        true,
                    );
                    bindings[k] = b;
                    scripts[k] = s;
                }
                None => {
                    let known = manifest.ports.iter().map(|p| p.name).collect();
                    self.unknown_attr(doc, a, &node_id, known, &path);
                }
            }
        }
        for (k, port) in manifest.ports.iter().enumerate() {
            if !matches!(bindings[k], PortBinding::Unset) {
                continue;
            }
            if let Some(default) = port.default {
                let port = port.clone();
                let (b, s) =
                    self.bind_port(doc, scope, &port, default, el.pos, &path, &node_id, false);
                bindings[k] = b;
                scripts[k] = s;
            } else if port.required {
                let problem = Problem::MissingPort {
                    node_id: node_id.clone(),
                    port: port.name.to_string(),
                };
                self.push(doc, el.pos, Some(&path), problem);
            }
        }
        let conditions = self.conditions(doc, el, scope, &path);

        // Substitution (tests): the node is checked as written, then replaced.
        let substitute = self
            .opts
            .rules
            .as_ref()
            .and_then(|r| r.find(&name, &node_id, &path))
            .cloned();
        let (behavior_manifest, test) = match &substitute {
            None => (manifest.clone(), None),
            Some(Substitute::Test(_, cfg)) => (manifest.clone(), Some(cfg.clone())),
            Some(Substitute::Node(other)) => match self.reg.get(other) {
                Some(m) => (m.clone(), None),
                None => {
                    let problem = Problem::UnknownNode {
                        id: other.clone(),
                        suggestion: self.reg.suggest(other),
                    };
                    self.push(doc, el.pos, Some(&path), problem);
                    (manifest.clone(), None)
                }
            },
        };
        let attach_children = test.is_none()
            && (substitute.is_none() || behavior_manifest.children.accepts(el.children.len()));
        if substitute.is_none() && !manifest.children.accepts(el.children.len()) {
            let problem = Problem::WrongChildCount {
                node_id: node_id.clone(),
                expected: manifest.children.describe(),
                found: el.children.len(),
            };
            self.push(doc, el.pos, Some(&path), problem);
        }

        let id = NodeId(self.tree.nodes.len() as u32);
        self.tree.nodes.push(NodeRecord {
            kind: behavior_manifest.kind,
            manifest: manifest.clone(),
            name: Arc::from(name.as_str()),
            path: Arc::from(path.as_str()),
            parent,
            children: Box::new([]),
            ports: bindings.into_boxed_slice(),
            scope,
            conditions,
            catch_panics: behavior_manifest.catch_panics,
            depth: depth as u16,
            reason: None,
        });
        self.tree.behaviors.push(None);

        let mut children = Vec::with_capacity(el.children.len());
        for c in &el.children {
            let parent = if attach_children { Some(id) } else { None };
            if let Some(cid) = self.element(doc, c, scope, prefix, subtree_name, parent, depth + 1)
            {
                children.push(cid);
            }
        }
        if attach_children {
            self.tree.nodes[id.0 as usize].children = children.into_boxed_slice();
        }

        let behavior: Option<Box<dyn Node>> = match test {
            Some(cfg) => self.test_node(doc, el, scope, &path, &cfg),
            None => {
                let Tree {
                    nodes, blackboard, ..
                } = &mut self.tree;
                let rec = &nodes[id.0 as usize];
                let mut resolve = |k: &str| blackboard.resolve(scope, k);
                let mut ctx = BuildContext {
                    id: &node_id,
                    name: &name,
                    path: &path,
                    ports: &manifest.ports,
                    bindings: &rec.ports,
                    scripts: &scripts,
                    resources: &self.opts.resources,
                    resolve: &mut resolve,
                    enums: self.reg.enums(),
                };
                match (behavior_manifest.factory)(&mut ctx) {
                    Ok(b) => Some(b),
                    Err(e) => {
                        let problem = Problem::BadStructure {
                            reason: format!("{node_id}: {e}"),
                        };
                        self.push(doc, el.pos, Some(&path), problem);
                        None
                    }
                }
            }
        };
        self.tree.behaviors[id.0 as usize] = behavior;
        Some(id)
    }

    fn test_node(
        &mut self,
        doc: &Document,
        el: &Element,
        scope: ScopeId,
        path: &str,
        cfg: &crate::substitution::TestNodeConfig,
    ) -> Option<Box<dyn Node>> {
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
        Some(TestNode::boxed(cfg.clone(), ok, fail, post))
    }

    /// Check the children of an element that could not be built.
    fn orphans(
        &mut self,
        doc: &'a Document,
        el: &'a Element,
        scope: ScopeId,
        prefix: &str,
        subtree_name: &str,
        depth: usize,
    ) {
        for c in &el.children {
            self.element(doc, c, scope, prefix, subtree_name, None, depth + 1);
        }
    }

    #[allow(clippy::too_many_arguments)]
    fn subtree(
        &mut self,
        doc: &'a Document,
        el: &'a Element,
        scope: ScopeId,
        subtree_name: &str,
        parent: Option<NodeId>,
        depth: usize,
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
        if self.stack.contains(&target) {
            // Reported by the cycle check; do not recurse forever.
            return None;
        }
        let manifest = self.reg.get("SubTree").cloned()?;

        let mut remap: HashMap<String, String> = HashMap::new();
        let mut constants: Vec<(String, String)> = Vec::new();
        let mut autoremap = false;
        let mut autoremap_binding = PortBinding::Unset;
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
                        autoremap = b;
                        autoremap_binding = PortBinding::Literal {
                            raw: Arc::from(value.as_str()),
                            value: Some(Value::Bool(b)),
                        };
                    }
                    Err(reason) => {
                        let problem = Problem::BadLiteral {
                            node_id: "SubTree".into(),
                            port: "_autoremap".into(),
                            value: value.clone(),
                            ty: "bool".into(),
                            reason,
                        };
                        self.push(doc, a.value_pos, Some(&path), problem);
                    }
                },
                n if Self::is_condition_attr(n) || METADATA_ATTRS.contains(&n) => {}
                n if n.starts_with(|c: char| c.is_alphabetic()) => match blackboard_pointer(&value)
                {
                    Some(key) => {
                        remap.insert(n.to_string(), key.to_string());
                    }
                    None => constants.push((n.to_string(), value.clone())),
                },
                _ => self.unknown_attr(doc, a, &format!("SubTree {target}"), Vec::new(), &path),
            }
        }
        if let Some(model) = self.models.get(target.as_str()).copied() {
            for p in &model.ports {
                let written =
                    remap.contains_key(&p.name) || constants.iter().any(|(n, _)| *n == p.name);
                if written || autoremap {
                    continue;
                }
                match &p.default {
                    Some(d) => match blackboard_pointer(d) {
                        Some(key) => {
                            remap.insert(p.name.clone(), key.to_string());
                        }
                        None => constants.push((p.name.clone(), d.clone())),
                    },
                    None => {
                        let problem = Problem::MissingPort {
                            node_id: format!("SubTree {target}"),
                            port: p.name.clone(),
                        };
                        self.push(doc, el.pos, Some(&path), problem);
                    }
                }
            }
        }
        let conditions = self.conditions(doc, el, scope, &path);

        let mut inner_name = subtree_name.to_string();
        if !inner_name.is_empty() {
            inner_name.push('/');
        }
        match el.attr("name") {
            Some(n) => inner_name.push_str(&n.value),
            None => inner_name.push_str(&format!("{target}::{uid}")),
        }
        // Remapped keys must exist in the parent scope to be found there.
        for outer in remap.values() {
            self.tree.blackboard.resolve(scope, outer);
        }
        let inner_scope = self
            .tree
            .blackboard
            .add_scope(scope, &inner_name, remap, autoremap);
        for (k, v) in constants {
            self.tree
                .blackboard
                .create_local(inner_scope, &k, Value::str(&v));
        }

        let id = NodeId(self.tree.nodes.len() as u32);
        self.tree.nodes.push(NodeRecord {
            kind: NodeKind::SubTree,
            manifest: manifest.clone(),
            name: Arc::from(el.instance_name()),
            path: Arc::from(path.as_str()),
            parent,
            children: Box::new([]),
            ports: vec![autoremap_binding].into_boxed_slice(),
            scope,
            conditions,
            catch_panics: false,
            depth: depth as u16,
            reason: None,
        });
        let behavior = crate::nodes::decorators::subtree::SubTreeNode::boxed(&target);
        self.tree.behaviors.push(Some(behavior));

        self.instantiated.insert(target.clone());
        self.stack.push(target.clone());
        let child = self.element(
            sub_doc,
            &sub_tree.root,
            inner_scope,
            &format!("{inner_name}/"),
            &inner_name,
            Some(id),
            depth + 1,
        );
        self.stack.pop();
        if let Some(c) = child {
            self.tree.nodes[id.0 as usize].children = vec![c].into_boxed_slice();
        }
        Some(id)
    }
}
