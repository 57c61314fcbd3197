//! `hoist schema scenario|robot|tree [--plugin LIB]`: a JSON Schema on stdout, for editors
//! (`# yaml-language-server: $schema=...`, docs/editors.md).

use crate::cli::{SchemaArgs, SchemaKind};
use crate::commands::common;
use crate::exit::Outcome;
use crate::schema;

pub fn run(args: &SchemaArgs) -> Outcome {
    let v = match args.what {
        SchemaKind::Scenario => schema::scenario(),
        SchemaKind::Robot => schema::robot(),
        SchemaKind::Tree => match common::registry(&args.plugins) {
            Ok(r) => schema::tree(&r),
            Err(e) => {
                eprintln!("error: {e}");
                return Outcome::BadInput;
            }
        },
    };
    match serde_json::to_string_pretty(&v) {
        Ok(text) => {
            println!("{text}");
            Outcome::Success
        }
        Err(e) => {
            eprintln!("error: cannot write the schema: {e}");
            Outcome::BadInput
        }
    }
}
