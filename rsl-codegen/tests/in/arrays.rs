//! surface arrays(float weights[3] = {0.25, 0.5, 1};) {
//!   float acc[2]; acc[0] = s; acc[1] = t;
//!   float w = weights[floor(s * 3)];      /* s = 1 reads past the end: 0, one warning */
//!   float sum = acc[0] + acc[1];
//!   if (s > 0.5) acc[1] = 10;
//!   uniform float u[2] = {1, 2}; u[1] = u[1] + u[0];
//!   Ci = color(w, sum, acc[1]); Oi = color(arraylength(weights) + u[1]);
//! }
use crate::builder::*;
use rsl_frontend::ir::{Arg, ExprKind, Unit};
use rsl_frontend::sema::types::{ArrayLen, BaseType};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "arrays");
    let fa3 = T::Array(BaseType::Float, ArrayLen::Fixed(3));
    let weights = b.param(
        "weights",
        fa3,
        U,
        Const::Array(vec![Const::Float(0.25), Const::Float(0.5), Const::Float(1.0)]),
    );
    let acc = b.local("acc", T::Array(BaseType::Float, ArrayLen::Fixed(2)), V);
    let (w, sum) = (b.local("w", T::FLOAT, V), b.local("sum", T::FLOAT, V));
    let (ci, oi) = (b.g("Ci"), b.g("Oi"));
    let (i0, sv) = (b.f(0.0), b.gv("s"));
    let s0 = Stmt::Assign { place: Place::Element(acc, i0), value: sv, span: Default::default() };
    let (i1, tv) = (b.f(1.0), b.gv("t"));
    let s1 = Stmt::Assign { place: Place::Element(acc, i1), value: tv, span: Default::default() };
    let (sv, three) = (b.gv("s"), b.f(3.0));
    let s3 = b.mul(sv, three);
    let k = b.call("floor", vec![Arg::Value(s3)], T::FLOAT, V, false);
    let wk = b.e(ExprKind::Element(weights, k), T::FLOAT, V);
    let s2 = b.assign(w, wk);
    let i0 = b.f(0.0);
    let a0 = b.e(ExprKind::Element(acc, i0), T::FLOAT, V);
    let i1 = b.f(1.0);
    let a1 = b.e(ExprKind::Element(acc, i1), T::FLOAT, V);
    let a01 = b.add(a0, a1);
    let s3 = b.assign(sum, a01);
    let (sv, half) = (b.gv("s"), b.f(0.5));
    let cond = b.gt(sv, half);
    let (i1, ten) = (b.f(1.0), b.f(10.0));
    let s4 = Stmt::Assign { place: Place::Element(acc, i1), value: ten, span: Default::default() };
    let (wv, sumv, i1) = (b.v(w), b.v(sum), b.f(1.0));
    let a1 = b.e(ExprKind::Element(acc, i1), T::FLOAT, V);
    let c = b.construct(T::COLOR, &[wv, sumv, a1]);
    let s5 = b.assign(ci, c);
    let fa2 = T::Array(BaseType::Float, ArrayLen::Fixed(2));
    let u = b.local("u", fa2, U);
    let init =
        b.e(ExprKind::Const(Const::Array(vec![Const::Float(1.0), Const::Float(2.0)])), fa2, K);
    let u0 = b.assign(u, init);
    let (i1, i1b, i0) = (b.f(1.0), b.f(1.0), b.f(0.0));
    let (e1, e0) =
        (b.e(ExprKind::Element(u, i1), T::FLOAT, U), b.e(ExprKind::Element(u, i0), T::FLOAT, U));
    let sum10 = b.add(e1, e0);
    let u1 = Stmt::Assign { place: Place::Element(u, i1b), value: sum10, span: Default::default() };
    let wts = b.e(ExprKind::Var(weights), fa3, U);
    let n = b.call("arraylength", vec![Arg::Value(wts)], T::FLOAT, U, false);
    let i1 = b.f(1.0);
    let e1 = b.e(ExprKind::Element(u, i1), T::FLOAT, U);
    let n = b.add(n, e1);
    let nc = b.col(n);
    let s6 = b.assign(oi, nc);
    b.finish(vec![s0, s1, s2, s3, if_(cond, vec![s4], vec![]), u0, u1, s5, s6])
}
