//! The YAML spelling of a tree file → [`Document`], with positions (saphyr's marked tree).
//!
//! ```yaml
//! main_tree_to_execute: MainTree
//! include: [library.yaml]
//! trees:
//!   MainTree:
//!     Sequence:
//!       name: root
//!       children:
//!         - Script: {code: "count := 0"}
//!         - AlwaysSuccess
//!         - SubTree: {ID: Talk, message: "{greeting}"}
//! models:
//!   - {kind: Action, ID: Say, ports: [{input_port: message, type: std::string}]}
//! ```
//!
//! A node is its ID alone, or a one-key mapping `ID: body` where the body is empty, a list of
//! children, or a mapping of attributes with an optional `children:` list. Scalars are read as
//! written (`1.50` stays `"1.50"`), so every attribute is the same string as in XML.

use std::path::Path;

use saphyr::{LoadableYamlNode, MarkedYaml, YamlData, YamlLoader};
use saphyr_parser::Parser;

use super::{Attr, Document, Element, Format, Include, ModelDef, ModelPort, TreeDef};
use crate::error::{Diagnostic, Pos, Problem};

type Node<'a> = MarkedYaml<'a>;

fn pos_of(n: &Node) -> Pos {
    Pos::new(n.span.start.line() as u32, n.span.start.col() as u32 + 1)
}

struct Reader<'f> {
    file: &'f Path,
}

impl Reader<'_> {
    fn bad(&self, n: &Node, reason: impl Into<String>) -> Diagnostic {
        Diagnostic::at(
            self.file,
            pos_of(n),
            Problem::BadStructure {
                reason: reason.into(),
            },
        )
    }

    /// The scalar's text as written (after unquoting).
    fn scalar<'n>(&self, n: &'n Node) -> Option<&'n str> {
        match &n.data {
            YamlData::Representation(s, _, _) => Some(s),
            YamlData::Tagged(_, inner) => self.scalar(inner),
            _ => None,
        }
    }

    fn string(&self, n: &Node, what: &str) -> Result<String, Diagnostic> {
        self.scalar(n)
            .map(str::to_string)
            .ok_or_else(|| self.bad(n, format!("{what} must be a plain value")))
    }

    fn mapping<'n>(
        &self,
        n: &'n Node<'n>,
        what: &str,
    ) -> Result<Vec<(&'n Node<'n>, &'n Node<'n>)>, Diagnostic> {
        match &n.data {
            YamlData::Mapping(m) => Ok(m.iter().collect()),
            _ => Err(self.bad(n, format!("{what} must be a mapping"))),
        }
    }

    fn sequence<'n>(&self, n: &'n Node<'n>, what: &str) -> Result<&'n [Node<'n>], Diagnostic> {
        match &n.data {
            YamlData::Sequence(s) => Ok(s),
            _ => Err(self.bad(n, format!("{what} must be a list"))),
        }
    }

    fn is_null(&self, n: &Node) -> bool {
        match &n.data {
            YamlData::Representation(s, style, _) => {
                *style == saphyr_parser::ScalarStyle::Plain
                    && (s.is_empty() || s == "~" || s == "null")
            }
            _ => false,
        }
    }

    fn element(&self, n: &Node, depth: usize) -> Result<Element, Diagnostic> {
        if depth > super::xml_read::MAX_DEPTH {
            return Err(self.bad(
                n,
                format!(
                    "the tree is nested deeper than {} levels: this node is past the limit",
                    super::xml_read::MAX_DEPTH
                ),
            ));
        }
        if let Some(tag) = self.scalar(n) {
            return Ok(Element {
                tag: tag.to_string(),
                pos: pos_of(n),
                attrs: Vec::new(),
                children: Vec::new(),
            });
        }
        let entries = self.mapping(n, "a node")?;
        let [(key, body)] = entries.as_slice() else {
            return Err(self.bad(
                n,
                "a node is a mapping with one key, its ID (`Sequence: {children: [...]}`)",
            ));
        };
        let mut e = Element {
            tag: self.string(key, "a node ID")?,
            pos: pos_of(key),
            attrs: Vec::new(),
            children: Vec::new(),
        };
        if self.is_null(body) {
            return Ok(e);
        }
        if let YamlData::Sequence(children) = &body.data {
            e.children = children
                .iter()
                .map(|c| self.element(c, depth + 1))
                .collect::<Result<_, _>>()?;
            return Ok(e);
        }
        for (k, v) in self.mapping(body, "the body of a node")? {
            let name = self.string(k, "an attribute name")?;
            if name == "children" {
                e.children = self
                    .sequence(v, "children")?
                    .iter()
                    .map(|c| self.element(c, depth + 1))
                    .collect::<Result<_, _>>()?;
            } else {
                e.attrs.push(Attr {
                    value: self.string(v, &format!("attribute \"{name}\""))?,
                    name,
                    name_pos: pos_of(k),
                    value_pos: pos_of(v),
                });
            }
        }
        Ok(e)
    }

    fn model(&self, n: &Node) -> Result<ModelDef, Diagnostic> {
        let mut kind = None;
        let mut id = None;
        let mut ports = Vec::new();
        for (k, v) in self.mapping(n, "a node model")? {
            match self.string(k, "a model key")?.as_str() {
                "kind" => kind = Some(self.string(v, "kind")?),
                "ID" => id = Some(self.string(v, "ID")?),
                "ports" => {
                    for p in self.sequence(v, "ports")? {
                        ports.push(self.model_port(p)?);
                    }
                }
                other => {
                    return Err(self.bad(k, format!("unknown key \"{other}\" in a node model")));
                }
            }
        }
        let kind = kind.ok_or_else(|| self.bad(n, "a node model needs a kind"))?;
        if !super::GENERIC_TAGS.contains(&kind.as_str()) {
            return Err(self.bad(
                n,
                format!(
                    "model kind \"{kind}\" is not Action, Condition, Control, Decorator or SubTree"
                ),
            ));
        }
        Ok(ModelDef {
            kind,
            id: id.ok_or_else(|| self.bad(n, "a node model needs an ID"))?,
            pos: pos_of(n),
            ports,
        })
    }

    fn model_port(&self, n: &Node) -> Result<ModelPort, Diagnostic> {
        let mut port = ModelPort {
            direction: String::new(),
            name: String::new(),
            ty: None,
            default: None,
            description: String::new(),
        };
        for (k, v) in self.mapping(n, "a port model")? {
            let key = self.string(k, "a port key")?;
            match key.as_str() {
                "input_port" | "output_port" | "inout_port" => {
                    port.direction = key;
                    port.name = self.string(v, "a port name")?;
                }
                "type" => port.ty = Some(self.string(v, "type")?),
                "default" => port.default = Some(self.string(v, "default")?),
                "description" => port.description = self.string(v, "description")?,
                other => {
                    return Err(self.bad(k, format!("unknown key \"{other}\" in a port model")));
                }
            }
        }
        if port.direction.is_empty() {
            return Err(self.bad(
                n,
                "a port model needs input_port, output_port or inout_port: NAME",
            ));
        }
        Ok(port)
    }
}

/// saphyr's parser recurses per nesting level: refuse absurd nesting before it sees the text.
fn check_nesting(text: &str, file: &Path) -> Result<(), Diagnostic> {
    const MAX_INDENT: usize = 600;
    const MAX_FLOW: usize = 200;
    let too_deep = |line: usize, col: usize| {
        Diagnostic::at(
            file,
            Pos::new(line as u32, col as u32),
            Problem::BadStructure {
                reason: "the file is nested too deeply".into(),
            },
        )
    };
    let mut flow = 0usize;
    let mut quote: Option<char> = None;
    for (l, line) in text.lines().enumerate() {
        let indent = line.len() - line.trim_start_matches([' ', '\t']).len();
        if indent > MAX_INDENT {
            return Err(too_deep(l + 1, indent + 1));
        }
        for (c, ch) in line.chars().enumerate() {
            match (quote, ch) {
                (Some(q), x) if x == q => quote = None,
                (Some(_), _) => {}
                (None, '\'' | '"') => quote = Some(ch),
                (None, '#') => break,
                (None, '[' | '{') => {
                    flow += 1;
                    if flow > MAX_FLOW {
                        return Err(too_deep(l + 1, c + 1));
                    }
                }
                (None, ']' | '}') => flow = flow.saturating_sub(1),
                _ => {}
            }
        }
    }
    Ok(())
}

/// Parse the YAML spelling. Fails on malformed YAML or a file not shaped like a tree file.
pub fn parse_yaml(text: &str, file: &Path) -> Result<Document, Diagnostic> {
    check_nesting(text, file)?;
    let mut loader: YamlLoader<'_, Node<'_>> = YamlLoader::default();
    loader.early_parse(false);
    let mut parser = Parser::new_from_str(text);
    let scan = parser
        .load(&mut loader, true)
        .err()
        .or_else(|| loader.error().cloned());
    if let Some(e) = scan {
        let m = e.marker();
        return Err(Diagnostic::at(
            file,
            Pos::new(m.line() as u32, m.col() as u32 + 1),
            Problem::MalformedYaml {
                reason: e.info().to_string(),
            },
        ));
    }
    let docs = loader.into_documents();
    let r = Reader { file };
    let mut doc = Document::empty(file, Format::Yaml);
    let Some(top) = docs.first() else {
        return Err(Diagnostic::at(
            file,
            Pos::new(1, 1),
            Problem::BadStructure {
                reason: "the file is empty".into(),
            },
        ));
    };
    if docs.len() > 1 {
        return Err(r.bad(&docs[1], "a tree file holds one YAML document"));
    }
    for (k, v) in r.mapping(top, "the top level")? {
        match r.string(k, "a top-level key")?.as_str() {
            "BTCPP_format" => doc.btcpp_format = Some(r.string(v, "BTCPP_format")?),
            "main_tree_to_execute" => {
                doc.main_tree = Some((r.string(v, "main_tree_to_execute")?, pos_of(v)))
            }
            "include" => {
                for i in r.sequence(v, "include")? {
                    doc.includes.push(Include {
                        path: r.string(i, "an include path")?,
                        pos: pos_of(i),
                    });
                }
            }
            "trees" => {
                for (id, root) in r.mapping(v, "trees")? {
                    doc.trees.push(TreeDef {
                        id: r.string(id, "a tree ID")?,
                        pos: pos_of(id),
                        root: r.element(root, 0)?,
                    });
                }
            }
            "models" => {
                for m in r.sequence(v, "models")? {
                    doc.models.push(r.model(m)?);
                }
            }
            other => {
                return Err(r.bad(
                    k,
                    format!(
                        "unknown top-level key \"{other}\" (expected trees, main_tree_to_execute, include, models, BTCPP_format)"
                    ),
                ));
            }
        }
    }
    Ok(doc)
}

// `LoadableYamlNode` is needed in scope for the loader's node type.
#[allow(dead_code)]
fn _assert_loadable<'a, T: LoadableYamlNode<'a>>() {}
