//! The YAML as written: a tree of nodes, each with its position, built from saphyr-parser's
//! events with an explicit stack (no recursion, so nesting costs no stack) within
//! [`crate::limits`]. `--set` values join the tree as nodes of their own source.

use std::collections::HashMap;
use std::io::Read;
use std::path::Path;

use saphyr_parser::{Event, Parser, ScalarStyle, Span};

use crate::limits::{MAX_DEPTH, MAX_FILE_BYTES, MAX_NODES};
use crate::problem::{Location, Problem, Problems, Reading};

/// One node and where it starts.
#[derive(Clone, Debug, PartialEq)]
pub struct Node {
    pub value: NodeValue,
    /// Index into the document's sources.
    pub source: u16,
    /// 1-based line and column (0, 0 for a `--set` value).
    pub line: usize,
    pub col: usize,
}

#[derive(Clone, Debug, PartialEq)]
pub enum NodeValue {
    /// A scalar as written; `plain` when unquoted (only plain scalars are numbers, booleans or
    /// null).
    Scalar {
        text: String,
        plain: bool,
    },
    Seq(Vec<Node>),
    /// Keys with their nodes (a key's node is its scalar), in file order, without duplicates.
    Map(Vec<(Node, Node)>),
}

impl Node {
    /// The key text of a mapping key node.
    pub fn key_text(&self) -> &str {
        match &self.value {
            NodeValue::Scalar { text, .. } => text,
            _ => "",
        }
    }

    /// Whether this is YAML's null (`~`, `null`, nothing).
    pub fn is_null(&self) -> bool {
        matches!(&self.value, NodeValue::Scalar { text, plain: true }
            if matches!(text.as_str(), "" | "~" | "null" | "Null" | "NULL"))
    }

    fn count(&self) -> usize {
        let mut n = 0;
        let mut stack = vec![self];
        while let Some(x) = stack.pop() {
            n += 1;
            match &x.value {
                NodeValue::Scalar { .. } => {}
                NodeValue::Seq(items) => stack.extend(items),
                NodeValue::Map(entries) => stack.extend(entries.iter().map(|(_, v)| v)),
            }
        }
        n
    }
}

/// A parsed file (and any `--set` values put into it).
#[derive(Clone, Debug)]
pub struct Document {
    pub root: Node,
    /// Source names: the file first, then one per `--set`.
    pub sources: Vec<String>,
    /// Problems found while parsing that do not stop it (duplicate keys).
    problems: Vec<Problem>,
}

/// A collection being built, with its anchor and key path.
enum Open {
    Seq(Node, Vec<Node>, usize, String),
    /// The mapping, its entries, a key waiting for its value, its anchor and key path.
    Map(Node, Vec<(Node, Node)>, Option<Node>, usize, String),
}

/// The key path of the next value in the innermost open collection.
fn child_path(stack: &[Open]) -> String {
    match stack.last() {
        None => String::new(),
        Some(Open::Seq(_, items, _, p)) => format!("{p}[{}]", items.len()),
        Some(Open::Map(_, _, Some(k), _, p)) if p.is_empty() => k.key_text().to_owned(),
        Some(Open::Map(_, _, Some(k), _, p)) => format!("{p}.{}", k.key_text()),
        Some(Open::Map(_, _, None, _, p)) => p.clone(),
    }
}

/// Read `path` as text for [`Document::parse`]: a regular file (not a FIFO or a device, which
/// could block or never end), at most [`MAX_FILE_BYTES`], UTF-8 (a bad byte is located).
pub fn read_text(path: &Path) -> Result<String, Problem> {
    let name = path.display().to_string();
    let fail = |line_col, message: String| Problem {
        at: Location {
            source: name.clone(),
            line_col,
        },
        key: String::new(),
        message,
    };
    let meta = std::fs::metadata(path).map_err(|e| fail(None, format!("cannot read: {e}")))?;
    if !meta.is_file() {
        return Err(fail(None, "cannot read: not a regular file".into()));
    }
    if meta.len() > MAX_FILE_BYTES {
        return Err(fail(
            None,
            format!(
                "{} bytes is larger than the {MAX_FILE_BYTES} bytes a file may have",
                meta.len()
            ),
        ));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| fail(None, format!("cannot read: {e}")))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(fail(
            None,
            format!("larger than the {MAX_FILE_BYTES} bytes a file may have"),
        ));
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = 1 + good.iter().filter(|b| **b == b'\n').count();
        let start = good.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
        let col = 1 + String::from_utf8_lossy(&good[start..]).chars().count();
        fail(Some((line, col)), "not UTF-8 text".into())
    })
}

impl Document {
    /// Parse `text` (named `name` in messages). A YAML syntax error, a document nested deeper
    /// than [`MAX_DEPTH`] or larger than [`MAX_NODES`] stops parsing with that one problem.
    pub fn parse(text: &str, name: &str) -> Result<Document, Problems> {
        let sources = vec![name.to_owned()];
        let mut problems = Vec::new();
        let root = parse_tree(text, 0, name, &mut problems)
            .map_err(|p| Problems::sorted(vec![p], &sources))?;
        Ok(Document {
            root,
            sources,
            problems,
        })
    }

    /// The location of `node`.
    pub fn location(&self, node: &Node) -> Location {
        Location {
            source: self.sources[node.source as usize].clone(),
            line_col: (node.line > 0).then_some((node.line, node.col)),
        }
    }

    /// Put the YAML value `value` at dotted key path `key` (list items by index:
    /// `obstacles.0.size_mm`), creating mappings on the way; its problems name the source
    /// `--set KEY=VALUE`.
    pub fn set(&mut self, key: &str, value: &str) -> Result<(), String> {
        let parts: Vec<&str> = key.split('.').collect();
        if key.is_empty() || parts.iter().any(|p| p.is_empty()) {
            return Err(format!("'{key}' is not a dotted key path"));
        }
        let source = u16::try_from(self.sources.len()).map_err(|_| "too many --set")?;
        let origin = format!("--set {key}={value}");
        let mut ignored = Vec::new();
        let mut node = parse_tree(value, source, &origin, &mut ignored)
            .map_err(|p| format!("the value is not YAML: {}", p.message))?;
        // A --set value has no line in any file.
        let mut stack = vec![&mut node];
        while let Some(n) = stack.pop() {
            n.line = 0;
            n.col = 0;
            match &mut n.value {
                NodeValue::Scalar { .. } => {}
                NodeValue::Seq(items) => stack.extend(items.iter_mut()),
                NodeValue::Map(entries) => {
                    for (k, v) in entries.iter_mut() {
                        k.line = 0;
                        k.col = 0;
                        stack.push(v);
                    }
                }
            }
        }
        let mut here = &mut self.root;
        for (i, part) in parts.iter().enumerate() {
            let last = i + 1 == parts.len();
            if here.is_null() {
                if part.parse::<usize>().is_ok() {
                    return Err(format!(
                        "'{}' is empty: there is no item {part}",
                        parts[..i].join(".")
                    ));
                }
                here.value = NodeValue::Map(Vec::new());
                here.source = source;
                here.line = 0;
                here.col = 0;
            }
            here = match &mut here.value {
                NodeValue::Seq(items) => {
                    let len = items.len();
                    let idx: usize = part
                        .parse()
                        .map_err(|_| format!("'{part}' is not an index into a list"))?;
                    items.get_mut(idx).ok_or_else(|| {
                        format!("index {idx} is out of range (the list has {len})")
                    })?
                }
                NodeValue::Map(entries) => {
                    match entries.iter().position(|(k, _)| k.key_text() == *part) {
                        Some(at) => &mut entries[at].1,
                        None => {
                            let key = Node {
                                value: NodeValue::Scalar {
                                    text: (*part).to_owned(),
                                    plain: true,
                                },
                                source,
                                line: 0,
                                col: 0,
                            };
                            let empty = Node {
                                value: NodeValue::Scalar {
                                    text: String::new(),
                                    plain: true,
                                },
                                ..key.clone()
                            };
                            entries.push((key, empty));
                            &mut entries.last_mut().expect("just pushed").1
                        }
                    }
                }
                NodeValue::Scalar { .. } => {
                    return Err(format!("'{}' is not a mapping", parts[..i].join(".")));
                }
            };
            if last {
                *here = node;
                self.sources.push(origin);
                return Ok(());
            }
        }
        Ok(())
    }

    /// The node at key path `key` (`plate.mass_kg`, `obstacles[1].size_mm`; a key that holds
    /// dots itself, like `expect`'s `summary.max_hand_force_n`, matches too), if the document
    /// has one.
    pub fn get(&self, key: &str) -> Option<&Node> {
        let mut here = &self.root;
        let mut rest = key;
        while !rest.is_empty() {
            rest = rest.strip_prefix('.').unwrap_or(rest);
            match &here.value {
                NodeValue::Seq(items) => {
                    let r = rest.strip_prefix('[')?;
                    let end = r.find(']')?;
                    here = items.get(r[..end].parse::<usize>().ok()?)?;
                    rest = &r[end + 1..];
                }
                NodeValue::Map(entries) => {
                    let (k, v) = entries
                        .iter()
                        .filter(|(k, _)| {
                            let k = k.key_text();
                            rest == k
                                || rest
                                    .strip_prefix(k)
                                    .is_some_and(|r| r.starts_with(['.', '[']))
                        })
                        .max_by_key(|(k, _)| k.key_text().len())?;
                    here = v;
                    rest = &rest[k.key_text().len()..];
                }
                NodeValue::Scalar { .. } => return None,
            }
        }
        Some(here)
    }

    /// Where the value at `key` is, or its nearest ancestor in the document.
    pub fn position(&self, key: &str) -> Location {
        let mut k = key;
        loop {
            if let Some(n) = self.get(k) {
                return self.location(n);
            }
            match k.rfind(['.', '[']) {
                Some(cut) => k = &k[..cut],
                None => return self.location(&self.root),
            }
        }
    }

    /// A problem at `key` (located at its value, or at its nearest ancestor).
    pub fn problem(&self, key: &str, message: impl Into<String>) -> Problem {
        Problem {
            at: self.position(key),
            key: key.to_owned(),
            message: message.into(),
        }
    }

    /// Read the document as a `T`, collecting every problem (see [`Reading`]).
    pub fn read<T: serde::de::DeserializeOwned>(&self) -> Reading<T> {
        let mut r = crate::de::read::<T>(self);
        r.problems.extend(self.problems.iter().cloned());
        r.problems = self.sorted(std::mem::take(&mut r.problems)).0;
        r
    }

    /// `problems` in file order.
    pub fn sorted(&self, problems: Vec<Problem>) -> Problems {
        Problems::sorted(problems, &self.sources)
    }
}

fn at(span: &Span) -> (usize, usize) {
    (span.start.line(), span.start.col() + 1)
}

/// Build the tree of `text` (source index `source`, named `name`); soft problems (duplicate
/// keys) go to `problems`, the first hard one is returned.
fn parse_tree(
    text: &str,
    source: u16,
    name: &str,
    problems: &mut Vec<Problem>,
) -> Result<Node, Problem> {
    let fail = |(line, col): (usize, usize), message: String| Problem {
        at: Location {
            source: name.to_owned(),
            line_col: Some((line, col)),
        },
        key: String::new(),
        message,
    };
    let mut parser = Parser::new_from_str(text);
    let mut stack: Vec<Open> = Vec::new();
    let mut anchors: HashMap<usize, Node> = HashMap::new();
    let mut nodes = 0usize;
    let mut root: Option<Node> = None;
    let mut documents = 0;
    while let Some(event) = parser.next_event() {
        let (event, span) = event.map_err(|e| {
            let message = if e.info().contains("recursion limit") {
                format!("nested deeper than {MAX_DEPTH} levels")
            } else {
                format!("not valid YAML: {}", e.info())
            };
            fail((e.marker().line(), e.marker().col() + 1), message)
        })?;
        let pos = at(&span);
        let mk = |value: NodeValue| Node {
            value,
            source,
            line: pos.0,
            col: pos.1,
        };
        let complete: Option<(Node, usize)> = match event {
            Event::StreamStart | Event::StreamEnd | Event::DocumentEnd | Event::Nothing => None,
            Event::DocumentStart(_) => {
                documents += 1;
                if documents > 1 {
                    return Err(fail(pos, "more than one YAML document (`---`)".into()));
                }
                None
            }
            Event::Scalar(text, style, anchor, tag) => {
                let mut plain = style == ScalarStyle::Plain;
                if let Some(tag) = tag {
                    match (tag.is_yaml_core_schema(), tag.suffix.as_str()) {
                        (true, "str") => plain = false,
                        (true, "int" | "float" | "bool" | "null") => {}
                        _ => return Err(fail(pos, format!("the YAML tag {tag} is not supported"))),
                    }
                }
                Some((
                    mk(NodeValue::Scalar {
                        text: text.into_owned(),
                        plain,
                    }),
                    anchor,
                ))
            }
            Event::Alias(id) => {
                let Some(n) = anchors.get(&id) else {
                    return Err(fail(pos, "an alias to an unknown anchor".into()));
                };
                nodes += n.count();
                if nodes > MAX_NODES {
                    return Err(fail(
                        pos,
                        format!("more than {MAX_NODES} values (aliases expanded)"),
                    ));
                }
                let mut n = n.clone();
                n.line = pos.0;
                n.col = pos.1;
                Some((n, 0))
            }
            Event::SequenceStart(anchor, ref tag) | Event::MappingStart(anchor, ref tag) => {
                if let Some(tag) = tag
                    && !(tag.is_yaml_core_schema() && matches!(tag.suffix.as_str(), "seq" | "map"))
                {
                    return Err(fail(pos, format!("the YAML tag {tag} is not supported")));
                }
                if stack.len() >= MAX_DEPTH {
                    return Err(fail(pos, format!("nested deeper than {MAX_DEPTH} levels")));
                }
                if let Some(Open::Map(_, _, None, _, _)) = stack.last() {
                    return Err(fail(
                        pos,
                        "a key must be a name, not a list or a mapping".into(),
                    ));
                }
                let seq = matches!(event, Event::SequenceStart(..));
                let node = mk(NodeValue::Scalar {
                    text: String::new(),
                    plain: true,
                });
                let path = child_path(&stack);
                stack.push(if seq {
                    Open::Seq(node, Vec::new(), anchor, path)
                } else {
                    Open::Map(node, Vec::new(), None, anchor, path)
                });
                None
            }
            Event::SequenceEnd => match stack.pop() {
                Some(Open::Seq(mut node, items, anchor, _)) => {
                    node.value = NodeValue::Seq(items);
                    Some((node, anchor))
                }
                _ => return Err(fail(pos, "unbalanced list".into())),
            },
            Event::MappingEnd => match stack.pop() {
                Some(Open::Map(mut node, entries, _, anchor, _)) => {
                    node.value = NodeValue::Map(entries);
                    Some((node, anchor))
                }
                _ => return Err(fail(pos, "unbalanced mapping".into())),
            },
        };
        let Some((node, anchor)) = complete else {
            continue;
        };
        nodes += 1;
        if nodes > MAX_NODES {
            return Err(fail(pos, format!("more than {MAX_NODES} values")));
        }
        if anchor > 0 {
            anchors.insert(anchor, node.clone());
        }
        match stack.last_mut() {
            None => root = Some(node),
            Some(Open::Seq(_, items, _, _)) => items.push(node),
            Some(Open::Map(_, entries, pending, _, path)) => match pending.take() {
                None => {
                    if !matches!(node.value, NodeValue::Scalar { .. }) {
                        return Err(fail(pos, "a key must be a name".into()));
                    }
                    *pending = Some(node);
                }
                Some(key) => {
                    if let Some((first, _)) =
                        entries.iter().find(|(k, _)| k.key_text() == key.key_text())
                    {
                        problems.push(Problem {
                            at: Location {
                                source: name.to_owned(),
                                line_col: Some((key.line, key.col)),
                            },
                            key: if path.is_empty() {
                                key.key_text().to_owned()
                            } else {
                                format!("{path}.{}", key.key_text())
                            },
                            message: format!(
                                "duplicate key (first at line {}); the first is kept",
                                first.line
                            ),
                        });
                    } else {
                        entries.push((key, node));
                    }
                }
            },
        }
    }
    Ok(root.unwrap_or(Node {
        value: NodeValue::Scalar {
            text: String::new(),
            plain: true,
        },
        source,
        line: 1,
        col: 1,
    }))
}
