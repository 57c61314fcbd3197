//! `hoist experiment paper`: checks the options, runs [`crate::experiment::run_paper`], prints
//! where the files went and Table II. Exit 0 when every run reached its threshold, 1 when some
//! did not (the files are written either way), 2 on bad input. `sweep` and `merge` are in
//! [`super::sweep`].

use std::path::{Path, PathBuf};

use crate::cli::{ExperimentArgs, ExperimentCommand, PaperArgs};
use crate::exit::Outcome;
use crate::experiment::design::{Design, ObstacleBox, Plate};
use crate::experiment::runner::RunSettings;
use crate::experiment::{PaperConfig, run_paper, tables};

pub fn run(args: &ExperimentArgs) -> Outcome {
    match &args.which {
        ExperimentCommand::Paper(a) => paper(a),
        ExperimentCommand::Sweep(a) => super::sweep::sweep(a),
        ExperimentCommand::Merge(a) => super::sweep::merge(a),
    }
}

/// `acrylic` → `scenarios/acrylic.yaml`; a path (with a `/` or a `.yaml`/`.yml` ending) is
/// taken as it is, and named by its file stem.
pub(crate) fn plate(spec: &str) -> Result<Plate, String> {
    let spec = spec.trim();
    if spec.is_empty() {
        return Err("an empty plate name".into());
    }
    let is_path = spec.contains('/') || spec.ends_with(".yaml") || spec.ends_with(".yml");
    let scenario = if is_path {
        PathBuf::from(spec)
    } else {
        Path::new("scenarios").join(format!("{spec}.yaml"))
    };
    let name = scenario
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| spec.to_owned());
    if !scenario.is_file() {
        return Err(format!(
            "plate '{spec}': no scenario file {} (give a name from scenarios/ or a path)",
            scenario.display()
        ));
    }
    Ok(Plate { name, scenario })
}

/// The config the flags describe, or every problem with them.
pub fn config(a: &PaperArgs) -> Result<PaperConfig, Vec<String>> {
    let mut problems = Vec::new();
    for (flag, n) in [("--runs", a.runs), ("--table-runs", a.table_runs)] {
        if n == 0 {
            problems.push(format!("{flag} must be at least 1"));
        }
    }
    let jobs = super::common::jobs(a.jobs).unwrap_or_else(|| {
        problems.push("--jobs must be at least 1".into());
        0
    });
    let mut plates = Vec::new();
    for p in &a.plates {
        match plate(p) {
            Ok(p) if plates.iter().any(|q: &Plate| q.name == p.name) => {
                problems.push(format!("--plates names '{}' twice", p.name))
            }
            Ok(p) => plates.push(p),
            Err(e) => problems.push(format!("--plates: {e}")),
        }
    }
    if a.plates.is_empty() {
        problems.push("--plates needs at least one plate".into());
    }
    let figure_plate = plate(&a.figure_plate).map_err(|e| format!("--figure-plate: {e}"));
    for s in &a.set {
        let key = s.split_once('=').map_or(s.as_str(), |(k, _)| k.trim());
        if ["planner.weights", "planner.seed", "obstacles"]
            .iter()
            .any(|k| key == *k || key.starts_with(&format!("{k}.")))
        {
            problems.push(format!(
                "--set {key}: the experiment sets this itself (weights and obstacle per run; \
                 seeds from --seed)"
            ));
        }
    }
    let figure_plate = match figure_plate {
        Ok(p) => Some(p),
        Err(e) => {
            problems.push(e);
            None
        }
    };
    match figure_plate {
        Some(figure_plate) if problems.is_empty() => Ok(PaperConfig {
            out: a.out.clone(),
            design: Design {
                plates,
                table_runs: a.table_runs,
                figure_plate,
                figure_runs: a.runs,
                first_seed: a.seed,
                obstacle: ObstacleBox::PAPER,
            },
            run: RunSettings {
                tree: a.tree.clone(),
                overrides: a.set.clone(),
                obstacle: ObstacleBox::PAPER,
                plugins: a.plugins.clone(),
                report_dir: a.out.join("runs"),
                jobs,
                quiet: a.quiet,
            },
        }),
        _ => Err(problems),
    }
}

fn paper(a: &PaperArgs) -> Outcome {
    let config = match config(a) {
        Ok(c) => c,
        Err(problems) => {
            for p in problems {
                eprintln!("error: {p}");
            }
            return Outcome::BadInput;
        }
    };
    let result = match run_paper(&config) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("error: {e}");
            return Outcome::BadInput;
        }
    };
    print!("{}", tables::table2_markdown(&result.table2));
    let failed = result.failed_runs();
    println!(
        "{} runs ({} did not reach the threshold) in {:.1} s on {} jobs; {} files in {}",
        result.records.len(),
        failed,
        result.wall_s,
        config.run.jobs,
        result.files.len() + 1,
        config.out.display()
    );
    if failed == 0 {
        Outcome::Success
    } else {
        Outcome::TaskFailure
    }
}
