//! hoist-engine: a behaviour-tree engine that loads and ticks BehaviorTree.CPP v4 trees (XML,
//! or the same model spelled in YAML) with BT.CPP's semantics.
//!
//! It knows nothing about robots: skills are nodes registered from outside (linked in or loaded
//! from plugins), and whatever they need (a robot back end, a planner) reaches them through
//! [`Resources`]. It loads skill plugins (see [Plugins](#plugins)) and can be watched from
//! outside — served to Groot2 over ZMQ (BT.CPP's protocol, the default `groot2` feature) and
//! logged as `.btlog` files ([`loggers`]) — but draws no GUI of its own.
//!
//! # Loading and ticking
//!
//! Loading has two stages: a file parses into a positioned [`Document`] (XML with roxmltree,
//! YAML with saphyr), then [`TreeBuilder`] checks it against a [`Registry`] and builds a
//! [`Tree`], reporting every problem at once as `FILE:LINE:COL: message`.
//!
//! ```
//! use hoist_engine::{Registry, TreeBuilder, TreeFiles, Format, NodeStatus};
//! let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="Main">
//!     <Sequence><Script code="n := 0"/><Script code="n += 1"/></Sequence>
//!   </BehaviorTree></root>"#;
//! let files = TreeFiles::from_text(xml, "main.xml".as_ref(), Format::Xml).unwrap();
//! let registry = Registry::new();
//! let mut tree = TreeBuilder::new(&registry).build(&files).unwrap();
//! assert_eq!(tree.tick_once(), NodeStatus::Success);
//! assert_eq!(tree.get("n").unwrap().as_f64(), Some(1.0));
//! ```
//!
//! # Writing nodes
//!
//! A leaf implements [`SyncAction`], [`Condition`] or — for anything that takes time, such as
//! a robot skill — [`StatefulAction`], and is registered with its ports:
//!
//! ```
//! use std::sync::Arc;
//! use std::time::Duration;
//! use hoist_engine::*;
//!
//! /// Something the host owns and the skill uses (in hoist: the robot back end).
//! struct Winch { speed_m_s: f64 }
//!
//! /// Pull `distance_m` of rope; writes how much was pulled to `pulled_m`.
//! struct Pull { winch: Arc<Winch>, done_at: Duration, distance_m: f64 }
//!
//! impl StatefulAction for Pull {
//!     fn on_start(&mut self, ctx: &mut TickCtx) -> TickResult {
//!         self.distance_m = ctx.get_input("distance_m")?;
//!         if self.distance_m <= 0.0 {
//!             return Err(ctx.fail("distance_m must be positive")); // reason goes to the trace
//!         }
//!         let secs = self.distance_m / self.winch.speed_m_s;
//!         self.done_at = ctx.now() + Duration::from_secs_f64(secs);
//!         ctx.wake_at(self.done_at); // tick again when the time is up
//!         Ok(NodeStatus::Running)
//!     }
//!     fn on_running(&mut self, ctx: &mut TickCtx) -> TickResult {
//!         if ctx.now() < self.done_at {
//!             return Ok(NodeStatus::Running);
//!         }
//!         ctx.set_output("pulled_m", self.distance_m)?;
//!         Ok(NodeStatus::Success)
//!     }
//!     fn on_halted(&mut self, _ctx: &mut TickCtx) { /* stop the winch */ }
//! }
//!
//! let mut registry = Registry::new();
//! registry
//!     .register_stateful(
//!         "Pull",
//!         vec![
//!             PortDef::input::<f64>("distance_m").default("0.1").doc("how much rope to pull"),
//!             PortDef::output::<f64>("pulled_m").doc("how much was pulled"),
//!         ],
//!         |b| Ok(Pull { winch: b.resource::<Winch>()?, done_at: Duration::ZERO, distance_m: 0.0 }),
//!     )
//!     .unwrap()
//!     .doc("pulls the rope");
//!
//! let mut resources = Resources::new();
//! resources.insert(Arc::new(Winch { speed_m_s: 0.5 }));
//! let clock = Arc::new(ManualClock::new()); // the simulator's virtual time
//! let xml = r#"<root><BehaviorTree ID="T"><Pull distance_m="1.0" pulled_m="{got}"/></BehaviorTree></root>"#;
//! let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
//! let mut tree = TreeBuilder::new(&registry)
//!     .resources(resources)
//!     .clock(clock.clone())
//!     .build(&files)
//!     .unwrap();
//! assert_eq!(tree.tick_once(), NodeStatus::Running);
//! assert_eq!(tree.tick_while_running(Duration::from_millis(100)), NodeStatus::Success);
//! assert_eq!(clock.now(), Duration::from_secs(2));
//! assert_eq!(tree.get("got").unwrap().as_f64(), Some(1.0));
//! ```
//!
//! Your own structured types travel on the blackboard as themselves (no JSON per access):
//! implement [`CustomPortType`] and declare ports with them (`PortDef::output::<Rope>("rope")`).
//! Ports connected through one key must agree on the type; the builder checks it at load time.
//!
//! A panic inside a node from outside the engine becomes a FAILURE with the panic message as
//! its reason; the host keeps running. Observers ([`Observer`], [`TraceWriter`]) see every
//! status transition; [`Tree::status_of`] and [`Tree::get`]/[`Tree::set`] let the host query
//! nodes and the root blackboard.
//!
//! # Plugins
//!
//! A skill plugin is a shared library (a Rust `cdylib`) that adds node types to a host's
//! [`Registry`] without rebuilding the host; [`plugin`] loads them.
//!
//! ## Writing one
//!
//! A plugin is a `cdylib` crate that depends on hoist-engine, registers its nodes the same way
//! linked-in nodes are registered, and ends with one line:
//!
//! ```
//! use hoist_engine::{DuplicateNode, NodeStatus, PortDef, Registry, SyncAction, TickCtx, TickResult};
//!
//! /// Writes `value` times `gain` to `scaled`; SUCCESS. `<Scale value="{f}" gain="2" scaled="{g}"/>`
//! struct Scale;
//! impl SyncAction for Scale {
//!     fn tick(&mut self, ctx: &mut TickCtx<'_>) -> TickResult {
//!         let (v, k): (f64, f64) = (ctx.get_input("value")?, ctx.get_input("gain")?);
//!         ctx.set_output("scaled", v * k)?;
//!         Ok(NodeStatus::Success)
//!     }
//! }
//!
//! pub fn register(registry: &mut Registry) -> Result<(), DuplicateNode> {
//!     let ports = vec![
//!         PortDef::input::<f64>("value"),
//!         PortDef::input::<f64>("gain").default("1"),
//!         PortDef::output::<f64>("scaled"),
//!     ];
//!     registry.register_sync("Scale", ports, |_| Ok(Scale))?.doc("multiplies a number");
//!     Ok(())
//! }
//!
//! hoist_engine::export_plugin!(register);
//! # let mut r = Registry::empty();
//! # register(&mut r).unwrap();
//! # assert!(r.contains("Scale"));
//! ```
//!
//! `skills/examples/example_skills/` is a complete one, with a tutorial in its README.
//!
//! ## Loading
//!
//! [`load_plugin`](plugin::load_plugin) opens a library and checks its header;
//! [`LoadedPlugin::register`](plugin::LoadedPlugin::register) (or
//! [`register_plugins`](plugin::register_plugins) for several) then moves its node types into a
//! registry, with the library's path as their `source` (shown by `hoist nodes`, and named in a
//! duplicate-ID error together with the first registrant).
//! [`expand_plugin_path`](plugin::expand_plugin_path) turns a `HOIST_PLUGIN_PATH` value into
//! library files. Every failure is a [`PluginError`](plugin::PluginError) whose message starts
//! with the file.
//!
//! Loaded libraries are **pinned**: they stay mapped until the process exits. Holding the
//! library in the registry and in each tree would cover node types and nodes, but not what else
//! points into a plugin's code: values its nodes left on a blackboard that the host keeps
//! (their drop glue and serialiser are plugin functions), threads it started, thread-local
//! destructors it registered. Unloading any of those is a crash, so nothing is unloaded
//! ([`load_plugin_unpinned`](plugin::load_plugin_unpinned) exists, with that contract, for
//! hosts that must).
//!
//! ## The handshake
//!
//! The library exports one symbol, [`ENTRY_SYMBOL`](plugin::ENTRY_SYMBOL)
//! (`hoist_plugin_entry`), an `extern "C" fn() -> *const
//! `[`PluginHeader`](plugin::PluginHeader). The host calls it first, reads only the
//! version-independent [`HeaderPrefix`](plugin::HeaderPrefix) (magic `HOISTPLG`,
//! [`PLUGIN_ABI_VERSION`](plugin::PLUGIN_ABI_VERSION), header size), and only if those are its
//! own reads the rest and compares, reporting every difference at once:
//!
//! | field | what it pins |
//! |---|---|
//! | `hoist_version` | hoist-engine's crate version (= hoist's workspace version) |
//! | `rustc_version` | `rustc -vV` of the compiler: release, commit hash, LLVM version |
//! | `target` | target triple |
//! | `build_flags` | debug assertions on/off (debug vs release profile); `panic = "unwind"` |
//! | `source_digest` | hash of hoist-engine's `Cargo.toml`, `build.rs` and `src/**` |
//! | `layout_fingerprint` | names, sizes, alignments of the [boundary types](plugin::fingerprint::boundary_types) |
//!
//! Only then does it call the header's `register` function. `type_identity` (the `TypeId`s of
//! the engine's types) is recorded as
//! [`PluginInfo::same_build`](plugin::PluginInfo::same_build) but not required; see below.
//!
//! ## What crosses the boundary, and why that is sound only after the handshake
//!
//! Rust has no stable ABI, and a plugin is not a C library: it is statically linked with its
//! own copy of the standard library and of hoist-engine, and host and plugin hand each other
//! ordinary Rust values — `Box<dyn Node>` (its vtable points into the plugin), the `&mut
//! TickCtx` a node ticks with (it points into the host's [`Tree`], which the plugin's copy of
//! the engine code reads and writes), the plugin's [`Registry`] with its factories,
//! [`PortDef`]s whose `&'static str`s live in the plugin, [`Value`]s, [`NodeError`]s,
//! `String`s. That is only sound when both sides lay out every one of these types identically
//! and their code agrees on what it means: the same compiler, the same hoist-engine sources,
//! the same dependency layouts, target and profile — exactly what the header establishes.
//! Without such a check, trait objects across a dylib boundary are unsound (Bevy removed its
//! dylib plugins for that reason, bevyengine/bevy#11969, #13080). The consequences, one by one:
//!
//! - **Allocation.** Each side frees what the other allocated (the plugin's boxed nodes and
//!   registry, error strings, values). Both must use the same global allocator: Rust's default,
//!   the system allocator. A plugin must not set `#[global_allocator]`, and a host that sets
//!   one must not load plugins. The handshake cannot check this; hoist sets none.
//! - **Panics.** A panic must not unwind out of an `extern "C"` function (it aborts), so the
//!   entry and registration functions catch theirs. And a panic can only be caught by the copy
//!   of the standard library that raised it — `catch_unwind` in the host aborts on a plugin's
//!   panic ("Rust cannot catch foreign exceptions"). So every node type from outside the engine
//!   is wrapped, where it is registered, in a guard compiled into the same binary
//!   (`guard.rs`) — the host's skills in the host's, a plugin's nodes in the plugin's —
//!   because either side may tick the other's nodes (a plugin decorator ticks host children).
//!   A panicking plugin skill becomes FAILURE with `panicked: <message>` as its reason, a
//!   panicking factory a load error, and the host keeps running. A plugin built with
//!   `panic = "abort"` is refused. Not guarded, so they must not panic: the engine's built-in
//!   nodes when a plugin's decorator or control ticks them (a panic there is an engine bug),
//!   the `Serialize`, `Deserialize` and `Drop` of a plugin's custom port types (the host calls
//!   them for traces and when a value is replaced) and the host's callbacks a plugin calls
//!   (clock, observers).
//! - **`TypeId`.** [`Resources`], custom port values and port type checks key on `TypeId`, and
//!   a `TypeId` is a hash of the type's path *and its crate's cargo metadata*: source, version,
//!   features, dependency graph, profile, compiler. A plugin built in its own cargo workspace
//!   gets other `TypeId`s even for identical sources (cargo hashes a path dependency's location
//!   relative to the workspace root). The lookups then fail cleanly — `b.resource::<Backend>()`
//!   says the host provided no such resource, a custom value written by the other side (a
//!   `json` one too) does not convert — never a wrong cast. For hoist-engine's own port types
//!   (script ports, Loop queues, statuses) the loader maps the plugin's `TypeId`s to the
//!   host's, so those work from any plugin. A plugin that uses host resources (the robot back
//!   end) or shares custom port types with linked-in skills must be built in the same cargo
//!   build as the host — a member of the hoist workspace, built by the same `cargo build`
//!   (`cargo build --release --workspace` makes `hoist` and `libhoist_skills.so` together).
//!   [`PluginInfo::same_build`](plugin::PluginInfo::same_build) says which kind a loaded plugin
//!   is; `tests/plugins.rs` shows both.
//! - **Per-copy state.** Each copy of std and hoist-engine has its own globals: a plugin's
//!   `static`s and thread-locals are its own, it has its own panic hook (which prints its
//!   panics to stderr) and its own stdout buffer (lines may interleave with the host's).
//!
//! Not checked: a dependency of hoist-engine at another version with the same sizes (the
//! plugin's lock file should match hoist's); unreleased edits to crates other than hoist-engine
//! (their `TypeId`s do not change) — rebuild plugins together with the host.

// Load errors are rare and end the load: their size does not matter.
#![allow(clippy::result_large_err)]

pub mod binding;
pub mod blackboard;
pub mod build_context;
pub mod builder;
pub mod clock;
mod conditions;
pub mod document;
pub mod draw;
pub mod error;
pub mod files;
mod guard;
pub mod inspector;
pub mod leaf;
pub mod loggers;
pub mod models;
pub mod node;
mod node_id;
mod node_kind;
pub mod nodes;
pub mod observer;
pub mod plugin;
pub mod port;
pub mod registry;
pub mod resources;
pub mod script;
mod state;
pub mod status;
pub mod substitution;
pub mod tree;
pub mod value;

pub use blackboard::{Blackboard, EntryId, ScopeId};
pub use build_context::BuildContext;
pub use builder::TreeBuilder;
pub use clock::{Clock, ManualClock, SystemClock};
pub use document::{Document, Format};
pub use error::{
    BtlogError, Diagnostic, Diagnostics, Location, NodeError, PortError, Pos, Problem, TreeError,
};
pub use files::TreeFiles;
pub use inspector::{Hooks, Inspector, TreeView};
pub use leaf::{Condition, StatefulAction, SyncAction};
pub use node::{Node, TickCtx, TickResult};
pub use node_id::NodeId;
pub use node_kind::NodeKind;
pub use observer::{Observer, Shared, TraceWriter, Transition, TransitionLog};
pub use port::{PortDef, PortDirection, ScriptCode};
pub use registry::{ChildCount, DuplicateNode, NodeManifest, Registry};
pub use resources::Resources;
pub use state::{Failure, SubtreeInstance};
pub use status::NodeStatus;
pub use substitution::{SubstitutionRules, TestNodeConfig};
pub use tree::{NodeView, Tree, status_view};
pub use value::{CustomPortType, PortType, PortValue, Queue, Value};
