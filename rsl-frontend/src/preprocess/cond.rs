//! Conditional inclusion: `#if`, `#ifdef`, `#ifndef`, `#elif`, `#else`, `#endif`.

use super::errors::Msg;
use super::expr::{self, ETok};
use super::lexer::Kind;
use super::macros::check_macro_name;
use super::pp::Pp;
use super::token::{Tok, flag, sym};
use crate::source::FileSpan;

/// Where a conditional block stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum CondState {
    /// The current branch is taken.
    Active,
    /// No branch taken yet; a later `#elif` or `#else` may be.
    Waiting,
    /// A branch was taken; the rest are skipped.
    Done,
    /// The whole block is inside a skipped block.
    Dead,
}

#[derive(Clone, Debug)]
pub(crate) struct Cond {
    pub state: CondState,
    pub else_seen: bool,
    /// `if`, `ifdef` or `ifndef`.
    pub directive: &'static str,
    /// The opening directive's name.
    pub span: FileSpan,
}

impl Pp<'_> {
    /// Whether lines are being skipped.
    pub fn skipping(&self) -> bool {
        self.conds.last().is_some_and(|c| c.state != CondState::Active)
    }

    /// Whether the top conditional belongs to the file being read.
    fn cond_in_file(&self) -> bool {
        let base = self.stack.last().map_or(0, |f| f.cond_base);
        self.conds.len() > base
    }

    /// `#if`, `#ifdef`, `#ifndef`; `name` is the directive name token.
    pub fn do_if(&mut self, directive: &'static str, name: &Tok) {
        let span = self.tok_span(name);
        let state = if self.skipping() {
            CondState::Dead
        } else {
            let taken = match directive {
                "if" => self.eval_if_line(directive, name),
                _ => self.ifdef_line(directive, name) == (directive == "ifdef"),
            };
            if taken { CondState::Active } else { CondState::Waiting }
        };
        self.conds.push(Cond { state, else_seen: false, directive, span });
    }

    pub fn do_elif(&mut self, name: &Tok) {
        if !self.cond_in_file() {
            self.report(Msg::WithoutIf("elif"), self.tok_span(name));
            return;
        }
        let Some(top) = self.conds.last() else { return };
        if top.else_seen {
            self.report(Msg::ElifAfterElse, self.tok_span(name));
            if let Some(c) = self.conds.last_mut() {
                if c.state != CondState::Dead {
                    c.state = CondState::Done;
                }
            }
            return;
        }
        let next = match top.state {
            CondState::Active => CondState::Done,
            CondState::Waiting => {
                if self.eval_if_line("elif", name) {
                    CondState::Active
                } else {
                    CondState::Waiting
                }
            }
            s => s,
        };
        if let Some(c) = self.conds.last_mut() {
            c.state = next;
        }
    }

    pub fn do_else(&mut self, name: &Tok) {
        if !self.cond_in_file() {
            self.report(Msg::WithoutIf("else"), self.tok_span(name));
            return;
        }
        let Some(top) = self.conds.last().cloned() else {
            return;
        };
        if top.else_seen {
            self.report(Msg::ElseAfterElse, self.tok_span(name));
        }
        let next = match top.state {
            CondState::Active => CondState::Done,
            CondState::Waiting if !top.else_seen => CondState::Active,
            CondState::Waiting => CondState::Done,
            s => s,
        };
        if top.state != CondState::Dead {
            self.warn_extra_tokens("else");
        }
        if let Some(c) = self.conds.last_mut() {
            c.state = next;
            c.else_seen = true;
        }
    }

    pub fn do_endif(&mut self, name: &Tok) {
        if !self.cond_in_file() {
            self.report(Msg::WithoutIf("endif"), self.tok_span(name));
            return;
        }
        if let Some(c) = self.conds.pop() {
            if c.state != CondState::Dead {
                self.warn_extra_tokens("endif");
            }
        }
    }

    /// Warns when tokens follow a directive that takes none (or fewer).
    pub fn warn_extra_tokens(&mut self, directive: &'static str) {
        if let Some(t) = self.lex_token(false) {
            self.report(Msg::ExtraTokens(directive), self.tok_span(&t));
        }
    }

    /// Whether the macro named on an `#ifdef`/`#ifndef` line is defined.
    fn ifdef_line(&mut self, directive: &'static str, name: &Tok) -> bool {
        let Some(t) = self.lex_token(false) else {
            self.report(Msg::NoMacroName(directive), self.tok_span(name));
            return false;
        };
        let span = |t: &Tok| self.tok_span(t);
        if let Err((msg, at)) = check_macro_name(&t, &self.interner, &span) {
            self.report(msg, at);
            return false;
        }
        self.warn_extra_tokens(directive);
        self.macros.get(t.sym).is_some()
    }

    /// Expands and evaluates the rest of an `#if`/`#elif` line (errors make it false).
    fn eval_if_line(&mut self, directive: &'static str, name: &Tok) -> bool {
        let toks = self.lex_rest();
        let name_span = self.tok_span(name);
        if toks.is_empty() {
            self.report(Msg::IfWithoutExpr(directive), name_span);
            return false;
        }
        let end = {
            let last = self.tok_span(&toks[toks.len() - 1]);
            FileSpan::new(last.file, last.hi, last.hi)
        };
        let expanded = match self.expand_if(toks) {
            Ok(t) => t,
            Err((msg, at)) => {
                self.report(msg, at);
                return false;
            }
        };
        if self.fatal {
            return false;
        }
        let etoks: Vec<ETok> = expanded
            .iter()
            .map(|t| ETok { kind: t.kind, text: self.interner.rc(t.sym), span: self.tok_span(t) })
            .collect();
        let mut warnings = Vec::new();
        let r = expr::eval(&etoks, end, &mut warnings);
        for (msg, at) in warnings {
            self.report(msg, at);
        }
        match r {
            Ok(v) => v,
            Err((msg, at)) => {
                self.report(msg, at);
                false
            }
        }
    }

    /// Macro-expands an `#if` line, replacing `defined X` and `defined(X)` by 1 or 0.
    fn expand_if(&mut self, toks: Vec<Tok>) -> Result<Vec<Tok>, (Msg, FileSpan)> {
        self.with_list(toks, |pp| {
            let mut out = Vec::new();
            while let Some(t) = pp.next_expanded() {
                if t.kind != Kind::Ident || t.sym != sym::DEFINED {
                    out.push(t);
                    continue;
                }
                let mut operand = pp.next_raw();
                let paren = operand.is_some_and(|o| o.sym == sym::LPAREN);
                if paren {
                    operand = pp.next_raw();
                }
                let Some(id) = operand.filter(|o| o.kind == Kind::Ident) else {
                    let at = operand.as_ref().map_or_else(|| pp.tok_span(&t), |o| pp.tok_span(o));
                    return Err((Msg::DefinedNeedsIdent, at));
                };
                if paren {
                    match pp.next_raw() {
                        Some(r) if r.sym == sym::RPAREN => {}
                        other => {
                            let at =
                                other.as_ref().map_or_else(|| pp.tok_span(&id), |o| pp.tok_span(o));
                            return Err((Msg::DefinedMissingParen, at));
                        }
                    }
                }
                let value = if pp.macros.get(id.sym).is_some() { sym::ONE } else { sym::ZERO };
                out.push(Tok::made(value, Kind::Number, t.has(flag::WS), t.origin));
            }
            Ok(out)
        })
    }
}
