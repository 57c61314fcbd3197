//! Pictures of trees, for documents and pull requests: Graphviz DOT, Mermaid, or an SVG laid
//! out here (and shown live, with statuses, by `hoist run --monitor`).
//!
//! A [`Drawing`] is made from the tree files as written ([`Drawing::from_files`], no node
//! code needed: kinds come from the registry when it knows the node, else from the element),
//! with each `<BehaviorTree>` apart or with SubTrees expanded in place; or from a built tree
//! ([`Drawing::from_tree`], expanded, every node with its uid).

mod dot;
mod mermaid;
mod svg;

use crate::document::Element;
use crate::files::TreeFiles;
use crate::node_kind::NodeKind;
use crate::registry::Registry;
use crate::tree::Tree;

pub use dot::to_dot;
pub use mermaid::to_mermaid;
pub use svg::{SvgOptions, to_svg};

/// One node of a drawing.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawNode {
    /// The registration ID (`Sequence`, `Pull`; `SubTree` for a SubTree).
    pub id: String,
    /// The instance name, when it is not the ID.
    pub name: Option<String>,
    pub kind: NodeKind,
    pub children: Vec<usize>,
    /// BT.CPP's uid, when drawn from a built tree.
    pub uid: Option<u16>,
    /// A SubTree's tree ID.
    pub subtree: Option<String>,
}

impl DrawNode {
    /// The text in the node's box: the name above the ID, or the ID alone.
    pub fn label_lines(&self) -> Vec<String> {
        let id = match &self.subtree {
            Some(t) => format!("SubTree {t}"),
            None => self.id.clone(),
        };
        match &self.name {
            Some(n) if *n != id => vec![n.clone(), id],
            _ => vec![id],
        }
    }
}

/// Trees to draw: each a title and a root.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Drawing {
    pub nodes: Vec<DrawNode>,
    /// `(tree ID, root)`, the main tree first.
    pub trees: Vec<(String, usize)>,
    /// Not expanded: a SubTree node and the root of the tree it opens.
    pub links: Vec<(usize, usize)>,
}

fn kind_of(el: &Element, reg: Option<&Registry>) -> NodeKind {
    if el.is_subtree() {
        return NodeKind::SubTree;
    }
    if let Some(m) = reg.and_then(|r| r.get(el.node_id())) {
        return m.kind;
    }
    match (el.tag.as_str(), el.children.len()) {
        ("Action", _) => NodeKind::Action,
        ("Condition", _) => NodeKind::Condition,
        ("Decorator", _) => NodeKind::Decorator,
        ("Control", _) => NodeKind::Control,
        (_, 0) => NodeKind::Action,
        (_, 1) => NodeKind::Decorator,
        _ => NodeKind::Control,
    }
}

impl Drawing {
    /// The trees of `files`, the main one first. With `expand`, a SubTree's tree is drawn
    /// under it (once per instance; a cycle is cut) and only the main tree is listed; else
    /// every tree is drawn once and SubTrees link to it.
    pub fn from_files(files: &TreeFiles, reg: Option<&Registry>, expand: bool) -> Drawing {
        let defs: Vec<&crate::document::TreeDef> =
            files.docs.iter().flat_map(|d| d.trees.iter()).collect();
        let top = files.top();
        let main = top
            .main_tree
            .as_ref()
            .map(|(id, _)| id.as_str())
            .or_else(|| top.trees.first().map(|t| t.id.as_str()));
        let mut order: Vec<&crate::document::TreeDef> = Vec::new();
        if let Some(m) = main.and_then(|m| defs.iter().find(|t| t.id == m)) {
            order.push(m);
        }
        for t in &defs {
            if !order.iter().any(|o| o.id == t.id) {
                order.push(t);
            }
        }
        let mut d = Drawing::default();
        let find = |id: &str| defs.iter().copied().find(|t| t.id == id);
        if expand {
            if let Some(t) = order.first() {
                let mut stack = vec![t.id.clone()];
                let root = d.add_expanded(&t.root, reg, &find, &mut stack);
                d.trees.push((t.id.clone(), root));
            }
            return d;
        }
        for t in &order {
            let root = d.add(&t.root, reg);
            d.trees.push((t.id.clone(), root));
        }
        let roots: Vec<(String, usize)> = d.trees.clone();
        for (i, n) in d.nodes.iter().enumerate() {
            if let Some(sub) = &n.subtree
                && let Some((_, r)) = roots.iter().find(|(id, _)| id == sub)
            {
                d.links.push((i, *r));
            }
        }
        d
    }

    fn node(el: &Element, reg: Option<&Registry>) -> DrawNode {
        let subtree = el.is_subtree().then(|| el.node_id().to_string());
        let name = el.attr("name").map(|a| a.value.clone());
        DrawNode {
            id: if el.is_subtree() {
                "SubTree".into()
            } else {
                el.node_id().to_string()
            },
            name,
            kind: kind_of(el, reg),
            children: Vec::new(),
            uid: None,
            subtree,
        }
    }

    fn add(&mut self, el: &Element, reg: Option<&Registry>) -> usize {
        let i = self.nodes.len();
        self.nodes.push(Self::node(el, reg));
        for c in &el.children {
            let ci = self.add(c, reg);
            self.nodes[i].children.push(ci);
        }
        i
    }

    fn add_expanded<'t>(
        &mut self,
        el: &Element,
        reg: Option<&Registry>,
        find: &dyn Fn(&str) -> Option<&'t crate::document::TreeDef>,
        stack: &mut Vec<String>,
    ) -> usize {
        let i = self.nodes.len();
        self.nodes.push(Self::node(el, reg));
        if el.is_subtree() {
            let target = el.node_id().to_string();
            if !stack.contains(&target)
                && let Some(t) = find(&target)
            {
                stack.push(target);
                let ci = self.add_expanded(&t.root, reg, find, stack);
                stack.pop();
                self.nodes[i].children.push(ci);
            }
            return i;
        }
        for c in &el.children {
            let ci = self.add_expanded(c, reg, find, stack);
            self.nodes[i].children.push(ci);
        }
        i
    }

    /// A built tree, SubTrees expanded, every node with its uid.
    pub fn from_tree(tree: &Tree) -> Drawing {
        let state = tree.state();
        let mut d = Drawing::default();
        for (i, n) in state.nodes.iter().enumerate() {
            let subtree = state
                .subtrees
                .iter()
                .find(|s| s.subtree_node.map(|x| x.0 as usize) == Some(i))
                .map(|s| s.tree_id.to_string());
            d.nodes.push(DrawNode {
                id: n.registration_id.to_string(),
                name: (*n.name != *n.registration_id).then(|| n.name.to_string()),
                kind: n.kind,
                children: n.children.iter().map(|c| c.0 as usize).collect(),
                uid: Some(n.uid),
                subtree,
            });
        }
        if let Some(main) = state.subtrees.first()
            && !d.nodes.is_empty()
        {
            d.trees.push((main.tree_id.to_string(), 0));
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Format;

    const XML: &str = r#"<root BTCPP_format="4" main_tree_to_execute="Main">
      <BehaviorTree ID="Main"><Sequence name="all"><SubTree ID="Grab" name="left"/>
        <Inverter><MyCheck/></Inverter></Sequence></BehaviorTree>
      <BehaviorTree ID="Grab"><Fallback><Pick/><AlwaysFailure/></Fallback></BehaviorTree>
    </root>"#;

    fn files() -> TreeFiles {
        TreeFiles::from_text(XML, "t.xml".as_ref(), Format::Xml).unwrap()
    }

    #[test]
    fn subtrees_apart_or_expanded() {
        let reg = Registry::new();
        let d = Drawing::from_files(&files(), Some(&reg), false);
        assert_eq!(
            d.trees.iter().map(|t| t.0.as_str()).collect::<Vec<_>>(),
            ["Main", "Grab"]
        );
        assert_eq!(d.links.len(), 1);
        let kinds: Vec<NodeKind> = d.nodes.iter().map(|n| n.kind).collect();
        use NodeKind::*;
        assert_eq!(
            kinds,
            [Control, SubTree, Decorator, Action, Control, Action, Action]
        );
        let e = Drawing::from_files(&files(), Some(&reg), true);
        assert_eq!(e.trees.len(), 1);
        assert!(e.links.is_empty());
        assert_eq!(e.nodes[1].children, vec![2]);
        assert_eq!(e.nodes[2].id, "Fallback");
        assert_eq!(e.nodes[1].label_lines(), ["left", "SubTree Grab"]);
    }

    #[test]
    fn a_subtree_cycle_is_cut() {
        let xml = r#"<root BTCPP_format="4" main_tree_to_execute="A">
          <BehaviorTree ID="A"><SubTree ID="B"/></BehaviorTree>
          <BehaviorTree ID="B"><SubTree ID="A"/></BehaviorTree></root>"#;
        let f = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
        let d = Drawing::from_files(&f, None, true);
        assert_eq!(d.nodes.len(), 2);
    }
}
