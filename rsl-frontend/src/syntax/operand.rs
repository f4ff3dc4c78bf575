//! From pest pairs to expressions: operands (primary, postfix and prefix operators) here,
//! operator precedence in `expr.rs`.
// Boxes passed by value are deliberate: they keep stack frames small on the recursive path.
#![allow(clippy::boxed_local)]

use pest::iterators::Pair;

use super::MAX_EXPR_DEPTH;
use super::ast::*;
use super::ctx::{Abort, Ctx, Res};
use super::errors;
use super::expr::{Built, Infix, SeqBuilder, TooDeep, assign_op, binary_op};
use super::grammar::Rule;
use super::literal::{self, Issue};
use super::parser::type_name;
use crate::source::Span;

const LIMIT: u32 = MAX_EXPR_DEPTH as u32;

// Stack use: expressions nest (through parentheses, calls, indexing) as deep as the pre-check
// allows, and debug builds give every temporary its own stack slot. So the functions on the
// recursive path move only boxes, and nodes are assembled in small helpers.

/// An `expr` pair, with the height of its tree.
pub(crate) fn expr(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Built>> {
    expr_impl(cx, p, false)
}

/// An `expr` pair.
pub(crate) fn expr_boxed(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Expr>> {
    let b = expr_impl(cx, p, false)?;
    Ok(into_expr(b))
}

/// The first part of a `for` header, where a declaration is a common mistake.
pub(crate) fn expr_in_for_init(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Expr>> {
    let b = expr_impl(cx, p, true)?;
    Ok(into_expr(b))
}

#[inline(never)]
fn into_expr(b: Box<Built>) -> Box<Expr> {
    Box::new(b.expr)
}

/// An initializer or default value: an `expr` or an `array_init`.
pub(crate) fn init(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Expr>> {
    if p.as_rule() != Rule::array_init {
        return expr_boxed(cx, p);
    }
    let span = cx.span(&p);
    let (items, depth) = expr_list(cx, p)?;
    let b = node(cx, ExprKind::ArrayInit(items), span, depth)?;
    Ok(into_expr(b))
}

/// A node above children of height at most `child_depth`, or the error that it is too high.
#[inline(never)]
fn node(cx: &mut Ctx, kind: ExprKind, span: Span, child_depth: u32) -> Res<Box<Built>> {
    match Built::node(kind, span, child_depth, LIMIT) {
        Ok(b) => Ok(Box::new(b)),
        Err(TooDeep(at)) => Err(too_deep(cx, at)),
    }
}

fn too_deep(cx: &mut Ctx, at: Span) -> Abort {
    cx.error(errors::expression_too_deep(), at);
    Abort
}

/// Moves a built expression into a list, returning its height.
#[inline(never)]
fn push_built(items: &mut Vec<Expr>, b: Box<Built>) -> u32 {
    let Built { expr, depth } = *b;
    items.push(expr);
    depth
}

/// The `expr` children of a pair, built, with the greatest height among them (0 if none).
fn expr_list(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<(Vec<Expr>, u32)> {
    let mut items = Vec::new();
    let mut depth = 0;
    for q in p.into_inner() {
        if q.as_rule() == Rule::expr {
            let b = expr(cx, q)?;
            depth = depth.max(push_built(&mut items, b));
        }
    }
    Ok((items, depth))
}

fn expr_impl(cx: &mut Ctx, p: Pair<'_, Rule>, for_init: bool) -> Res<Box<Built>> {
    let mut seq = SeqBuilder::new(LIMIT);
    let mut prefixes: Vec<Pair<'_, Rule>> = Vec::new();
    let mut current: Option<Box<Built>> = None;
    for q in p.into_inner() {
        match q.as_rule() {
            Rule::neg | Rule::not | Rule::cast => prefixes.push(q),
            Rule::index | Rule::member => {
                let base = current.take().expect("a postfix operator follows a primary");
                current = Some(postfix(cx, base, q)?);
            }
            Rule::binop | Rule::assign_op | Rule::ternary_op => {
                let operand = current.take().expect("an operator follows an operand");
                let operand = apply_prefixes(cx, &mut prefixes, operand)?;
                seq.operand(operand);
                let span = cx.span(&q);
                let op = infix(cx, q)?;
                if let Err(TooDeep(at)) = seq.infix(op, span) {
                    return Err(too_deep(cx, at));
                }
            }
            _ => current = Some(primary(cx, q)?),
        }
    }
    let operand = current.expect("an expression ends with an operand");
    let operand = apply_prefixes(cx, &mut prefixes, operand)?;
    seq.operand(operand);
    finish(cx, seq, for_init)
}

#[inline(never)]
fn finish(cx: &mut Ctx, seq: SeqBuilder, for_init: bool) -> Res<Box<Built>> {
    let (built, bad_targets) = seq.finish().map_err(|TooDeep(at)| too_deep(cx, at))?;
    for (span, is_cast) in bad_targets {
        if for_init && is_cast {
            cx.error(errors::FOR_DECLARATION, span);
        } else {
            cx.error(errors::CANNOT_ASSIGN, span);
        }
    }
    Ok(Box::new(built))
}

fn infix(cx: &mut Ctx, q: Pair<'_, Rule>) -> Res<Infix> {
    Ok(match q.as_rule() {
        Rule::binop => Infix::Binary(binary_op(q.as_str()).expect("binop spelling")),
        Rule::assign_op => Infix::Assign(assign_op(q.as_str()).expect("assign_op spelling")),
        _ => {
            let mid = q
                .into_inner()
                .find(|m| m.as_rule() == Rule::expr)
                .expect("ternary_op has its middle");
            Infix::Ternary(expr(cx, mid)?)
        }
    })
}

/// Applies the collected prefix operators, innermost (last written) first.
#[inline(never)]
fn apply_prefixes(
    cx: &mut Ctx,
    prefixes: &mut Vec<Pair<'_, Rule>>,
    mut b: Box<Built>,
) -> Res<Box<Built>> {
    while let Some(q) = prefixes.pop() {
        let Built { expr: operand, depth } = *b;
        let span = cx.span(&q).to(operand.span);
        let kind = match q.as_rule() {
            Rule::neg => ExprKind::Unary { op: UnaryOp::Neg, expr: Box::new(operand) },
            Rule::not => ExprKind::Unary { op: UnaryOp::Not, expr: Box::new(operand) },
            _ => {
                let mut ty = TypeName::Float;
                let mut space = None;
                for c in q.into_inner() {
                    match c.as_rule() {
                        Rule::cast_type => ty = type_name(c.as_str()),
                        Rule::strings => space = Some(string_lit(cx, c)),
                        _ => {}
                    }
                }
                ExprKind::Cast { ty, space, expr: Box::new(operand) }
            }
        };
        b = node(cx, kind, span, depth)?;
    }
    Ok(b)
}

fn ident(cx: &Ctx, p: &Pair<'_, Rule>) -> Ident {
    Ident { name: p.as_str().to_string(), span: cx.span(p) }
}

fn primary(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Built>> {
    match p.as_rule() {
        Rule::name => name(cx, p),
        Rule::paren => paren(cx, p),
        _ => Ok(leaf(cx, p)),
    }
}

/// Literals, names, `null`, `this`.
#[inline(never)]
fn leaf(cx: &mut Ctx, p: Pair<'_, Rule>) -> Box<Built> {
    let span = cx.span(&p);
    let kind = match p.as_rule() {
        Rule::number => {
            let (v, issues) = literal::number_value(p.as_str());
            report_issues(cx, span, issues);
            ExprKind::Number(v)
        }
        Rule::char_lit => {
            let (v, issues) = literal::char_value(p.as_str());
            report_issues(cx, span, issues);
            ExprKind::Number(v)
        }
        Rule::strings => ExprKind::String(string_lit(cx, p)),
        Rule::kw_null => ExprKind::Null,
        _ => ExprKind::This,
    };
    Box::new(Built::leaf(kind, span))
}

/// A `name` pair: a plain name, or a call when it has arguments.
fn name(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Built>> {
    let span = cx.span(&p);
    let mut inner = p.clone().into_inner();
    let name = ident(cx, &inner.next().expect("a name"));
    if inner.next().is_none() {
        return Ok(Box::new(Built::leaf(ExprKind::Ident(name), span)));
    }
    let (args, depth) = expr_list(cx, p)?;
    node(cx, ExprKind::Call { callee: name, args }, span, depth)
}

/// `(e)` is `e` itself (its span widened to the parentheses); more elements make a tuple.
fn paren(cx: &mut Ctx, p: Pair<'_, Rule>) -> Res<Box<Built>> {
    let span = cx.span(&p);
    let (items, depth) = expr_list(cx, p)?;
    paren_node(cx, items, span, depth)
}

#[inline(never)]
fn paren_node(cx: &mut Ctx, mut items: Vec<Expr>, span: Span, depth: u32) -> Res<Box<Built>> {
    if items.len() == 1 {
        let mut e = items.pop().expect("one element");
        e.span = span;
        Ok(Box::new(Built { expr: e, depth }))
    } else {
        node(cx, ExprKind::Tuple(items), span, depth)
    }
}

fn postfix(cx: &mut Ctx, base: Box<Built>, p: Pair<'_, Rule>) -> Res<Box<Built>> {
    let span = base.expr.span.to(cx.span(&p));
    if p.as_rule() == Rule::index {
        let e =
            p.into_inner().find(|q| q.as_rule() == Rule::expr).expect("index has its expression");
        let index = expr(cx, e)?;
        return index_node(cx, base, index, span);
    }
    let mut name = None;
    let mut is_call = false;
    let mut args = Vec::new();
    let mut depth = base.depth;
    for q in p.into_inner() {
        match q.as_rule() {
            Rule::ident => name = Some(ident(cx, &q)),
            Rule::open_args => is_call = true,
            Rule::expr => {
                let a = expr(cx, q)?;
                depth = depth.max(push_built(&mut args, a));
            }
            _ => {}
        }
    }
    let name = name.expect("member has a name");
    member_node(cx, base, name, is_call.then_some(args), span, depth)
}

#[inline(never)]
fn index_node(cx: &mut Ctx, base: Box<Built>, index: Box<Built>, span: Span) -> Res<Box<Built>> {
    let depth = base.depth.max(index.depth);
    let kind = ExprKind::Index { base: Box::new(base.expr), index: Box::new(index.expr) };
    node(cx, kind, span, depth)
}

#[inline(never)]
fn member_node(
    cx: &mut Ctx,
    base: Box<Built>,
    name: Ident,
    args: Option<Vec<Expr>>,
    span: Span,
    depth: u32,
) -> Res<Box<Built>> {
    let base = Box::new(base.expr);
    let kind = match args {
        Some(args) => ExprKind::MethodCall { base, method: name, args },
        None => ExprKind::Member { base, member: name },
    };
    node(cx, kind, span, depth)
}

/// A `strings` pair: adjacent literals, joined.
pub(crate) fn string_lit(cx: &mut Ctx, p: Pair<'_, Rule>) -> StringLit {
    let span = cx.span(&p);
    let mut value = String::new();
    for s in p.into_inner() {
        let (v, issues) = literal::string_value(s.as_str());
        let sspan = cx.span(&s);
        report_issues(cx, sspan, issues);
        value.push_str(&v);
    }
    StringLit { value, span }
}

fn report_issues(cx: &mut Ctx, lit: Span, issues: Vec<Issue>) {
    for i in issues {
        let span = Span::new(lit.lo + i.lo, lit.lo + i.hi);
        if i.is_error {
            cx.error(i.message, span);
        } else {
            cx.warning(i.message, span);
        }
    }
}
