//! Splitting clean text into preprocessing tokens, and the quick scans for lines that need no
//! tokens (text lines without macros, lines inside skipped conditional blocks).
//!
//! Tokens follow C: identifiers, pp-numbers (`1`, `0x1F`, `1.5e-3f`, also `1e+x`), string and
//! character literals, punctuators (longest match), and any other single character. Blanks are
//! space, tab, CR, vertical tab and form feed; comments count as blanks. An unterminated literal
//! runs to the end of its line as one "other" token and is not an error here: in skipped blocks
//! it is legal (prose with apostrophes), elsewhere the parser reports it.

/// What a preprocessing token is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Kind {
    Ident,
    Number,
    Str,
    Char,
    Punct,
    Other,
    /// The empty token that stands for an empty macro argument next to `##` (never output).
    Placemarker,
}

pub(crate) fn is_blank(b: u8) -> bool {
    matches!(b, b' ' | b'\t' | b'\r' | 0x0b | 0x0c)
}

pub(crate) fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_'
}

pub(crate) fn is_ident_char(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

const PUNCT3: [&[u8]; 3] = [b"...", b"<<=", b">>="];
const PUNCT2: [&[u8]; 20] = [
    b"->", b"++", b"--", b"<<", b">>", b"<=", b">=", b"==", b"!=", b"&&", b"||", b"*=", b"/=",
    b"%=", b"+=", b"-=", b"&=", b"^=", b"|=", b"##",
];
const PUNCT1: &[u8] = b"[](){}.&*+-~!/%<>^|?:;=,#";

/// Length of the punctuator at the start of `s`, if one starts there.
fn punct_len(s: &[u8]) -> Option<usize> {
    if s.len() >= 3 && PUNCT3.iter().any(|p| s[..3] == **p) {
        return Some(3);
    }
    if s.len() >= 2 && PUNCT2.iter().any(|p| s[..2] == **p) {
        return Some(2);
    }
    match s.first() {
        Some(b) if PUNCT1.contains(b) => Some(1),
        _ => None,
    }
}

/// Length of the UTF-8 character whose first byte is `b`.
fn char_len(b: u8) -> usize {
    match b {
        0xF0..=0xFF => 4,
        0xE0..=0xEF => 3,
        0xC0..=0xDF => 2,
        _ => 1,
    }
}

/// End of the pp-number starting at `i`.
fn number_end(s: &[u8], mut i: usize) -> usize {
    i += 1;
    while i < s.len() {
        let c = s[i];
        let sign_after_exponent =
            (c == b'+' || c == b'-') && matches!(s[i - 1], b'e' | b'E' | b'p' | b'P');
        if !(is_ident_char(c) || c == b'.' || sign_after_exponent) {
            break;
        }
        i += 1;
    }
    i
}

/// End of the string or character literal starting at `i`, and whether it was terminated on
/// its line. Unterminated, it stops before the line's `\n` (or `\r\n`).
fn literal_end(s: &[u8], i: usize) -> (usize, bool) {
    let quote = s[i];
    let mut j = i + 1;
    while j < s.len() {
        match s[j] {
            b'\n' => return (j, false),
            b'\r' if s.get(j + 1) == Some(&b'\n') => return (j, false),
            b'\\' if j + 1 < s.len() && s[j + 1] != b'\n' => j += 2,
            c if c == quote => return (j + 1, true),
            _ => j += 1,
        }
    }
    (s.len(), false)
}

/// End of the block comment whose `/*` is at `i`, or `None` if it never ends.
fn block_comment_end(s: &[u8], i: usize) -> Option<usize> {
    let mut j = i + 2;
    while j + 1 < s.len() {
        if s[j] == b'*' && s[j + 1] == b'/' {
            return Some(j + 2);
        }
        j += 1;
    }
    None
}

fn line_end(s: &[u8], i: usize) -> usize {
    s[i..].iter().position(|&b| b == b'\n').map_or(s.len(), |p| i + p)
}

/// What [`Cursor::skip_ws`] skipped.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Ws {
    /// Only blanks, no comment (and so no newline inside one).
    pub plain: bool,
    /// Offset of a `/*` that has no end; the cursor is then at the end of the text.
    pub unterminated: Option<usize>,
}

/// A position in clean text, moving forward over blanks, comments and tokens.
pub(crate) struct Cursor<'a> {
    s: &'a [u8],
    pub pos: usize,
}

impl<'a> Cursor<'a> {
    pub fn new(text: &'a str, pos: usize) -> Cursor<'a> {
        Cursor { s: text.as_bytes(), pos: pos.min(text.len()) }
    }

    pub fn peek(&self) -> Option<u8> {
        self.s.get(self.pos).copied()
    }

    #[cfg(test)]
    pub fn at_end(&self) -> bool {
        self.pos >= self.s.len()
    }

    /// At the end of the logical line: a `\n` or the end of the text.
    pub fn at_eol(&self) -> bool {
        matches!(self.peek(), None | Some(b'\n'))
    }

    /// Skips blanks and comments, stopping at a `\n` that is not inside a block comment.
    pub fn skip_ws(&mut self) -> Ws {
        let mut ws = Ws { plain: true, unterminated: None };
        while let Some(b) = self.peek() {
            if is_blank(b) {
                self.pos += 1;
            } else if b == b'/' && self.s.get(self.pos + 1) == Some(&b'*') {
                ws.plain = false;
                match block_comment_end(self.s, self.pos) {
                    Some(end) => self.pos = end,
                    None => {
                        ws.unterminated = Some(self.pos);
                        self.pos = self.s.len();
                    }
                }
            } else if b == b'/' && self.s.get(self.pos + 1) == Some(&b'/') {
                ws.plain = false;
                self.pos = line_end(self.s, self.pos);
            } else {
                break;
            }
        }
        ws
    }

    /// Lexes the token at the cursor (which must not be at a blank, a comment or the end of a
    /// line): its kind and byte range.
    pub fn token(&mut self) -> Option<(Kind, usize, usize)> {
        let s = self.s;
        let i = self.pos;
        let b = *s.get(i)?;
        if b == b'\n' {
            return None;
        }
        let (kind, end) = if is_ident_start(b) {
            let mut j = i + 1;
            while j < s.len() && is_ident_char(s[j]) {
                j += 1;
            }
            (Kind::Ident, j)
        } else if b.is_ascii_digit()
            || (b == b'.' && s.get(i + 1).is_some_and(|c| c.is_ascii_digit()))
        {
            (Kind::Number, number_end(s, i))
        } else if b == b'"' || b == b'\'' {
            match literal_end(s, i) {
                (end, true) if b == b'"' => (Kind::Str, end),
                (end, true) => (Kind::Char, end),
                (end, false) => (Kind::Other, end),
            }
        } else if let Some(n) = punct_len(&s[i..]) {
            (Kind::Punct, i + n)
        } else {
            (Kind::Other, (i + char_len(b)).min(s.len()))
        };
        self.pos = end;
        Some((kind, i, end))
    }

    /// Moves to the end of the logical line without making tokens (literals and comments are
    /// still recognised, so that a `"/*"` does not open a comment). Returns the offset of an
    /// unterminated block comment, if one was met.
    pub fn skip_line(&mut self) -> Option<usize> {
        let s = self.s;
        while let Some(b) = self.peek() {
            match b {
                b'\n' => break,
                b'/' if s.get(self.pos + 1) == Some(&b'*') => {
                    match block_comment_end(s, self.pos) {
                        Some(end) => self.pos = end,
                        None => {
                            let at = self.pos;
                            self.pos = s.len();
                            return Some(at);
                        }
                    }
                }
                b'/' if s.get(self.pos + 1) == Some(&b'/') => self.pos = line_end(s, self.pos),
                b'"' | b'\'' => self.pos = literal_end(s, self.pos).0,
                _ => self.pos += 1,
            }
        }
        None
    }
}

/// The first token of `text`: its kind and length (used to check a `##` result).
pub(crate) fn first_token(text: &str) -> Option<(Kind, usize)> {
    let mut c = Cursor::new(text, 0);
    let (kind, start, end) = c.token()?;
    if start != 0 {
        return None;
    }
    Some((kind, end))
}

/// The result of [`scan_text_line`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct LineScan {
    /// Where the logical line ends (its `\n`, or the end of the text).
    pub end: usize,
    /// An identifier for which `is_macro` said yes; the scan stopped there.
    pub has_macro: bool,
    /// Offset of an unterminated `/*`.
    pub unterminated: Option<usize>,
}

/// Scans the logical line starting at `pos` for identifiers that name macros, recording the
/// block and line comments it passes in `comments` (as byte ranges).
pub(crate) fn scan_text_line(
    text: &str,
    pos: usize,
    comments: &mut Vec<(usize, usize)>,
    mut is_macro: impl FnMut(&[u8]) -> bool,
) -> LineScan {
    let s = text.as_bytes();
    let mut i = pos;
    let mut scan = LineScan { end: s.len(), has_macro: false, unterminated: None };
    while i < s.len() {
        let b = s[i];
        match b {
            b'\n' => {
                scan.end = i;
                return scan;
            }
            b'/' if s.get(i + 1) == Some(&b'*') => match block_comment_end(s, i) {
                Some(end) => {
                    comments.push((i, end));
                    i = end;
                }
                None => {
                    comments.push((i, s.len()));
                    scan.unterminated = Some(i);
                    return scan;
                }
            },
            b'/' if s.get(i + 1) == Some(&b'/') => {
                let end = line_end(s, i);
                comments.push((i, end));
                i = end;
            }
            b'"' | b'\'' => i = literal_end(s, i).0,
            b'0'..=b'9' => i = number_end(s, i),
            b'.' if s.get(i + 1).is_some_and(|c| c.is_ascii_digit()) => i = number_end(s, i),
            _ if is_ident_start(b) => {
                let start = i;
                i += 1;
                while i < s.len() && is_ident_char(s[i]) {
                    i += 1;
                }
                if is_macro(&s[start..i]) {
                    scan.has_macro = true;
                    scan.end = i;
                    return scan;
                }
            }
            _ => i += 1,
        }
    }
    scan
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tokens(text: &str) -> Vec<(Kind, &str)> {
        let mut c = Cursor::new(text, 0);
        let mut out = Vec::new();
        loop {
            c.skip_ws();
            if c.at_eol() {
                if c.at_end() {
                    break;
                }
                c.pos += 1;
                continue;
            }
            let (k, a, b) = c.token().unwrap();
            out.push((k, &text[a..b]));
        }
        out
    }

    #[test]
    fn lexes_c_tokens_with_longest_punctuators() {
        use Kind::*;
        assert_eq!(
            tokens("a+++b <<= 0x1e+1 .5f x->y ... 'c' \"s\\\"t\" @"),
            vec![
                (Ident, "a"),
                (Punct, "++"),
                (Punct, "+"),
                (Ident, "b"),
                (Punct, "<<="),
                (Number, "0x1e+1"),
                (Number, ".5f"),
                (Ident, "x"),
                (Punct, "->"),
                (Ident, "y"),
                (Punct, "..."),
                (Char, "'c'"),
                (Str, "\"s\\\"t\""),
                (Other, "@"),
            ]
        );
    }

    #[test]
    fn unterminated_literals_run_to_the_end_of_the_line() {
        use Kind::*;
        assert_eq!(
            tokens("don't /* x */\r\nb"),
            vec![(Ident, "don"), (Other, "'t /* x */"), (Ident, "b")]
        );
    }

    #[test]
    fn comments_are_blanks_and_block_comments_span_lines() {
        let mut c = Cursor::new("  /* a\nb */ // c\nx", 0);
        let ws = c.skip_ws();
        assert!(!ws.plain);
        assert_eq!(c.pos, 16);
        let mut c = Cursor::new("x /* never", 1);
        assert_eq!(c.skip_ws().unterminated, Some(2));
        assert!(c.at_end());
    }

    #[test]
    fn non_ascii_and_nul_are_single_other_tokens() {
        assert_eq!(tokens("é\0"), vec![(Kind::Other, "é"), (Kind::Other, "\0")]);
    }

    #[test]
    fn line_scan_skips_literals_numbers_and_comments() {
        let mut comments = Vec::new();
        let text = "x = \"M\" + 0xM1 /* M */ + y; // M\nM";
        let scan = scan_text_line(text, 0, &mut comments, |n| n == b"M");
        assert!(!scan.has_macro);
        assert_eq!(scan.end, 32);
        assert_eq!(comments, vec![(15, 22), (28, 32)]);
        let scan = scan_text_line(text, 33, &mut comments, |n| n == b"M");
        assert!(scan.has_macro);
    }
}
