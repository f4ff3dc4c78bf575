//! The nesting pre-check: before pest (a recursive-descent parser) sees an item, measure how
//! deeply its constructs nest and refuse more than [`MAX_NESTING`](super::MAX_NESTING) levels.
//!
//! A level is an open bracket `(` `[` `{`, an open `?` waiting for its `:`, or the unbraced body
//! of `if`, `else`, `while`, `for`, `illuminance`, `illuminate`, `solar` or `gather`, which
//! lasts until the statement ends. The count follows the grammar closely enough that it never
//! under-counts what pest will recurse through (`else if` chains are a loop in the grammar and
//! cost nothing here either).

use super::lexer::{TokKind, Token};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Level {
    /// `(`; `header` is set for the header of a construct (`if (...)`), and tells whether its
    /// body may be followed by `else`.
    Paren {
        header: Option<bool>,
    },
    Bracket,
    /// `{`; `body` is set when the brace block is the body of a construct.
    Brace {
        body: Option<bool>,
    },
    Question,
    /// An unbraced construct body; `takes_else` for `if` and `gather`.
    Body {
        takes_else: bool,
    },
}

/// `Err(i)`: token `i` is where the nesting first goes past `limit`.
pub(crate) fn check(tokens: &[Token], src: &str, limit: usize) -> Result<(), usize> {
    let mut stack: Vec<Level> = Vec::new();
    // Set after a construct keyword: the next `(` is its header.
    let mut header_pending: Option<bool> = None;
    // Set after a header's `)` or `else`: the next token starts the body.
    let mut expect_body: Option<bool> = None;
    let next_is_else = |i: usize| tokens.get(i + 1).is_some_and(|t| t.is_word(src, "else"));

    for (i, tok) in tokens.iter().enumerate() {
        let text = tok.text(src);
        let is_punct = tok.kind == TokKind::Punct;
        if let Some(takes_else) = expect_body.take() {
            if is_punct && text == "{" {
                stack.push(Level::Brace { body: Some(takes_else) });
                if stack.len() > limit {
                    return Err(i);
                }
                continue;
            }
            if is_punct && text == ";" {
                // An empty body.
                if !(takes_else && next_is_else(i)) {
                    end_statement(&mut stack, next_is_else(i));
                }
                continue;
            }
            stack.push(Level::Body { takes_else });
            if stack.len() > limit {
                return Err(i);
            }
        }
        if tok.kind == TokKind::Word {
            match text {
                "if" | "gather" => header_pending = Some(true),
                "while" | "for" | "illuminance" | "illuminate" | "solar" => {
                    header_pending = Some(false)
                }
                "else" => {
                    let else_if = tokens.get(i + 1).is_some_and(|t| t.is_word(src, "if"));
                    if !else_if {
                        expect_body = Some(false);
                    }
                }
                _ => {}
            }
            continue;
        }
        if !is_punct {
            continue;
        }
        match text {
            "(" => {
                stack.push(Level::Paren { header: header_pending.take() });
            }
            "[" => stack.push(Level::Bracket),
            "{" => stack.push(Level::Brace { body: None }),
            "?" => stack.push(Level::Question),
            ":" if stack.last() == Some(&Level::Question) => {
                stack.pop();
            }
            ")" | "]" => {
                while stack.last() == Some(&Level::Question) {
                    stack.pop();
                }
                match (text, stack.last().copied()) {
                    (")", Some(Level::Paren { header })) => {
                        stack.pop();
                        expect_body = header;
                    }
                    ("]", Some(Level::Bracket)) => {
                        stack.pop();
                    }
                    // A mismatched bracket: the grammar reports it.
                    _ => {}
                }
            }
            "}" => {
                let Some(open) = stack.iter().rposition(|l| matches!(l, Level::Brace { .. }))
                else {
                    continue;
                };
                let Level::Brace { body } = stack[open] else {
                    continue;
                };
                stack.truncate(open);
                match body {
                    Some(true) if next_is_else(i) => {}
                    Some(_) => end_statement(&mut stack, next_is_else(i)),
                    None => {}
                }
            }
            ";" => {
                while stack.last() == Some(&Level::Question) {
                    stack.pop();
                }
                if !matches!(stack.last(), Some(Level::Paren { .. } | Level::Bracket)) {
                    end_statement(&mut stack, next_is_else(i));
                }
            }
            _ => {}
        }
        if stack.len() > limit {
            return Err(i);
        }
    }
    Ok(())
}

/// A statement just ended: close the unbraced bodies it completes. When `else` follows, it
/// belongs to the innermost `if` (or `gather`) whose body just ended, and the closing stops
/// there.
fn end_statement(stack: &mut Vec<Level>, else_follows: bool) {
    while let Some(Level::Body { takes_else }) = stack.last().copied() {
        stack.pop();
        if takes_else && else_follows {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::syntax::lexer::lex;

    fn max_ok(src: &str) -> usize {
        let toks = lex(src).tokens;
        (0..64).find(|&l| check(&toks, src, l).is_ok()).unwrap_or(64)
    }

    #[test]
    fn counts_brackets_and_questions() {
        assert_eq!(max_ok("x = ((a[1]));"), 3);
        assert_eq!(max_ok("x = a ? b : c ? d : e;"), 1);
        assert_eq!(max_ok("x = a ? b ? c : d : e;"), 2);
    }

    #[test]
    fn counts_unbraced_bodies_until_the_statement_ends() {
        assert_eq!(max_ok("if (a) if (b) if (c) x = 1; y = 2;"), 3);
        // Each body ends at its `;`: a sequence does not accumulate.
        assert_eq!(max_ok("if (a) x; if (b) y; if (c) z;"), 1);
        assert_eq!(max_ok("if (a) {} if (b) {} if (c) {}"), 1);
        // `else if` chains are flat.
        assert_eq!(max_ok("if (a) x; else if (b) y; else if (c) z; else w;"), 1);
        // The `else` of an inner `if` is still inside the outer body.
        assert_eq!(max_ok("if (a) if (b) x; else if (c) if (d) y;"), 3);
        assert_eq!(max_ok("if (a) if (b) {} else { if (c) {} }"), 3);
        assert_eq!(max_ok("while (a) for (;;) { x; }"), 2);
    }
}
