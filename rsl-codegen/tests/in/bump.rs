//! displacement bump(float Km = 0.1;) { P += Km * N; N = calculatenormal(P); }
use crate::builder::*;
use rsl_frontend::ir::{Arg, Unit};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Displacement, "bump");
    let km = b.param("Km", T::FLOAT, U, Const::Float(0.1));
    let (p, n) = (b.g("P"), b.g("N"));
    let (kv, nv) = (b.v(km), b.v(n));
    let kn = b.conv(kv, T::NORMAL);
    let off = b.mul(kn, nv);
    let pv = b.v(p);
    let moved = b.add(pv, off);
    let s0 = b.assign(p, moved);
    let pv = b.v(p);
    let cn = b.call("calculatenormal", vec![Arg::Value(pv)], T::NORMAL, V, true);
    let s1 = b.assign(n, cn);
    b.finish(vec![s0, s1])
}
