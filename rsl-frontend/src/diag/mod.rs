//! One diagnostic type for every stage of the compiler, and its rendering.
//!
//! Stages push [`Diagnostic`]s into a [`Diagnostics`] accumulator; the driver stops before the
//! next stage when an error was pushed. Locations are always [`FileSpan`]s, i.e. positions in
//! original files: stages that work on expanded text resolve their spans through the
//! [`SourceMap`](crate::source::SourceMap) when they report.

mod render;

pub use render::{RenderStyle, render, render_all};

use crate::source::FileSpan;

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Severity {
    Note,
    Warning,
    Error,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Label {
    pub span: FileSpan,
    pub message: String,
}

#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    pub severity: Severity,
    pub message: String,
    /// Where the problem is; its message is printed next to the caret.
    pub primary: Label,
    /// Other places worth showing (a previous definition, the macro that produced the text).
    pub labels: Vec<Label>,
    /// Plain-text notes printed after the source excerpt ("help: declare it varying").
    pub notes: Vec<String>,
}

impl Diagnostic {
    pub fn new(severity: Severity, message: impl Into<String>, span: FileSpan) -> Diagnostic {
        Diagnostic {
            severity,
            message: message.into(),
            primary: Label { span, message: String::new() },
            labels: Vec::new(),
            notes: Vec::new(),
        }
    }

    pub fn error(message: impl Into<String>, span: FileSpan) -> Diagnostic {
        Diagnostic::new(Severity::Error, message, span)
    }

    pub fn warning(message: impl Into<String>, span: FileSpan) -> Diagnostic {
        Diagnostic::new(Severity::Warning, message, span)
    }

    /// Sets the text printed at the primary caret.
    pub fn with_label_message(mut self, message: impl Into<String>) -> Diagnostic {
        self.primary.message = message.into();
        self
    }

    pub fn with_label(mut self, span: FileSpan, message: impl Into<String>) -> Diagnostic {
        self.labels.push(Label { span, message: message.into() });
        self
    }

    pub fn with_note(mut self, note: impl Into<String>) -> Diagnostic {
        self.notes.push(note.into());
        self
    }

    pub fn is_error(&self) -> bool {
        self.severity == Severity::Error
    }
}

/// The accumulator every stage reports into.
#[derive(Clone, Debug, Default)]
pub struct Diagnostics {
    list: Vec<Diagnostic>,
    errors: usize,
}

/// More errors than this for one compilation are summarised rather than listed.
pub const MAX_ERRORS: usize = 100;

impl Diagnostics {
    pub fn new() -> Diagnostics {
        Diagnostics::default()
    }

    pub fn push(&mut self, d: Diagnostic) {
        if d.is_error() {
            self.errors += 1;
            if self.errors > MAX_ERRORS {
                return;
            }
        }
        self.list.push(d);
    }

    pub fn has_errors(&self) -> bool {
        self.errors > 0
    }

    pub fn error_count(&self) -> usize {
        self.errors
    }

    pub fn warning_count(&self) -> usize {
        self.list.iter().filter(|d| d.severity == Severity::Warning).count()
    }

    pub fn iter(&self) -> impl Iterator<Item = &Diagnostic> {
        self.list.iter()
    }

    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    pub fn len(&self) -> usize {
        self.list.len()
    }

    pub fn into_vec(self) -> Vec<Diagnostic> {
        self.list
    }

    /// Errors pushed beyond [`MAX_ERRORS`] (counted, not kept).
    pub fn suppressed_errors(&self) -> usize {
        self.errors.saturating_sub(MAX_ERRORS)
    }

    /// Sorts by file and position, keeping the order of diagnostics at the same place.
    pub fn sort(&mut self) {
        self.list.sort_by_key(|d| (d.primary.span.file, d.primary.span.lo));
    }
}
