//! The RSL front end: source text in, checked program out.
//!
//! Data flows one way through the stages, each in its own module:
//! `preprocess` (C preprocessor with a source map) -> `syntax` (pest grammar -> AST) ->
//! `sema` (names, types, classes; the builtin table in `builtins`) and later `ir`. Every stage
//! reports into one [`diag::Diagnostics`] accumulator, and the driver stops before the next
//! stage when a stage reported an error.

pub mod builtins;
pub mod diag;
pub mod driver;
pub mod ir;
pub mod lower;
pub mod preprocess;
pub mod sema;
pub mod source;
pub mod syntax;
