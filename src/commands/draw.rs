//! `hoist draw TREE --format dot|mermaid|svg [--expand]`: a picture of a tree as written, for a
//! document or a pull request. Node code is not needed: kinds come from the registered nodes
//! (built-ins, crane skills, plugins) where they are known.

use hoist_engine::TreeFiles;
use hoist_engine::draw::{Drawing, SvgOptions, to_dot, to_mermaid, to_svg};

use crate::cli::{DrawArgs, DrawFormat};
use crate::commands::common;
use crate::exit::Outcome;

pub fn run(args: &DrawArgs) -> Outcome {
    let files = match TreeFiles::load(&args.tree) {
        Ok(f) => f,
        Err(d) => {
            common::print_diagnostics(&d);
            return Outcome::BadInput;
        }
    };
    let registry = match common::registry(&args.plugins) {
        Ok(r) => Some(r),
        Err(e) => {
            eprintln!("warning: {e}; node kinds are guessed from the tree");
            None
        }
    };
    let d = Drawing::from_files(&files, registry.as_ref(), args.expand);
    if d.trees.is_empty() {
        eprintln!("error: {}: no <BehaviorTree> to draw", args.tree.display());
        return Outcome::BadInput;
    }
    let text = match args.format {
        DrawFormat::Dot => to_dot(&d),
        DrawFormat::Mermaid => to_mermaid(&d),
        DrawFormat::Svg => to_svg(&d, &SvgOptions::default()),
    };
    match &args.out {
        Some(p) => match std::fs::write(p, text) {
            Ok(()) => Outcome::Success,
            Err(e) => {
                eprintln!("error: {}: {e}", p.display());
                Outcome::BadInput
            }
        },
        None => {
            print!("{text}");
            Outcome::Success
        }
    }
}
