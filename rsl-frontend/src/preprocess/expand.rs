//! Macro expansion by the rules of C.
//!
//! Tokens are pulled one at a time from a stack of contexts (each the rescanned result of one
//! macro expansion) over a base: the file being read (text lines; a function-like macro's
//! arguments may continue on later lines) or a token list (a directive's operands, a macro
//! argument being pre-expanded). Output streams out as it is produced, so memory stays
//! proportional to the nesting depth, not to the size of the expansion.
//!
//! Recursion stops as in C: while a macro's expansion is being rescanned the macro is
//! *disabled*, and an identifier naming a disabled macro is painted (`NOEXPAND`) for good, so
//! it never expands later either. A function-like macro's arguments are fully expanded before
//! substitution (except next to `#` and `##`), with the macro itself still enabled.

use std::rc::Rc;

use super::errors::Msg;
use super::lexer::{self, Kind};
use super::macros::{Item, MacroId, MacroKind};
use super::pp::{MAX_ARG_DEPTH, MAX_EXPANSION_TOKENS, Pp};
use super::token::{Origin, Tok, flag, sym};
use crate::source::{Expansion, FileSpan};

/// Where tokens come from below the macro contexts.
pub(crate) enum Base {
    /// The file on top of the include stack.
    Lexer,
    /// A fixed list of tokens.
    List { toks: Vec<Tok>, pos: usize },
}

/// The rescan of one macro expansion.
pub(crate) struct Context {
    pub toks: Vec<Tok>,
    pub pos: usize,
    /// The macro to enable again when the context is used up.
    pub mac: Option<MacroId>,
}

/// Why argument collection failed.
enum ArgsError {
    /// End of file, end of a token list, or a directive line before the closing `)`.
    Unterminated,
}

impl Pp<'_> {
    fn pop_ctx(&mut self) {
        if let Some(c) = self.ctx.pop() {
            if let Some(m) = c.mac {
                self.macros.disabled[m as usize] = false;
            }
        }
    }

    /// The next token, without expanding it. With `cross`, the file base reads across lines.
    fn next_raw_in(&mut self, cross: bool) -> Option<Tok> {
        loop {
            match self.ctx.last_mut() {
                Some(c) if c.pos < c.toks.len() => {
                    let t = c.toks[c.pos];
                    c.pos += 1;
                    return Some(t);
                }
                Some(_) => self.pop_ctx(),
                None => break,
            }
        }
        match &mut self.base {
            Base::List { toks, pos } => {
                let t = toks.get(*pos).copied();
                *pos += 1;
                t
            }
            Base::Lexer => self.lex_token(cross),
        }
    }

    /// The next token, not macro-expanded (the operand of `defined`).
    pub fn next_raw(&mut self) -> Option<Tok> {
        self.next_raw_in(false)
    }

    /// Whether the next token is `(`, reading on across lines in a text line.
    fn peek_lparen(&mut self) -> bool {
        loop {
            match self.ctx.last() {
                Some(c) if c.pos < c.toks.len() => return c.toks[c.pos].sym == sym::LPAREN,
                Some(_) => self.pop_ctx(),
                None => break,
            }
        }
        match &self.base {
            Base::List { toks, pos } => toks.get(*pos).is_some_and(|t| t.sym == sym::LPAREN),
            Base::Lexer => self.lexer_peek_lparen(),
        }
    }

    fn lexer_peek_lparen(&self) -> bool {
        if self.group_stop {
            return false;
        }
        let Some(fc) = self.stack.last() else {
            return false;
        };
        let mut c = lexer::Cursor::new(&fc.text.clean, fc.pos);
        loop {
            c.skip_ws();
            match c.peek() {
                Some(b'(') => return true,
                Some(b'\n') => c.pos += 1,
                _ => return false,
            }
        }
    }

    /// The next token after macro expansion.
    pub fn next_expanded(&mut self) -> Option<Tok> {
        loop {
            if self.fatal {
                return None;
            }
            let mut t = self.next_raw_in(false)?;
            if t.kind != Kind::Ident || t.has(flag::NOEXPAND) {
                return Some(t);
            }
            let Some(m) = self.macros.get(t.sym) else {
                return Some(t);
            };
            if self.macros.disabled[m as usize] {
                t.set(flag::NOEXPAND, true);
                return Some(t);
            }
            match self.macros.mac(m).kind {
                MacroKind::Line | MacroKind::File => return Some(self.dynamic(m, &t)),
                MacroKind::Object => {
                    let toks = self.substitute(m, &t, &[], None);
                    self.push_context(toks, m, &t);
                }
                MacroKind::Function => {
                    if !self.peek_lparen() {
                        return Some(t);
                    }
                    match self.invocation(m, &t) {
                        Some(toks) => self.push_context(toks, m, &t),
                        None => {
                            t.set(flag::NOEXPAND, true);
                            return Some(t);
                        }
                    }
                }
            }
        }
    }

    /// Reads the arguments of a function-like macro and substitutes them; `None` after an
    /// error (reported).
    fn invocation(&mut self, m: MacroId, name: &Tok) -> Option<Vec<Tok>> {
        let (args, rparen) = match self.collect_args(m) {
            Ok(r) => r,
            Err(ArgsError::Unterminated) => {
                let mac_name = self.interner.get(name.sym).to_string();
                let mut d = Msg::UnterminatedArgs(mac_name).at(self.tok_span(name));
                if self.group_stop {
                    d = d.with_note("a directive line ends the argument list");
                }
                self.report_diag(d);
                return None;
            }
        };
        let args = self.check_arg_count(m, name, args)?;
        Some(self.substitute(m, name, &args, Some(&rparen)))
    }

    fn collect_args(&mut self, m: MacroId) -> Result<(Vec<Vec<Tok>>, Tok), ArgsError> {
        let mac = self.macros.mac(m);
        let nparams = mac.params.len();
        let variadic = mac.variadic;
        // The `(`.
        self.next_raw_in(true).ok_or(ArgsError::Unterminated)?;
        let mut args: Vec<Vec<Tok>> = vec![Vec::new()];
        let mut depth = 0u32;
        loop {
            let Some(mut t) = self.next_raw_in(true) else {
                return Err(ArgsError::Unterminated);
            };
            t.set(flag::DIRECT, false);
            if t.kind == Kind::Ident && !t.has(flag::NOEXPAND) {
                if let Some(mm) = self.macros.get(t.sym) {
                    if self.macros.disabled[mm as usize] {
                        t.set(flag::NOEXPAND, true);
                    }
                }
            }
            if t.sym == sym::LPAREN {
                depth += 1;
            } else if t.sym == sym::RPAREN {
                if depth == 0 {
                    return Ok((args, t));
                }
                depth -= 1;
            } else if t.sym == sym::COMMA && depth == 0 && !(variadic && args.len() == nparams) {
                args.push(Vec::new());
                continue;
            }
            if let Some(a) = args.last_mut() {
                a.push(t);
            }
        }
    }

    fn check_arg_count(
        &mut self,
        m: MacroId,
        name: &Tok,
        mut args: Vec<Vec<Tok>>,
    ) -> Option<Vec<Vec<Tok>>> {
        let mac = self.macros.mac(m);
        let n = mac.params.len();
        let variadic = mac.variadic;
        let given = args.len();
        let ok = if n == 0 {
            let empty = given == 1 && args[0].is_empty();
            if empty {
                args.clear();
            }
            empty
        } else if variadic {
            if given == n - 1 {
                args.push(Vec::new());
            }
            given + 1 >= n
        } else {
            given == n
        };
        if ok {
            return Some(args);
        }
        let given = if n == 0 && given == 1 && args[0].is_empty() { 0 } else { given };
        let msg = Msg::ArgCount {
            name: self.interner.get(name.sym).to_string(),
            expected: if variadic { n - 1 } else { n },
            given,
            variadic,
        };
        let def = mac.def;
        let d = msg.at(self.tok_span(name)).with_label(def, "macro defined here");
        self.report_diag(d);
        None
    }

    /// Pushes a macro's substituted body for rescanning, with the macro disabled meanwhile.
    fn push_context(&mut self, mut toks: Vec<Tok>, m: MacroId, name: &Tok) {
        self.expansion_tokens += toks.len();
        if self.expansion_tokens > MAX_EXPANSION_TOKENS {
            let at = self.tok_span(name);
            self.fatal_error(Msg::ExpansionTooLarge(MAX_EXPANSION_TOKENS), at);
            return;
        }
        if toks.is_empty() {
            return;
        }
        let outermost = matches!(self.base, Base::Lexer) && self.ctx.is_empty();
        if outermost && name.has(flag::DIRECT) {
            // Keep the original spacing before the invocation.
            self.emit_ws_before(name);
            toks[0].set(flag::WS, false);
        } else {
            toks[0].set(flag::WS, name.has(flag::WS));
        }
        self.macros.disabled[m as usize] = true;
        self.ctx.push(Context { toks, pos: 0, mac: Some(m) });
    }

    /// The span a new expansion maps to: the outermost invocation, from the macro name to the
    /// closing parenthesis.
    fn call_span(&self, name: &Tok, rparen: Option<&Tok>) -> FileSpan {
        let a = self.tok_span(name);
        match rparen {
            Some(r) => {
                let b = self.tok_span(r);
                if a.file == b.file && b.hi >= a.lo {
                    FileSpan::new(a.file, a.lo.min(b.lo), a.hi.max(b.hi))
                } else {
                    a
                }
            }
            None => a,
        }
    }

    /// The source-map expansion record for `mac` invoked at `call` (shared by all tokens of
    /// that invocation).
    fn expansion(&mut self, m: MacroId, call: FileSpan) -> u32 {
        let slot = m as usize;
        if self.last_expansion.len() <= slot {
            self.last_expansion.resize(slot + 1, None);
        }
        if let Some((c, e)) = self.last_expansion[slot] {
            if c == call {
                return e;
            }
        }
        let mac = self.macros.mac(m);
        let key = (mac.name, call, mac.def);
        if let Some(&e) = self.expansion_ids.get(&key) {
            self.last_expansion[slot] = Some((call, e));
            return e;
        }
        let e = self.out.map.add_expansion(Expansion {
            name: self.interner.get(mac.name).to_string(),
            call,
            def: mac.def,
        });
        self.expansion_ids.insert(key, e);
        self.last_expansion[slot] = Some((call, e));
        e
    }

    /// `__LINE__` or `__FILE__`.
    fn dynamic(&mut self, m: MacroId, t: &Tok) -> Tok {
        let call = self.call_span(t, None);
        let e = self.expansion(m, call);
        let (text, kind) = if self.macros.mac(m).kind == MacroKind::Line {
            let line = self.files.get(call.file).line_col(call.lo).0 as i64;
            let delta = self.stack.last().filter(|f| f.id == call.file).map_or(0, |f| f.line_delta);
            ((line + delta).max(0).to_string(), Kind::Number)
        } else {
            let name = match self.stack.last().filter(|f| f.id == call.file) {
                Some(f) => match &f.name_override {
                    Some(n) => n.to_string(),
                    None => self.files.get(call.file).name.clone(),
                },
                None => self.files.get(call.file).name.clone(),
            };
            (quote(&name), Kind::Str)
        };
        let sym = self.interner.intern(&text);
        Tok::made(sym, kind, t.has(flag::WS), Origin::Exp(e))
    }

    /// The body of macro `m` with its arguments substituted (placemarkers removed).
    fn substitute(
        &mut self,
        m: MacroId,
        name: &Tok,
        args: &[Vec<Tok>],
        rparen: Option<&Tok>,
    ) -> Vec<Tok> {
        let call = self.call_span(name, rparen);
        let e = self.expansion(m, call);
        let body: Rc<[Item]> = self.macros.mac(m).body.clone();
        let origin = Origin::Exp(e);
        let body_tok = |t: &Tok| Tok { origin, flags: t.flags & flag::WS, ..*t };
        let placemarker = |ws: bool| Tok::made(sym::EMPTY, Kind::Placemarker, ws, origin);
        let mut out: Vec<Tok> = Vec::with_capacity(body.len());
        let mut expanded: Vec<Option<Vec<Tok>>> = vec![None; args.len()];
        let mut i = 0;
        while i < body.len() {
            match body[i] {
                Item::Tok(t) => out.push(body_tok(&t)),
                Item::Str { idx, ws } => {
                    let s = self.stringize(&args[idx as usize], ws, origin);
                    out.push(s);
                }
                Item::Param { idx, ws, raw: true } => {
                    let arg = &args[idx as usize];
                    if arg.is_empty() {
                        out.push(placemarker(ws));
                    } else {
                        let at = out.len();
                        out.extend_from_slice(arg);
                        out[at].set(flag::WS, ws);
                    }
                }
                Item::Param { idx, ws, raw: false } => {
                    let k = idx as usize;
                    if expanded[k].is_none() {
                        expanded[k] = Some(self.expand_arg(args[k].clone()));
                    }
                    if let Some(x) = &expanded[k] {
                        if !x.is_empty() {
                            let at = out.len();
                            out.extend_from_slice(x);
                            out[at].set(flag::WS, ws);
                        }
                    }
                }
                Item::Paste { .. } => {
                    i += 1;
                    let right: Vec<Tok> = match body.get(i) {
                        Some(Item::Tok(t)) => vec![body_tok(t)],
                        Some(Item::Param { idx, .. }) => args[*idx as usize].clone(),
                        Some(Item::Str { idx, .. }) => {
                            vec![self.stringize(&args[*idx as usize], false, origin)]
                        }
                        Some(Item::Paste { .. }) | None => Vec::new(),
                    };
                    let left = out.pop().unwrap_or_else(|| placemarker(false));
                    let mut right = right.into_iter();
                    let first = right.next().unwrap_or_else(|| placemarker(false));
                    let pasted = self.paste(left, first, origin, call, m);
                    out.extend(pasted);
                    out.extend(right);
                }
            }
            i += 1;
            if self.fatal {
                break;
            }
        }
        out.retain(|t| t.kind != Kind::Placemarker);
        out
    }

    /// `left ## right`: one token, or both unchanged after an error.
    fn paste(
        &mut self,
        left: Tok,
        right: Tok,
        origin: Origin,
        call: FileSpan,
        m: MacroId,
    ) -> Vec<Tok> {
        if right.kind == Kind::Placemarker {
            return vec![left];
        }
        if left.kind == Kind::Placemarker {
            let mut r = right;
            r.set(flag::WS, left.has(flag::WS));
            return vec![r];
        }
        let text = format!("{}{}", self.interner.get(left.sym), self.interner.get(right.sym));
        match lexer::first_token(&text) {
            Some((kind, len)) if len == text.len() => {
                let sym = self.interner.intern(&text);
                vec![Tok::made(sym, kind, left.has(flag::WS), origin)]
            }
            _ => {
                let msg = Msg::InvalidPaste(
                    self.interner.get(left.sym).to_string(),
                    self.interner.get(right.sym).to_string(),
                );
                let def = self.macros.mac(m).def;
                let d = msg.at(call).with_label(def, "in this macro");
                self.report_diag(d);
                let mut r = right;
                r.origin = origin;
                vec![left, r]
            }
        }
    }

    /// `# param`: the argument's spelling as a string literal.
    fn stringize(&mut self, arg: &[Tok], ws: bool, origin: Origin) -> Tok {
        let mut s = String::from("\"");
        let mut first = true;
        for t in arg {
            if t.kind == Kind::Placemarker {
                continue;
            }
            if !first && t.has(flag::WS) {
                s.push(' ');
            }
            first = false;
            let text = self.interner.get(t.sym);
            if matches!(t.kind, Kind::Str | Kind::Char) {
                for c in text.chars() {
                    if c == '"' || c == '\\' {
                        s.push('\\');
                    }
                    s.push(c);
                }
            } else {
                s.push_str(text);
            }
        }
        s.push('"');
        let sym = self.interner.intern(&s);
        Tok::made(sym, Kind::Str, ws, origin)
    }

    /// Fully macro-expands one argument, as if it were the rest of the file.
    fn expand_arg(&mut self, toks: Vec<Tok>) -> Vec<Tok> {
        let needs = toks.iter().any(|t| {
            t.kind == Kind::Ident && !t.has(flag::NOEXPAND) && self.macros.get(t.sym).is_some()
        });
        if !needs {
            return toks;
        }
        if self.arg_depth >= MAX_ARG_DEPTH {
            let at = toks.first().map_or_else(|| self.here(), |t| self.tok_span(t));
            self.fatal_error(Msg::ArgsTooDeep(MAX_ARG_DEPTH), at);
            return toks;
        }
        self.arg_depth += 1;
        let out = self.expand_list(toks);
        self.arg_depth -= 1;
        self.expansion_tokens += out.len();
        if self.expansion_tokens > MAX_EXPANSION_TOKENS {
            let at = self.here();
            self.fatal_error(Msg::ExpansionTooLarge(MAX_EXPANSION_TOKENS), at);
        }
        out
    }

    /// Macro-expands a token list on its own (the current contexts stay as they are).
    pub fn expand_list(&mut self, toks: Vec<Tok>) -> Vec<Tok> {
        self.with_list(toks, |pp| {
            let mut out = Vec::new();
            while let Some(t) = pp.next_expanded() {
                out.push(t);
                if out.len() > MAX_EXPANSION_TOKENS {
                    let at = pp.tok_span(&t);
                    pp.fatal_error(Msg::ExpansionTooLarge(MAX_EXPANSION_TOKENS), at);
                }
            }
            out
        })
    }

    /// Runs `f` with a token list as the base and no contexts, then restores the state.
    pub fn with_list<R>(&mut self, toks: Vec<Tok>, f: impl FnOnce(&mut Self) -> R) -> R {
        let saved_ctx = std::mem::take(&mut self.ctx);
        let saved_base = std::mem::replace(&mut self.base, Base::List { toks, pos: 0 });
        let r = f(self);
        // Contexts left over (only after a fatal error) are dropped with their macros enabled.
        while !self.ctx.is_empty() {
            self.pop_ctx();
        }
        self.ctx = saved_ctx;
        self.base = saved_base;
        r
    }
}

/// A string literal whose value is `s`.
pub(crate) fn quote(s: &str) -> String {
    let mut q = String::with_capacity(s.len() + 2);
    q.push('"');
    for c in s.chars() {
        match c {
            '"' | '\\' => {
                q.push('\\');
                q.push(c);
            }
            '\n' => q.push_str("\\n"),
            _ => q.push(c),
        }
    }
    q.push('"');
    q
}
