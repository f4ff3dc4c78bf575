//! Parsing: the pest grammar, and the AST built from it.

pub mod ast;
