//! Helpers shared by the commands: building the registry from the skill and plugin flags,
//! printing load problems.

use std::path::{Path, PathBuf};

use hoist_engine::plugin::{self, LoadedPlugin, PluginError};
use hoist_engine::{Diagnostics, Registry};

use crate::cli::PluginArgs;

/// Where the node types of a command come from, besides the engine's built-ins.
#[derive(Clone, Debug, Default)]
pub struct NodeSources {
    /// Register the crane skills linked into this binary (`hoist_skills::register`).
    pub builtin_skills: bool,
    /// Plugin libraries, in load order. Build it with [`NodeSources::from_args`].
    pub plugins: Vec<PathBuf>,
}

impl NodeSources {
    /// What a command's flags ask for: the linked-in crane skills unless
    /// `--no-builtin-skills`, and the plugins from `HOIST_PLUGIN_PATH`, then `scenario`'s
    /// `plugins:` list (paths already resolved against the scenario file), then `--plugin`.
    ///
    /// A scenario's entry loads only if the command line allows it (loading a plugin runs its
    /// code, and a scenario file must not be able to run code on its own): the same library
    /// given with `--plugin` or found through `HOIST_PLUGIN_PATH`, or one under an
    /// `--allow-plugin` path.
    pub fn from_args(args: &PluginArgs, scenario: &[PathBuf]) -> Result<Self, PluginError> {
        let mut plugins = plugin::plugin_path_from_env()?;
        let resolve = |p: &Path| p.canonicalize().unwrap_or_else(|_| p.to_owned());
        let allowed: Vec<PathBuf> = plugins
            .iter()
            .chain(&args.plugins)
            .chain(&args.allow_plugins)
            .map(|p| resolve(p))
            .collect();
        for p in scenario {
            let lib = resolve(p);
            if !allowed.iter().any(|a| lib.starts_with(a)) {
                return Err(PluginError::NotAllowed { path: p.clone() });
            }
        }
        plugins.extend(scenario.iter().cloned());
        plugins.extend(args.plugins.iter().cloned());
        Ok(NodeSources {
            builtin_skills: !args.no_builtin_skills,
            plugins,
        })
    }

    /// Build the registry: built-in nodes, then the crane skills, then every plugin in order
    /// (a file named twice is loaded once). Returns the loaded plugins too.
    pub fn registry(&self) -> Result<(Registry, Vec<LoadedPlugin>), PluginError> {
        let mut registry = Registry::new();
        if self.builtin_skills {
            registry.set_source("hoist-skills");
            hoist_skills::register(&mut registry).map_err(PluginError::Duplicate)?;
            registry.set_source("host");
        }
        let plugins = plugin::load_plugins(&self.plugins)?;
        plugin::register_plugins(&mut registry, &plugins)?;
        Ok((registry, plugins))
    }
}

/// The registry a command without a scenario builds trees with.
pub fn registry(args: &PluginArgs) -> Result<Registry, PluginError> {
    Ok(NodeSources::from_args(args, &[])?.registry()?.0)
}

/// Print every diagnostic on stderr, one a line, then a count.
pub fn print_diagnostics(d: &Diagnostics) {
    for x in d.iter() {
        eprintln!("{x}");
    }
    let n = d.len();
    eprintln!("{n} problem{}", if n == 1 { "" } else { "s" });
}

/// The `--jobs` value: as given, else the number of cores; 0 is a problem (`None`).
pub fn jobs(flag: Option<usize>) -> Option<usize> {
    let n = flag.unwrap_or_else(|| {
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    });
    (n > 0).then_some(n)
}
