//! Finding top-level item boundaries with a brace scan, so that each item is parsed on its
//! own and an error in one item does not hide the errors of the next.
//!
//! An item ends at a `}` that closes its outermost brace (a following `;` is kept with it), or
//! at a `;` outside every bracket (`plugin "x";`). Parentheses are tracked only outside braces.
//! A `{` inside them after `=` or `,` is an array default (`float k[2] = {0, 1}`); any other `{`
//! starts a body and forgives an unclosed `(` before it, so a broken parameter list does not
//! swallow the rest of the file.

use super::lexer::{TokKind, Token};

/// What the scan found: a run of tokens to parse, or a `}` with nothing to close.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Piece {
    /// Tokens `first..end` form one item.
    Item { first: usize, end: usize },
    /// Token `at` is a `}` outside every item.
    UnmatchedClose { at: usize },
}

pub(crate) fn split(tokens: &[Token], src: &str) -> Vec<Piece> {
    let mut pieces = Vec::new();
    let mut start = 0usize;
    let mut braces = 0usize;
    let mut parens = 0usize;
    let mut i = 0usize;
    while i < tokens.len() {
        let t = &tokens[i];
        let mut end_after = None;
        if t.kind == TokKind::Punct {
            match t.text(src) {
                "{" => {
                    let initializer = braces > 0
                        || (parens > 0
                            && i > 0
                            && (tokens[i - 1].is_punct(src, "=")
                                || tokens[i - 1].is_punct(src, ",")));
                    if !initializer {
                        parens = 0;
                    }
                    braces += 1;
                }
                "}" if braces == 0 => {
                    if i > start {
                        pieces.push(Piece::Item { first: start, end: i });
                    }
                    pieces.push(Piece::UnmatchedClose { at: i });
                    start = i + 1;
                }
                "}" => {
                    braces -= 1;
                    if braces == 0 && parens == 0 {
                        let semi = tokens.get(i + 1).is_some_and(|n| n.is_punct(src, ";"));
                        end_after = Some(if semi { i + 1 } else { i });
                    }
                }
                "(" | "[" if braces == 0 => parens += 1,
                ")" | "]" if braces == 0 => parens = parens.saturating_sub(1),
                ";" if braces == 0 && parens == 0 => end_after = Some(i),
                _ => {}
            }
        }
        if let Some(last) = end_after {
            pieces.push(Piece::Item { first: start, end: last + 1 });
            start = last + 1;
            i = last;
        }
        i += 1;
    }
    if start < tokens.len() {
        pieces.push(Piece::Item { first: start, end: tokens.len() });
    }
    pieces
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::lexer::lex;

    fn items(src: &str) -> Vec<String> {
        let toks = lex(src).tokens;
        split(&toks, src)
            .into_iter()
            .map(|p| match p {
                Piece::Item { first, end } => {
                    src[toks[first].lo as usize..toks[end - 1].hi as usize].to_string()
                }
                Piece::UnmatchedClose { .. } => "<}>".to_string(),
            })
            .collect()
    }

    #[test]
    fn splits_at_closing_braces_and_top_level_semicolons() {
        assert_eq!(
            items("plugin \"a\"; surface s(float a = 1; float b = 2) { x; } class c() {};"),
            ["plugin \"a\";", "surface s(float a = 1; float b = 2) { x; }", "class c() {};"]
        );
        assert_eq!(items("f() { } } g() { }"), ["f() { }", "<}>", "g() { }"]);
        // An unclosed `(` is forgiven at the next `{`.
        assert_eq!(items("f(float a; { } g() {}"), ["f(float a; { }", "g() {}"]);
        // Array defaults in a parameter list are not bodies.
        assert_eq!(
            items("surface s(float k[2] = {0, 1}, j[1] = {{2}}) { } g() {}"),
            ["surface s(float k[2] = {0, 1}, j[1] = {{2}}) { }", "g() {}"]
        );
    }
}
