//! Parsing: the pest grammar, and the AST built from it.
//!
//! [`parse`] turns preprocessed text into an [`ast::SourceUnit`], reporting syntax errors as
//! diagnostics; [`print_rsl`] writes an AST back as RSL; [`dump`] shows it as an indented tree.
//!
//! How a text is parsed: a small tokenizer (`lexer`) finds lexical errors and the top-level
//! item boundaries (`items`), and blanks out comments (pest then only skips white space); each
//! item's nesting is measured (`depth`) and refused past [`MAX_NESTING`]; pest parses the item
//! with `grammar.pest`; the pairs become AST nodes
//! (`parser`, `stmt`, `operand`), with operator precedence applied by an iterative builder
//! (`expr`) that refuses trees deeper than [`MAX_EXPR_DEPTH`]. A failing item is reported
//! (`expect` chooses the message) and left out; the next item is parsed all the same.

pub mod ast;
mod ctx;
mod depth;
mod driver;
mod dump;
mod errors;
mod expect;
mod expr;
mod grammar;
mod items;
mod lexer;
mod literal;
mod operand;
mod parser;
mod printer;
mod stmt;

use crate::diag::Diagnostics;
use crate::source::SourceMap;

/// Most levels of brackets, `?:` and unbraced statement bodies one item may nest.
pub const MAX_NESTING: usize = 256;

/// Greatest height of an expression tree (a name or literal is 1, `a + b` is 2).
pub const MAX_EXPR_DEPTH: usize = 256;

/// Parses preprocessed text. Errors go to `diags` (resolved through `map`); the unit holds
/// every top-level item that parsed without error.
pub fn parse(text: &str, map: &SourceMap, diags: &mut Diagnostics) -> ast::SourceUnit {
    driver::parse_unit(text, map, diags)
}

pub use dump::dump;
pub use printer::print_rsl;
