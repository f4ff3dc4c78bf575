//! Preprocessing tokens as the expander moves them around: an interned spelling, a kind, a few
//! flags, and where the token came from.

use std::rc::Rc;

use super::hash::FxHashMap;
pub(crate) use super::lexer::Kind;
use crate::source::FileId;

/// An interned spelling.
pub(crate) type Sym = u32;

/// Spellings interned first, at fixed numbers.
pub(crate) mod sym {
    use super::Sym;
    pub const LPAREN: Sym = 0;
    pub const RPAREN: Sym = 1;
    pub const COMMA: Sym = 2;
    pub const HASH: Sym = 3;
    pub const HASHHASH: Sym = 4;
    pub const ELLIPSIS: Sym = 5;
    pub const DEFINED: Sym = 6;
    pub const VA_ARGS: Sym = 7;
    pub const ONE: Sym = 8;
    pub const ZERO: Sym = 9;
    pub const EMPTY: Sym = 10;
    pub(super) const PRESET: [&str; 11] =
        ["(", ")", ",", "#", "##", "...", "defined", "__VA_ARGS__", "1", "0", ""];
}

/// Token flags.
pub(crate) mod flag {
    /// Whitespace (or a comment, or a newline) came before the token.
    pub const WS: u8 = 1;
    /// The whitespace before the token, in its file, holds blanks only (no comment, no newline),
    /// so it can be copied as it is.
    pub const PLAIN: u8 = 2;
    /// Read straight from the file being processed, not taken through a macro: it is output
    /// with the original text before it.
    pub const DIRECT: u8 = 4;
    /// "Painted blue": an identifier naming a macro that was being expanded when the
    /// identifier was produced. It never expands again.
    pub const NOEXPAND: u8 = 8;
}

/// Where a token's text comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Origin {
    /// The token's spelling is the clean text of `file` at `off`.
    File { file: FileId, off: u32 },
    /// Made by a macro body; an index into the source map's expansions.
    Exp(u32),
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Tok {
    pub sym: Sym,
    pub kind: Kind,
    pub flags: u8,
    pub origin: Origin,
    /// For a token read from a file: clean offset where the whitespace before it starts.
    pub ws_start: u32,
}

impl Tok {
    pub fn has(&self, f: u8) -> bool {
        self.flags & f != 0
    }

    pub fn set(&mut self, f: u8, on: bool) {
        if on {
            self.flags |= f;
        } else {
            self.flags &= !f;
        }
    }

    /// A token made by the expander (not read from a file).
    pub fn made(sym: Sym, kind: Kind, ws: bool, origin: Origin) -> Tok {
        Tok { sym, kind, flags: if ws { flag::WS } else { 0 }, origin, ws_start: 0 }
    }
}

/// Every spelling seen, each stored once.
pub(crate) struct Interner {
    map: FxHashMap<Rc<str>, Sym>,
    strs: Vec<Rc<str>>,
}

impl Interner {
    pub fn new() -> Interner {
        let mut i = Interner { map: FxHashMap::default(), strs: Vec::new() };
        for s in sym::PRESET {
            i.intern(s);
        }
        i
    }

    pub fn intern(&mut self, s: &str) -> Sym {
        if let Some(&id) = self.map.get(s) {
            return id;
        }
        let rc: Rc<str> = Rc::from(s);
        let id = self.strs.len() as Sym;
        self.strs.push(rc.clone());
        self.map.insert(rc, id);
        id
    }

    /// The symbol of a spelling already interned.
    pub fn lookup(&self, s: &str) -> Option<Sym> {
        self.map.get(s).copied()
    }

    pub fn get(&self, sym: Sym) -> &str {
        &self.strs[sym as usize]
    }

    /// A shared handle to a spelling, to keep while the interner is borrowed mutably.
    pub fn rc(&self, sym: Sym) -> Rc<str> {
        self.strs[sym as usize].clone()
    }
}
