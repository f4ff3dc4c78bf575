//! surface endless() { float x = 0; while (1) x += 1; Ci = color(x); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "endless");
    let ci = b.g("Ci");
    let x = b.local("x", T::FLOAT, V);
    let s0 = b.setf(x, 0.0);
    let one = b.f(1.0);
    let inc = b.f(1.0);
    let body = b.inc(x, inc);
    let xv = b.v(x);
    let c = b.col(xv);
    let out = b.assign(ci, c);
    b.finish(vec![s0, while_(one, vec![body], vec![]), out])
}
