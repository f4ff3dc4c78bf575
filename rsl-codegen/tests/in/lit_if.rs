//! surface lit_if() { color acc = 0;
//!   if (s > 0.5) { illuminance(P, N, PI/2) { acc += Cl; } }
//!   Ci = acc; }
use crate::builder::*;
use rsl_frontend::ir::{Illuminance, Unit};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "lit_if");
    let ci = b.g("Ci");
    let acc = b.local("acc", T::COLOR, V);
    let zero = b.c3(T::COLOR, [0.0; 3]);
    let s0 = b.assign(acc, zero);
    let (sv, half) = (b.gv("s"), b.f(0.5));
    let cond = b.gt(sv, half);
    let (l, cl, ol) = (b.g("L"), b.g("Cl"), b.g("Ol"));
    let clv = b.v(cl);
    let add = b.inc(acc, clv);
    let (p, n, pi, two) = (b.gv("P"), b.gv("N"), b.gv("PI"), b.f(2.0));
    let half_pi = b.div(pi, two);
    let il = Illuminance {
        category: None,
        position: p,
        cone: Some((n, half_pi)),
        send: vec![],
        receive: vec![],
        refresh: false,
        l,
        cl,
        ol,
        body: block(vec![add]),
    };
    let accv = b.v(acc);
    let out = b.assign(ci, accv);
    b.finish(vec![s0, if_(cond, vec![Stmt::Illuminance(il)], vec![]), out])
}
