//! BT.CPP 4's scripting language: parsed at load time into an AST, names bound to blackboard
//! entries at build time, evaluated without string lookups.
//!
//! `a := 1; b = a + 2 * 3; msg := 'n=' .. b; ok := b >= 7 && !done; c = ok ? 1 : 2`

mod ast;
mod eval;
mod lexer;
mod parse_error;
pub mod parser;

pub use ast::{AssignOp, BinOp, CmpOp, Expr, Script, UnOp};
pub use eval::{CompiledScript, Enums, eval_truthy};
pub use parse_error::ParseError;
pub use parser::parse;
