//! A serde `Deserializer` over a [`Document`] that does not stop at the first problem.
//!
//! serde's derived code stops at the first wrong type or missing key. So a reading runs in
//! passes: a pass that fails records its problem and marks the key path as a *placeholder*;
//! the next pass reads a neutral value there (0, "", an empty list, `None`, a mapping of
//! placeholders) and gets further. Unknown keys never stop a pass: they are recorded and
//! skipped. Every pass adds a placeholder, so the passes end; a placeholder that still fails
//! (a type that refuses neutral values) makes its parent one.
//!
//! Scalars are typed by what the serde type asks for, not guessed: a number must be an
//! unquoted decimal (`.nan` and `.inf` are refused as not finite), a whole number may not have
//! a fraction, exponent or sign `+`, a boolean is `true` or `false`.

use std::cell::RefCell;
use std::collections::{BTreeSet, HashMap};
use std::fmt;

use serde::de::{self, DeserializeOwned, DeserializeSeed, IntoDeserializer, Visitor};

use crate::document::{Document, Node, NodeValue};
use crate::problem::{Location, Problem, Reading};

/// Passes before a reading gives up (each adds a placeholder).
const MAX_PASSES: usize = 200;

pub(crate) fn read<T: DeserializeOwned>(doc: &Document) -> Reading<T> {
    let mut placeholders: BTreeSet<String> = BTreeSet::new();
    let mut hard: Vec<Problem> = Vec::new();
    let mut wanted: HashMap<String, &'static str> = HashMap::new();
    for _ in 0..MAX_PASSES {
        let ctx = Ctx {
            doc,
            placeholders: &placeholders,
            soft: RefCell::new(Vec::new()),
            wanted: RefCell::new(HashMap::new()),
        };
        let result = T::deserialize(De::at(&ctx, Some(&doc.root), String::new()));
        wanted.extend(ctx.wanted.into_inner());
        let soft = ctx.soft.into_inner();
        match result {
            Ok(value) => {
                hard.extend(soft);
                return finish(Some(value), hard, placeholders, &wanted);
            }
            Err(e) => {
                let key = e.placeholder_key();
                if placeholders.contains(&key) {
                    // A placeholder that fails again: its parent becomes one.
                    match parent(&key) {
                        Some(p) => {
                            placeholders.insert(p);
                        }
                        None => {
                            hard.extend(soft);
                            return finish(None, hard, placeholders, &wanted);
                        }
                    }
                    continue;
                }
                hard.push(e.problem(doc));
                placeholders.insert(key);
            }
        }
    }
    finish(None, hard, placeholders, &wanted)
}

fn finish<T>(
    value: Option<T>,
    mut problems: Vec<Problem>,
    placeholders: BTreeSet<String>,
    wanted: &HashMap<String, &'static str>,
) -> Reading<T> {
    for p in &mut problems {
        if p.message == MISSING
            && let Some(w) = wanted.get(&p.key)
        {
            p.message = format!("missing ({w} is needed)");
        }
    }
    Reading {
        value,
        problems,
        placeholders: placeholders.into_iter().collect(),
    }
}

const MISSING: &str = "missing";

fn parent(key: &str) -> Option<String> {
    if key.is_empty() {
        return None;
    }
    Some(key[..key.rfind(['.', '[']).unwrap_or(0)].to_owned())
}

fn join(key: &str, name: &str) -> String {
    if key.is_empty() {
        name.to_owned()
    } else {
        format!("{key}.{name}")
    }
}

struct Ctx<'a> {
    doc: &'a Document,
    placeholders: &'a BTreeSet<String>,
    /// Problems that do not stop a pass (unknown keys).
    soft: RefCell<Vec<Problem>>,
    /// What each placeholder stands for ("a number"), for "missing" messages.
    wanted: RefCell<HashMap<String, &'static str>>,
}

/// A problem on its way out of serde's code; the innermost deserializer that sees it without a
/// key gives it its own.
#[derive(Debug)]
pub(crate) struct Error {
    key: Option<String>,
    at: Option<Location>,
    message: String,
    /// A missing field's name (the placeholder goes at `key.field`).
    missing: Option<String>,
}

impl Error {
    fn new(message: impl Into<String>) -> Error {
        Error {
            key: None,
            at: None,
            message: message.into(),
            missing: None,
        }
    }

    fn placeholder_key(&self) -> String {
        let key = self.key.clone().unwrap_or_default();
        match &self.missing {
            Some(f) => join(&key, f),
            None => key,
        }
    }

    fn problem(&self, doc: &Document) -> Problem {
        Problem {
            at: self.at.clone().unwrap_or_else(|| doc.location(&doc.root)),
            key: self.placeholder_key(),
            message: self.message.clone(),
        }
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for Error {}

impl de::Error for Error {
    fn custom<M: fmt::Display>(msg: M) -> Self {
        Error::new(msg.to_string())
    }

    fn invalid_type(unexp: de::Unexpected<'_>, exp: &dyn de::Expected) -> Self {
        Error::new(format!("expected {exp}, got {unexp}"))
    }

    fn invalid_value(unexp: de::Unexpected<'_>, exp: &dyn de::Expected) -> Self {
        Error::new(format!("expected {exp}, got {unexp}"))
    }

    fn invalid_length(len: usize, exp: &dyn de::Expected) -> Self {
        Error::new(format!("expected {exp}, got {len} items"))
    }

    fn unknown_variant(variant: &str, expected: &'static [&'static str]) -> Self {
        Error::new(unknown(variant, expected, "value"))
    }

    fn unknown_field(field: &str, expected: &'static [&'static str]) -> Self {
        Error::new(unknown(field, expected, "key"))
    }

    fn missing_field(field: &'static str) -> Self {
        Error {
            missing: Some(field.to_owned()),
            ..Error::new(MISSING)
        }
    }

    fn duplicate_field(field: &'static str) -> Self {
        Error::new(format!("`{field}` is given twice"))
    }
}

/// "unknown key; did you mean `x`?" or the list of what is known.
fn unknown(name: &str, expected: &[&str], what: &str) -> String {
    let best = expected
        .iter()
        .map(|e| (strsim::jaro_winkler(name, e), *e))
        .max_by(|a, b| a.0.total_cmp(&b.0));
    match best {
        Some((score, e)) if score >= 0.8 => format!("unknown {what}; did you mean `{e}`?"),
        _ if expected.is_empty() => format!("unknown {what} `{name}`"),
        _ => format!(
            "unknown {what} `{name}`; expected one of {}",
            expected
                .iter()
                .map(|e| format!("`{e}`"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// How a node reads in a message.
fn shown(node: &Node) -> String {
    match &node.value {
        _ if node.is_null() => "nothing (null)".to_owned(),
        NodeValue::Scalar { text, plain } => {
            let mut t: String = text.chars().take(40).collect();
            if t.len() < text.len() {
                t.push('…');
            }
            if *plain {
                format!("`{t}`")
            } else {
                format!("the text \"{t}\"")
            }
        }
        NodeValue::Seq(_) => "a list".to_owned(),
        NodeValue::Map(_) => "a mapping".to_owned(),
    }
}

/// The deserializer of one node (`None`: a placeholder) at key path `key`.
struct De<'c, 'a> {
    ctx: &'c Ctx<'a>,
    node: Option<&'a Node>,
    key: String,
}

impl<'c, 'a> De<'c, 'a> {
    fn at(ctx: &'c Ctx<'a>, node: Option<&'a Node>, key: String) -> Self {
        let node = node.filter(|_| !ctx.placeholders.contains(&key));
        De { ctx, node, key }
    }

    /// Give `e` this node's key and position if it has none yet.
    fn locate(&self, mut e: Error) -> Error {
        if e.key.is_none() {
            e.key = Some(self.key.clone());
            e.at = Some(match self.node {
                Some(n) => self.ctx.doc.location(n),
                None => self.ctx.doc.position(&self.key),
            });
        }
        e
    }

    fn fail<T>(&self, message: impl Into<String>) -> Result<T, Error> {
        Err(self.locate(Error::new(message)))
    }

    /// "expected `what`, got …" at this node.
    fn not_a<T>(&self, what: &str) -> Result<T, Error> {
        let got = self.node.map_or_else(|| "nothing".to_owned(), shown);
        self.fail(format!("expected {what}, got {got}"))
    }

    fn visit_items<V: Visitor<'a>>(
        self,
        items: Vec<Option<&'a Node>>,
        v: V,
    ) -> Result<V::Value, Error> {
        let seq = Seq {
            ctx: self.ctx,
            items: items.into_iter(),
            key: self.key.clone(),
            index: 0,
        };
        v.visit_seq(seq).map_err(|e| self.locate(e))
    }

    fn visit_entries<V: Visitor<'a>>(
        self,
        entries: Vec<(&'a str, Option<&'a Node>)>,
        v: V,
    ) -> Result<V::Value, Error> {
        let map = Map {
            ctx: self.ctx,
            entries: entries.into_iter(),
            key: self.key.clone(),
            value: None,
        };
        v.visit_map(map).map_err(|e| self.locate(e))
    }

    fn want(&self, what: &'static str) {
        self.ctx.wanted.borrow_mut().insert(self.key.clone(), what);
    }

    fn plain(&self) -> Option<&'a str> {
        match self.node.map(|n| &n.value) {
            Some(NodeValue::Scalar { text, plain: true }) => Some(text.trim()),
            _ => None,
        }
    }

    fn number(&self) -> Result<f64, Error> {
        let node = self.node.expect("not a placeholder");
        let Some(t) = self.plain() else {
            return match &node.value {
                NodeValue::Scalar { text, .. } => self.fail(format!(
                    "expected a number, got the text \"{text}\" (numbers are written without quotes)"
                )),
                _ => self.fail(format!("expected a number, got {}", shown(node))),
            };
        };
        match t {
            ".nan" | ".NaN" | ".NAN" => {
                return self.fail("is NaN (not a number): a finite number is needed");
            }
            ".inf" | ".Inf" | ".INF" | "+.inf" | "+.Inf" | "+.INF" | "-.inf" | "-.Inf"
            | "-.INF" => return self.fail("is infinite: a finite number is needed"),
            _ => {}
        }
        let numeric = !t.is_empty()
            && t.chars().any(|c| c.is_ascii_digit())
            && t.chars().all(|c| c.is_ascii_digit() || "+-.eE".contains(c));
        match t.parse::<f64>() {
            Ok(v) if numeric && v.is_finite() => Ok(v),
            Ok(_) if numeric => self.fail(format!("`{t}` is too large: a finite number is needed")),
            _ => self.fail(format!("expected a number, got {}", shown(node))),
        }
    }

    fn integer(&self, min: i128, max: i128) -> Result<i128, Error> {
        let node = self.node.expect("not a placeholder");
        let range = || format!("a whole number from {min} to {max}");
        let Some(t) = self.plain() else {
            return self.fail(format!("expected {}, got {}", range(), shown(node)));
        };
        let digits = t.strip_prefix('-').unwrap_or(t);
        if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit()) {
            return self.fail(format!("expected {}, got {}", range(), shown(node)));
        }
        match t.parse::<i128>() {
            Ok(v) if (min..=max).contains(&v) => Ok(v),
            _ => self.fail(format!("must be {}, got {t}", range())),
        }
    }
}

macro_rules! integers {
    ($($method:ident $visit:ident $t:ty),*) => {$(
        fn $method<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
            if self.node.is_none() {
                self.want("a whole number");
                return v.$visit(0);
            }
            let x = self.integer(<$t>::MIN as i128, <$t>::MAX as i128)?;
            let r = v.$visit(x as $t);
            r.map_err(|e| self.locate(e))
        }
    )*};
}

impl<'a> de::Deserializer<'a> for De<'_, 'a> {
    type Error = Error;

    fn deserialize_any<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        let Some(node) = self.node else {
            return v.visit_unit().map_err(|e| self.locate(e));
        };
        let r = match &node.value {
            _ if node.is_null() => v.visit_unit(),
            NodeValue::Scalar { text, plain: false } => v.visit_str(text),
            NodeValue::Scalar { text, plain: true } => {
                let t = text.trim();
                if let Ok(b) = parse_bool(t) {
                    v.visit_bool(b)
                } else if let Ok(i) = t.parse::<i64>() {
                    v.visit_i64(i)
                } else if let Ok(u) = t.parse::<u64>() {
                    v.visit_u64(u)
                } else if t.chars().any(|c| c.is_ascii_digit())
                    && t.chars().all(|c| c.is_ascii_digit() || "+-.eE".contains(c))
                    || t.starts_with(['.', '+', '-']) && t.to_ascii_lowercase().ends_with(".inf")
                    || t.eq_ignore_ascii_case(".nan")
                {
                    v.visit_f64(self.number()?)
                } else {
                    v.visit_str(t)
                }
            }
            NodeValue::Seq(_) => return self.deserialize_seq(v),
            NodeValue::Map(_) => return self.deserialize_map(v),
        };
        r.map_err(|e| self.locate(e))
    }

    fn deserialize_bool<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        let Some(node) = self.node else {
            self.want("true or false");
            return v.visit_bool(false);
        };
        match self.plain().map(parse_bool) {
            Some(Ok(b)) => v.visit_bool(b).map_err(|e| self.locate(e)),
            _ => self.fail(format!("expected true or false, got {}", shown(node))),
        }
    }

    integers!(
        deserialize_i8 visit_i8 i8, deserialize_i16 visit_i16 i16,
        deserialize_i32 visit_i32 i32, deserialize_i64 visit_i64 i64,
        deserialize_u8 visit_u8 u8, deserialize_u16 visit_u16 u16,
        deserialize_u32 visit_u32 u32, deserialize_u64 visit_u64 u64
    );

    fn deserialize_f32<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        self.deserialize_f64(v)
    }

    fn deserialize_f64<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        if self.node.is_none() {
            self.want("a number");
            return v.visit_f64(0.0);
        }
        let x = self.number()?;
        v.visit_f64(x).map_err(|e| self.locate(e))
    }

    fn deserialize_char<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        self.deserialize_str(v)
    }

    fn deserialize_str<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        let Some(node) = self.node else {
            self.want("text");
            return v.visit_str("");
        };
        match &node.value {
            NodeValue::Scalar { text, .. } if !node.is_null() => {
                v.visit_str(text).map_err(|e| self.locate(e))
            }
            _ => self.fail(format!("expected text, got {}", shown(node))),
        }
    }

    fn deserialize_string<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        self.deserialize_str(v)
    }

    fn deserialize_bytes<V: Visitor<'a>>(self, _: V) -> Result<V::Value, Error> {
        self.fail("bytes are not read from YAML")
    }

    fn deserialize_byte_buf<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        self.deserialize_bytes(v)
    }

    fn deserialize_option<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        match self.node {
            None => v.visit_none(),
            Some(n) if n.is_null() => v.visit_none(),
            Some(_) => {
                let key = self.key.clone();
                v.visit_some(self).map_err(|e| {
                    let mut e = e;
                    if e.key.is_none() {
                        e.key = Some(key);
                    }
                    e
                })
            }
        }
    }

    fn deserialize_unit<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        match self.node {
            Some(n) if !n.is_null() => self.fail(format!("expected nothing, got {}", shown(n))),
            _ => v.visit_unit(),
        }
    }

    fn deserialize_unit_struct<V: Visitor<'a>>(
        self,
        _: &'static str,
        v: V,
    ) -> Result<V::Value, Error> {
        self.deserialize_unit(v)
    }

    fn deserialize_newtype_struct<V: Visitor<'a>>(
        self,
        _: &'static str,
        v: V,
    ) -> Result<V::Value, Error> {
        v.visit_newtype_struct(self)
    }

    fn deserialize_seq<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        let items: Vec<Option<&'a Node>> = match self.node.map(|n| &n.value) {
            None => {
                self.want("a list");
                Vec::new()
            }
            Some(NodeValue::Seq(items)) => items.iter().map(Some).collect(),
            Some(_) => return self.not_a("a list"),
        };
        self.visit_items(items, v)
    }

    fn deserialize_tuple<V: Visitor<'a>>(self, len: usize, v: V) -> Result<V::Value, Error> {
        let items: Vec<Option<&'a Node>> = match self.node.map(|n| &n.value) {
            None => {
                self.want("a list");
                vec![None; len]
            }
            Some(NodeValue::Seq(items)) if items.len() == len => items.iter().map(Some).collect(),
            Some(NodeValue::Seq(items)) => {
                return self.fail(format!(
                    "expected a list of {len}, got {} items",
                    items.len()
                ));
            }
            Some(_) => return self.not_a(&format!("a list of {len}")),
        };
        self.visit_items(items, v)
    }

    fn deserialize_tuple_struct<V: Visitor<'a>>(
        self,
        _: &'static str,
        len: usize,
        v: V,
    ) -> Result<V::Value, Error> {
        self.deserialize_tuple(len, v)
    }

    fn deserialize_map<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        let entries = match self.node.map(|n| &n.value) {
            None => {
                self.want("a mapping");
                Vec::new()
            }
            Some(NodeValue::Map(entries)) => entries
                .iter()
                .map(|(k, n)| (k.key_text(), Some(n)))
                .collect(),
            Some(_) => return self.not_a("a mapping"),
        };
        self.visit_entries(entries, v)
    }

    fn deserialize_struct<V: Visitor<'a>>(
        self,
        _: &'static str,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Error> {
        let mut entries: Vec<(&'a str, Option<&'a Node>)> = Vec::new();
        match self.node.map(|n| &n.value) {
            None => {
                self.want("a mapping");
                entries.extend(fields.iter().map(|f| (*f, None)));
            }
            Some(NodeValue::Map(map)) => {
                for (k, n) in map {
                    let name = k.key_text();
                    if fields.contains(&name) {
                        entries.push((name, Some(n)));
                    } else {
                        self.ctx.soft.borrow_mut().push(Problem {
                            at: self.ctx.doc.location(k),
                            key: join(&self.key, name),
                            message: unknown(name, fields, "key"),
                        });
                    }
                }
                for f in fields {
                    if !entries.iter().any(|(name, _)| name == f)
                        && self.ctx.placeholders.contains(&join(&self.key, f))
                    {
                        entries.push((f, None));
                    }
                }
            }
            Some(_) => return self.not_a("a mapping"),
        }
        self.visit_entries(entries, v)
    }

    fn deserialize_enum<V: Visitor<'a>>(
        self,
        _: &'static str,
        variants: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Error> {
        let (variant, value, key): (&'a str, Option<&'a Node>, String) = match self.node {
            None => {
                self.want("one of the listed values");
                let first = variants.first().copied().unwrap_or_default();
                (first, None, join(&self.key, first))
            }
            Some(node) => match &node.value {
                NodeValue::Scalar { text, .. } if variants.contains(&text.as_str()) => {
                    (text.as_str(), None, self.key.clone())
                }
                NodeValue::Map(entries) if entries.len() == 1 => {
                    let (k, n) = &entries[0];
                    let name = k.key_text();
                    if !variants.contains(&name) {
                        return Err(Error {
                            key: Some(join(&self.key, name)),
                            at: Some(self.ctx.doc.location(k)),
                            ..Error::new(unknown(name, variants, "kind"))
                        });
                    }
                    (name, Some(n), join(&self.key, name))
                }
                NodeValue::Scalar { text, .. } if !node.is_null() => {
                    return self.fail(unknown(text, variants, "value"));
                }
                _ => {
                    return self.fail(format!(
                        "expected one of {}, got {}",
                        variants.join(", "),
                        shown(node)
                    ));
                }
            },
        };
        let placeholder = self.node.is_none();
        let access = Enum {
            ctx: self.ctx,
            variant,
            value,
            key,
            placeholder,
        };
        v.visit_enum(access).map_err(|e| self.locate(e))
    }

    fn deserialize_identifier<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        self.deserialize_str(v)
    }

    fn deserialize_ignored_any<V: Visitor<'a>>(self, v: V) -> Result<V::Value, Error> {
        v.visit_unit()
    }
}

fn parse_bool(t: &str) -> Result<bool, ()> {
    match t {
        "true" | "True" | "TRUE" => Ok(true),
        "false" | "False" | "FALSE" => Ok(false),
        _ => Err(()),
    }
}

struct Seq<'c, 'a> {
    ctx: &'c Ctx<'a>,
    items: std::vec::IntoIter<Option<&'a Node>>,
    key: String,
    index: usize,
}

impl<'a> de::SeqAccess<'a> for Seq<'_, 'a> {
    type Error = Error;

    fn next_element_seed<S: DeserializeSeed<'a>>(
        &mut self,
        seed: S,
    ) -> Result<Option<S::Value>, Error> {
        let Some(node) = self.items.next() else {
            return Ok(None);
        };
        let key = format!("{}[{}]", self.key, self.index);
        self.index += 1;
        seed.deserialize(De::at(self.ctx, node, key)).map(Some)
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.items.len())
    }
}

struct Map<'c, 'a> {
    ctx: &'c Ctx<'a>,
    entries: std::vec::IntoIter<(&'a str, Option<&'a Node>)>,
    key: String,
    value: Option<(&'a str, Option<&'a Node>)>,
}

impl<'a> de::MapAccess<'a> for Map<'_, 'a> {
    type Error = Error;

    fn next_key_seed<K: DeserializeSeed<'a>>(
        &mut self,
        seed: K,
    ) -> Result<Option<K::Value>, Error> {
        let Some((name, node)) = self.entries.next() else {
            return Ok(None);
        };
        self.value = Some((name, node));
        let key: de::value::StrDeserializer<'_, Error> = name.into_deserializer();
        seed.deserialize(key).map(Some)
    }

    fn next_value_seed<S: DeserializeSeed<'a>>(&mut self, seed: S) -> Result<S::Value, Error> {
        let (name, node) = self.value.take().expect("a key first");
        seed.deserialize(De::at(self.ctx, node, join(&self.key, name)))
    }

    fn size_hint(&self) -> Option<usize> {
        Some(self.entries.len())
    }
}

struct Enum<'c, 'a> {
    ctx: &'c Ctx<'a>,
    variant: &'a str,
    value: Option<&'a Node>,
    key: String,
    placeholder: bool,
}

impl<'c, 'a> de::EnumAccess<'a> for Enum<'c, 'a> {
    type Error = Error;
    type Variant = Self;

    fn variant_seed<S: DeserializeSeed<'a>>(self, seed: S) -> Result<(S::Value, Self), Error> {
        let name: de::value::StrDeserializer<'_, Error> = self.variant.into_deserializer();
        Ok((seed.deserialize(name)?, self))
    }
}

impl<'a> de::VariantAccess<'a> for Enum<'_, 'a> {
    type Error = Error;

    fn unit_variant(self) -> Result<(), Error> {
        match self.value {
            Some(n) if !n.is_null() => Err(Error {
                key: Some(self.key.clone()),
                at: Some(self.ctx.doc.location(n)),
                ..Error::new(format!("`{}` takes no value", self.variant))
            }),
            _ => Ok(()),
        }
    }

    fn newtype_variant_seed<S: DeserializeSeed<'a>>(self, seed: S) -> Result<S::Value, Error> {
        seed.deserialize(self.content())
    }

    fn tuple_variant<V: Visitor<'a>>(self, len: usize, v: V) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_tuple(self.content(), len, v)
    }

    fn struct_variant<V: Visitor<'a>>(
        self,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, Error> {
        de::Deserializer::deserialize_struct(self.content(), "", fields, v)
    }
}

impl<'c, 'a> Enum<'c, 'a> {
    /// The variant's content; a variant written as a bare name has an empty mapping.
    fn content(&self) -> De<'c, 'a> {
        if self.placeholder {
            return De {
                ctx: self.ctx,
                node: None,
                key: self.key.clone(),
            };
        }
        De::at(self.ctx, self.value.or(Some(&EMPTY_MAP)), self.key.clone())
    }
}

static EMPTY_MAP: Node = Node {
    value: NodeValue::Map(Vec::new()),
    source: 0,
    line: 0,
    col: 0,
};
