//! Reporting from lowering: spans of the expanded text resolved to files, the chain of
//! inlined calls shown with each problem inside a function, and each distinct problem
//! reported once however many calls instantiate it.

use std::collections::HashSet;

use super::messages;
use crate::diag::{Diagnostic, Diagnostics, Severity};
use crate::source::{SourceMap, Span};

/// One problem to report.
#[derive(Clone, Debug)]
pub(crate) struct Problem {
    pub severity: Severity,
    pub span: Span,
    pub message: String,
    /// Text at the primary caret.
    pub label: String,
    /// Other places to show.
    pub labels: Vec<(Span, String)>,
    pub notes: Vec<String>,
}

impl Problem {
    pub fn error(span: Span, message: String) -> Problem {
        Problem {
            severity: Severity::Error,
            span,
            message,
            label: String::new(),
            labels: Vec::new(),
            notes: Vec::new(),
        }
    }

    pub fn warning(span: Span, message: String) -> Problem {
        Problem { severity: Severity::Warning, ..Problem::error(span, message) }
    }

    pub fn label(mut self, text: impl Into<String>) -> Problem {
        self.label = text.into();
        self
    }

    pub fn with_label(mut self, span: Span, text: impl Into<String>) -> Problem {
        self.labels.push((span, text.into()));
        self
    }

    pub fn note(mut self, text: impl Into<String>) -> Problem {
        self.notes.push(text.into());
        self
    }
}

/// Pushes problems into the diagnostics, once per (place, message).
pub(crate) struct Reporter<'a, 'd> {
    map: &'a SourceMap,
    diags: &'d mut Diagnostics,
    seen: HashSet<(u32, u32, String)>,
}

impl<'a, 'd> Reporter<'a, 'd> {
    pub fn new(map: &'a SourceMap, diags: &'d mut Diagnostics) -> Self {
        Reporter { map, diags, seen: HashSet::new() }
    }

    /// Reports `p`; `calls` is the chain of inlined calls it was found in, innermost first
    /// (function name and call span). A problem already reported at the same place with the
    /// same message is dropped.
    pub fn report(&mut self, p: Problem, calls: &[(String, Span)]) {
        if !self.seen.insert((p.span.lo, p.span.hi, p.message.clone())) {
            return;
        }
        let mut d = Diagnostic::new(p.severity, p.message, self.map.resolve(p.span))
            .with_label_message(p.label);
        for (span, text) in p.labels {
            d = d.with_label(self.map.resolve(span), text);
        }
        for (name, span) in calls {
            d = d.with_label(self.map.resolve(*span), messages::in_call_of(name));
        }
        if let Some((name, _)) = calls.first() {
            d = d.with_note(messages::inlined_note(name));
        }
        for n in p.notes {
            d = d.with_note(n);
        }
        self.diags.push(d);
    }

    /// Errors reported so far (by every stage).
    pub fn error_count(&self) -> usize {
        self.diags.error_count()
    }
}
