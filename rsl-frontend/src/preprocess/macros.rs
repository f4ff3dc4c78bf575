//! Macro definitions: the table of defined macros and the parsing of `#define` lines.

use std::rc::Rc;

use super::errors::Msg;
use super::token::{Interner, Kind, Sym, Tok, flag, sym};
use crate::source::FileSpan;

pub(crate) type MacroId = u32;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum MacroKind {
    Object,
    Function,
    /// `__LINE__`: the presumed line where it is used.
    Line,
    /// `__FILE__`: the presumed file name where it is used.
    File,
}

/// One element of a macro body.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Item {
    Tok(Tok),
    /// A parameter; `raw` when next to `##` (the argument is then not macro-expanded).
    Param {
        idx: u32,
        ws: bool,
        raw: bool,
    },
    /// `# param`: the argument's spelling as a string literal.
    Str {
        idx: u32,
        ws: bool,
    },
    /// `##` between the items before and after it.
    Paste {
        ws: bool,
    },
}

#[derive(Clone, Debug)]
pub(crate) struct Macro {
    pub name: Sym,
    pub kind: MacroKind,
    /// Parameter names; a variadic macro's last one is `__VA_ARGS__`.
    pub params: Vec<Sym>,
    pub variadic: bool,
    pub body: Rc<[Item]>,
    /// The macro's name in its `#define`.
    pub def: FileSpan,
}

impl Macro {
    pub fn builtin(name: Sym, kind: MacroKind, def: FileSpan) -> Macro {
        Macro { name, kind, params: Vec::new(), variadic: false, body: Rc::from(Vec::new()), def }
    }

    pub fn is_builtin(&self) -> bool {
        matches!(self.kind, MacroKind::Line | MacroKind::File)
    }

    /// Whether two definitions are the same in the sense of C (same parameters, same body
    /// tokens with the same whitespace separation), so that redefining is allowed silently.
    pub fn same_as(&self, other: &Macro) -> bool {
        if self.kind != other.kind
            || self.params != other.params
            || self.variadic != other.variadic
            || self.body.len() != other.body.len()
        {
            return false;
        }
        self.body.iter().zip(other.body.iter()).all(|(a, b)| match (a, b) {
            (Item::Tok(x), Item::Tok(y)) => {
                x.sym == y.sym && x.kind == y.kind && x.has(flag::WS) == y.has(flag::WS)
            }
            (Item::Param { idx: i, ws: w, .. }, Item::Param { idx: j, ws: v, .. })
            | (Item::Str { idx: i, ws: w }, Item::Str { idx: j, ws: v }) => i == j && w == v,
            (Item::Paste { ws: w }, Item::Paste { ws: v }) => w == v,
            _ => false,
        })
    }
}

/// Bits of a small filter over macro names, to reject most identifiers without hashing.
const FILTER_BITS: usize = 4096;

fn filter_bit(name: &[u8]) -> usize {
    let first = name.first().copied().unwrap_or(0) as usize;
    let last = name.last().copied().unwrap_or(0) as usize;
    (first * 131 + last * 31 + name.len() * 7) % FILTER_BITS
}

/// The macros defined at this point of the compilation.
pub(crate) struct MacroTable {
    pub list: Vec<Macro>,
    /// `by_sym[s]`: the macro currently named `s`.
    by_sym: Vec<Option<MacroId>>,
    /// Set while the macro's expansion is being rescanned (C's "disabled" macros).
    pub disabled: Vec<bool>,
    filter: Vec<u64>,
}

impl MacroTable {
    pub fn new() -> MacroTable {
        MacroTable {
            list: Vec::new(),
            by_sym: Vec::new(),
            disabled: Vec::new(),
            filter: vec![0; FILTER_BITS / 64],
        }
    }

    pub fn get(&self, name: Sym) -> Option<MacroId> {
        self.by_sym.get(name as usize).copied().flatten()
    }

    pub fn mac(&self, id: MacroId) -> &Macro {
        &self.list[id as usize]
    }

    /// Defines (or replaces) a macro; returns the previous definition under that name.
    pub fn define(&mut self, m: Macro, spelling: &str) -> Option<MacroId> {
        let name = m.name as usize;
        if self.by_sym.len() <= name {
            self.by_sym.resize(name + 1, None);
        }
        let bit = filter_bit(spelling.as_bytes());
        self.filter[bit / 64] |= 1 << (bit % 64);
        let id = self.list.len() as MacroId;
        self.list.push(m);
        self.disabled.push(false);
        self.by_sym[name].replace(id)
    }

    pub fn undef(&mut self, name: Sym) -> Option<MacroId> {
        self.by_sym.get_mut(name as usize).and_then(Option::take)
    }

    /// Whether the identifier `name` currently names a macro.
    pub fn is_macro_name(&self, interner: &Interner, name: &[u8]) -> bool {
        let bit = filter_bit(name);
        if self.filter[bit / 64] & (1 << (bit % 64)) == 0 {
            return false;
        }
        std::str::from_utf8(name)
            .ok()
            .and_then(|n| interner.lookup(n))
            .and_then(|s| self.get(s))
            .is_some()
    }
}

/// A `#define` problem and where it is.
pub(crate) type DefineError = (Msg, FileSpan);

/// Parses the tokens after `#define` (the name first) into a macro.
pub(crate) fn parse_define(
    toks: &[Tok],
    interner: &Interner,
    span: &dyn Fn(&Tok) -> FileSpan,
    directive_end: FileSpan,
) -> Result<Macro, DefineError> {
    let Some(name) = toks.first() else {
        return Err((Msg::NoMacroName("define"), directive_end));
    };
    check_macro_name(name, interner, span)?;
    let mut rest = &toks[1..];
    let mut params = Vec::new();
    let mut variadic = false;
    let function_like = rest.first().is_some_and(|t| t.sym == sym::LPAREN && !t.has(flag::WS));
    if function_like {
        let lparen = rest[0];
        rest = &rest[1..];
        let mut closed = false;
        let mut expect_name = true;
        let mut last = lparen;
        while let Some(&t) = rest.first() {
            rest = &rest[1..];
            last = t;
            if t.sym == sym::RPAREN && (!expect_name || params.is_empty()) {
                closed = true;
                break;
            }
            if expect_name {
                if t.sym == sym::ELLIPSIS {
                    variadic = true;
                    params.push(sym::VA_ARGS);
                    match rest.first() {
                        Some(r) if r.sym == sym::RPAREN => {
                            rest = &rest[1..];
                            closed = true;
                        }
                        _ => {}
                    }
                    break;
                }
                if t.kind != Kind::Ident {
                    return Err((Msg::BadParam(interner.get(t.sym).into()), span(&t)));
                }
                if t.sym == sym::VA_ARGS {
                    return Err((Msg::VaArgsOutsideVariadic, span(&t)));
                }
                if params.contains(&t.sym) {
                    return Err((Msg::DuplicateParam(interner.get(t.sym).into()), span(&t)));
                }
                params.push(t.sym);
                expect_name = false;
            } else if t.sym == sym::COMMA {
                expect_name = true;
            } else {
                return Err((Msg::BadParamSeparator(interner.get(t.sym).into()), span(&t)));
            }
        }
        if !closed {
            let at = match rest.first() {
                Some(t) => span(t),
                None => {
                    let s = span(&last);
                    FileSpan::new(s.file, s.hi, s.hi)
                }
            };
            return Err((Msg::MissingParamParen, at));
        }
    }
    let body = parse_body(rest, &params, variadic, function_like, span)?;
    Ok(Macro {
        name: name.sym,
        kind: if function_like { MacroKind::Function } else { MacroKind::Object },
        params,
        variadic,
        body: Rc::from(body),
        def: span(name),
    })
}

/// Checks the name token of `#define`, `#undef`, `#ifdef`, `#ifndef` and `defined`.
pub(crate) fn check_macro_name(
    name: &Tok,
    interner: &Interner,
    span: &dyn Fn(&Tok) -> FileSpan,
) -> Result<(), DefineError> {
    if name.kind != Kind::Ident {
        return Err((Msg::MacroNameNotIdent(interner.get(name.sym).into()), span(name)));
    }
    if name.sym == sym::DEFINED {
        return Err((Msg::DefinedAsMacroName, span(name)));
    }
    Ok(())
}

fn parse_body(
    toks: &[Tok],
    params: &[Sym],
    variadic: bool,
    function_like: bool,
    span: &dyn Fn(&Tok) -> FileSpan,
) -> Result<Vec<Item>, DefineError> {
    let param_index = |t: &Tok| -> Option<u32> {
        if t.kind != Kind::Ident {
            return None;
        }
        params.iter().position(|&p| p == t.sym).map(|i| i as u32)
    };
    let mut body: Vec<Item> = Vec::with_capacity(toks.len());
    let mut i = 0;
    while i < toks.len() {
        let t = toks[i];
        // The first body token's leading whitespace is not part of the body.
        let ws = i > 0 && t.has(flag::WS);
        if t.sym == sym::VA_ARGS && !variadic {
            return Err((Msg::VaArgsOutsideVariadic, span(&t)));
        }
        let after_paste = matches!(body.last(), Some(Item::Paste { .. }));
        if t.sym == sym::HASHHASH && !after_paste {
            if body.is_empty() || i + 1 == toks.len() {
                return Err((Msg::PasteAtEdge, span(&t)));
            }
            body.push(Item::Paste { ws });
        } else if function_like && t.sym == sym::HASH {
            match toks.get(i + 1).and_then(param_index) {
                Some(idx) => {
                    body.push(Item::Str { idx, ws });
                    i += 1;
                }
                None => return Err((Msg::HashNotParam, span(&t))),
            }
        } else if let Some(idx) = param_index(&t) {
            body.push(Item::Param { idx, ws, raw: after_paste });
        } else {
            let mut t = t;
            t.set(flag::WS, ws);
            t.set(flag::DIRECT | flag::PLAIN | flag::NOEXPAND, false);
            body.push(Item::Tok(t));
        }
        i += 1;
    }
    // A parameter followed by `##` is used unexpanded too.
    for k in 0..body.len() {
        if let Item::Param { idx, ws, .. } = body[k] {
            if matches!(body.get(k + 1), Some(Item::Paste { .. })) {
                body[k] = Item::Param { idx, ws, raw: true };
            }
        }
    }
    if let Some(Item::Paste { .. }) = body.last() {
        let t = toks[toks.len() - 1];
        return Err((Msg::PasteAtEdge, span(&t)));
    }
    Ok(body)
}
