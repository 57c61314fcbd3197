//! The positioned document model: what a tree file says, before anything is checked against
//! the node registry. XML and YAML both parse into it; the writers print it back.
//!
//! Parsing only checks the file's shape (elements, nesting, required `ID`s); node IDs, ports,
//! scripts and subtrees are checked by the builder, which reports all problems at once.

mod xml_read;
mod xml_write;
mod yaml_read;
mod yaml_write;

use std::path::{Path, PathBuf};

use crate::error::{Diagnostic, Pos, Problem};

pub use xml_read::parse_xml;
pub use xml_write::to_xml;
pub use yaml_read::parse_yaml;
pub use yaml_write::to_yaml;

/// The largest tree, include or substitution file read (bytes); the largest shipped tree is a
/// few hundred KB.
pub const MAX_FILE_BYTES: u64 = 8 << 20;

/// Read `path` as the text of a tree or substitution file: a regular file (a FIFO could block
/// forever and a device never end, so neither is opened), at most [`MAX_FILE_BYTES`] (checked
/// while reading too, for a file that grows), and UTF-8 — a bad byte is reported at its line
/// and column.
pub fn read_text(path: &Path) -> Result<String, Diagnostic> {
    use std::io::Read;
    let fail = |pos: Pos, reason: String| Diagnostic::at(path, pos, Problem::Unreadable { reason });
    let meta = std::fs::metadata(path).map_err(|e| fail(Pos::new(1, 1), e.to_string()))?;
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file"
        };
        return Err(fail(Pos::new(1, 1), what.into()));
    }
    let too_large = || {
        fail(
            Pos::new(1, 1),
            format!("larger than the {MAX_FILE_BYTES} bytes a tree file may have"),
        )
    };
    if meta.len() > MAX_FILE_BYTES {
        return Err(too_large());
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes))
        .map_err(|e| fail(Pos::new(1, 1), e.to_string()))?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(too_large());
    }
    String::from_utf8(bytes).map_err(|e| {
        let good = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = 1 + good.iter().filter(|b| **b == b'\n').count();
        let start = good.iter().rposition(|b| *b == b'\n').map_or(0, |i| i + 1);
        let col = 1 + String::from_utf8_lossy(&good[start..]).chars().count();
        let n = |x: usize| u32::try_from(x).unwrap_or(u32::MAX);
        Diagnostic::at(path, Pos::new(n(line), n(col)), Problem::NotUtf8)
    })
}

/// Standard input as the text of a tree file, within [`read_text`]'s size limit.
fn read_stdin() -> Result<String, Diagnostic> {
    use std::io::Read;
    let fail = |reason: String| {
        Diagnostic::at(
            Path::new(STDIN_NAME),
            Pos::new(1, 1),
            Problem::Unreadable { reason },
        )
    };
    let mut text = String::new();
    std::io::stdin()
        .take(MAX_FILE_BYTES + 1)
        .read_to_string(&mut text)
        .map_err(|e| fail(e.to_string()))?;
    if text.len() as u64 > MAX_FILE_BYTES {
        return Err(fail(format!(
            "larger than the {MAX_FILE_BYTES} bytes a tree file may have"
        )));
    }
    Ok(text)
}

/// The two spellings of a tree file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Xml,
    Yaml,
}

impl Format {
    /// From the file extension (`.yaml`/`.yml` are YAML, everything else XML).
    pub fn of_path(path: &Path) -> Format {
        match path.extension().and_then(|e| e.to_str()) {
            Some("yaml") | Some("yml") => Format::Yaml,
            _ => Format::Xml,
        }
    }
}

/// One attribute, with the positions of its name and its value.
#[derive(Clone, Debug)]
pub struct Attr {
    pub name: String,
    pub value: String,
    pub name_pos: Pos,
    pub value_pos: Pos,
}

/// One node of a tree as written: `<Tag attr="..">children</Tag>`.
#[derive(Clone, Debug)]
pub struct Element {
    /// The element name: a node ID (`Sequence`), or a generic tag (`Action`, `Condition`,
    /// `Control`, `Decorator`, `SubTree`) whose `ID` attribute names the node.
    pub tag: String,
    pub pos: Pos,
    pub attrs: Vec<Attr>,
    pub children: Vec<Element>,
}

/// Generic element names whose `ID` attribute is the node ID (BT.CPP's `NodeType` names).
pub const GENERIC_TAGS: &[&str] = &["Action", "Condition", "Control", "Decorator", "SubTree"];

impl Element {
    pub fn attr(&self, name: &str) -> Option<&Attr> {
        self.attrs.iter().find(|a| a.name == name)
    }

    /// Whether the tag is a generic one whose `ID` attribute names the node
    /// (`<Action ID="Pull"/>`).
    pub fn is_generic(&self) -> bool {
        GENERIC_TAGS.contains(&self.tag.as_str())
    }

    /// The registered node ID this element instantiates.
    pub fn node_id(&self) -> &str {
        if self.is_generic() {
            self.attr("ID").map(|a| a.value.as_str()).unwrap_or("")
        } else {
            &self.tag
        }
    }

    pub fn is_subtree(&self) -> bool {
        self.tag == "SubTree"
    }

    /// The instance name (the `name` attribute, else the node ID).
    pub fn instance_name(&self) -> &str {
        self.attr("name")
            .map(|a| a.value.as_str())
            .unwrap_or_else(|| self.node_id())
    }

    /// Count of elements in this subtree, this one included.
    pub fn count(&self) -> usize {
        1 + self.children.iter().map(Element::count).sum::<usize>()
    }
}

/// `<BehaviorTree ID="...">` with its single root node.
#[derive(Clone, Debug)]
pub struct TreeDef {
    pub id: String,
    pub pos: Pos,
    pub root: Element,
}

/// A port of a model in `<TreeNodesModel>`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ModelPort {
    /// `input_port`, `output_port` or `inout_port`.
    pub direction: String,
    pub name: String,
    pub ty: Option<String>,
    pub default: Option<String>,
    pub description: String,
}

/// A node model declared in the file (`<Action ID="X"><input_port .../></Action>`).
#[derive(Clone, Debug)]
pub struct ModelDef {
    /// `Action`, `Condition`, `Control`, `Decorator` or `SubTree`.
    pub kind: String,
    pub id: String,
    pub pos: Pos,
    pub ports: Vec<ModelPort>,
}

/// `<include path="..."/>`.
#[derive(Clone, Debug)]
pub struct Include {
    pub path: String,
    pub pos: Pos,
}

/// What messages call a tree read from standard input (the path `-`).
pub const STDIN_NAME: &str = "<stdin>";

/// A parsed tree file.
#[derive(Clone, Debug)]
pub struct Document {
    pub file: PathBuf,
    pub format: Format,
    /// `BTCPP_format` of the root element, kept for writing back.
    pub btcpp_format: Option<String>,
    pub main_tree: Option<(String, Pos)>,
    pub includes: Vec<Include>,
    pub trees: Vec<TreeDef>,
    pub models: Vec<ModelDef>,
}

impl Document {
    pub fn empty(file: &Path, format: Format) -> Self {
        Document {
            file: file.to_path_buf(),
            format,
            btcpp_format: None,
            main_tree: None,
            includes: Vec::new(),
            trees: Vec::new(),
            models: Vec::new(),
        }
    }

    /// Parse text in the given format.
    pub fn parse(text: &str, file: &Path, format: Format) -> Result<Document, Diagnostic> {
        match format {
            Format::Xml => parse_xml(text, file),
            Format::Yaml => parse_yaml(text, file),
        }
    }

    /// Read and parse a file (format from its extension), within [`read_text`]'s limits.
    ///
    /// The path `-` reads standard input: named `<stdin>` in messages, XML if its first
    /// non-blank character is `<` and YAML otherwise, its includes relative to the current
    /// directory.
    pub fn read(path: &Path) -> Result<Document, Diagnostic> {
        if path == Path::new("-") {
            let name = Path::new(STDIN_NAME);
            let text = read_stdin()?;
            let format = if text.trim_start().starts_with('<') {
                Format::Xml
            } else {
                Format::Yaml
            };
            return Document::parse(&text, name, format);
        }
        let text = read_text(path)?;
        Document::parse(&text, path, Format::of_path(path))
    }

    /// The same content, positions and file aside (what a lossless conversion keeps).
    pub fn same_content(&self, other: &Document) -> bool {
        fn el(a: &Element, b: &Element) -> bool {
            a.tag == b.tag
                && a.attrs.len() == b.attrs.len()
                && a.attrs
                    .iter()
                    .zip(&b.attrs)
                    .all(|(x, y)| x.name == y.name && x.value == y.value)
                && a.children.len() == b.children.len()
                && a.children.iter().zip(&b.children).all(|(x, y)| el(x, y))
        }
        self.btcpp_format == other.btcpp_format
            && self.main_tree.as_ref().map(|m| &m.0) == other.main_tree.as_ref().map(|m| &m.0)
            && self.includes.len() == other.includes.len()
            && self
                .includes
                .iter()
                .zip(&other.includes)
                .all(|(a, b)| a.path == b.path)
            && self.trees.len() == other.trees.len()
            && self
                .trees
                .iter()
                .zip(&other.trees)
                .all(|(a, b)| a.id == b.id && el(&a.root, &b.root))
            && self.models.len() == other.models.len()
            && self
                .models
                .iter()
                .zip(&other.models)
                .all(|(a, b)| a.kind == b.kind && a.id == b.id && a.ports == b.ports)
    }
}
