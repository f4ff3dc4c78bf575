//! `#if` expressions: C integer constant expressions, evaluated in 64 bits.
//!
//! Values are `intmax_t` or `uintmax_t` as in C: a constant is unsigned when it has a `u`
//! suffix or does not fit in a signed 64-bit integer, and an operation is unsigned when either
//! operand is (shifts take the left operand's type; comparisons and logical operators give a
//! signed 0 or 1). Identifiers left after macro expansion are 0. Signed overflow wraps, with a
//! warning. Shifts by a negative count shift the other way; shifts by 64 or more give 0 (or -1
//! for a negative signed value shifted right). Division by zero is an error, unless the
//! operand is not evaluated (`0 && 1/0`, the untaken side of `?:`). Character constants have
//! the value of their character (plain `char` is signed, so `'\xff'` is -1); a multi-character
//! constant folds its characters in base 256 into an `int`, with a warning.

use std::rc::Rc;

use super::errors::Msg;
use super::lexer::Kind;
use crate::source::FileSpan;

/// A token of an expanded `#if` line.
#[derive(Clone, Debug)]
pub(crate) struct ETok {
    pub kind: Kind,
    pub text: Rc<str>,
    pub span: FileSpan,
}

/// Nesting (parentheses, unary operators, `?:`) deeper than this is an error.
const MAX_DEPTH: u32 = 256;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Val {
    bits: u64,
    unsigned: bool,
}

impl Val {
    fn signed(v: i64) -> Val {
        Val { bits: v as u64, unsigned: false }
    }

    fn truth(b: bool) -> Val {
        Val::signed(i64::from(b))
    }

    fn is_true(self) -> bool {
        self.bits != 0
    }

    fn i(self) -> i64 {
        self.bits as i64
    }
}

/// Evaluates an expanded `#if` line. Warnings go to `warnings`; the error ends evaluation.
pub(crate) fn eval(
    toks: &[ETok],
    end: FileSpan,
    warnings: &mut Vec<(Msg, FileSpan)>,
) -> Result<bool, (Msg, FileSpan)> {
    let mut p = Parser { toks, pos: 0, depth: 0, end, warnings };
    let v = p.comma(true)?;
    if let Some(t) = p.toks.get(p.pos) {
        let text = t.text.to_string();
        let starts_value =
            matches!(t.kind, Kind::Ident | Kind::Number | Kind::Char) || &*t.text == "(";
        let msg =
            if starts_value { Msg::ExprMissingOperator(text) } else { Msg::ExprUnexpected(text) };
        return Err((msg, t.span));
    }
    Ok(v.is_true())
}

struct Parser<'t, 'w> {
    toks: &'t [ETok],
    pos: usize,
    depth: u32,
    end: FileSpan,
    warnings: &'w mut Vec<(Msg, FileSpan)>,
}

type R = Result<Val, (Msg, FileSpan)>;

/// Binary operators by precedence (higher binds tighter).
fn binary_prec(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "&&" => 2,
        "|" => 3,
        "^" => 4,
        "&" => 5,
        "==" | "!=" => 6,
        "<" | ">" | "<=" | ">=" => 7,
        "<<" | ">>" => 8,
        "+" | "-" => 9,
        "*" | "/" | "%" => 10,
        _ => return None,
    })
}

impl Parser<'_, '_> {
    fn peek_op(&self) -> Option<&str> {
        self.toks.get(self.pos).filter(|t| t.kind == Kind::Punct).map(|t| &*t.text)
    }

    fn here(&self) -> FileSpan {
        self.toks.get(self.pos).map_or(self.end, |t| t.span)
    }

    fn deeper(&mut self) -> Result<(), (Msg, FileSpan)> {
        self.depth += 1;
        if self.depth > MAX_DEPTH { Err((Msg::ExprTooDeep, self.here())) } else { Ok(()) }
    }

    fn warn(&mut self, ev: bool, msg: Msg, span: FileSpan) {
        if ev {
            self.warnings.push((msg, span));
        }
    }

    fn comma(&mut self, ev: bool) -> R {
        let mut v = self.cond(ev)?;
        while self.peek_op() == Some(",") {
            self.pos += 1;
            v = self.cond(ev)?;
        }
        Ok(v)
    }

    fn cond(&mut self, ev: bool) -> R {
        let c = self.binary(1, ev)?;
        if self.peek_op() != Some("?") {
            return Ok(c);
        }
        self.pos += 1;
        self.deeper()?;
        let t = c.is_true();
        let a = self.comma(ev && t)?;
        if self.peek_op() != Some(":") {
            return Err((Msg::ExprMissingColon, self.here()));
        }
        self.pos += 1;
        let b = self.cond(ev && !t)?;
        self.depth -= 1;
        let unsigned = a.unsigned || b.unsigned;
        let v = if t { a } else { b };
        Ok(Val { bits: v.bits, unsigned })
    }

    fn binary(&mut self, min: u8, ev: bool) -> R {
        let mut left = self.unary(ev)?;
        while let Some(op) = self.peek_op() {
            let Some(prec) = binary_prec(op) else { break };
            if prec < min {
                break;
            }
            let op = op.to_string();
            let span = self.here();
            self.pos += 1;
            left = match op.as_str() {
                "&&" => {
                    let right = self.binary(prec + 1, ev && left.is_true())?;
                    Val::truth(left.is_true() && right.is_true())
                }
                "||" => {
                    let right = self.binary(prec + 1, ev && !left.is_true())?;
                    Val::truth(left.is_true() || right.is_true())
                }
                _ => {
                    let right = self.binary(prec + 1, ev)?;
                    self.apply(&op, left, right, ev, span)?
                }
            };
        }
        Ok(left)
    }

    fn apply(&mut self, op: &str, l: Val, r: Val, ev: bool, span: FileSpan) -> R {
        let unsigned = l.unsigned || r.unsigned;
        let arith = |bits: u64| Val { bits, unsigned };
        Ok(match op {
            "*" | "+" | "-" => {
                let (bits, overflow) = if unsigned {
                    let v = match op {
                        "*" => l.bits.wrapping_mul(r.bits),
                        "+" => l.bits.wrapping_add(r.bits),
                        _ => l.bits.wrapping_sub(r.bits),
                    };
                    (v, false)
                } else {
                    let (v, o) = match op {
                        "*" => l.i().overflowing_mul(r.i()),
                        "+" => l.i().overflowing_add(r.i()),
                        _ => l.i().overflowing_sub(r.i()),
                    };
                    (v as u64, o)
                };
                if overflow {
                    self.warn(ev, Msg::ExprOverflow, span);
                }
                arith(bits)
            }
            "/" | "%" => {
                if r.bits == 0 {
                    if ev {
                        return Err((Msg::ExprDivZero, span));
                    }
                    return Ok(arith(0));
                }
                if unsigned {
                    arith(if op == "/" { l.bits / r.bits } else { l.bits % r.bits })
                } else {
                    let (v, o) = if op == "/" {
                        l.i().overflowing_div(r.i())
                    } else {
                        l.i().overflowing_rem(r.i())
                    };
                    if o {
                        self.warn(ev, Msg::ExprOverflow, span);
                    }
                    arith(v as u64)
                }
            }
            "<<" | ">>" => {
                let count = if r.unsigned { r.bits.min(64) as i64 } else { r.i() };
                let left_shift = (op == "<<") == (count >= 0);
                let n = count.unsigned_abs();
                let bits = if left_shift {
                    if n >= 64 { 0 } else { l.bits << n }
                } else if l.unsigned {
                    if n >= 64 { 0 } else { l.bits >> n }
                } else if n >= 64 {
                    if l.i() < 0 { u64::MAX } else { 0 }
                } else {
                    (l.i() >> n) as u64
                };
                Val { bits, unsigned: l.unsigned }
            }
            "<" | ">" | "<=" | ">=" => {
                let ord = if unsigned { l.bits.cmp(&r.bits) } else { l.i().cmp(&r.i()) };
                Val::truth(match op {
                    "<" => ord.is_lt(),
                    ">" => ord.is_gt(),
                    "<=" => ord.is_le(),
                    _ => ord.is_ge(),
                })
            }
            "==" => Val::truth(l.bits == r.bits),
            "!=" => Val::truth(l.bits != r.bits),
            "&" => arith(l.bits & r.bits),
            "^" => arith(l.bits ^ r.bits),
            "|" => arith(l.bits | r.bits),
            _ => return Err((Msg::ExprUnexpected(op.to_string()), span)),
        })
    }

    fn unary(&mut self, ev: bool) -> R {
        let Some(t) = self.toks.get(self.pos) else {
            return Err((Msg::ExprExpectedValue("the end of the line".into()), self.end));
        };
        let span = t.span;
        if t.kind == Kind::Punct {
            let op = t.text.clone();
            match &*op {
                "+" | "-" | "~" | "!" => {
                    self.pos += 1;
                    self.deeper()?;
                    let v = self.unary(ev)?;
                    self.depth -= 1;
                    return Ok(match &*op {
                        "+" => v,
                        "-" => {
                            if !v.unsigned && v.i() == i64::MIN {
                                self.warn(ev, Msg::ExprOverflow, span);
                            }
                            Val { bits: v.bits.wrapping_neg(), unsigned: v.unsigned }
                        }
                        "~" => Val { bits: !v.bits, unsigned: v.unsigned },
                        _ => Val::truth(!v.is_true()),
                    });
                }
                "(" => {
                    self.pos += 1;
                    self.deeper()?;
                    let v = self.comma(ev)?;
                    if self.peek_op() != Some(")") {
                        return Err((Msg::ExprMissingParen, self.here()));
                    }
                    self.pos += 1;
                    self.depth -= 1;
                    return Ok(v);
                }
                _ => {}
            }
        }
        self.pos += 1;
        match t.kind {
            Kind::Number => number(&t.text).map_err(|m| (m, span)),
            Kind::Char => {
                let (v, multi) = char_value(&t.text).map_err(|m| (m, span))?;
                if multi {
                    self.warn(ev, Msg::ExprMultiChar, span);
                }
                Ok(Val::signed(v))
            }
            Kind::Ident => Ok(Val::signed(0)),
            Kind::Str => Err((Msg::ExprString, span)),
            _ => Err((Msg::ExprExpectedValue(format!("`{}`", t.text)), span)),
        }
    }
}

/// The value of an integer constant (decimal, octal, hex, or binary), with C suffixes.
fn number(text: &str) -> Result<Val, Msg> {
    let lower = text.to_ascii_lowercase();
    let (radix, digits_start) = if lower.starts_with("0x") {
        (16, 2)
    } else if lower.starts_with("0b") {
        (2, 2)
    } else if lower.starts_with('0') && lower.len() > 1 {
        (8, 1)
    } else {
        (10, 0)
    };
    let body = &lower[digits_start..];
    let digits_len = body
        .bytes()
        .take_while(|b| b.is_ascii_hexdigit() && (radix == 16 || b.is_ascii_digit()))
        .count();
    let (digits, suffix) = body.split_at(digits_len);
    let is_float = suffix.starts_with('.')
        || if radix == 16 { suffix.starts_with('p') } else { suffix.starts_with('e') };
    if is_float {
        return Err(Msg::ExprFloat(text.to_string()));
    }
    let unsigned_suffix = match suffix {
        "" | "l" | "ll" => false,
        "u" | "ul" | "lu" | "ull" | "llu" => true,
        _ => return Err(Msg::ExprBadNumber(text.to_string())),
    };
    if digits.is_empty() && radix != 8 {
        return Err(Msg::ExprBadNumber(text.to_string()));
    }
    let mut v: u64 = 0;
    for b in digits.bytes() {
        let d = (b as char).to_digit(16).unwrap_or(99) as u64;
        if d >= radix {
            return Err(Msg::ExprBadNumber(text.to_string()));
        }
        v = v
            .checked_mul(radix)
            .and_then(|v| v.checked_add(d))
            .ok_or_else(|| Msg::ExprTooLarge(text.to_string()))?;
    }
    Ok(Val { bits: v, unsigned: unsigned_suffix || v > i64::MAX as u64 })
}

/// The value of a character constant, and whether it has several characters.
fn char_value(text: &str) -> Result<(i64, bool), Msg> {
    let inner = text.strip_prefix('\'').and_then(|t| t.strip_suffix('\'')).unwrap_or("");
    let mut chars = inner.chars().peekable();
    let mut values: Vec<u32> = Vec::new();
    while let Some(c) = chars.next() {
        if c != '\\' {
            values.push(c as u32);
            continue;
        }
        let Some(e) = chars.next() else { break };
        let v = match e {
            'n' => 10,
            't' => 9,
            'r' => 13,
            'a' => 7,
            'b' => 8,
            'f' => 12,
            'v' => 11,
            'e' | 'E' => 27,
            '0'..='7' => {
                let mut v = e.to_digit(8).unwrap_or(0);
                for _ in 0..2 {
                    match chars.peek().and_then(|c| c.to_digit(8)) {
                        Some(d) => {
                            v = v * 8 + d;
                            chars.next();
                        }
                        None => break,
                    }
                }
                v
            }
            'x' => {
                let mut v: u32 = 0;
                while let Some(d) = chars.peek().and_then(|c| c.to_digit(16)) {
                    v = v.wrapping_mul(16).wrapping_add(d);
                    chars.next();
                }
                v
            }
            other => other as u32,
        };
        values.push(v);
    }
    match values.as_slice() {
        [] => Err(Msg::ExprEmptyChar),
        [one] if *one <= 0xff => Ok((i64::from(*one as u8 as i8), false)),
        [one] => Ok((i64::from(*one), false)),
        many => {
            let mut acc: u32 = 0;
            for &c in many {
                acc = (acc << 8) | (c & 0xff);
            }
            Ok((i64::from(acc as i32), true))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::FileId;

    /// A tiny tokenizer for expression tests: numbers, identifiers, chars, punctuators.
    fn toks(src: &str) -> Vec<ETok> {
        let mut c = super::super::lexer::Cursor::new(src, 0);
        let mut v = Vec::new();
        loop {
            c.skip_ws();
            let Some((kind, a, b)) = c.token() else { break };
            v.push(ETok {
                kind,
                text: Rc::from(&src[a..b]),
                span: FileSpan::new(FileId(0), a as u32, b as u32),
            });
        }
        v
    }

    fn ev(src: &str) -> Result<bool, Msg> {
        let mut w = Vec::new();
        eval(&toks(src), FileSpan::new(FileId(0), 0, 0), &mut w).map_err(|e| e.0)
    }

    fn value(src: &str) -> i64 {
        // Compare against each candidate to read the value back through `==`.
        for v in -300..=300 {
            if ev(&format!("({src}) == {}", if v < 0 { format!("-{}", -v) } else { v.to_string() }))
                == Ok(true)
            {
                return v;
            }
        }
        panic!("value of {src} out of the probed range");
    }

    #[test]
    fn precedence_and_associativity_follow_c() {
        assert_eq!(value("1 + 2 * 3"), 7);
        assert_eq!(value("(1 + 2) * 3"), 9);
        assert_eq!(value("10 - 4 - 3"), 3);
        assert_eq!(value("1 << 2 + 1"), 8);
        assert_eq!(value("7 & 3 | 8"), 11);
        assert_eq!(value("6 ^ 3 & 1"), 7);
        assert_eq!(value("1 ? 2 : 3 ? 4 : 5"), 2);
        assert_eq!(value("0 ? 2 : 0 ? 4 : 5"), 5);
        assert_eq!(value("-7 / 2"), -3);
        assert_eq!(value("-7 % 2"), -1);
        assert_eq!(value("!0 + !5 + ~0"), 0);
        assert_eq!(value("(1, 2)"), 2);
        assert_eq!(value("3 > 2 > 1"), 0);
    }

    #[test]
    fn unsigned_arithmetic_follows_the_usual_conversions() {
        assert_eq!(ev("-1 < 0"), Ok(true));
        assert_eq!(ev("-1 < 0u"), Ok(false));
        assert_eq!(ev("0xffffffffffffffff == -1"), Ok(true));
        assert_eq!(ev("0xffffffffffffffff > 0"), Ok(true));
        assert_eq!(ev("(0 ? 1u : -1) > 0"), Ok(true));
        assert_eq!(value("-16 >> 2"), -4);
        assert_eq!(value("1 << -1"), 0);
        assert_eq!(value("1 << 64"), 0);
        assert_eq!(value("-1 >> 70"), -1);
    }

    #[test]
    fn constants_in_every_base_and_characters() {
        assert_eq!(value("0x1F"), 31);
        assert_eq!(value("017"), 15);
        assert_eq!(value("0b101"), 5);
        assert_eq!(value("10UL"), 10);
        assert_eq!(value("'a'"), 97);
        assert_eq!(value("'\\n'"), 10);
        assert_eq!(value("'\\x41'"), 65);
        assert_eq!(value("'\\101'"), 65);
        assert_eq!(value("'\\xff'"), -1);
        assert_eq!(value("'\\0'"), 0);
        assert_eq!(value("'ab' - 'a' * 256"), 98);
        assert_eq!(value("undefined_name + 1"), 1);
    }

    #[test]
    fn errors_are_reported_and_short_circuit_skips_them() {
        assert_eq!(ev("1 / 0"), Err(Msg::ExprDivZero));
        assert_eq!(ev("1 % 0"), Err(Msg::ExprDivZero));
        assert_eq!(ev("0 && 1 / 0"), Ok(false));
        assert_eq!(ev("1 || 1 / 0"), Ok(true));
        assert_eq!(ev("1 ? 2 : 1 / 0"), Ok(true));
        assert_eq!(ev("1.5"), Err(Msg::ExprFloat("1.5".into())));
        assert_eq!(ev("1e3"), Err(Msg::ExprFloat("1e3".into())));
        assert_eq!(ev("08"), Err(Msg::ExprBadNumber("08".into())));
        assert_eq!(ev("12abc"), Err(Msg::ExprBadNumber("12abc".into())));
        assert_eq!(
            ev("99999999999999999999"),
            Err(Msg::ExprTooLarge("99999999999999999999".into()))
        );
        assert_eq!(ev("(1"), Err(Msg::ExprMissingParen));
        assert_eq!(ev("1 ? 2"), Err(Msg::ExprMissingColon));
        assert_eq!(ev("1 2"), Err(Msg::ExprMissingOperator("2".into())));
        assert_eq!(ev("1 = 2"), Err(Msg::ExprUnexpected("=".into())));
        assert_eq!(ev("1 +"), Err(Msg::ExprExpectedValue("the end of the line".into())));
        assert_eq!(ev("\"s\""), Err(Msg::ExprString));
        assert_eq!(ev("''"), Err(Msg::ExprEmptyChar));
    }

    #[test]
    fn overflow_warns_and_wraps() {
        let mut w = Vec::new();
        let r = eval(&toks("0x7fffffffffffffff + 1 < 0"), FileSpan::new(FileId(0), 0, 0), &mut w);
        assert_eq!(r, Ok(true));
        assert_eq!(w.len(), 1);
        assert_eq!(w[0].0, Msg::ExprOverflow);
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let deep = format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000));
        assert_eq!(ev(&deep), Err(Msg::ExprTooDeep));
        let bangs = format!("{}1", "!".repeat(100_000));
        assert_eq!(ev(&bangs), Err(Msg::ExprTooDeep));
        let conds = "1 ? 1 : ".repeat(10_000) + "1";
        assert_eq!(ev(&conds), Err(Msg::ExprTooDeep));
    }
}
