//! The preprocessor's state and its main loop: one logical line at a time, through the stack of
//! files being read.
//!
//! Output line structure: every physical line of a file gives exactly one output line. A line
//! group that spans several physical lines (a splice, a multi-line comment, a macro invocation
//! whose arguments continue on later lines) is written on its first output line, followed by
//! blank lines for the rest. Directive lines and lines of skipped blocks give blank lines
//! (`#pragma` lines are kept). The text of an `#include`d file follows the (blank) line of
//! its `#include`.

use std::collections::HashSet;
use std::path::PathBuf;
use std::rc::Rc;

use super::cond::Cond;
use super::errors::Msg;
use super::expand::{Base, Context};
use super::hash::FxHashMap;
use super::lexer::{self, Cursor};
use super::macros::MacroTable;
use super::output::{Output, would_paste};
use super::text::FileText;
use super::token::{Interner, Origin, Sym, Tok, flag};
use super::{FileLoader, Options, Pragma};
use crate::diag::{Diagnostic, Diagnostics};
use crate::source::{FileId, FileSpan, SourceFiles};

/// Preprocessed text larger than this ends the run with an error.
pub(crate) const MAX_OUTPUT: usize = 64 << 20;
/// More tokens than this made by macro substitution end the run with an error.
pub(crate) const MAX_EXPANSION_TOKENS: usize = 1 << 22;
/// Deeper nesting of macro invocations inside macro arguments ends the run with an error.
pub(crate) const MAX_ARG_DEPTH: u32 = 200;
/// Deeper `#include` nesting ends the run with an error.
pub(crate) const MAX_INCLUDE_DEPTH: usize = 64;
/// More `#include` directives than this (counting every time one is processed) end the run.
pub(crate) const MAX_INCLUDES: usize = 10_000;

/// One file being read (a frame of the include stack).
pub(crate) struct FileCx {
    pub id: FileId,
    pub text: Rc<FileText>,
    /// Lexer position in `text.clean`.
    pub pos: usize,
    /// Depth of the conditional stack when the file was entered.
    pub cond_base: usize,
    /// Whether the file's lines go to the output (not for the built-in and command-line
    /// definitions).
    pub emit: bool,
    /// Presumed line = physical line + `line_delta` (set by `#line`).
    pub line_delta: i64,
    /// Presumed file name (set by `#line N "name"`).
    pub name_override: Option<Rc<str>>,
    /// An unterminated comment was reported (it runs to the end of the file, so there is at
    /// most one).
    pub comment_reported: bool,
}

pub(crate) struct Pp<'a> {
    pub files: &'a mut SourceFiles,
    pub loader: &'a mut dyn FileLoader,
    pub diags: &'a mut Diagnostics,
    pub opts: &'a Options,
    pub interner: Interner,
    pub macros: MacroTable,
    /// Clean texts, by file id.
    pub texts: Vec<Option<Rc<FileText>>>,
    pub stack: Vec<FileCx>,
    pub conds: Vec<Cond>,
    pub out: Output,
    pub pragmas: Vec<Pragma>,
    pub files_read: Vec<PathBuf>,
    pub read_ids: HashSet<FileId>,
    /// Files that said `#pragma once`.
    pub once: HashSet<FileId>,
    /// Paths tried for an `#include` and not found.
    pub missing: HashSet<PathBuf>,
    pub includes: usize,
    // --- expansion state
    pub ctx: Vec<Context>,
    pub base: Base,
    /// The current text line group met a directive line while reading on; it is over.
    pub group_stop: bool,
    /// Clean end offset of the last token read from the current file.
    pub last_lex_end: usize,
    pub arg_depth: u32,
    pub expansion_tokens: usize,
    pub expansion_ids: FxHashMap<(Sym, FileSpan, FileSpan), u32>,
    /// The last expansion record made for each macro (most lookups hit it).
    pub last_expansion: Vec<Option<(FileSpan, u32)>>,
    /// A limit was hit: stop everything.
    pub fatal: bool,
    /// Comment ranges of the line being scanned (reused).
    pub comments: Vec<(usize, usize)>,
}

impl<'a> Pp<'a> {
    pub fn new(
        files: &'a mut SourceFiles,
        loader: &'a mut dyn FileLoader,
        diags: &'a mut Diagnostics,
        opts: &'a Options,
        main: FileId,
    ) -> Pp<'a> {
        let capacity = files.get(main).text.len() + 64;
        Pp {
            files,
            loader,
            diags,
            opts,
            interner: Interner::new(),
            macros: MacroTable::new(),
            texts: Vec::new(),
            stack: Vec::new(),
            conds: Vec::new(),
            out: Output::new(main, MAX_OUTPUT, capacity),
            pragmas: Vec::new(),
            files_read: Vec::new(),
            read_ids: HashSet::new(),
            once: HashSet::new(),
            missing: HashSet::new(),
            includes: 0,
            ctx: Vec::new(),
            base: Base::Lexer,
            group_stop: false,
            last_lex_end: 0,
            arg_depth: 0,
            expansion_tokens: 0,
            expansion_ids: FxHashMap::default(),
            last_expansion: Vec::new(),
            fatal: false,
            comments: Vec::new(),
        }
    }

    // ------------------------------------------------------------------ files

    /// The clean text of a file in `files` (made on first use).
    pub fn text_of(&mut self, id: FileId) -> Rc<FileText> {
        let i = id.0 as usize;
        if self.texts.len() <= i {
            self.texts.resize(i + 1, None);
        }
        if let Some(t) = &self.texts[i] {
            return t.clone();
        }
        let t = Rc::new(FileText::new(&self.files.get(id).text));
        self.texts[i] = Some(t.clone());
        t
    }

    /// Records a file as read (for `files_read`), once.
    pub fn note_read(&mut self, id: FileId) {
        if self.read_ids.insert(id) {
            self.files_read.push(self.files.get(id).path.clone());
        }
    }

    /// Reads a whole file: pushes it and runs until it (and what it includes) is done.
    pub fn process(&mut self, id: FileId, emit: bool) {
        if self.fatal {
            return;
        }
        self.enter(id, emit);
        let depth = self.stack.len() - 1;
        while !self.fatal && self.stack.len() > depth {
            self.step();
        }
        if self.fatal {
            self.stack.truncate(depth);
            self.ctx.clear();
        }
    }

    /// Pushes a file on the include stack.
    pub fn enter(&mut self, id: FileId, emit: bool) {
        let text = self.text_of(id);
        self.stack.push(FileCx {
            id,
            text,
            pos: 0,
            cond_base: self.conds.len(),
            emit,
            line_delta: 0,
            name_override: None,
            comment_reported: false,
        });
        if emit {
            self.out.mark(id, 1, None);
        }
    }

    /// Processes one logical line of the top file, or leaves the file at its end.
    fn step(&mut self) {
        let Some(fc) = self.stack.last() else { return };
        let ft = fc.text.clone();
        let start = fc.pos;
        if start >= ft.len() {
            self.leave_file();
            return;
        }
        let mut c = Cursor::new(&ft.clean, start);
        c.skip_ws();
        if c.peek() == Some(b'#') {
            self.directive(start);
        } else if self.skipping() {
            let mut c = Cursor::new(&ft.clean, start);
            let unterminated = c.skip_line();
            self.set_pos(c.pos);
            if let Some(p) = unterminated {
                self.report_unterminated_comment(p);
            }
            self.end_group(start);
        } else {
            self.text_line(start);
        }
        if self.out.overflow && !self.fatal {
            let at = self.here();
            self.fatal_error(Msg::OutputTooLarge(MAX_OUTPUT), at);
        }
    }

    fn leave_file(&mut self) {
        let Some(fc) = self.stack.pop() else { return };
        if self.conds.len() > fc.cond_base {
            for c in self.conds.split_off(fc.cond_base) {
                self.report(Msg::UnterminatedIf(c.directive), c.span);
            }
        }
        if let Some(top) = self.stack.last() {
            if top.emit && fc.emit {
                let (id, line) = (top.id, self.presumed_line_at(top.pos));
                let name = top.name_override.as_ref().map(|n| n.to_string());
                self.out.mark(id, line, name);
            }
        }
    }

    pub fn set_pos(&mut self, pos: usize) {
        if let Some(fc) = self.stack.last_mut() {
            fc.pos = pos;
        }
    }

    pub fn top_id(&self) -> FileId {
        self.stack.last().map_or(FileId(0), |f| f.id)
    }

    fn emitting(&self) -> bool {
        self.stack.last().is_some_and(|f| f.emit)
    }

    // ------------------------------------------------------------------ positions

    /// 0-based physical line of a clean offset of the top file.
    fn physical_line(&self, clean: usize) -> usize {
        match self.stack.last() {
            Some(fc) => self.files.get(fc.id).line_index(fc.text.raw(clean as u32)),
            None => 0,
        }
    }

    /// 1-based presumed line (after `#line`) of a clean offset of the top file.
    pub fn presumed_line_at(&self, clean: usize) -> u32 {
        let delta = self.stack.last().map_or(0, |f| f.line_delta);
        (self.physical_line(clean) as i64 + 1 + delta).clamp(0, u32::MAX as i64) as u32
    }

    /// The original-file span of a token.
    pub fn tok_span(&self, t: &Tok) -> FileSpan {
        match t.origin {
            Origin::File { file, off } => {
                let len = self.interner.get(t.sym).len() as u32;
                match self.texts.get(file.0 as usize).and_then(|t| t.as_ref()) {
                    Some(ft) => FileSpan::new(file, ft.raw(off), ft.raw_end(off + len)),
                    None => FileSpan::new(file, off, off + len),
                }
            }
            Origin::Exp(e) => self.out.map.expansions()[e as usize].call,
        }
    }

    /// A zero-width span at a clean offset of the top file.
    pub fn point(&self, clean: usize) -> FileSpan {
        match self.stack.last() {
            Some(fc) => {
                let raw = fc.text.raw(clean as u32);
                FileSpan::new(fc.id, raw, raw)
            }
            None => FileSpan::new(FileId(0), 0, 0),
        }
    }

    /// Where the top file is being read.
    pub fn here(&self) -> FileSpan {
        self.point(self.stack.last().map_or(0, |f| f.pos))
    }

    // ------------------------------------------------------------------ diagnostics

    pub fn report(&mut self, msg: Msg, span: FileSpan) {
        self.diags.push(msg.at(span));
    }

    pub fn report_diag(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    /// Reports an error that ends the whole run.
    pub fn fatal_error(&mut self, msg: Msg, span: FileSpan) {
        if !self.fatal {
            self.fatal = true;
            self.report(msg, span);
        }
    }

    pub fn report_unterminated_comment(&mut self, clean: usize) {
        let Some(fc) = self.stack.last_mut() else {
            return;
        };
        if fc.comment_reported {
            return;
        }
        fc.comment_reported = true;
        let raw = fc.text.raw(clean as u32);
        let span = FileSpan::new(fc.id, raw, raw + 2);
        self.report(Msg::UnterminatedComment, span);
    }

    // ------------------------------------------------------------------ lexing

    /// Reads the next token of the top file. Without `cross`, stops at the end of the line;
    /// with it, reads on across newlines (macro arguments), but not into a directive line.
    pub fn lex_token(&mut self, cross: bool) -> Option<Tok> {
        if self.group_stop {
            return None;
        }
        let fc = self.stack.last()?;
        let ft = fc.text.clone();
        let file = fc.id;
        let mut c = Cursor::new(&ft.clean, fc.pos);
        let ws_start = c.pos;
        let ws = c.skip_ws();
        let mut plain = ws.plain;
        let mut unterminated = ws.unterminated;
        while cross && c.peek() == Some(b'\n') {
            c.pos += 1;
            plain = false;
            let line_start = c.pos;
            let w = c.skip_ws();
            unterminated = unterminated.or(w.unterminated);
            if c.peek() == Some(b'#') {
                self.set_pos(line_start);
                self.group_stop = true;
                return None;
            }
        }
        if let Some(p) = unterminated {
            self.report_unterminated_comment(p);
        }
        if c.at_eol() {
            self.set_pos(c.pos);
            return None;
        }
        let (kind, start, end) = c.token()?;
        self.set_pos(end);
        self.last_lex_end = end;
        let sym = self.interner.intern(&ft.clean[start..end]);
        let mut flags = flag::DIRECT;
        if start > ws_start {
            flags |= flag::WS;
        }
        if plain {
            flags |= flag::PLAIN;
        }
        Some(Tok {
            sym,
            kind,
            flags,
            origin: Origin::File { file, off: start as u32 },
            ws_start: ws_start as u32,
        })
    }

    /// The tokens of the rest of the current line.
    pub fn lex_rest(&mut self) -> Vec<Tok> {
        let mut v = Vec::new();
        while let Some(t) = self.lex_token(false) {
            v.push(t);
        }
        v
    }

    // ------------------------------------------------------------------ text lines

    fn text_line(&mut self, start: usize) {
        let Some(fc) = self.stack.last() else { return };
        let ft = fc.text.clone();
        let file = fc.id;
        let emit = fc.emit;
        self.comments.clear();
        let interner = &self.interner;
        let macros = &self.macros;
        let scan = lexer::scan_text_line(&ft.clean, start, &mut self.comments, |name| {
            macros.is_macro_name(interner, name)
        });
        if !scan.has_macro {
            if emit {
                let mut prev = start;
                for &(lo, hi) in &self.comments {
                    self.out.copy(&ft, file, prev, lo);
                    self.out.comment_space(&ft, file, lo);
                    prev = hi;
                }
                self.out.copy(&ft, file, prev, scan.end);
            }
            self.set_pos(scan.end);
            if let Some(p) = scan.unterminated {
                self.report_unterminated_comment(p);
            }
            self.end_group(start);
            return;
        }
        // Slow path: tokens, with macro expansion.
        self.base = Base::Lexer;
        self.group_stop = false;
        self.last_lex_end = start;
        self.out.line_start();
        while let Some(t) = self.next_expanded() {
            self.emit(t);
            if self.out.overflow {
                let at = self.tok_span(&t);
                self.fatal_error(Msg::OutputTooLarge(MAX_OUTPUT), at);
            }
        }
        self.ctx.clear();
        let pos = self.stack.last().map_or(start, |f| f.pos);
        if emit && self.last_lex_end < pos {
            self.out.ws_region(&ft, file, self.last_lex_end, pos);
        }
        self.group_stop = false;
        self.end_group(start);
    }

    /// Ends the line group that started at `start`: writes its newline, and one more for each
    /// further physical line it spanned, and moves past it.
    pub fn end_group(&mut self, start: usize) {
        let Some(fc) = self.stack.last() else { return };
        let ft = fc.text.clone();
        let (file, emit, pos) = (fc.id, fc.emit, fc.pos);
        let s = ft.clean.as_bytes();
        let first = self.physical_line(start);
        if pos < s.len() && s[pos] == b'\n' {
            let last = self.physical_line(pos);
            if emit {
                self.out.copy(&ft, file, pos, pos + 1);
                self.out.newlines(last - first);
            }
            self.set_pos(pos + 1);
        } else if pos >= s.len() && !(pos > start && s[pos - 1] == b'\n') {
            // The file ends without a final newline: write one anyway.
            let last = self.physical_line(pos);
            if emit {
                self.out.newlines(last - first + 1);
            }
        } else {
            // The group already read past its last newline (it stopped before a directive).
            let last = self.physical_line(pos);
            if emit {
                self.out.newlines(last.saturating_sub(first));
            }
        }
        self.out.line_start();
    }

    /// Writes one token of a text line.
    pub fn emit(&mut self, t: Tok) {
        if !self.emitting() || t.kind == super::lexer::Kind::Placemarker {
            return;
        }
        let text = self.interner.rc(t.sym);
        if let (true, Origin::File { file, off }) = (t.has(flag::DIRECT), t.origin) {
            if let Some(ft) = self.texts.get(file.0 as usize).cloned().flatten() {
                let start = off as usize;
                let end = start + text.len();
                let ws = t.ws_start as usize;
                if ws == start
                    && self.out.last_file_end != Some((file, off))
                    && would_paste(self.out.last, t.kind, &text)
                {
                    self.out.inserted(" ");
                }
                if t.has(flag::PLAIN) {
                    self.out.copy(&ft, file, ws, end);
                } else {
                    self.out.ws_region(&ft, file, ws, start);
                    self.out.copy(&ft, file, start, end);
                }
                self.out.note_token(t.kind, &text, Some((file, end as u32)));
                return;
            }
        }
        let space = t.has(flag::WS) || would_paste(self.out.last, t.kind, &text);
        match t.origin {
            Origin::Exp(e) => {
                if space {
                    self.out.expanded(" ", e);
                }
                self.out.expanded(&text, e);
            }
            Origin::File { file, off } => {
                let Some(ft) = self.texts.get(file.0 as usize).cloned().flatten() else {
                    if space {
                        self.out.inserted(" ");
                    }
                    self.out.inserted(&text);
                    self.out.note_token(t.kind, &text, None);
                    return;
                };
                let start = off as usize;
                let end = start + text.len();
                // A token of a macro argument right after the one before it in the file
                // keeps the spacing it was written with.
                let follows = self.out.last_file_end == Some((file, t.ws_start));
                if follows && t.has(flag::PLAIN) {
                    self.out.copy(&ft, file, t.ws_start as usize, end);
                } else {
                    if space {
                        self.out.inserted(" ");
                    }
                    self.out.copy(&ft, file, start, end);
                }
                self.out.note_token(t.kind, &text, Some((file, end as u32)));
                return;
            }
        }
        self.out.note_token(t.kind, &text, None);
    }

    /// Writes the whitespace before a token read from the file (used when the token is a macro
    /// name whose expansion takes its place).
    pub fn emit_ws_before(&mut self, t: &Tok) {
        if !self.emitting() {
            return;
        }
        if let Origin::File { file, off } = t.origin {
            if let Some(ft) = self.texts.get(file.0 as usize).cloned().flatten() {
                self.out.ws_region(&ft, file, t.ws_start as usize, off as usize);
            }
        }
    }
}
