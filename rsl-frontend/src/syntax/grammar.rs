//! The pest parser generated from `grammar.pest`.

use pest_derive::Parser;

/// The RSL grammar; [`Rule::item_unit`] parses one top-level item.
#[derive(Parser)]
#[grammar = "syntax/grammar.pest"]
pub(crate) struct RslGrammar;
