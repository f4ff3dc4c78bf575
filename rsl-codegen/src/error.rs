//! Why the back end could not translate a unit.

use std::fmt;

use rsl_frontend::diag::Diagnostic;
use rsl_frontend::source::{SourceMap, Span};

/// IR the back end cannot translate (yet), or a bug.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum EmitError {
    /// A construct this back end does not translate yet; `what` names it ("varying matrix
    /// values", "texture()", ...). The caller reports "not supported yet: WHAT" at `span`.
    Unsupported { what: String, span: Span },
    /// The IR broke one of its own rules (an index out of range, a type that cannot occur), or
    /// the generated text did not parse: a bug in an earlier stage or here.
    Internal(String),
}

impl EmitError {
    pub(crate) fn unsupported(what: impl Into<String>, span: Span) -> EmitError {
        EmitError::Unsupported { what: what.into(), span }
    }

    pub(crate) fn internal(what: impl Into<String>) -> EmitError {
        EmitError::Internal(what.into())
    }
}

impl fmt::Display for EmitError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EmitError::Unsupported { what, .. } => write!(f, "not supported yet: {what}"),
            EmitError::Internal(what) => write!(f, "internal error in the code generator: {what}"),
        }
    }
}

impl std::error::Error for EmitError {}

pub(crate) type Result<T> = std::result::Result<T, EmitError>;

impl EmitError {
    /// The error as a diagnostic at its place in the source ("not supported yet: ..."); an
    /// internal error points at the start of the file.
    pub fn to_diagnostic(&self, map: &SourceMap) -> Diagnostic {
        match self {
            EmitError::Unsupported { span, .. } => {
                Diagnostic::error(self.to_string(), map.resolve(*span))
            }
            EmitError::Internal(_) => {
                Diagnostic::error(self.to_string(), map.resolve(Span::new(0, 0)))
            }
        }
    }
}
