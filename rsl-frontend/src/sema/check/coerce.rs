//! Checked expressions on their way to a place with a type: implicit conversions made
//! explicit, untyped tuples given their type, and placeholders for expressions that failed.

use crate::sema::conversions::{Conversion, convert};
use crate::sema::messages as msg;
use crate::sema::typed_ast::{Expr, ExprKind};
use crate::sema::types::{BaseType, Type};
use crate::source::Span;
use crate::syntax::ast::BinaryOp;

use super::Checker;

/// A checked expression and what the checker still knows about it.
#[derive(Clone, Debug)]
pub(crate) struct Typed {
    pub expr: Expr,
    /// Its type came from a call whose overload was picked without knowing the type the
    /// context wants (`noise(P)` alone): checking it again with that type may pick another.
    pub flexible: bool,
    /// It failed (an error was reported): no further errors about it.
    pub bad: bool,
}

impl Typed {
    pub fn new(kind: ExprKind, ty: Type, span: Span) -> Typed {
        Typed { expr: Expr { kind, ty, span }, flexible: false, bad: false }
    }

    /// A failed expression standing in for a value of type `ty`.
    pub fn bad(ty: Type, span: Span) -> Typed {
        Typed { expr: placeholder(ty, span), flexible: false, bad: true }
    }

    pub fn ty(&self) -> Type {
        self.expr.ty
    }
}

/// The stand-in for a value that failed to check (never lowered: the program has errors).
pub(crate) fn placeholder(ty: Type, span: Span) -> Expr {
    Expr { kind: ExprKind::Float(0.0), ty, span }
}

/// The zero value of a type, used to fill the elements of an array initializer that are not
/// given: 0 for numbers (a zero matrix for matrices), "" for strings, null for handles.
pub(crate) fn zero(b: BaseType, span: Span) -> Expr {
    let float = Expr { kind: ExprKind::Float(0.0), ty: Type::FLOAT, span };
    match b {
        BaseType::Float => float,
        BaseType::String => Expr { kind: ExprKind::String(String::new()), ty: Type::STRING, span },
        BaseType::Shader => Expr { kind: ExprKind::Null, ty: Type::SHADER, span },
        _ => Expr { kind: ExprKind::Convert(Box::new(float)), ty: Type::Base(b), span },
    }
}

/// Wraps `e` in a conversion to `ty`.
pub(crate) fn convert_to(e: Expr, ty: Type) -> Expr {
    let span = e.span;
    Expr { kind: ExprKind::Convert(Box::new(e)), ty, span }
}

/// Gives an untyped tuple expression (a tuple literal, or arithmetic, a conditional or a
/// negation built from untyped tuples and floats) the concrete type `to`, pushing the type
/// down to its leaves. Floats beside an untyped tuple are promoted here.
pub(crate) fn retype(e: Expr, to: Type) -> Expr {
    if !e.ty.is_untyped() {
        return if e.ty == to || e.ty.is_array() { e } else { convert_to(e, to) };
    }
    let Expr { kind, span, .. } = e;
    let kind = match kind {
        ExprKind::Tuple(items) => ExprKind::Tuple(items),
        ExprKind::Binary { op, lhs, rhs } => ExprKind::Binary {
            op,
            lhs: Box::new(retype(*lhs, to)),
            rhs: Box::new(retype(*rhs, to)),
        },
        ExprKind::Unary { op, expr } => ExprKind::Unary { op, expr: Box::new(retype(*expr, to)) },
        ExprKind::Ternary { cond, then, else_ } => ExprKind::Ternary {
            cond,
            then: Box::new(retype(*then, to)),
            else_: Box::new(retype(*else_, to)),
        },
        other => return convert_to(Expr { kind: other, ty: to, span }, to),
    };
    Expr { kind, ty: to, span }
}

/// Whether `e` (an untyped expression) holds a cross product, which only point-like types
/// have.
fn has_cross(e: &Expr) -> bool {
    if !e.ty.is_untyped() {
        return false;
    }
    match &e.kind {
        ExprKind::Binary { op, lhs, rhs } => {
            *op == BinaryOp::Cross || has_cross(lhs) || has_cross(rhs)
        }
        ExprKind::Unary { expr, .. } => has_cross(expr),
        ExprKind::Ternary { then, else_, .. } => has_cross(then) || has_cross(else_),
        _ => false,
    }
}

impl Checker<'_> {
    /// Converts a checked expression to `to`, or reports why it cannot be: `why` builds the
    /// message from the source and target types (reported at `t`'s span).
    pub(super) fn coerce(
        &mut self,
        t: Typed,
        to: Type,
        why: impl FnOnce(Type, Type) -> String,
    ) -> Expr {
        let span = t.expr.span;
        if t.bad {
            return placeholder(to, span);
        }
        let from = t.ty();
        if from == to {
            return t.expr;
        }
        match convert(from, to) {
            None => {
                self.error(span, why(from, to));
                placeholder(to, span)
            }
            Some(Conversion::Exact) => t.expr,
            Some(Conversion::Tuple) => {
                if has_cross(&t.expr) && !to.is_point_like() {
                    self.error(span, msg::cross_of_untyped_as(to));
                }
                retype(t.expr, to)
            }
            Some(Conversion::PointLike | Conversion::Promote) => convert_to(t.expr, to),
        }
    }

    /// An operand converted to the type an operator wants. A float beside an untyped tuple
    /// stays a float until the tuple gets its type.
    pub(super) fn operand(&mut self, t: Typed, to: Type) -> Expr {
        if to.is_untyped() && (t.ty().is_float() || t.ty() == to) {
            return t.expr;
        }
        self.coerce(t, to, msg::cannot_convert)
    }

    /// A value whose context gives it no type: an untyped tuple becomes a point (or a
    /// matrix) with a warning.
    pub(super) fn settle(&mut self, t: Typed) -> Expr {
        let ty = t.ty();
        if !ty.is_untyped() || t.bad {
            return t.expr;
        }
        let to = ty.untyped_default();
        self.warning(t.expr.span, msg::untyped_tuple_default(ty, to));
        self.coerce(t, to, msg::cannot_convert)
    }
}
