//! The expanded text being written, with its source map and line marks.

use super::LineMark;
use super::lexer::Kind;
use super::text::FileText;
use crate::source::{FileId, SourceMap};

pub(crate) struct Output {
    pub text: String,
    pub map: SourceMap,
    pub marks: Vec<LineMark>,
    /// Kind and last byte of the last token written, while nothing (not even a space) has been
    /// written after it on the line. Used to keep tokens from pasting together.
    pub last: Option<(Kind, u8)>,
    /// `(file, clean end)` of the last token written, when it was copied from a file.
    pub last_file_end: Option<(FileId, u32)>,
    limit: usize,
    /// Set when a write would have passed `limit`; nothing more is written.
    pub overflow: bool,
}

impl Output {
    pub fn new(root: FileId, limit: usize, capacity: usize) -> Output {
        Output {
            text: String::with_capacity(capacity.min(limit)),
            map: SourceMap::new(root),
            marks: Vec::new(),
            last: None,
            last_file_end: None,
            limit,
            overflow: false,
        }
    }

    fn room(&mut self, n: usize) -> bool {
        if self.overflow || self.text.len() + n > self.limit {
            self.overflow = true;
            false
        } else {
            true
        }
    }

    fn out(&self) -> u32 {
        self.text.len() as u32
    }

    /// Copies clean text `lo..hi` of `file`, mapping it byte for byte.
    pub fn copy(&mut self, ft: &FileText, file: FileId, lo: usize, hi: usize) {
        if hi <= lo || !self.room(hi - lo) {
            return;
        }
        let text = &mut self.text;
        let map = &mut self.map;
        ft.raw_runs(lo, hi, |c, raw, n| {
            map.push_file(text.len() as u32, n as u32, file, raw);
            text.push_str(&ft.clean[c..c + n]);
        });
    }

    /// Writes the space that replaces the comment starting at clean offset `at`.
    pub fn comment_space(&mut self, ft: &FileText, file: FileId, at: usize) {
        if !self.room(1) {
            return;
        }
        self.map.push_file(self.out(), 1, file, ft.raw(at as u32));
        self.text.push(' ');
        self.last = None;
    }

    /// Writes whitespace `lo..hi` of a file: blanks as they are, each comment as one space,
    /// newlines dropped (the line's newlines are written when the line ends).
    pub fn ws_region(&mut self, ft: &FileText, file: FileId, lo: usize, hi: usize) {
        let s = ft.clean.as_bytes();
        let hi = hi.min(s.len());
        let mut run = lo;
        let mut i = lo;
        while i < hi {
            match s[i] {
                b'\n' => {
                    self.copy(ft, file, run, i);
                    i += 1;
                    run = i;
                }
                b'/' if i + 1 < hi && s[i + 1] == b'*' => {
                    self.copy(ft, file, run, i);
                    self.comment_space(ft, file, i);
                    let mut j = i + 2;
                    while j + 1 < hi && !(s[j] == b'*' && s[j + 1] == b'/') {
                        j += 1;
                    }
                    i = (j + 2).min(hi);
                    run = i;
                }
                b'/' if i + 1 < hi && s[i + 1] == b'/' => {
                    self.copy(ft, file, run, i);
                    self.comment_space(ft, file, i);
                    let mut j = i;
                    while j < hi && s[j] != b'\n' {
                        j += 1;
                    }
                    i = j;
                    run = i;
                }
                _ => i += 1,
            }
        }
        self.copy(ft, file, run, hi);
        if hi > lo {
            self.last = None;
            self.last_file_end = None;
        }
    }

    /// Writes text that comes from no file (a space, a newline); it maps to the end of what
    /// came before it.
    pub fn inserted(&mut self, s: &str) {
        if self.room(s.len()) {
            self.text.push_str(s);
        }
        self.last = None;
        self.last_file_end = None;
    }

    /// Writes text made by macro expansion `e`.
    pub fn expanded(&mut self, s: &str, e: u32) {
        if self.room(s.len()) {
            self.map.push_expansion(self.out(), s.len() as u32, e);
            self.text.push_str(s);
        }
    }

    pub fn newlines(&mut self, n: usize) {
        for _ in 0..n {
            self.inserted("\n");
        }
    }

    /// Records that the output line starting here has presumed position `line` of `file`.
    pub fn mark(&mut self, file: FileId, line: u32, name: Option<String>) {
        let out = self.out();
        if let Some(last) = self.marks.last_mut() {
            if last.out == out {
                *last = LineMark { out, file, line, name };
                return;
            }
        }
        self.marks.push(LineMark { out, file, line, name });
    }

    /// Notes the token just written (for [`would_paste`]).
    pub fn note_token(&mut self, kind: Kind, text: &str, file_end: Option<(FileId, u32)>) {
        self.last = text.as_bytes().last().map(|&b| (kind, b));
        self.last_file_end = file_end;
    }

    /// Forgets the last token (at the start of a line).
    pub fn line_start(&mut self) {
        self.last = None;
        self.last_file_end = None;
    }
}

/// Whether writing a token of `kind` spelled `text` right after `prev` (no space) would read
/// back as different tokens, e.g. `-` `-` as `--`, `a` `b` as `ab`, `/` `/` as a comment.
pub(crate) fn would_paste(prev: Option<(Kind, u8)>, kind: Kind, text: &str) -> bool {
    let Some((pk, pb)) = prev else { return false };
    let Some(&c) = text.as_bytes().first() else {
        return false;
    };
    let word = |k: Kind| matches!(k, Kind::Ident | Kind::Number);
    let word_char = |b: u8| b.is_ascii_alphanumeric() || b == b'_';
    if word(pk) && (word(kind) || word_char(c)) {
        return true;
    }
    if pk == Kind::Number
        && (c == b'.' || ((c == b'+' || c == b'-') && matches!(pb, b'e' | b'E' | b'p' | b'P')))
    {
        return true;
    }
    if pb == b'.' && c.is_ascii_digit() {
        return true;
    }
    if pk == Kind::Punct && matches!(kind, Kind::Punct | Kind::Other) {
        const PAIRS: [&[u8; 2]; 22] = [
            b"++", b"--", b"<<", b">>", b"<=", b">=", b"==", b"!=", b"&&", b"||", b"*=", b"/=",
            b"%=", b"+=", b"-=", b"&=", b"^=", b"|=", b"->", b"##", b"//", b"/*",
        ];
        let pair = [pb, c];
        if PAIRS.iter().any(|p| **p == pair) || (pb == b'.' && c == b'.') {
            return true;
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pasting_is_detected_for_words_operators_and_comments() {
        let p = |k, b| Some((k, b));
        assert!(would_paste(p(Kind::Ident, b'a'), Kind::Ident, "b"));
        assert!(would_paste(p(Kind::Number, b'1'), Kind::Ident, "x"));
        assert!(would_paste(p(Kind::Punct, b'-'), Kind::Punct, "-"));
        assert!(would_paste(p(Kind::Punct, b'-'), Kind::Punct, ">"));
        assert!(would_paste(p(Kind::Punct, b'/'), Kind::Punct, "/"));
        assert!(would_paste(p(Kind::Punct, b'/'), Kind::Punct, "*"));
        assert!(would_paste(p(Kind::Number, b'e'), Kind::Punct, "+"));
        assert!(!would_paste(p(Kind::Punct, b'('), Kind::Ident, "x"));
        assert!(!would_paste(p(Kind::Ident, b'x'), Kind::Punct, ")"));
        assert!(!would_paste(p(Kind::Punct, b'+'), Kind::Punct, "-"));
        assert!(!would_paste(None, Kind::Ident, "x"));
    }
}
