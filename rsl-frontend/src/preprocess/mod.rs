//! The C preprocessor that RSL shaders are written for.
//!
//! [`preprocess`] turns a main file (already in [`SourceFiles`]) into one expanded text for the
//! parser, with a [`SourceMap`] from every position of that text back to a file, line and
//! column: text copied from a file maps byte for byte (also inside included headers), tokens
//! that came from a macro argument map to where the argument was written, and tokens made by a
//! macro body map to the outermost invocation, with an [`Expansion`](crate::source::Expansion)
//! record naming the macro and its definition.
//!
//! # What it does
//! - `#include "f"` and `#include <f>` (also with a macro that expands to either form) search
//!   the including file's folder, then [`Options::include_dirs`] in order. Nesting is limited
//!   to 64 files (guarded mutual includes are fine); `#pragma once` is honoured.
//! - Object-like and function-like `#define` (also variadic, `...` and `__VA_ARGS__`), `#`,
//!   `##`, `#undef`, expanded by the rules of C (rescanning; a macro does not expand inside its
//!   own expansion, and a name painted that way stays unexpanded). Invocations may span lines.
//! - `#if`/`#ifdef`/`#ifndef`/`#elif`/`#else`/`#endif` with C integer constant expressions
//!   (see `expr.rs`). Skipped blocks may hold anything: only their conditional directives are
//!   looked at, and no lexical errors are reported inside them (an unterminated comment still
//!   is, since it swallows the rest of the file).
//! - `#error` (an error), `#warning` (a warning), `#pragma` (the line stays in the output, where
//!   the parser treats a line starting with `#` as a comment, and is recorded in
//!   [`Expanded::pragmas`]), the null directive `#`, and `#line N ["file"]` (also the
//!   `# N "file"` markers that `cpp` writes).
//! - `#line` changes the *presumed* position only: the values of `__LINE__` and `__FILE__` and
//!   the markers written by [`with_line_markers`]. Diagnostics and the source map keep pointing
//!   at the physical file and line, which is where the user can find the text.
//! - Backslash-newline splices (also before CRLF), comments (each becomes one space; the
//!   newlines inside a block comment are written at the end of its line, see below), CRLF line
//!   endings, a missing final newline, NUL bytes and other stray characters (passed on to the
//!   parser).
//!
//! # Output layout
//! Every physical line of a file gives one line of output, so line *n* of the output of a file
//! without includes is line *n* of the file. A construct spanning several lines (a splice, a
//! multi-line comment, a macro invocation whose arguments go on) is written on its first line
//! and followed by blank lines. Directive lines and skipped lines become blank lines (`#pragma`
//! lines are kept); an included file's lines follow the blank line of its `#include`. The
//! output always ends with a newline (unless it is empty). Text without macro uses keeps its
//! original spacing; around macro expansions, tokens are separated by one space where the
//! source had whitespace, and a space is added where two tokens would otherwise run together.
//!
//! # Predefined macros
//! - `__RSLC__` is `1`: it identifies this compiler, for code that must know.
//! - `__FILE__` and `__LINE__` are computed where they are used (after `#line`): `__LINE__`
//!   is the line where the `__LINE__` token itself stands, or, when a macro body produced it,
//!   the line where the outermost invocation starts.
//! - No renderer switches (`BMRT`, `PRMAN`, `AQSIS`, `DELIGHT`, ...) are defined: this compiler
//!   is none of those renderers, and claiming to be one would select code paths written for
//!   their private extensions. A user who wants such a code path passes `-D`.
//! - `__DATE__` and `__TIME__` are not defined: builds must be reproducible.
//!
//! Then [`Options::defines`] are applied in order, then [`Options::undefines`].
//!
//! # Limits
//! Output larger than 64 MiB, more than 4 Mi tokens made by macro substitution, macro
//! arguments nested more than 200 deep, `#include` nesting deeper than 64, or more than 10,000
//! `#include`s end the run with an error, so that bad input cannot make it hang or run out of
//! memory.
//!
//! # Not supported
//! `_Pragma`, `__VA_OPT__`, the GNU comma deletion `, ## __VA_ARGS__` and named variadic
//! parameters (`args...`), `__has_include`, `#include_next`, `#ident`, `#assert`, trigraphs and
//! digraphs. Directives inside the arguments of a macro invocation end the argument list (an
//! error); C leaves this undefined, GCC processes them.

mod cond;
mod directive;
mod errors;
mod expand;
mod expr;
mod hash;
mod include;
mod lexer;
mod macros;
mod markers;
mod output;
mod pp;
mod text;
mod token;

use std::path::{Path, PathBuf};

pub use markers::with_line_markers;

use crate::diag::Diagnostics;
use crate::source::{FileId, FileSpan, SourceFiles, SourceMap};
use macros::{Macro, MacroKind};

/// Command-line style options: `-I`, `-D`, `-U`.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Options {
    /// Folders searched for included files, after the including file's own folder.
    pub include_dirs: Vec<PathBuf>,
    /// `-D NAME` (`None`: the value is `1`) and `-D NAME=VALUE`. `NAME` may be `F(x)` for a
    /// function-like macro.
    pub defines: Vec<(String, Option<String>)>,
    /// `-U NAME`.
    pub undefines: Vec<String>,
}

/// Reads included files.
pub trait FileLoader {
    /// The text of the file at `path`. Invalid UTF-8 is the loader's to replace. An error of
    /// kind `NotFound` (or `NotADirectory`, `IsADirectory`) means "not here, keep searching";
    /// any other error is reported.
    fn load(&mut self, path: &Path) -> std::io::Result<String>;
}

/// Reads files from disk; invalid UTF-8 becomes U+FFFD.
#[derive(Clone, Copy, Debug, Default)]
pub struct FsLoader;

impl FileLoader for FsLoader {
    fn load(&mut self, path: &Path) -> std::io::Result<String> {
        let bytes = std::fs::read(path)?;
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }
}

/// A `#pragma` line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Pragma {
    /// What follows `#pragma`, with comments replaced by spaces and the ends trimmed.
    pub text: String,
    /// Where that text is.
    pub span: FileSpan,
}

/// A presumed position: the output line starting at `out` is line `line` of `file` (or of
/// `name`, after `#line N "name"`); the lines after it follow on until the next mark.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct LineMark {
    pub out: u32,
    pub file: FileId,
    pub line: u32,
    pub name: Option<String>,
}

/// The result of [`preprocess`].
#[derive(Clone, Debug)]
pub struct Expanded {
    /// The expanded text the parser reads.
    pub text: String,
    /// Maps every byte of `text` that came from a file back to it.
    pub map: SourceMap,
    pub pragmas: Vec<Pragma>,
    /// Every file read, the main file first, each once (for `cargo:rerun-if-changed`).
    pub files_read: Vec<PathBuf>,
    /// Presumed positions, for [`with_line_markers`].
    pub line_marks: Vec<LineMark>,
}

const PREDEFINED: &[(&str, &str)] = &[("__RSLC__", "1")];

/// The macros defined before any `-D`, with their values. `__FILE__` and `__LINE__` are also
/// defined, but their values depend on where they are used.
pub fn predefined_macros() -> &'static [(&'static str, &'static str)] {
    PREDEFINED
}

/// The text of the `<built-in>` file that holds the predefined macros.
fn builtin_text() -> String {
    let mut t = String::from("// __FILE__ and __LINE__ are computed where they are used.\n");
    for (name, value) in PREDEFINED {
        t.push_str(&format!("#define {name} {value}\n"));
    }
    t
}

/// The text of the `<command line>` file: one `#define` per `-D`, one `#undef` per `-U`.
fn command_line_text(opts: &Options) -> String {
    let one_line = |s: &str| s.replace(['\r', '\n'], " ");
    let mut t = String::new();
    for (name, value) in &opts.defines {
        let value = value.as_deref().unwrap_or("1");
        t.push_str(&format!("#define {} {}\n", one_line(name), one_line(value)));
    }
    for name in &opts.undefines {
        t.push_str(&format!("#undef {}\n", one_line(name)));
    }
    t
}

/// Preprocesses `main` (already loaded into `files`); included files are added to `files`.
/// Also adds two files of its own, `<built-in>` and (with `-D`/`-U`) `<command line>`, that
/// hold the predefined and command-line definitions, so that diagnostics about them have a
/// place to point at.
pub fn preprocess(
    files: &mut SourceFiles,
    main: FileId,
    opts: &Options,
    loader: &mut dyn FileLoader,
    diags: &mut Diagnostics,
) -> Expanded {
    let builtin_src = builtin_text();
    let dynamic: Vec<(&str, MacroKind, u32)> =
        [("__FILE__", MacroKind::File), ("__LINE__", MacroKind::Line)]
            .into_iter()
            .map(|(n, k)| (n, k, builtin_src.find(n).unwrap_or(0) as u32))
            .collect();
    let builtin = files.add("<built-in>", "<built-in>", builtin_src);
    let command_line = (!opts.defines.is_empty() || !opts.undefines.is_empty())
        .then(|| files.add("<command line>", "<command line>", command_line_text(opts)));
    let mut pp = pp::Pp::new(files, loader, diags, opts, main);
    for (name, kind, at) in dynamic {
        let sym = pp.interner.intern(name);
        let def = FileSpan::new(builtin, at, at + name.len() as u32);
        pp.define(Macro::builtin(sym, kind, def));
    }
    pp.process(builtin, false);
    if let Some(c) = command_line {
        pp.process(c, false);
    }
    pp.note_read(main);
    pp.process(main, true);
    Expanded {
        text: pp.out.text,
        map: pp.out.map,
        pragmas: pp.pragmas,
        files_read: pp.files_read,
        line_marks: pp.out.marks,
    }
}
