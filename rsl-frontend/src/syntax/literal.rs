//! Values of literals: numbers in every C form, character constants, strings with C escapes.
//!
//! The grammar (and the tokenizer) decide where a literal ends; these functions compute its
//! value and report what the form alone cannot rule out (an octal number with an 8 in it, an
//! escape out of range). Issues carry byte offsets relative to the literal's text.

use super::errors;

/// A problem inside one literal.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Issue {
    pub is_error: bool,
    pub message: String,
    /// Byte range within the literal's text.
    pub lo: u32,
    pub hi: u32,
}

impl Issue {
    fn whole(is_error: bool, message: String, text: &str) -> Issue {
        Issue { is_error, message, lo: 0, hi: text.len() as u32 }
    }
}

/// The value of a number literal as written in C (RSL has only floats: integers, hex, octal
/// and character forms all become their numeric value).
pub(crate) fn number_value(text: &str) -> (f64, Vec<Issue>) {
    let mut issues = Vec::new();
    let value = if text.len() > 1 && (text.starts_with("0x") || text.starts_with("0X")) {
        hex_value(&text[2..])
    } else if text.contains(['.', 'e', 'E']) || text.ends_with(['f', 'F']) {
        let body = text.trim_end_matches(['f', 'F', 'l', 'L']);
        body.parse::<f64>().unwrap_or(0.0)
    } else {
        let digits = text.trim_end_matches(['u', 'U', 'l', 'L']);
        if digits.len() > 1 && digits.starts_with('0') {
            match octal_value(digits) {
                Some(v) => {
                    let decimal = digits.parse::<f64>().unwrap_or(v);
                    if v != decimal {
                        issues.push(Issue::whole(false, errors::octal_literal(text, v), text));
                    }
                    v
                }
                None => {
                    issues.push(Issue::whole(true, errors::bad_octal_digit(text), text));
                    0.0
                }
            }
        } else {
            digits.parse::<f64>().unwrap_or(0.0)
        }
    };
    if value.is_infinite() || (value as f32).is_infinite() {
        issues.push(Issue::whole(false, errors::number_too_large(text), text));
    }
    (value, issues)
}

/// `1F`, `1.8p3`: the part after `0x`.
fn hex_value(body: &str) -> f64 {
    if let Some(p) = body.find(['p', 'P']) {
        let (mant, exp) = (&body[..p], &body[p + 1..]);
        let exp = exp.trim_end_matches(['f', 'F', 'l', 'L']);
        let (int, frac) = mant.split_once('.').unwrap_or((mant, ""));
        let mut v = fold_digits(int, 16.0);
        let mut scale = 1.0 / 16.0;
        for c in frac.chars() {
            v += f64::from(c.to_digit(16).unwrap_or(0)) * scale;
            scale /= 16.0;
        }
        let e: i32 = exp.parse().unwrap_or(if exp.starts_with('-') { i32::MIN } else { i32::MAX });
        v * 2f64.powi(e)
    } else {
        fold_digits(body.trim_end_matches(['u', 'U', 'l', 'L']), 16.0)
    }
}

fn fold_digits(digits: &str, radix: f64) -> f64 {
    digits
        .chars()
        .fold(0.0, |acc, c| acc * radix + f64::from(c.to_digit(radix as u32).unwrap_or(0)))
}

fn octal_value(digits: &str) -> Option<f64> {
    if digits.bytes().all(|b| (b'0'..=b'7').contains(&b)) {
        Some(fold_digits(digits, 8.0))
    } else {
        None
    }
}

/// The value of a character constant `'a'`, `'\n'`, `'\101'`: its character code.
pub(crate) fn char_value(text: &str) -> (f64, Vec<Issue>) {
    let body = &text[1..text.len() - 1];
    let (decoded, mut issues) = unescape(body, 1);
    let mut chars = decoded.chars();
    match (chars.next(), chars.next()) {
        (Some(c), None) => (f64::from(c as u32), issues),
        _ => {
            issues.push(Issue::whole(true, errors::CHAR_NOT_ONE.into(), text));
            (0.0, issues)
        }
    }
}

/// The value of one string literal token (with its quotes).
pub(crate) fn string_value(text: &str) -> (String, Vec<Issue>) {
    unescape(&text[1..text.len() - 1], 1)
}

/// Resolves C escapes. `base` is the offset of `body` within the literal text (for issues).
/// Octal and hex escapes give one byte value, stored as the character with that code
/// (U+0000 to U+00FF).
fn unescape(body: &str, base: u32) -> (String, Vec<Issue>) {
    let mut out = String::with_capacity(body.len());
    let mut issues = Vec::new();
    let mut it = body.char_indices().peekable();
    while let Some((i, c)) = it.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        let Some((_, e)) = it.next() else {
            out.push('\\');
            break;
        };
        let simple = match e {
            'n' => Some('\n'),
            't' => Some('\t'),
            'r' => Some('\r'),
            'a' => Some('\u{07}'),
            'b' => Some('\u{08}'),
            'f' => Some('\u{0C}'),
            'v' => Some('\u{0B}'),
            '\\' | '\'' | '"' | '?' => Some(e),
            _ => None,
        };
        if let Some(s) = simple {
            out.push(s);
            continue;
        }
        let mut end = i + 1 + e.len_utf8();
        let value = if e.is_digit(8) {
            let mut v = e.to_digit(8).unwrap_or(0);
            for _ in 0..2 {
                match it.peek() {
                    Some(&(j, d)) if d.is_digit(8) => {
                        v = v * 8 + d.to_digit(8).unwrap_or(0);
                        end = j + 1;
                        it.next();
                    }
                    _ => break,
                }
            }
            Some(v)
        } else if e == 'x' {
            let mut v: u32 = 0;
            let mut any = false;
            while let Some(&(j, d)) = it.peek() {
                let Some(h) = d.to_digit(16) else { break };
                v = v.saturating_mul(16).saturating_add(h);
                any = true;
                end = j + 1;
                it.next();
            }
            if any { Some(v) } else { None }
        } else if e == '\n' {
            // A line splice the preprocessor left: it joins the lines.
            continue;
        } else {
            None
        };
        let seq = &body[i..end];
        let (lo, hi) = (base + i as u32, base + end as u32);
        match value {
            Some(v) if v <= 0xFF => out.push(char::from(v as u8)),
            Some(_) => issues.push(Issue {
                is_error: true,
                message: errors::escape_out_of_range(seq),
                lo,
                hi,
            }),
            None => {
                issues.push(Issue {
                    is_error: false,
                    message: errors::unknown_escape(seq),
                    lo,
                    hi,
                });
                out.push(e);
            }
        }
    }
    (out, issues)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_resolve_to_their_characters() {
        let (s, issues) = string_value(r#""a\tb\n\\\"\101\x41\0""#);
        assert_eq!(s, "a\tb\n\\\"AA\0");
        assert!(issues.is_empty());
        let (s, issues) = string_value(r#""\q""#);
        assert_eq!(s, "q");
        assert_eq!((issues[0].lo, issues[0].hi), (1, 3));
        assert!(!issues[0].is_error);
        let (_, issues) = string_value(r#""\x100""#);
        assert!(issues[0].is_error);
    }
}
