//! Every message the preprocessor can report, in one place.

use std::fmt::Write as _;
use std::path::PathBuf;

use crate::diag::{Diagnostic, Severity};
use crate::source::FileSpan;

/// One preprocessor diagnostic, before it gets a place.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Msg {
    // --- lexical
    UnterminatedComment,

    // --- directives in general
    InvalidDirective(String),
    ExtraTokens(&'static str),
    ErrorDirective(String),
    WarningDirective(String),

    // --- conditionals
    WithoutIf(&'static str),
    ElseAfterElse,
    ElifAfterElse,
    UnterminatedIf(&'static str),

    // --- macro names and definitions
    NoMacroName(&'static str),
    MacroNameNotIdent(String),
    DefinedAsMacroName,
    Redefined(String),
    RedefinedBuiltin(String),
    UndefinedBuiltin(String),
    BadParam(String),
    BadParamSeparator(String),
    DuplicateParam(String),
    MissingParamParen,
    VaArgsOutsideVariadic,
    HashNotParam,
    PasteAtEdge,

    // --- macro invocations
    ArgCount { name: String, expected: usize, given: usize, variadic: bool },
    UnterminatedArgs(String),
    InvalidPaste(String, String),
    ExpansionTooLarge(usize),
    OutputTooLarge(usize),
    ArgsTooDeep(u32),

    // --- #if expressions
    IfWithoutExpr(&'static str),
    DefinedNeedsIdent,
    DefinedMissingParen,
    ExprExpectedValue(String),
    ExprMissingOperator(String),
    ExprUnexpected(String),
    ExprMissingParen,
    ExprMissingColon,
    ExprTooDeep,
    ExprFloat(String),
    ExprBadNumber(String),
    ExprTooLarge(String),
    ExprString,
    ExprEmptyChar,
    ExprMultiChar,
    ExprDivZero,
    ExprOverflow,

    // --- #include
    IncludeExpectsName,
    IncludeEmptyName,
    IncludeNotFound { name: String, searched: Vec<PathBuf> },
    IncludeReadError { path: PathBuf, error: String },
    IncludeTooDeep { limit: usize, chain: Vec<String> },
    TooManyIncludes(usize),

    // --- #line
    LineExpectsNumber(String),
    LineNumberRange,
    LineBadFileName(String),
}

fn s_if_plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

impl Msg {
    pub fn severity(&self) -> Severity {
        use Msg::*;
        match self {
            ExtraTokens(_) | WarningDirective(_) | Redefined(_) | RedefinedBuiltin(_)
            | UndefinedBuiltin(_) | ExprMultiChar | ExprOverflow => Severity::Warning,
            _ => Severity::Error,
        }
    }

    pub fn text(&self) -> String {
        use Msg::*;
        match self {
            UnterminatedComment => "unterminated comment".into(),
            InvalidDirective(d) => format!("invalid preprocessing directive `#{d}`"),
            ExtraTokens(d) => format!("extra tokens at end of `#{d}` directive"),
            ErrorDirective(t) => format!("#error {t}").trim_end().into(),
            WarningDirective(t) => format!("#warning {t}").trim_end().into(),
            WithoutIf(d) => format!("`#{d}` without `#if`"),
            ElseAfterElse => "`#else` after `#else`".into(),
            ElifAfterElse => "`#elif` after `#else`".into(),
            UnterminatedIf(d) => format!("unterminated `#{d}`"),
            NoMacroName(d) => format!("no macro name given in `#{d}` directive"),
            MacroNameNotIdent(t) => format!("macro names must be identifiers, found `{t}`"),
            DefinedAsMacroName => "`defined` cannot be used as a macro name".into(),
            Redefined(n) => format!("`{n}` redefined with a different body"),
            RedefinedBuiltin(n) => format!("redefining the built-in macro `{n}`"),
            UndefinedBuiltin(n) => format!("undefining the built-in macro `{n}`"),
            BadParam(t) => {
                format!("expected a parameter name in the macro parameter list, found `{t}`")
            }
            BadParamSeparator(t) => {
                format!("expected `,` or `)` in the macro parameter list, found `{t}`")
            }
            DuplicateParam(n) => format!("duplicate macro parameter `{n}`"),
            MissingParamParen => "missing `)` in the macro parameter list".into(),
            VaArgsOutsideVariadic => {
                "`__VA_ARGS__` can only appear in the body of a variadic macro".into()
            }
            HashNotParam => "`#` is not followed by a macro parameter".into(),
            PasteAtEdge => "`##` cannot appear at either end of a macro body".into(),
            ArgCount { name, expected, given, variadic } => format!(
                "macro `{name}` takes {}{expected} argument{}, but {given} {} given",
                if *variadic { "at least " } else { "" },
                s_if_plural(*expected),
                if *given == 1 { "was" } else { "were" },
            ),
            UnterminatedArgs(n) => format!("unterminated argument list invoking macro `{n}`"),
            InvalidPaste(a, b) => {
                format!("pasting `{a}` and `{b}` does not give a valid preprocessing token")
            }
            ExpansionTooLarge(n) => format!(
                "macro expansion produced more than {n} tokens (is a macro expanding exponentially?)"
            ),
            OutputTooLarge(n) => format!(
                "preprocessed text is larger than {} MiB (is a macro expanding exponentially?)",
                n >> 20
            ),
            ArgsTooDeep(n) => format!("macro arguments nested more than {n} levels deep"),
            IfWithoutExpr(d) => format!("`#{d}` with no expression"),
            DefinedNeedsIdent => "operator `defined` requires an identifier".into(),
            DefinedMissingParen => "missing `)` after `defined(NAME`".into(),
            ExprExpectedValue(t) => {
                format!("expected a value in preprocessor expression, found {t}")
            }
            ExprMissingOperator(t) => format!("missing binary operator before `{t}`"),
            ExprUnexpected(t) => format!("`{t}` is not valid in a preprocessor expression"),
            ExprMissingParen => "missing `)` in preprocessor expression".into(),
            ExprMissingColon => "missing `:` in conditional expression".into(),
            ExprTooDeep => "preprocessor expression nested too deeply".into(),
            ExprFloat(t) => format!("floating-point constant `{t}` in preprocessor expression"),
            ExprBadNumber(t) => format!("invalid integer constant `{t}`"),
            ExprTooLarge(t) => format!("integer constant `{t}` is too large"),
            ExprString => "string literal in preprocessor expression".into(),
            ExprEmptyChar => "empty character constant".into(),
            ExprMultiChar => "multi-character character constant".into(),
            ExprDivZero => "division by zero in preprocessor expression".into(),
            ExprOverflow => "integer overflow in preprocessor expression".into(),
            IncludeExpectsName => "`#include` expects \"FILENAME\" or <FILENAME>".into(),
            IncludeEmptyName => "empty file name in `#include`".into(),
            IncludeNotFound { name, searched } => {
                let mut t = format!("cannot find include file `{name}`; searched");
                for (i, dir) in searched.iter().enumerate() {
                    let dir = if dir.as_os_str().is_empty() {
                        ".".to_string()
                    } else {
                        dir.display().to_string()
                    };
                    let sep = if i == 0 { " " } else { ", " };
                    let _ = write!(t, "{sep}`{dir}`");
                }
                t
            }
            IncludeReadError { path, error } => {
                format!("cannot read include file `{}`: {error}", path.display())
            }
            IncludeTooDeep { limit, chain } => {
                format!("#include nested more than {limit} levels deep: {}", chain.join(" -> "))
            }
            TooManyIncludes(n) => format!("more than {n} `#include`s in one compilation"),
            LineExpectsNumber(t) => format!("`#line` expects a line number, found {t}"),
            LineNumberRange => "line number in `#line` is out of range".into(),
            LineBadFileName(t) => format!("invalid file name `{t}` in `#line` directive"),
        }
    }

    pub fn at(self, span: FileSpan) -> Diagnostic {
        Diagnostic::new(self.severity(), self.text(), span)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn argument_counts_read_naturally() {
        let m = Msg::ArgCount { name: "F".into(), expected: 2, given: 1, variadic: false };
        assert_eq!(m.text(), "macro `F` takes 2 arguments, but 1 was given");
        let m = Msg::ArgCount { name: "G".into(), expected: 1, given: 0, variadic: true };
        assert_eq!(m.text(), "macro `G` takes at least 1 argument, but 0 were given");
    }

    #[test]
    fn missing_include_names_the_folders() {
        let m = Msg::IncludeNotFound {
            name: "a.h".into(),
            searched: vec![PathBuf::new(), PathBuf::from("inc")],
        };
        assert_eq!(m.text(), "cannot find include file `a.h`; searched `.`, `inc`");
    }
}
