//! Directive lines: dispatch, and the directives that are not about conditionals or includes
//! (`#define`, `#undef`, `#line`, `#error`, `#warning`, `#pragma`).

use std::rc::Rc;

use super::Pragma;
use super::errors::Msg;
use super::lexer::{Cursor, Kind};
use super::macros::{Macro, check_macro_name, parse_define};
use super::pp::Pp;
use super::token::{Origin, Tok, flag};
use crate::source::FileSpan;

impl Pp<'_> {
    /// Processes the directive line that starts at clean offset `start` (its first token is `#`).
    pub fn directive(&mut self, start: usize) {
        let Some(hash) = self.lex_token(false) else {
            self.end_group(start);
            return;
        };
        let name = self.lex_token(false);
        let dname: Option<Rc<str>> =
            name.filter(|t| t.kind == Kind::Ident).map(|t| self.interner.rc(t.sym));
        if self.skipping() {
            if let (Some(n), Some(d)) = (&name, dname.as_deref()) {
                match d {
                    "if" => self.do_if("if", n),
                    "ifdef" => self.do_if("ifdef", n),
                    "ifndef" => self.do_if("ifndef", n),
                    "elif" => self.do_elif(n),
                    "else" => self.do_else(n),
                    "endif" => self.do_endif(n),
                    _ => {}
                }
            }
            self.finish_directive(start);
            return;
        }
        let Some(n) = name else {
            // The null directive.
            self.end_group(start);
            return;
        };
        match dname.as_deref() {
            Some("define") => self.do_define(&n),
            Some("undef") => self.do_undef(&n),
            Some("include") => return self.do_include(start, &n),
            Some("if") => self.do_if("if", &n),
            Some("ifdef") => self.do_if("ifdef", &n),
            Some("ifndef") => self.do_if("ifndef", &n),
            Some("elif") => self.do_elif(&n),
            Some("else") => self.do_else(&n),
            Some("endif") => self.do_endif(&n),
            Some("line") => return self.do_line(start, None),
            Some("error") => self.do_message(&hash, true),
            Some("warning") => self.do_message(&hash, false),
            Some("pragma") => return self.do_pragma(start, hash, n),
            _ if n.kind == Kind::Number => return self.do_line(start, Some(n)),
            _ => {
                let d = self.interner.get(n.sym).to_string();
                self.report(Msg::InvalidDirective(d), self.tok_span(&n));
            }
        }
        self.finish_directive(start);
    }

    /// Skips what is left of the directive line and ends it.
    fn finish_directive(&mut self, start: usize) {
        if let Some(fc) = self.stack.last() {
            let ft = fc.text.clone();
            let mut c = Cursor::new(&ft.clean, fc.pos);
            let unterminated = c.skip_line();
            self.set_pos(c.pos);
            if let Some(p) = unterminated {
                self.report_unterminated_comment(p);
            }
        }
        self.end_group(start);
    }

    /// A span just after a token (for "missing X" errors).
    pub fn after(&self, t: &Tok) -> FileSpan {
        let s = self.tok_span(t);
        FileSpan::new(s.file, s.hi, s.hi)
    }

    fn do_define(&mut self, directive: &Tok) {
        let toks = self.lex_rest();
        let end = self.after(directive);
        let span = |t: &Tok| self.tok_span(t);
        match parse_define(&toks, &self.interner, &span, end) {
            Ok(m) => self.define(m),
            Err((msg, at)) => self.report(msg, at),
        }
    }

    /// Adds a definition, warning when it changes an existing one.
    pub fn define(&mut self, m: Macro) {
        if let Some(old) = self.macros.get(m.name) {
            let old = self.macros.mac(old);
            let name = self.interner.get(m.name).to_string();
            if old.is_builtin() {
                self.report(Msg::RedefinedBuiltin(name), m.def);
            } else if !old.same_as(&m) {
                let d = Msg::Redefined(name).at(m.def).with_label(old.def, "previous definition");
                self.report_diag(d);
            }
        }
        let spelling = self.interner.rc(m.name);
        self.macros.define(m, &spelling);
    }

    fn do_undef(&mut self, directive: &Tok) {
        let Some(t) = self.lex_token(false) else {
            self.report(Msg::NoMacroName("undef"), self.tok_span(directive));
            return;
        };
        let span = |t: &Tok| self.tok_span(t);
        if let Err((msg, at)) = check_macro_name(&t, &self.interner, &span) {
            self.report(msg, at);
            return;
        }
        if let Some(m) = self.macros.get(t.sym) {
            if self.macros.mac(m).is_builtin() {
                let name = self.interner.get(t.sym).to_string();
                self.report(Msg::UndefinedBuiltin(name), self.tok_span(&t));
            }
        }
        self.macros.undef(t.sym);
        self.warn_extra_tokens("undef");
    }

    /// The spelling of tokens read from the file, with their original spacing (a comment or
    /// newline between two tokens becomes one space).
    pub fn spelling_of(&self, toks: &[Tok]) -> String {
        let mut s = String::new();
        for (i, t) in toks.iter().enumerate() {
            if i > 0 && t.has(flag::WS) {
                match (t.has(flag::PLAIN), t.origin) {
                    (true, Origin::File { file, off }) => {
                        match self.texts.get(file.0 as usize).and_then(|x| x.as_ref()) {
                            Some(ft) => s.push_str(&ft.clean[t.ws_start as usize..off as usize]),
                            None => s.push(' '),
                        }
                    }
                    _ => s.push(' '),
                }
            }
            s.push_str(self.interner.get(t.sym));
        }
        s
    }

    /// `#error` (an error) and `#warning` (a warning), reported with the line's text.
    fn do_message(&mut self, hash: &Tok, error: bool) {
        let toks = self.lex_rest();
        let text = self.spelling_of(&toks);
        let lo = self.tok_span(hash);
        let hi = toks.last().map_or_else(|| self.here(), |t| self.tok_span(t));
        let span = FileSpan::new(lo.file, lo.lo, hi.hi.max(lo.hi));
        let msg = if error { Msg::ErrorDirective(text) } else { Msg::WarningDirective(text) };
        self.report(msg, span);
    }

    /// `#pragma`: kept in the output as it is, and recorded; `#pragma once` also marks the file
    /// as not to be entered again.
    fn do_pragma(&mut self, start: usize, hash: Tok, name: Tok) {
        let toks = self.lex_rest();
        if toks.len() == 1 && self.interner.get(toks[0].sym) == "once" {
            let id = self.top_id();
            self.once.insert(id);
        }
        let text = self.spelling_of(&toks);
        let span = match (toks.first(), toks.last()) {
            (Some(a), Some(b)) => {
                let (a, b) = (self.tok_span(a), self.tok_span(b));
                FileSpan::new(a.file, a.lo, b.hi)
            }
            _ => self.after(&name),
        };
        self.pragmas.push(Pragma { text, span });
        self.out.line_start();
        self.emit(hash);
        self.emit(name);
        for t in toks {
            self.emit(t);
        }
        self.finish_directive_keeping(start);
    }

    /// Ends a directive line whose tokens were written, writing its trailing whitespace too.
    fn finish_directive_keeping(&mut self, start: usize) {
        if let Some(fc) = self.stack.last() {
            let (ft, file, pos, emit) = (fc.text.clone(), fc.id, fc.pos, fc.emit);
            if emit && self.last_lex_end < pos {
                self.out.ws_region(&ft, file, self.last_lex_end, pos);
            }
        }
        self.end_group(start);
    }

    /// `#line N ["file"]`, and the GNU form `# N "file" flags...` (`number` is then N).
    fn do_line(&mut self, start: usize, number: Option<Tok>) {
        let gnu = number.is_some();
        let mut toks = self.lex_rest();
        if let Some(n) = number {
            toks.insert(0, n);
        } else {
            toks = self.expand_list(toks);
        }
        let directive_end = self.here();
        let parsed = self.parse_line_operands(&toks, gnu, directive_end);
        self.finish_directive(start);
        let Some((line, name)) = parsed else { return };
        let pos = self.stack.last().map_or(0, |f| f.pos);
        let physical =
            self.presumed_line_at(pos) as i64 - self.stack.last().map_or(0, |f| f.line_delta);
        if let Some(fc) = self.stack.last_mut() {
            fc.line_delta = line as i64 - physical;
            if let Some(n) = &name {
                fc.name_override = Some(Rc::from(n.as_str()));
            }
            if fc.emit {
                let (id, name) = (fc.id, fc.name_override.as_ref().map(|n| n.to_string()));
                self.out.mark(id, line, name);
            }
        }
    }

    fn parse_line_operands(
        &mut self,
        toks: &[Tok],
        gnu: bool,
        end: FileSpan,
    ) -> Option<(u32, Option<String>)> {
        let Some(first) = toks.first() else {
            self.report(Msg::LineExpectsNumber("the end of the line".into()), end);
            return None;
        };
        let text = self.interner.get(first.sym);
        if first.kind != Kind::Number || !text.bytes().all(|b| b.is_ascii_digit()) {
            let found = format!("`{text}`");
            self.report(Msg::LineExpectsNumber(found), self.tok_span(first));
            return None;
        }
        let line = match text.parse::<u64>() {
            Ok(v) if v <= 2_147_483_647 => v as u32,
            _ => {
                self.report(Msg::LineNumberRange, self.tok_span(first));
                return None;
            }
        };
        let mut name = None;
        if let Some(t) = toks.get(1) {
            let spelled = self.interner.get(t.sym).to_string();
            match (t.kind == Kind::Str).then(|| unquote(&spelled)).flatten() {
                Some(n) => name = Some(n),
                None => {
                    self.report(Msg::LineBadFileName(spelled), self.tok_span(t));
                    return None;
                }
            }
            if !gnu {
                if let Some(extra) = toks.get(2) {
                    self.report(Msg::ExtraTokens("line"), self.tok_span(extra));
                }
            }
        }
        Some((line, name))
    }
}

/// The value of a string literal (simple escapes), or `None` if it is not one.
pub(crate) fn unquote(lit: &str) -> Option<String> {
    let inner = lit.strip_prefix('"')?.strip_suffix('"')?;
    let mut s = String::with_capacity(inner.len());
    let mut chars = inner.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            s.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => s.push('\n'),
            Some('t') => s.push('\t'),
            Some(other) => s.push(other),
            None => return None,
        }
    }
    Some(s)
}
