//! A Groot2 palette as a registry: `hoist validate --models FILE.xml` checks a tree against the
//! node models of a `<TreeNodesModel>` (what Groot2 exports, what `hoist nodes` prints) without
//! the nodes' code. The engine's built-ins stay registered (BT.CPP knows them too); each
//! palette node gets its kind, ports (direction, type, default) and the kind's child count,
//! and a stand-in behaviour that fails if it is ever ticked — a palette tree is validated,
//! never run. A palette's input without a default is optional here (a palette cannot say
//! otherwise, and BT.CPP checks inputs only when a node reads them).

use std::path::Path;

use hoist_engine::{
    Diagnostics, Document, Node, NodeError, NodeKind, PortDef, Registry, TickCtx, TickResult,
};

/// What the palette's nodes do when ticked: nothing they could be trusted with.
struct PaletteNode;

impl Node for PaletteNode {
    fn tick(&mut self, _ctx: &mut TickCtx<'_>) -> TickResult {
        Err(NodeError::new(
            "a node of a --models palette has no code to run",
        ))
    }
}

/// Problems of the palette file itself, one a line, `FILE[:LINE:COL]: message`.
#[derive(Debug, Default)]
pub struct PaletteError(pub Vec<String>);

impl std::fmt::Display for PaletteError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.join("\n"))
    }
}

/// Port names, types and defaults of a palette live as long as the command: the registry's
/// port tables hold `&'static str` (they are written in code everywhere else).
fn leak(s: &str) -> &'static str {
    Box::leak(s.to_owned().into_boxed_str())
}

/// The port of a palette entry, typed by its BT.CPP type name (untyped when there is none or
/// it is one hoist does not know: BT.CPP then converts at run time, and so does hoist).
fn port(direction: &str, name: &'static str, ty: Option<&str>) -> Option<PortDef> {
    macro_rules! typed {
        ($t:ty) => {
            match direction {
                "input_port" => PortDef::input::<$t>(name),
                "output_port" => PortDef::output::<$t>(name),
                "inout_port" => PortDef::inout::<$t>(name),
                _ => return None,
            }
        };
    }
    Some(match ty.unwrap_or("") {
        "double" | "float" => typed!(f64),
        "int" | "long" | "int64_t" => typed!(i64),
        "unsigned int" | "unsigned long" | "size_t" | "uint64_t" => typed!(u64),
        "bool" => typed!(bool),
        "std::string" => typed!(String),
        _ => typed!(hoist_engine::Value),
    })
}

/// The engine's built-ins plus every node of the palette at `path`.
pub fn registry(path: &Path) -> Result<Registry, PaletteError> {
    let doc = Document::read(path).map_err(|d| PaletteError(vec![d.to_string()]))?;
    let file = path.display().to_string();
    if doc.models.is_empty() {
        return Err(PaletteError(vec![format!(
            "{file}: no <TreeNodesModel> with node models (export one from Groot2, or `hoist nodes --format groot`)"
        )]));
    }
    let mut reg = Registry::new();
    reg.set_source(file.clone());
    let mut problems = Vec::new();
    for m in &doc.models {
        let at = format!("{file}:{}:{}", m.pos.line, m.pos.col);
        let kind = match m.kind.as_str() {
            "Action" => NodeKind::Action,
            "Condition" => NodeKind::Condition,
            "Control" => NodeKind::Control,
            "Decorator" => NodeKind::Decorator,
            // A SubTree's model belongs to the tree that defines it, not to a palette.
            "SubTree" => continue,
            other => {
                problems.push(format!("{at}: <{other}> is not a node kind"));
                continue;
            }
        };
        if reg.get(&m.id).is_some_and(|x| x.source == "built-in") {
            // Groot2 palettes may list built-ins; the engine's own model is the one used.
            continue;
        }
        let mut ports = Vec::new();
        for p in &m.ports {
            let Some(mut def) = port(&p.direction, leak(&p.name), p.ty.as_deref()) else {
                problems.push(format!(
                    "{at}: {}: unknown port element <{}>",
                    m.id, p.direction
                ));
                continue;
            };
            // A palette cannot say whether an input without a default is optional, and
            // BT.CPP does not require one at load time: neither does a palette check.
            def = match &p.default {
                Some(d) => def.default(leak(d)),
                None => def.optional(),
            };
            if !p.description.is_empty() {
                def = def.doc(leak(&p.description));
            }
            ports.push(def);
        }
        if let Err(e) = reg.register_node(&m.id, kind, ports, |_| Ok(Box::new(PaletteNode))) {
            problems.push(format!("{at}: {e}"));
        }
    }
    if problems.is_empty() {
        Ok(reg)
    } else {
        Err(PaletteError(problems))
    }
}

/// Validate `files` against `reg` (a palette registry): every problem at once.
pub fn validate(reg: &Registry, files: &hoist_engine::TreeFiles) -> Diagnostics {
    hoist_engine::TreeBuilder::new(reg).validate(files)
}
