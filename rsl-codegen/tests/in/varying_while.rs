//! surface varying_while() { float x = s, n = 0; while (x < 1) { x += 0.3; n += 1; }
//!   Ci = color(n, x, 0); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "varying_while");
    let ci = b.g("Ci");
    let x = b.local("x", T::FLOAT, V);
    let n = b.local("n", T::FLOAT, V);
    let sv = b.gv("s");
    let s0 = b.assign(x, sv);
    let s1 = b.setf(n, 0.0);
    let (xv, one) = (b.v(x), b.f(1.0));
    let cond = b.lt(xv, one);
    let d = b.f(0.3);
    let xinc = b.inc(x, d);
    let one = b.f(1.0);
    let ninc = b.inc(n, one);
    let (nv, xv, z) = (b.v(n), b.v(x), b.f(0.0));
    let c = b.construct(T::COLOR, &[nv, xv, z]);
    let out = b.assign(ci, c);
    b.finish(vec![s0, s1, while_(cond, vec![xinc, ninc], vec![]), out])
}
