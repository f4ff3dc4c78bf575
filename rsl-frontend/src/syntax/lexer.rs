//! A small tokenizer run before pest: its tokens give the item boundaries and the nesting
//! depth, and let error reporting find the tokens around a position; it reports lexical errors
//! (unterminated strings and comments, stray characters, bad numbers) with better messages
//! than a grammar failure would give; and it records the comments, which are blanked out of
//! the text pest parses. It recognises the same strings and numbers as `grammar.pest`, so a
//! file it accepts has the same token boundaries for pest.

use super::errors::LexErrorKind;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TokKind {
    /// A name or keyword.
    Word,
    Number,
    /// A character constant `'a'`.
    Char,
    Str,
    /// An operator or punctuation mark.
    Punct,
}

/// One token: its kind and byte range in the text given to [`lex`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Token {
    pub kind: TokKind,
    pub lo: u32,
    pub hi: u32,
}

impl Token {
    pub fn text<'t>(&self, src: &'t str) -> &'t str {
        &src[self.lo as usize..self.hi as usize]
    }

    /// True for a punctuation token spelled `p`.
    pub fn is_punct(&self, src: &str, p: &str) -> bool {
        self.kind == TokKind::Punct && self.text(src) == p
    }

    /// True for a word token spelled `w`.
    pub fn is_word(&self, src: &str, w: &str) -> bool {
        self.kind == TokKind::Word && self.text(src) == w
    }
}

/// A lexical error: what and where (byte range in the text).
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct LexError {
    pub kind: LexErrorKind,
    pub lo: u32,
    pub hi: u32,
}

/// The tokens of a text and the lexical errors found in it, both in text order.
#[derive(Debug, Default)]
pub(crate) struct Lexed {
    pub tokens: Vec<Token>,
    pub errors: Vec<LexError>,
    /// Byte ranges of comments and `#` lines, in order.
    pub comments: Vec<(u32, u32)>,
}

impl Lexed {
    /// `src` with every comment replaced by spaces (newlines kept), so that byte offsets stay
    /// the same. This is the text pest parses.
    pub fn blanked<'s>(&self, src: &'s str) -> std::borrow::Cow<'s, str> {
        if self.comments.is_empty() {
            return std::borrow::Cow::Borrowed(src);
        }
        let mut bytes = src.as_bytes().to_vec();
        for &(lo, hi) in &self.comments {
            for b in &mut bytes[lo as usize..hi as usize] {
                if *b != b'\n' {
                    *b = b' ';
                }
            }
        }
        // Only whole characters inside comments were replaced, by ASCII spaces.
        std::borrow::Cow::Owned(String::from_utf8(bytes).unwrap_or_else(|_| src.to_string()))
    }

    /// Index of the first token that starts at or after `pos`.
    pub fn first_at_or_after(&self, pos: u32) -> usize {
        self.tokens.partition_point(|t| t.lo < pos)
    }
}

/// Two-character operators (tried before the one-character ones). `++` and `--` are not RSL
/// operators: they lex as two tokens, so `a--b` is `a - -b`.
const PUNCT2: [&str; 11] = ["&&", "||", "==", "!=", "<=", ">=", "+=", "-=", "*=", "/=", "->"];
const PUNCT1: &[u8] = b"()[]{},;?:+-*/^.!<>=";

/// Splits `src` into tokens. Never fails: errors are collected and lexing goes on after them.
pub(crate) fn lex(src: &str) -> Lexed {
    let b = src.as_bytes();
    let mut out = Lexed::default();
    let mut i = 0usize;
    // True while only white space has been seen since the start of the line.
    let mut line_start = true;
    let err = |out: &mut Lexed, kind, lo: usize, hi: usize| {
        out.errors.push(LexError { kind, lo: lo as u32, hi: hi as u32 })
    };
    while i < b.len() {
        let c = b[i];
        match c {
            b'\n' => {
                i += 1;
                line_start = true;
                continue;
            }
            b' ' | b'\t' | b'\r' | 0x0B | 0x0C => {
                i += 1;
                continue;
            }
            _ => {}
        }
        let start = i;
        if c == b'#' {
            // A kept preprocessor line (`#pragma`, `#line`): skipped to the end of the line.
            if !line_start {
                err(&mut out, LexErrorKind::StrayHash, i, i + 1);
            }
            i = line_end(b, i);
            out.comments.push((start as u32, i as u32));
            continue;
        }
        line_start = false;
        if c == b'/' && b.get(i + 1) == Some(&b'*') {
            match find(b, i + 2, b"*/") {
                Some(end) => {
                    i = end + 2;
                    out.comments.push((start as u32, i as u32));
                }
                None => {
                    err(&mut out, LexErrorKind::UnterminatedComment, i, i + 2);
                    i = b.len();
                }
            }
            continue;
        }
        if c == b'/' && b.get(i + 1) == Some(&b'/') {
            i = line_end(b, i);
            out.comments.push((start as u32, i as u32));
            continue;
        }
        if c.is_ascii_alphabetic() || c == b'_' {
            while i < b.len() && (b[i].is_ascii_alphanumeric() || b[i] == b'_') {
                i += 1;
            }
            push(&mut out, TokKind::Word, start, i);
            continue;
        }
        if c.is_ascii_digit() || (c == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            i = number_end(b, i);
            let mut j = i;
            while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                j += 1;
            }
            if j > i {
                err(&mut out, LexErrorKind::BadNumberSuffix, start, j);
                i = j;
            } else {
                push(&mut out, TokKind::Number, start, i);
            }
            continue;
        }
        if c == b'"' || c == b'\'' {
            match quoted_end(b, i, c) {
                Some(end) => {
                    i = end;
                    if c == b'\'' && end == start + 2 {
                        err(&mut out, LexErrorKind::EmptyChar, start, end);
                    } else {
                        let kind = if c == b'"' { TokKind::Str } else { TokKind::Char };
                        push(&mut out, kind, start, end);
                    }
                }
                None => {
                    let kind = if c == b'"' {
                        LexErrorKind::UnterminatedString
                    } else {
                        LexErrorKind::UnterminatedChar
                    };
                    err(&mut out, kind, start, start + 1);
                    i = line_end(b, i);
                }
            }
            continue;
        }
        if PUNCT2.iter().any(|p| b[i..].starts_with(p.as_bytes())) {
            push(&mut out, TokKind::Punct, i, i + 2);
            i += 2;
            continue;
        }
        if PUNCT1.contains(&c) {
            push(&mut out, TokKind::Punct, i, i + 1);
            i += 1;
            continue;
        }
        // Anything else: one (possibly multi-byte) character that RSL has no use for. A run
        // of them on one line (binary data, pasted text) is one error, not one per character.
        let len = src[i..].chars().next().map_or(1, char::len_utf8);
        match out.errors.last_mut() {
            Some(last)
                if last.kind == LexErrorKind::UnexpectedChar
                    && b[last.hi as usize..i].iter().all(|&c| c == b' ' || c == b'\t') =>
            {
                last.hi = (i + len) as u32;
            }
            _ => err(&mut out, LexErrorKind::UnexpectedChar, i, i + len),
        }
        i += len;
    }
    out
}

fn push(out: &mut Lexed, kind: TokKind, lo: usize, hi: usize) {
    out.tokens.push(Token { kind, lo: lo as u32, hi: hi as u32 });
}

fn line_end(b: &[u8], mut i: usize) -> usize {
    while i < b.len() && b[i] != b'\n' {
        i += 1;
    }
    i
}

fn find(b: &[u8], from: usize, pat: &[u8]) -> Option<usize> {
    b.get(from..)?.windows(pat.len()).position(|w| w == pat).map(|p| p + from)
}

/// End (exclusive) of a string or character literal starting at `i`, or `None` when a newline
/// or the end of the text comes first. A backslash escapes the next byte (also a newline).
fn quoted_end(b: &[u8], i: usize, quote: u8) -> Option<usize> {
    let mut j = i + 1;
    while j < b.len() {
        match b[j] {
            c if c == quote => return Some(j + 1),
            b'\\' => j += 2,
            b'\n' => return None,
            _ => j += 1,
        }
    }
    None
}

fn digits(b: &[u8], mut i: usize, hex: bool) -> usize {
    while i < b.len() && (b[i].is_ascii_digit() || (hex && b[i].is_ascii_hexdigit())) {
        i += 1;
    }
    i
}

/// Length of an exponent (`e-3`, `p+4`) at `i`, or 0 when there is none.
fn exponent(b: &[u8], i: usize, letters: &[u8]) -> usize {
    if i < b.len() && letters.contains(&b[i]) {
        let mut j = i + 1;
        if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
            j += 1;
        }
        let k = digits(b, j, false);
        if k > j {
            return k - i;
        }
    }
    0
}

fn float_suffix(b: &[u8], i: usize) -> usize {
    usize::from(i < b.len() && matches!(b[i], b'f' | b'F' | b'l' | b'L'))
}

fn int_suffix(b: &[u8], i: usize) -> usize {
    let rest = &b[i.min(b.len())..];
    let is_u = |c: &u8| *c == b'u' || *c == b'U';
    let long = |r: &[u8]| {
        if r.starts_with(b"ll") || r.starts_with(b"LL") {
            2
        } else {
            usize::from(r.first().is_some_and(|c| *c == b'l' || *c == b'L'))
        }
    };
    if rest.first().is_some_and(is_u) {
        1 + long(&rest[1..])
    } else {
        let l = long(rest);
        if l > 0 { l + usize::from(rest.get(l).is_some_and(is_u)) } else { 0 }
    }
}

/// End of the number starting at `i`, by the same ordered alternatives as `grammar.pest`:
/// hex float, hex integer, decimal float, decimal integer.
pub(crate) fn number_end(b: &[u8], i: usize) -> usize {
    let hex = b.len() > i + 1 && b[i] == b'0' && (b[i + 1] == b'x' || b[i + 1] == b'X');
    if hex {
        let m = i + 2;
        let int_end = digits(b, m, true);
        // hex float: digits* . digits+ | digits+ .?  then a mandatory p exponent
        let mut mant_end = None;
        if int_end < b.len() && b[int_end] == b'.' {
            let frac_end = digits(b, int_end + 1, true);
            if frac_end > int_end + 1 || int_end > m {
                mant_end = Some(frac_end);
            }
        } else if int_end > m {
            mant_end = Some(int_end);
        }
        if let Some(me) = mant_end {
            let e = exponent(b, me, b"pP");
            if e > 0 {
                return me + e + float_suffix(b, me + e);
            }
        }
        if int_end > m {
            return int_end + int_suffix(b, int_end);
        }
    }
    let int_end = digits(b, i, false);
    if int_end < b.len() && b[int_end] == b'.' {
        let frac_end = digits(b, int_end + 1, false);
        if int_end > i || frac_end > int_end + 1 {
            let e = exponent(b, frac_end, b"eE");
            return frac_end + e + float_suffix(b, frac_end + e);
        }
    }
    let e = exponent(b, int_end, b"eE");
    if e > 0 {
        return int_end + e + float_suffix(b, int_end + e);
    }
    if int_end < b.len() && (b[int_end] == b'f' || b[int_end] == b'F') {
        return int_end + 1;
    }
    int_end + int_suffix(b, int_end)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn texts(src: &str) -> Vec<&str> {
        lex(src).tokens.iter().map(|t| t.text(src)).collect()
    }

    #[test]
    fn splits_operators_numbers_and_names() {
        assert_eq!(
            texts("a->b += 1.5e-3f; x<=y&&!z"),
            ["a", "->", "b", "+=", "1.5e-3f", ";", "x", "<=", "y", "&&", "!", "z"]
        );
        assert_eq!(texts("a--b"), ["a", "-", "-", "b"]);
        assert_eq!(texts("0x1Fu .5 1. 017 0x1.8p3"), ["0x1Fu", ".5", "1.", "017", "0x1.8p3"]);
    }

    #[test]
    fn skips_comments_and_hash_lines() {
        assert_eq!(texts("#pragma x\na /* b */ c // d\n  # line 3\ne"), ["a", "c", "e"]);
        let l = lex("a # b");
        assert_eq!(l.errors[0].kind, LexErrorKind::StrayHash);
    }

    #[test]
    fn reports_unterminated_literals() {
        let l = lex("x = \"abc\ny");
        assert_eq!(l.errors[0].kind, LexErrorKind::UnterminatedString);
        assert_eq!((l.errors[0].lo, l.errors[0].hi), (4, 5));
        assert_eq!(texts("x = \"abc\ny"), ["x", "=", "y"]);
        let l = lex("a /* b");
        assert_eq!(l.errors[0].kind, LexErrorKind::UnterminatedComment);
    }

    #[test]
    fn reports_bad_suffixes_and_characters() {
        let l = lex("1abc @ é");
        let kinds: Vec<_> = l.errors.iter().map(|e| e.kind).collect();
        assert_eq!(kinds, [LexErrorKind::BadNumberSuffix, LexErrorKind::UnexpectedChar]);
        // `@ é` is one run of stray characters: one error from the `@` to the end of `é`.
        assert_eq!((l.errors[1].lo, l.errors[1].hi), (5, 9));
        // Stray characters separated by other tokens stay separate errors.
        assert_eq!(lex("@ x @").errors.len(), 2);
    }
}
