//! Command-line definition of `hoist` (SPEC §7): what it accepts, nothing of what it does
//! (`main.rs` hands each command to its module in `commands/`).

use std::path::PathBuf;

use clap::{Args, Parser, Subcommand, ValueEnum};

/// What every command reads from the environment (shown under `--help`).
pub const ENVIRONMENT_HELP: &str = "\
Environment:
  HOIST_LOG          diagnostics of the skills and planners on stderr, as a tracing filter
                     (HOIST_LOG=debug, HOIST_LOG=hoist_skills=debug)
  HOIST_PLUGIN_PATH  skill plugins loaded before --plugin: a ':'-separated list of libraries
                     and directories (every *.so directly in a directory, in name order)

A TREE or scenario FILE given as '-' is read from standard input.
Exit status: 0 success, 1 a task or test failed, 2 bad input.";

#[derive(Debug, Parser)]
#[command(
    name = "hoist",
    version,
    about = "Behaviour trees for robots; a dual-arm UR3e that flips heavy plates with crane pulley blocks",
    after_help = ENVIRONMENT_HELP
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Debug, Subcommand)]
pub enum Command {
    /// Run a tree on the simulator (default) or the real robot.
    Run(RunArgs),
    /// Load and validate trees; report every problem with FILE:LINE:COL.
    Validate(ValidateArgs),
    /// Tick a tree with no robot and print the statuses and the root blackboard as JSON.
    Tick(TickArgs),
    /// Print the node models of everything registered.
    Nodes(NodesArgs),
    /// Convert a tree between XML and YAML.
    Convert(ConvertArgs),
    /// Draw a tree as Graphviz DOT, Mermaid or SVG.
    Draw(DrawArgs),
    /// Show a recorded .btlog (hoist's or BT.CPP's) in the terminal: statuses over time.
    Replay(ReplayArgs),
    /// Run scenario tests (scenario files with an `expect:` section).
    Test(TestArgs),
    /// Benchmarks from the command line.
    Bench(BenchArgs),
    /// Inverse kinematics: JSON lines of poses in, JSON lines of all solutions out.
    Ik(IkArgs),
    /// The paper's experiments.
    Experiment(ExperimentArgs),
    /// Real UR3e tools.
    Ur3e(Ur3eArgs),
    /// Scenario files: `show` prints one resolved, every default filled in.
    Scenario(ScenarioArgs),
    /// Print the JSON Schema of scenario files, robot files or YAML trees (for editors).
    Schema(SchemaArgs),
    /// Print a shell completion script.
    Completions(CompletionsArgs),
    /// Print the man page (roff), or write one page per command into a directory.
    Man(ManArgs),
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SchemaKind {
    /// Scenario files (scenarios/*.yaml).
    Scenario,
    /// Robot files (`--robot` of `hoist run --backend ur3e`).
    Robot,
    /// YAML trees, for the registered nodes (built-ins, the crane skills, plugins).
    Tree,
}

#[derive(Debug, Args)]
pub struct SchemaArgs {
    #[arg(value_enum)]
    pub what: SchemaKind,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// bash, elvish, fish, powershell or zsh.
    #[arg(value_enum)]
    pub shell: clap_complete::Shell,
}

#[derive(Debug, Args)]
pub struct ManArgs {
    /// Write hoist.1 and one hoist-COMMAND.1 per command into this directory instead.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
}

#[derive(Debug, Args)]
pub struct ScenarioArgs {
    #[command(subcommand)]
    pub what: ScenarioCommand,
}

#[derive(Debug, Subcommand)]
pub enum ScenarioCommand {
    /// Print the scenario as the run will use it: every default filled in, in the file's
    /// units (mm, deg, kg, N, s). Exit 2 with every problem of the file if it does not load.
    Show {
        /// The scenario file (`-`: standard input).
        file: PathBuf,
        /// Override a scenario value first, e.g. `planner.threshold_deg=55`; repeatable.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
}

/// Where plugins come from, shared by every command that builds a registry.
///
/// Plugins load in this order: the `HOIST_PLUGIN_PATH` variable, a scenario's `plugins:`
/// list, then `--plugin`. The variable is a `:`-separated list of library files and
/// directories (every `*.so` directly in a directory is loaded, in name order).
#[derive(Debug, Args, Clone, Default)]
pub struct PluginArgs {
    /// Load a skill plugin (a shared library built with hoist_engine::export_plugin!);
    /// repeatable. Also: HOIST_PLUGIN_PATH, a `:`-separated list of libraries and directories
    /// of `*.so`, loaded first.
    #[arg(long = "plugin", value_name = "LIB")]
    pub plugins: Vec<PathBuf>,
    /// Let a scenario's `plugins:` list load the libraries at PATH (a library, or a directory
    /// and everything under it); repeatable. Loading a plugin runs its code, so a scenario may
    /// load only what the command line allows: this, `--plugin` or `HOIST_PLUGIN_PATH`.
    #[arg(long = "allow-plugin", value_name = "PATH")]
    pub allow_plugins: Vec<PathBuf>,
    /// Do not register the crane skills linked into hoist; take them from a plugin instead
    /// (`--plugin target/release/libhoist_skills.so`).
    #[arg(long)]
    pub no_builtin_skills: bool,
    /// Let a tree's `<include>`s read files under DIR too; repeatable. Without it an include
    /// must lie inside the including tree's directory (symbolic links followed).
    #[arg(long = "allow-path", value_name = "DIR")]
    pub allow_paths: Vec<PathBuf>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum BackendKind {
    Sim,
    Ur3e,
}

#[derive(Debug, Args)]
pub struct RunArgs {
    /// The tree file (.xml or .yaml; `-`: standard input).
    pub tree: PathBuf,
    /// Scenario file (default: the plywood board; `-`: standard input).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = BackendKind::Sim)]
    pub backend: BackendKind,
    /// Robot file for `--backend ur3e` (each arm's host, ports, base pose, TCP).
    #[arg(long)]
    pub robot: Option<PathBuf>,
    /// Write the JSON report here.
    #[arg(long)]
    pub report: Option<PathBuf>,
    /// Write the transition trace (JSON lines) here.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    #[command(flatten)]
    pub plugins: PluginArgs,
    /// Override a scenario value for this run, e.g. `planner.threshold_deg=55`; repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Seed for every randomised part of the run (overrides `planner.seed`).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Print no live tree view or progress on stderr, only the final report table on stdout
    /// (errors are still printed).
    #[arg(long)]
    pub quiet: bool,
    /// Write a rerun.io recording of the run (needs the `rerun` feature).
    #[arg(long, value_name = "FILE.rrd")]
    pub record: Option<PathBuf>,
    /// Serve the tree to Groot2 (BT.CPP's protocol: ZMQ REP on PORT, PUB on PORT+1); the host
    /// defaults to 127.0.0.1, port 0 picks a free one, `--groot` alone is 127.0.0.1:1667
    /// (Groot2's default).
    #[arg(long, value_name = "[HOST:]PORT", num_args = 0..=1, default_missing_value = "1667")]
    pub groot: Option<crate::monitor::HostPort>,
    /// Write the transitions as a .btlog file (BT.CPP's FileLogger2 format; Groot2 replays it).
    #[arg(long, value_name = "FILE.btlog")]
    pub btlog: Option<PathBuf>,
    /// Serve a web page that shows the run live (tree, statuses, blackboard, plots, log).
    #[arg(long, value_name = "[HOST:]PORT")]
    pub monitor: Option<crate::monitor::HostPort>,
    /// Run the simulator at F times real time so a person can follow (default: as fast as it
    /// goes).
    #[arg(long, value_name = "F")]
    pub pace: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ReportFormat {
    /// Lines for people (problems on stderr).
    Text,
    /// One JSON document on stdout.
    Json,
    /// JUnit XML on stdout, as CI systems read it.
    Junit,
}

#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// Tree files (.xml or .yaml; `-`: standard input).
    #[arg(required = true)]
    pub trees: Vec<PathBuf>,
    /// Also warn about what hoist accepts but BehaviorTree.CPP 4 does not run the same
    /// (`{@key}` SubTree remappings, a missing BTCPP_format, BT.CPP 3 node names). Warnings
    /// alone exit 0.
    #[arg(long)]
    pub btcpp: bool,
    /// Check the trees against a Groot2 palette (a file with a `<TreeNodesModel>`) instead of
    /// the registered skills and plugins: the engine's built-ins plus the palette's nodes.
    #[arg(long, value_name = "FILE.xml")]
    pub models: Option<PathBuf>,
    #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DrawFormat {
    /// Graphviz (`dot -Tpng`).
    Dot,
    /// Mermaid flowchart (GitHub renders it in Markdown).
    Mermaid,
    /// A standalone SVG picture.
    Svg,
}

#[derive(Debug, Args)]
pub struct DrawArgs {
    /// The tree file (.xml or .yaml); its includes are read too.
    pub tree: PathBuf,
    #[arg(long, value_enum, default_value_t = DrawFormat::Svg)]
    pub format: DrawFormat,
    /// Draw each SubTree's tree under it instead of apart.
    #[arg(long)]
    pub expand: bool,
    /// Write here instead of stdout.
    #[arg(long, short)]
    pub out: Option<PathBuf>,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Args)]
pub struct ReplayArgs {
    /// The log (BT.CPP's FileLogger2 format).
    pub log: PathBuf,
    /// Replay at this many times the recorded speed; 0 prints everything at once.
    #[arg(long, default_value_t = 0.0)]
    pub speed: f64,
    /// After each moment of the log, the whole tree with every node's status, instead of one
    /// line per transition.
    #[arg(long)]
    pub tree: bool,
}

#[derive(Debug, Args)]
pub struct TickArgs {
    /// The tree file (.xml or .yaml; `-`: standard input).
    pub tree: PathBuf,
    /// Tick at most this many times.
    #[arg(long, default_value_t = 1000)]
    pub ticks: u64,
    /// Serve the tree to Groot2 (BT.CPP's protocol: ZMQ REP on PORT, PUB on PORT+1); the host
    /// defaults to 127.0.0.1, port 0 picks a free one, `--groot` alone is 127.0.0.1:1667
    /// (Groot2's default).
    #[arg(long, value_name = "[HOST:]PORT", num_args = 0..=1, default_missing_value = "1667")]
    pub groot: Option<crate::monitor::HostPort>,
    /// Between ticks, let MS milliseconds pass on the tree's clock and on the wall clock (so a
    /// person or a tool can follow); without it ticks follow each other at once, 10 ms apart on
    /// the tree's clock.
    #[arg(long, value_name = "MS")]
    pub period_ms: Option<u64>,
    /// Keep serving Groot2 S seconds after the last tick.
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    pub serve_s: f64,
    /// Write the transitions as a .btlog file (BT.CPP's FileLogger2 format; Groot2 replays it).
    #[arg(long, value_name = "FILE.btlog")]
    pub btlog: Option<PathBuf>,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum NodesFormat {
    /// A table for people: ID, kind, source, children, ports.
    Table,
    /// BehaviorTree.CPP's TreeNodesModel XML (Groot2 imports it).
    Groot,
    Json,
    /// JSON Schema of the YAML tree format for the registered nodes.
    YamlSchema,
}

#[derive(Debug, Args)]
pub struct NodesArgs {
    /// Default: `table` on a terminal, `groot` otherwise (in a pipe or a file).
    #[arg(long, value_enum)]
    pub format: Option<NodesFormat>,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum TreeFormat {
    Xml,
    Yaml,
}

#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// The tree file (.xml or .yaml; `-`: standard input).
    pub tree: PathBuf,
    #[arg(long, value_enum)]
    pub to: TreeFormat,
}

#[derive(Debug, Args)]
pub struct TestArgs {
    /// Scenario files or folders of them (default: scenarios/; `-`: one scenario on standard
    /// input).
    pub paths: Vec<PathBuf>,
    /// Parallel jobs (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// `json` or `junit`: the results as one document on stdout (progress lines go to
    /// stderr).
    #[arg(long, value_enum, default_value_t = ReportFormat::Text)]
    pub format: ReportFormat,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Args)]
pub struct BenchArgs {
    #[command(subcommand)]
    pub what: BenchCommand,
}

#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Nanoseconds per tick of a tree.
    Tick {
        tree: PathBuf,
        #[arg(long, default_value_t = 10_000)]
        ticks: u64,
        #[command(flatten)]
        plugins: PluginArgs,
    },
    /// Milliseconds per load + validate + build of a tree (parsing its text included).
    Load {
        tree: PathBuf,
        #[arg(long, default_value_t = 50)]
        reps: u64,
        #[command(flatten)]
        plugins: PluginArgs,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ArmArg {
    Left,
    Right,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum IkFrame {
    /// Pose of the tool flange in the world frame.
    World,
    /// Pose of the tool flange in the UR controller's base frame (as URScript).
    Base,
}

#[derive(Debug, Args)]
pub struct IkArgs {
    #[arg(long, value_enum, default_value_t = ArmArg::Left)]
    pub arm: ArmArg,
    #[arg(long, value_enum, default_value_t = IkFrame::World)]
    pub frame: IkFrame,
}

#[derive(Debug, Args)]
pub struct ExperimentArgs {
    #[command(subcommand)]
    pub which: ExperimentCommand,
}

#[derive(Debug, Subcommand)]
pub enum ExperimentCommand {
    /// The paper's §V experiments: Tables II–IV and Figs. 8–10, 12–14, with the paper's
    /// numbers beside ours.
    Paper(PaperArgs),
    /// The flip on N worlds drawn around the paper's plates: success rate with its 95 %
    /// interval, failure taxonomy, reproducers, plots (docs/sweep.md).
    Sweep(SweepArgs),
    /// Combine the shards of a sweep (`--shard I/N` runs) into its results.
    Merge(MergeArgs),
}

#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Worlds in the sweep.
    #[arg(long, default_value_t = 200)]
    pub n: u64,
    /// Seed of the worlds' draws: the same seed gives the same worlds and outcomes.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Worlds run at once, each its own process (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Run one slice: I/N (0-based; worlds whose index is I modulo N), or `auto` / `auto/N`
    /// from SLURM_ARRAY_TASK_ID (less SLURM_ARRAY_TASK_MIN; N from SLURM_ARRAY_TASK_COUNT) or
    /// JOB_COMPLETION_INDEX. Writes the partial result DIR/shard.json.
    #[arg(long, value_name = "I/N")]
    pub shard: Option<String>,
    /// Where the summary, plots, reproducers and every world's files go.
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
    /// The tree every world runs.
    #[arg(long, default_value = "trees/flip_plate.xml")]
    pub tree: PathBuf,
    /// A YAML file of the distribution's keys (the others keep their defaults).
    #[arg(long, value_name = "FILE.yaml")]
    pub distribution: Option<PathBuf>,
    /// Change one key of the distribution, e.g. `mu_finger=[0.05, 0.3]`; repeatable.
    #[arg(long = "dist", value_name = "KEY=VALUE")]
    pub dist: Vec<String>,
    /// Override a scenario value in every world, e.g. `planner.goal_samples=200`; repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// Wall-clock bound of one world's run (s): a run still going is killed and counted as
    /// crashed.
    #[arg(long, default_value_t = 600)]
    pub timeout_s: u64,
    /// Print the distribution (defaults, file and --dist applied) as YAML and exit.
    #[arg(long)]
    pub show_distribution: bool,
    /// Print no progress bar or per-world lines, only the summary.
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Args)]
pub struct MergeArgs {
    /// The shards' output directories (each with its shard.json).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Where the merged summary, plots and reproducers go.
    #[arg(long, default_value = "out/sweep")]
    pub out: PathBuf,
}

#[derive(Debug, Args)]
pub struct PaperArgs {
    /// Where the tables (Markdown, JSON), figures (SVG) and every run's report go.
    #[arg(long, default_value = "out/paper")]
    pub out: PathBuf,
    /// Runs in parallel (default: the number of cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Runs per goal-distribution figure (the paper uses 15).
    #[arg(long, default_value_t = 15)]
    pub runs: usize,
    /// Runs (seeds) averaged in each Table II cell.
    #[arg(long, default_value_t = 1)]
    pub table_runs: usize,
    /// The plates of Tables II–IV and Figs. 12–14: names of scenarios/NAME.yaml, or scenario
    /// files; comma-separated.
    #[arg(
        long,
        value_delimiter = ',',
        default_value = "acrylic,stainless,plywood"
    )]
    pub plates: Vec<String>,
    /// The plate of the goal-distribution figures (Figs. 8–10).
    #[arg(long, default_value = "acrylic")]
    pub figure_plate: String,
    /// The lifting tree every run executes.
    #[arg(long, default_value = "trees/lift_plate.xml")]
    pub tree: PathBuf,
    /// Override a scenario value in every run, e.g. `planner.goal_samples=200`; repeatable.
    /// The experiment sets `planner.weights`, `planner.seed` and `obstacles` itself.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
    /// The first seed; run k uses seed + k.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print no progress bar or per-run lines, only the tables' paths.
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub plugins: PluginArgs,
}

#[derive(Debug, Args)]
pub struct Ur3eArgs {
    #[command(subcommand)]
    pub what: Ur3eCommand,
}

#[derive(Debug, Subcommand)]
pub enum Ur3eCommand {
    /// A fake UR3e controller (RTDE, script ports, dashboard, Robotiq socket) on loopback.
    FakeController {
        #[arg(long, default_value = "127.0.0.1")]
        host: String,
        /// Added to every standard port (30004, 30002, 30003, 29999, 63352).
        #[arg(long, default_value_t = 0)]
        port_offset: u16,
        /// Start with an object this wide (mm, 0–85) between the gripper's fingers, as if it
        /// held the rope (12): what a grasp that expects an object needs (`object MM` on the
        /// side channel later).
        #[arg(long, value_name = "MM")]
        object_mm: Option<f64>,
    },
}
