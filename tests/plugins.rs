//! Skill plugins: real shared libraries built by these tests (the example plugin in
//! `skills/examples/example_skills/`, the test plugins in `tests/plugins/`, and
//! `libhoist_skills.so`), loaded through the CLI and in-process — the handshake and every way a
//! load can fail, panicking skills, duplicate IDs, `HOIST_PLUGIN_PATH`, linked-in vs plugin
//! skills giving the same results, and why `TypeId` lookups need the same build.
//!
//! The first test that needs a plugin builds them all with cargo, once per test run, into
//! `target/plugin-tests/` (debug libraries for a debug test build: the profiles must match).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, Mutex, OnceLock};

use hoist::commands::tick;
use hoist_engine::models::models_json;
use hoist_engine::plugin::{self, PluginError};
use hoist_engine::{
    Format, ManualClock, NodeStatus, Registry, Resources, TraceWriter, TreeBuilder, TreeFiles,
};

use crate::support::{hoist, repo};

// The same sources the plugins are built from, compiled into this test binary: the
// "linked-in" side of the comparisons.
#[path = "../skills/examples/example_skills/src/moving_average.rs"]
mod moving_average;
#[path = "plugins/src/needs_clock.rs"]
mod needs_clock;
#[path = "../skills/examples/example_skills/src/wait_until.rs"]
mod wait_until;

/// The built plugin libraries.
struct Built {
    example: PathBuf,
    /// `target/plugin-tests/<profile>/examples`, holding `lib<name>.so` per test plugin.
    test_dir: PathBuf,
}

fn built() -> &'static Built {
    static BUILT: OnceLock<Built> = OnceLock::new();
    BUILT.get_or_init(|| {
        let target = repo().join("target/plugin-tests");
        let release = !cfg!(debug_assertions);
        for manifest in [
            "skills/examples/example_skills/Cargo.toml",
            "tests/plugins/Cargo.toml",
        ] {
            let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
            let mut cmd = Command::new(cargo);
            cmd.current_dir(repo())
                .args(["build", "--quiet", "--manifest-path", manifest])
                .arg("--target-dir")
                .arg(&target);
            if manifest.starts_with("tests/") {
                cmd.arg("--examples");
            }
            if release {
                cmd.arg("--release");
            }
            let out = cmd.output().expect("run cargo");
            assert!(
                out.status.success(),
                "building {manifest} failed:\n{}",
                String::from_utf8_lossy(&out.stderr)
            );
        }
        let dir = target.join(if release { "release" } else { "debug" });
        Built {
            example: dir.join(lib_name("hoist_example_skills")),
            test_dir: dir.join("examples"),
        }
    })
}

fn lib_name(stem: &str) -> String {
    format!(
        "{}{stem}{}",
        std::env::consts::DLL_PREFIX,
        std::env::consts::DLL_SUFFIX
    )
}

fn example() -> &'static Path {
    &built().example
}

fn test_plugin(name: &str) -> PathBuf {
    built().test_dir.join(lib_name(name))
}

/// `libhoist_skills.so` as cargo built it next to the hoist binary under test (a dependency's
/// library stays in `deps/`): the same build, so the comparison holds once skills exist.
fn skills_plugin() -> PathBuf {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_hoist"));
    let p = bin
        .parent()
        .expect("the binary's directory")
        .join("deps")
        .join(lib_name("hoist_skills"));
    assert!(p.is_file(), "{} was not built", p.display());
    p
}

fn s(p: &Path) -> &str {
    p.to_str().expect("UTF-8 path")
}

/// Run `hoist` with extra environment variables.
fn hoist_env(args: &[&str], env: &[(&str, &str)]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_hoist"))
        .args(args)
        .env_remove(plugin::PLUGIN_PATH_VAR)
        .envs(env.iter().copied())
        .current_dir(repo())
        .output()
        .expect("run hoist");
    let v = |b: &[u8]| String::from_utf8_lossy(b).into_owned();
    (
        out.status.code().unwrap_or(-1),
        v(&out.stdout),
        v(&out.stderr),
    )
}

fn demo_tree() -> PathBuf {
    repo().join("skills/examples/example_skills/trees/demo.xml")
}

/// A `Write` the test keeps a handle to while the tree owns the trace writer.
#[derive(Clone, Default)]
struct SharedBuf(Arc<Mutex<Vec<u8>>>);

impl Write for SharedBuf {
    fn write(&mut self, b: &[u8]) -> std::io::Result<usize> {
        self.0.lock().unwrap().extend_from_slice(b);
        Ok(b.len())
    }
    fn flush(&mut self) -> std::io::Result<()> {
        Ok(())
    }
}

/// Tick `tree` as `hoist tick` does; the printed result and the JSON-lines trace.
fn tick_with_trace(registry: &Registry, tree: &Path) -> (String, String) {
    let mut t = tick::build(registry, tree, None).expect("the tree builds");
    let buf = SharedBuf::default();
    t.add_observer(Box::new(TraceWriter::new(buf.clone())));
    let run = tick::tick(&mut t, 1000);
    let text = String::from_utf8(buf.0.lock().unwrap().clone()).expect("UTF-8");
    (tick::format(&run), text)
}

fn with_plugins(paths: &[&Path]) -> Result<Registry, PluginError> {
    let mut r = Registry::new();
    let paths: Vec<PathBuf> = paths.iter().map(|p| p.to_path_buf()).collect();
    plugin::register_plugins(&mut r, &plugin::load_plugins(&paths)?)?;
    Ok(r)
}

/// `models_json` with each node's `source` blanked (it names where a node came from).
fn models_without_source(r: &Registry) -> serde_json::Value {
    let mut v = models_json(r);
    for n in v["nodes"].as_array_mut().expect("nodes") {
        n["source"] = serde_json::Value::Null;
    }
    v
}

#[test]
fn the_example_plugin_runs_its_demo_tree() {
    let (code, out, err) = hoist(&["tick", s(&demo_tree()), "--plugin", s(example())]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
    // WaitUntil saw `ready` on the tick the sensor raised it (50 ms); MovingAverage of
    // 40, 50, 60 N; the second WaitUntil timed out and the Fallback took the other branch.
    assert_eq!(
        v["blackboard"],
        serde_json::json!({"force_avg_n": 50.0, "force_n": 60.0, "i": 6, "ready": 1,
                           "samples": 3, "timed_out": 1, "waited_msec": 50})
    );
    assert_eq!(
        v["statuses"].as_array().and_then(|a| a.last()),
        Some(&"SUCCESS".into())
    );
}

#[test]
fn the_example_plugin_behaves_like_the_same_skills_linked_in() {
    let mut linked = Registry::new();
    wait_until::register(&mut linked).unwrap();
    moving_average::register(&mut linked).unwrap();
    let plugged = with_plugins(&[example()]).expect("the example loads");

    // Same models (ports, kinds, docs, long-running flags)...
    assert_eq!(
        models_without_source(&linked),
        models_without_source(&plugged)
    );
    let source = plugged.get("WaitUntil").expect("registered").source.clone();
    assert_eq!(source, example().display().to_string());

    // ...the same tick output and the same trace, transition for transition, including the
    // timeout's failure reason.
    let (out_linked, trace_linked) = tick_with_trace(&linked, &demo_tree());
    let (out_plugged, trace_plugged) = tick_with_trace(&plugged, &demo_tree());
    assert_eq!(out_linked, out_plugged);
    assert_eq!(trace_linked, trace_plugged);
    assert!(
        trace_plugged
            .contains(r#""reason":"timed out after 30 ms waiting for `force_avg_n > 100`""#),
        "{trace_plugged}"
    );
    // And the CLI prints what the linked-in skills give.
    let (code, cli, err) = hoist(&["tick", s(&demo_tree()), "--plugin", s(example())]);
    assert_eq!(code, 0, "{err}");
    assert_eq!(cli.trim(), out_linked);
}

#[test]
fn a_separately_built_plugin_gets_the_hosts_script_ports() {
    // The example is built in its own cargo workspace, so its hoist-engine has other TypeIds:
    // without the loader's mapping, `condition` would not be recognised as a script port and
    // WaitUntil could not be built.
    let p = plugin::load_plugin(example()).expect("loads");
    assert!(!p.info().same_build);
    let r = with_plugins(&[example()]).expect("registers");
    let port = r
        .get("WaitUntil")
        .unwrap()
        .port("condition")
        .unwrap()
        .clone();
    assert_eq!(
        port.ty.id,
        std::any::TypeId::of::<hoist_engine::ScriptCode>()
    );
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <WaitUntil condition="x := 1; x == 1"/></BehaviorTree></root>"#;
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let mut tree = TreeBuilder::new(&r).build(&files).expect("builds");
    assert_eq!(tree.tick_once(), NodeStatus::Success);
    // A script syntax error is a load error with its position, as for built-in script ports.
    let bad = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <WaitUntil condition="x == "/></BehaviorTree></root>"#;
    let files = TreeFiles::from_text(bad, "bad.xml".as_ref(), Format::Xml).unwrap();
    let Err(err) = TreeBuilder::new(&r).build(&files) else {
        panic!("a script syntax error was accepted")
    };
    let err = err.to_string();
    assert!(
        err.contains("bad.xml:2:") && err.contains("script"),
        "{err}"
    );
}

#[test]
fn crane_skills_from_the_plugin_equal_the_linked_in_ones() {
    let lib = skills_plugin();
    let nodes = |args: &[&str]| {
        let (code, out, err) = hoist(args);
        assert_eq!(code, 0, "{err}");
        let mut v: serde_json::Value = serde_json::from_str(&out).expect("JSON");
        for n in v["nodes"].as_array_mut().unwrap() {
            let src = n["source"].as_str().unwrap().to_string();
            assert!(
                src == "built-in" || src == "hoist-skills" || src == s(&lib),
                "{src}"
            );
            n["source"] = (src == "built-in").into();
        }
        v["nodes"].take()
    };
    let linked = nodes(&["nodes", "--format", "json"]);
    let plugged = nodes(&[
        "nodes",
        "--format",
        "json",
        "--no-builtin-skills",
        "--plugin",
        s(&lib),
    ]);
    assert_eq!(linked, plugged);
    // Without the plugin, `--no-builtin-skills` leaves only the engine's nodes.
    let bare = nodes(&["nodes", "--format", "json", "--no-builtin-skills"]);
    let all_builtin = bare.as_array().unwrap().iter().all(|n| n["source"] == true);
    assert!(all_builtin);

    // Every shipped tree ticks the same both ways (statuses, blackboard, errors, exit code).
    let mut trees: Vec<PathBuf> = std::fs::read_dir(repo().join("trees"))
        .expect("trees/")
        .map(|e| e.expect("entry").path())
        .filter(|p| matches!(p.extension().and_then(|e| e.to_str()), Some("xml" | "yaml")))
        .collect();
    trees.sort();
    assert!(!trees.is_empty());
    let dir = tempfile::tempdir().unwrap();
    let report = |extra: &[&str]| {
        let file = dir.path().join("report.json");
        // A tree of skills that move the simulated arm and the rope: the report's physics
        // (tilt, forces, sim time, ticks) must come out the same from either library.
        let mut args = vec![
            "run",
            "trees/basic_pull.xml",
            "--quiet",
            "--report",
            s(&file),
        ];
        args.extend_from_slice(extra);
        let (code, _, err) = hoist(&args);
        assert_eq!(code, 0, "{err}");
        let mut v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(&file).unwrap()).unwrap();
        // Wall-clock measurements differ between any two runs.
        let summary = v["summary"].as_object_mut().expect("summary");
        for k in ["wall_time_s", "planning_time_s"] {
            summary.remove(k);
        }
        // The summary's wall time too (the report keeps it there).
        v["summary"].as_object_mut().unwrap().remove("wall_time_s");
        v
    };
    assert_eq!(
        report(&[]),
        report(&["--no-builtin-skills", "--plugin", s(&lib)])
    );
    for t in &trees {
        let a = hoist(&["tick", s(t), "--ticks", "300"]);
        let b = hoist(&[
            "tick",
            s(t),
            "--ticks",
            "300",
            "--no-builtin-skills",
            "--plugin",
            s(&lib),
        ]);
        assert_eq!(a, b, "{}", t.display());
    }
}

#[test]
fn a_panicking_plugin_skill_fails_and_the_host_keeps_running() {
    let r = with_plugins(&[&test_plugin("good")]).expect("loads");
    // Three panics in a row, each one a FAILURE the Inverter turns into SUCCESS.
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence>
        <Repeat num_cycles="3"><Inverter><Explode/></Inverter></Repeat>
        <Script code="after := 1"/></Sequence></BehaviorTree></root>"#;
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let mut tree = TreeBuilder::new(&r).build(&files).expect("builds");
    let buf = SharedBuf::default();
    tree.add_observer(Box::new(TraceWriter::new(buf.clone())));
    assert_eq!(tree.tick_once(), NodeStatus::Success);
    assert_eq!(tree.get("after").and_then(|v| v.as_f64()), Some(1.0));
    let trace = String::from_utf8(buf.0.lock().unwrap().clone()).unwrap();
    let failures = trace
        .lines()
        .filter(|l| l.contains(r#""to":"FAILURE","reason":"panicked: the skill blew up""#))
        .count();
    assert_eq!(failures, 3, "{trace}");

    // Through the CLI: exit 1 (the task failed), not an abort; trace and report name it.
    let dir = tempfile::tempdir().unwrap();
    let tree_file = dir.path().join("explode.xml");
    std::fs::write(
        &tree_file,
        r#"<root BTCPP_format="4"><BehaviorTree ID="T"><Sequence><Explode/></Sequence></BehaviorTree></root>"#,
    )
    .unwrap();
    let (trace_file, report_file) = (dir.path().join("t.jsonl"), dir.path().join("r.json"));
    let (code, _, err) = hoist(&[
        "run",
        s(&tree_file),
        "--quiet",
        "--plugin",
        s(&test_plugin("good")),
        "--trace",
        s(&trace_file),
        "--report",
        s(&report_file),
    ]);
    assert_eq!(code, 1, "{err}");
    let report: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&report_file).unwrap()).unwrap();
    assert_eq!(report["failure"]["reason"], "panicked: the skill blew up");
    assert_eq!(report["failure"]["node"], "Explode::2");
    let trace = std::fs::read_to_string(&trace_file).unwrap();
    assert!(trace.contains(r#""node":"Explode::2","id":"Explode","from":"IDLE","to":"FAILURE","reason":"panicked: the skill blew up""#), "{trace}");
}

#[test]
fn a_host_skill_that_panics_under_a_plugin_decorator_fails_too() {
    // PassThrough's code — the plugin's copy of the engine — ticks the host's node. The
    // host's panic can only be caught by the host's std, so the guard must be the host's own
    // (registered with the node), not one in the caller's tick loop.
    let mut r = with_plugins(&[&test_plugin("good")]).expect("loads");
    r.register_sync("HostExplode", Vec::new(), |_| Ok(HostExplode))
        .unwrap();
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T"><Fallback>
        <PassThrough><HostExplode/></PassThrough>
        <PassThrough><Script code="after := 1"/></PassThrough>
        </Fallback></BehaviorTree></root>"#;
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let mut tree = TreeBuilder::new(&r).build(&files).expect("builds");
    assert_eq!(tree.tick_once(), NodeStatus::Success);
    assert_eq!(tree.get("after").and_then(|v| v.as_f64()), Some(1.0));
    let errors = tree.last_tick_errors();
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert_eq!(errors[0].reason, "panicked: the host skill blew up");
}

struct HostExplode;

impl hoist_engine::SyncAction for HostExplode {
    fn tick(&mut self, _ctx: &mut hoist_engine::TickCtx<'_>) -> hoist_engine::TickResult {
        panic!("the host skill blew up")
    }
}

#[test]
fn a_panicking_plugin_factory_is_a_load_error() {
    let (code, _, err) = hoist(&[
        "validate",
        "tests/fixtures/plugins/explode_on_build.xml",
        "--plugin",
        s(&test_plugin("good")),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("tests/fixtures/plugins/explode_on_build.xml:4:5: ExplodeOnBuild: panicked: the factory blew up"),
        "{err}"
    );
}

/// `hoist validate trees/hello.xml --plugin LIB` fails with exit 2 and this message.
fn refused(lib: &Path, message: &str) {
    let (code, out, err) = hoist(&["validate", "trees/hello.xml", "--plugin", s(lib)]);
    assert_eq!(code, 2, "{out}{err}");
    let expected = format!("error: {}: {message}", lib.display());
    assert!(err.contains(&expected), "expected\n{expected}\ngot\n{err}");
}

#[test]
fn a_missing_file_is_refused() {
    refused(&repo().join("target/no/such/libplugin.so"), "no such file");
}

#[test]
fn a_library_without_the_entry_symbol_is_refused() {
    let why = "not a hoist plugin: it exports no `hoist_plugin_entry` symbol";
    refused(&test_plugin("no_entry"), why);
    // A system library, where there is one at a usual place.
    for libm in [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/usr/lib/x86_64-linux-gnu/libm.so.6",
    ] {
        if Path::new(libm).is_file() {
            refused(Path::new(libm), why);
            return;
        }
    }
}

#[test]
fn a_file_that_is_not_a_library_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let text = dir.path().join("libnotes.so");
    let notes = "these are notes, not a shared library\n".repeat(10);
    std::fs::write(&text, notes).unwrap();
    refused(
        &text,
        "cannot be loaded as a shared library: invalid ELF header",
    );
    let empty = dir.path().join("libempty.so");
    std::fs::write(&empty, "").unwrap();
    refused(
        &empty,
        "cannot be loaded as a shared library: file too short",
    );
    refused(dir.path(), "is a directory, not a plugin library");
}

#[test]
fn headers_that_do_not_match_this_hoist_are_refused() {
    refused(
        &test_plugin("bad_magic"),
        "not a hoist plugin: `hoist_plugin_entry` did not return a hoist plugin header (bad magic)",
    );
    let size = std::mem::size_of::<plugin::PluginHeader>();
    refused(
        &test_plugin("bad_abi"),
        &format!(
            "plugin ABI version 99 (header of {size} bytes), but this hoist loads version 1 \
             ({size} bytes): rebuild the plugin against this hoist"
        ),
    );
    let version = env!("CARGO_PKG_VERSION");
    refused(
        &test_plugin("bad_version"),
        &format!(
            "built differently from this hoist (hoist version: the plugin has 0.0.1, this hoist \
             has {version}); rebuild the plugin"
        ),
    );
    refused(
        &test_plugin("bad_layout"),
        "built differently from this hoist (layout of the shared types (fingerprint): the plugin has ",
    );
    let (this, other) = if cfg!(debug_assertions) {
        ("a debug build", "a release build")
    } else {
        ("a release build", "a debug build")
    };
    refused(
        &test_plugin("other_profile"),
        &format!(
            "built differently from this hoist (profile: the plugin has {other} (debug assertions o"
        ),
    );
    let (_, _, err) = hoist(&["nodes", "--plugin", s(&test_plugin("other_profile"))]);
    assert!(err.contains(&format!("this hoist has {this}")), "{err}");
}

#[test]
fn a_panicking_registration_is_refused() {
    refused(
        &test_plugin("register_panics"),
        "registering its nodes failed: panicked: registration exploded",
    );
}

#[test]
fn two_plugins_registering_one_id_are_refused_naming_both() {
    let (good, ex) = (test_plugin("good"), example().to_path_buf());
    for (first, second) in [(&ex, &good), (&good, &ex)] {
        let (code, _, err) = hoist(&[
            "validate",
            "trees/hello.xml",
            "--plugin",
            s(first),
            "--plugin",
            s(second),
        ]);
        assert_eq!(code, 2);
        let expected = format!(
            "error: node ID \"WaitUntil\" is registered twice: by {} and by {}",
            first.display(),
            second.display()
        );
        assert!(err.contains(&expected), "{err}");
    }
    // And nothing of the second plugin is registered.
    let mut r = Registry::new();
    plugin::load_plugin(&ex).unwrap().register(&mut r).unwrap();
    let err = plugin::load_plugin(&good)
        .unwrap()
        .register(&mut r)
        .unwrap_err();
    assert!(matches!(err, PluginError::Duplicate(_)));
    assert!(!r.contains("Explode"));
}

#[test]
fn a_plugin_loads_once_and_registers_into_every_registry() {
    let relative = example().strip_prefix(repo()).unwrap().to_path_buf();
    let absolute = example().to_path_buf();
    // The test binary runs in the package root, so both spellings name one file.
    let both = plugin::load_plugins(&[relative, absolute]).expect("loads");
    assert_eq!(both.len(), 1);
    for _ in 0..2 {
        let mut r = Registry::new();
        let ids = both[0].register(&mut r).expect("registers");
        assert_eq!(ids, ["MovingAverage", "WaitUntil"]);
        assert!(r.get("MovingAverage").unwrap().port("window").is_some());
    }
}

#[test]
fn hoist_plugin_path_lists_libraries_and_directories() {
    let dir = tempfile::tempdir().unwrap();
    let libs = dir.path().join("libs");
    std::fs::create_dir(&libs).unwrap();
    std::fs::copy(test_plugin("good"), libs.join(lib_name("b_good"))).unwrap();
    std::fs::write(libs.join("README.txt"), "not a library, and not loaded").unwrap();
    std::fs::create_dir(libs.join("nested.so")).unwrap(); // a directory: skipped

    // Entries in order: a file, an empty entry, a directory of libraries.
    let value = format!("{}::{}", example().display(), libs.display());
    let paths = plugin::expand_plugin_path(value.as_ref()).unwrap();
    assert_eq!(
        paths,
        [example().to_path_buf(), libs.join(lib_name("b_good"))]
    );

    // The CLI loads them first; the example and the test plugin both register WaitUntil.
    let (code, _, err) = hoist_env(&["nodes"], &[(plugin::PLUGIN_PATH_VAR, &value)]);
    assert_eq!(code, 2);
    assert!(
        err.contains("node ID \"WaitUntil\" is registered twice"),
        "{err}"
    );
    // A plugin named both in the variable and with --plugin is loaded once.
    let value = example().display().to_string();
    let (code, out, err) = hoist_env(
        &["tick", s(&demo_tree()), "--plugin", s(example())],
        &[(plugin::PLUGIN_PATH_VAR, &value)],
    );
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("\"waited_msec\": 50"), "{out}");
    // A missing entry is an error naming the variable and the entry.
    let (code, _, err) = hoist_env(&["nodes"], &[(plugin::PLUGIN_PATH_VAR, "/no/such/dir")]);
    assert_eq!(code, 2);
    assert!(
        err.contains("error: HOIST_PLUGIN_PATH entry \"/no/such/dir\": no such file or directory"),
        "{err}"
    );
}

#[test]
fn typeid_lookups_need_the_same_build() {
    // The host provides a ManualClock resource; NeedsClock asks for it by TypeId.
    let clock = Arc::new(ManualClock::new());
    clock.advance(std::time::Duration::from_millis(1234));
    let mut resources = Resources::new();
    resources.insert(clock.clone());
    let xml = r#"<root BTCPP_format="4"><BehaviorTree ID="T">
        <NeedsClock now_msec="{t}"/></BehaviorTree></root>"#;
    let files = TreeFiles::from_text(xml, "t.xml".as_ref(), Format::Xml).unwrap();
    let build = |r: &Registry| {
        TreeBuilder::new(r)
            .resources(resources.clone())
            .clock(clock.clone())
            .build(&files)
    };

    // Compiled into this binary: its ManualClock is the host's type, and the lookup works.
    let mut linked = Registry::new();
    needs_clock::register(&mut linked).unwrap();
    let mut tree = build(&linked).expect("builds");
    assert_eq!(tree.tick_once(), NodeStatus::Success);
    assert_eq!(tree.get("t").and_then(|v| v.as_f64()), Some(1234.0));

    // The same source as a plugin built in its own cargo workspace: same layout (the
    // handshake passed), but hoist-engine's cargo metadata differs, so its
    // TypeId::of::<ManualClock>() is another value and the lookup finds nothing — a clean
    // error, never a wrong cast.
    let p = plugin::load_plugin(&test_plugin("good")).unwrap();
    assert!(!p.info().same_build);
    let mut plugged = Registry::new();
    p.register(&mut plugged).unwrap();
    let Err(err) = build(&plugged) else {
        panic!("a plugin's ManualClock lookup found the host's")
    };
    let err = err.to_string();
    assert!(
        err.contains(
            "NeedsClock: the host did not provide the resource hoist_engine::clock::ManualClock \
             (if it does provide one: this plugin comes from another cargo build than hoist, so \
             its types have other TypeIds"
        ),
        "{err}"
    );
}

#[test]
fn plugin_lock_files_pin_the_workspace_versions() {
    // The plugins' hoist-engine dependencies must be the versions hoist is built with (the
    // layout fingerprint cannot see every difference). After `cargo update`, copy Cargo.lock
    // into each plugin directory and run `cargo build` there.
    let versions = |path: &str| -> Vec<(String, String)> {
        let text = std::fs::read_to_string(repo().join(path)).expect(path);
        let mut out = Vec::new();
        let mut name = None;
        for line in text.lines() {
            if let Some(n) = line.strip_prefix("name = ") {
                name = Some(n.trim_matches('"').to_string());
            } else if let (Some(v), Some(n)) = (line.strip_prefix("version = "), name.take()) {
                out.push((n, v.trim_matches('"').to_string()));
            }
        }
        out
    };
    let workspace = versions("Cargo.lock");
    for lock in [
        "skills/examples/example_skills/Cargo.lock",
        "tests/plugins/Cargo.lock",
    ] {
        for (name, version) in versions(lock) {
            if name.starts_with("hoist-") {
                continue;
            }
            assert!(
                workspace.contains(&(name.clone(), version.clone())),
                "{lock}: {name} {version} is not the version in Cargo.lock"
            );
        }
    }
}

#[test]
fn node_models_show_plugin_nodes_the_same_in_every_format() {
    let nodes = |fmt: &str| {
        let (code, out, err) = hoist(&["nodes", "--format", fmt, "--plugin", s(example())]);
        assert_eq!(code, 0, "{err}");
        out
    };
    let xml = nodes("groot");
    let json: serde_json::Value = serde_json::from_str(&nodes("json")).unwrap();

    // The TreeNodesModel says what the JSON says, node for node, port for port.
    let doc = roxmltree::Document::parse(&xml).expect("well-formed XML");
    let model = doc
        .root_element()
        .children()
        .find(|n| n.has_tag_name("TreeNodesModel"))
        .expect("TreeNodesModel");
    let elements: Vec<_> = model.children().filter(|n| n.is_element()).collect();
    let listed = json["nodes"].as_array().unwrap();
    assert_eq!(elements.len(), listed.len());
    for (el, n) in elements.iter().zip(listed) {
        assert_eq!(el.tag_name().name(), n["kind"], "{n}");
        assert_eq!(el.attribute("ID"), n["id"].as_str());
        let ports: Vec<serde_json::Value> = el
            .children()
            .filter(|c| c.tag_name().name().ends_with("_port"))
            .map(|c| {
                serde_json::json!({
                    "direction": match c.tag_name().name() {
                        "input_port" => "in", "output_port" => "out", _ => "inout" },
                    "name": c.attribute("name"),
                    "type": c.attribute("type"),
                    "default": c.attribute("default"),
                    "description": c.text().unwrap_or(""),
                })
            })
            .collect();
        let expected: Vec<serde_json::Value> = n["ports"]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| {
                // What the XML has no place for.
                let mut p = p.clone();
                for k in ["required", "json_type", "allowed"] {
                    p.as_object_mut().unwrap().remove(k);
                }
                p
            })
            .collect();
        assert_eq!(ports, expected, "{}", n["id"]);
        let meta: Vec<(String, String)> = el
            .descendants()
            .filter(|c| c.has_tag_name("Metadata"))
            .flat_map(|c| {
                c.attributes()
                    .map(|a| (a.name().to_string(), a.value().to_string()))
            })
            .collect();
        let mut want = vec![("long_running".to_string(), n["long_running"].to_string())];
        if n["description"] != "" {
            want.insert(
                0,
                (
                    "description".into(),
                    n["description"].as_str().unwrap().into(),
                ),
            );
        }
        assert_eq!(meta, want, "{}", n["id"]);
    }
    // Besides the models, what the plugin's header said about its build.
    let info = &json["plugins"][0];
    assert_eq!(info["path"], s(example()));
    assert_eq!(info["hoist_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(info["debug_build"], cfg!(debug_assertions));
    assert_eq!(info["same_build"], false);
    let wait = listed.iter().find(|n| n["id"] == "WaitUntil").unwrap();
    assert_eq!(wait["long_running"], true);
    assert_eq!(wait["source"], s(example()));
    assert!(xml.contains(r#"<input_port name="timeout_msec" type="unsigned long" default="0">"#));

    // Our own reader takes the model back (a tree file may carry it, as Groot2 writes them).
    let model_text = &xml[xml.find("<TreeNodesModel>").unwrap()..xml.find("</root>").unwrap()];
    let file = format!(
        r#"<root BTCPP_format="4"><BehaviorTree ID="T"><AlwaysSuccess/></BehaviorTree>{model_text}</root>"#
    );
    TreeFiles::from_text(&file, "with_model.xml".as_ref(), Format::Xml).expect("reads");

    // The YAML schema: WaitUntil needs its condition (so it cannot be written bare), has a
    // typed timeout with its default, and takes no children.
    let schema: serde_json::Value = serde_json::from_str(&nodes("yaml-schema")).unwrap();
    let bare = schema["$defs"]["node"]["then"]["enum"].as_array().unwrap();
    assert!(bare.contains(&"AlwaysSuccess".into()) && !bare.contains(&"WaitUntil".into()));
    let wait = &schema["$defs"]["node.WaitUntil"];
    assert_eq!(
        schema["$defs"]["node"]["else"]["properties"]["WaitUntil"]["$ref"],
        "#/$defs/node.WaitUntil"
    );
    assert_eq!(
        wait["type"],
        serde_json::json!(["object"]),
        "only the mapping form: {wait}"
    );
    assert_eq!(wait["required"], serde_json::json!(["condition"]));
    let timeout = &wait["properties"]["timeout_msec"];
    assert_eq!(timeout["default"], "0");
    assert_eq!(timeout["type"], serde_json::json!(["integer", "string"]));
    assert!(wait["properties"].get("children").is_none());
}

#[test]
fn the_example_plugins_own_tests_pass() {
    // The tutorial tells users to test skills in-process; keep its tests honest.
    built();
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let out = Command::new(cargo)
        .current_dir(repo())
        .args([
            "test",
            "--quiet",
            "--manifest-path",
            "skills/examples/example_skills/Cargo.toml",
            "--target-dir",
            "target/plugin-tests",
        ])
        .output()
        .expect("run cargo");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && text.contains("2 passed"),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
