//! What every part of the parser shares while it works on one item: the text, where the item
//! starts in it, the source map and the diagnostics.

use pest::iterators::Pair;

use super::grammar::Rule;
use crate::diag::{Diagnostic, Diagnostics};
use crate::source::{SourceMap, Span};

/// An error was reported and the item being parsed is given up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Abort;

pub(crate) type Res<T> = Result<T, Abort>;

pub(crate) struct Ctx<'a> {
    /// The whole expanded text.
    pub text: &'a str,
    pub map: &'a SourceMap,
    pub diags: &'a mut Diagnostics,
    /// Offset of the item's text (what pest saw) in `text`.
    pub off: u32,
}

impl Ctx<'_> {
    /// The span of a pair, in the expanded text.
    pub fn span(&self, p: &Pair<'_, Rule>) -> Span {
        let s = p.as_span();
        Span::new(self.off + s.start() as u32, self.off + s.end() as u32)
    }

    pub fn error(&mut self, message: impl Into<String>, span: Span) {
        let d = Diagnostic::error(message, self.map.resolve(span));
        self.diags.push(d);
    }

    pub fn warning(&mut self, message: impl Into<String>, span: Span) {
        let d = Diagnostic::warning(message, self.map.resolve(span));
        self.diags.push(d);
    }

    pub fn push(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }
}
