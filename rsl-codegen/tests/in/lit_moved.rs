//! surface lit_moved() { color acc = 0;
//!   P = P + N * 0.5;                 /* N = (0,0,-1): moves the points 0.5 toward the camera */
//!   if (s > 0.5) { illuminance(P, N, PI/2) { acc += Cl; } }
//!   Ci = acc + color(diffuse(N)); }
//! P is written, so the lights must be evaluated at the moved points: the if runs at grid
//! level, and diffuse() too.
use crate::builder::*;
use rsl_frontend::ir::{Arg, Illuminance, Unit};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "lit_moved");
    let ci = b.g("Ci");
    let p = b.g("P");
    b.unit.vars[p.0 as usize].role = rsl_frontend::ir::VarRole::Global { written: true };
    let acc = b.local("acc", T::COLOR, V);
    let zero = b.c3(T::COLOR, [0.0; 3]);
    let s0 = b.assign(acc, zero);
    let (pv, nv, half) = (b.v(p), b.gv("N"), b.f(0.5));
    let hn = b.conv(half, T::NORMAL);
    let off = b.mul(nv, hn);
    let moved = b.add(pv, off);
    let s1 = b.assign(p, moved);
    let (sv, half) = (b.gv("s"), b.f(0.5));
    let cond = b.gt(sv, half);
    let (l, cl, ol) =
        (b.local("$L", T::VECTOR, V), b.local("$Cl", T::COLOR, V), b.local("$Ol", T::COLOR, V));
    let clv = b.v(cl);
    let add = b.inc(acc, clv);
    let (pv, n, pi, two) = (b.v(p), b.gv("N"), b.gv("PI"), b.f(2.0));
    let half_pi = b.div(pi, two);
    let il = Illuminance {
        category: None,
        position: pv,
        cone: Some((n, half_pi)),
        send: vec![],
        receive: vec![],
        refresh: false,
        l,
        cl,
        ol,
        body: block(vec![add]),
    };
    let n2 = b.gv("N");
    let d = b.call("diffuse", vec![Arg::Value(n2)], T::COLOR, V, false);
    let accv = b.v(acc);
    let sum = b.add(accv, d);
    let out = b.assign(ci, sum);
    b.finish(vec![s0, s1, if_(cond, vec![Stmt::Illuminance(il)], vec![]), out])
}
