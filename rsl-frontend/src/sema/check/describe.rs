//! Short source text of an expression, for messages ("cannot assign a point to a color
//! (`P` to `Ci`)"). Long expressions are not quoted.

use crate::syntax::ast::{Expr, ExprKind, UnaryOp};

/// The longest expression text a message quotes.
const MAX_LEN: usize = 40;

/// The expression in RSL spelling, or `None` when it is longer than a message should quote.
pub(crate) fn describe(e: &Expr) -> Option<String> {
    let mut out = String::new();
    write(e, &mut out).then_some(out)
}

/// Appends `e` to `out`; false once the text is too long.
fn write(e: &Expr, out: &mut String) -> bool {
    if out.len() > MAX_LEN {
        return false;
    }
    let ok = match &e.kind {
        ExprKind::Number(v) => {
            out.push_str(&number(*v));
            true
        }
        ExprKind::String(s) => {
            out.push('"');
            for c in s.value.chars() {
                match c {
                    '"' => out.push_str("\\\""),
                    '\\' => out.push_str("\\\\"),
                    '\n' => out.push_str("\\n"),
                    '\t' => out.push_str("\\t"),
                    c => out.push(c),
                }
            }
            out.push('"');
            true
        }
        ExprKind::Ident(id) => {
            out.push_str(&id.name);
            true
        }
        ExprKind::Tuple(items) => list(items, "(", ")", out),
        ExprKind::ArrayInit(items) => list(items, "{", "}", out),
        ExprKind::Cast { ty, space, expr } => {
            out.push_str(ty.keyword());
            out.push(' ');
            if let Some(s) = space {
                out.push('"');
                out.push_str(&s.value);
                out.push_str("\" ");
            }
            operand(expr, out)
        }
        ExprKind::Unary { op, expr } => {
            out.push(match op {
                UnaryOp::Neg => '-',
                UnaryOp::Not => '!',
            });
            operand(expr, out)
        }
        ExprKind::Binary { op, lhs, rhs } => {
            operand(lhs, out) && {
                out.push(' ');
                out.push_str(op.symbol());
                out.push(' ');
                operand(rhs, out)
            }
        }
        ExprKind::Ternary { cond, then, else_ } => {
            operand(cond, out)
                && {
                    out.push_str(" ? ");
                    operand(then, out)
                }
                && {
                    out.push_str(" : ");
                    operand(else_, out)
                }
        }
        ExprKind::Assign { op, target, value } => {
            write(target, out) && {
                out.push(' ');
                out.push_str(op.symbol());
                out.push(' ');
                write(value, out)
            }
        }
        ExprKind::Call { callee, args } => {
            out.push_str(&callee.name);
            list(args, "(", ")", out)
        }
        ExprKind::Index { base, index } => {
            operand(base, out)
                && {
                    out.push('[');
                    write(index, out)
                }
                && {
                    out.push(']');
                    true
                }
        }
        ExprKind::Member { base, member } => {
            operand(base, out) && {
                out.push_str("->");
                out.push_str(&member.name);
                true
            }
        }
        ExprKind::MethodCall { base, method, args } => {
            operand(base, out) && {
                out.push_str("->");
                out.push_str(&method.name);
                list(args, "(", ")", out)
            }
        }
        ExprKind::Null => {
            out.push_str("null");
            true
        }
        ExprKind::This => {
            out.push_str("this");
            true
        }
    };
    ok && out.len() <= MAX_LEN
}

/// An operand: compound expressions get parentheses.
fn operand(e: &Expr, out: &mut String) -> bool {
    let compound = matches!(
        e.kind,
        ExprKind::Binary { .. } | ExprKind::Ternary { .. } | ExprKind::Assign { .. }
    );
    if compound {
        out.push('(');
    }
    let ok = write(e, out);
    if compound {
        out.push(')');
    }
    ok
}

fn list(items: &[Expr], open: &str, close: &str, out: &mut String) -> bool {
    out.push_str(open);
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            out.push_str(", ");
        }
        if !write(item, out) {
            return false;
        }
    }
    out.push_str(close);
    true
}

/// A number as a shader writer would write it: `1`, `0.5`, `1e+20`.
fn number(v: f64) -> String {
    if v.is_finite() && v == v.trunc() && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::Span;
    use crate::syntax::ast::{BinaryOp, Ident};

    fn e(kind: ExprKind) -> Expr {
        Expr { kind, span: Span::default() }
    }

    fn id(name: &str) -> Expr {
        e(ExprKind::Ident(Ident { name: name.to_string(), span: Span::default() }))
    }

    #[test]
    fn quotes_short_expressions_in_rsl_spelling() {
        let sum = e(ExprKind::Binary {
            op: BinaryOp::Gt,
            lhs: Box::new(id("u")),
            rhs: Box::new(e(ExprKind::Number(0.5))),
        });
        assert_eq!(describe(&sum).as_deref(), Some("u > 0.5"));
        let neg = e(ExprKind::Unary { op: UnaryOp::Neg, expr: Box::new(sum) });
        assert_eq!(describe(&neg).as_deref(), Some("-(u > 0.5)"));
        assert_eq!(describe(&e(ExprKind::Number(1.0))).as_deref(), Some("1"));
    }

    #[test]
    fn long_expressions_are_not_quoted() {
        let long = id(&"x".repeat(MAX_LEN + 1));
        assert_eq!(describe(&long), None);
        let call = e(ExprKind::Call {
            callee: Ident { name: "f".into(), span: Span::default() },
            args: (0..30).map(|_| id("abc")).collect(),
        });
        assert_eq!(describe(&call), None);
    }
}
