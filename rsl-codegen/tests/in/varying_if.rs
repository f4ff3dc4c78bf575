//! surface varying_if() { float x = 0; if (s > 0.5) x = 1; else x = t; Ci = color(x); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "varying_if");
    let ci = b.g("Ci");
    let x = b.local("x", T::FLOAT, V);
    let init = b.setf(x, 0.0);
    let (sv, half) = (b.gv("s"), b.f(0.5));
    let cond = b.gt(sv, half);
    let then = b.setf(x, 1.0);
    let tv = b.gv("t");
    let els = b.assign(x, tv);
    let xv = b.v(x);
    let c = b.col(xv);
    let out = b.assign(ci, c);
    b.finish(vec![init, if_(cond, vec![then], vec![els]), out])
}
