//! surface uniform_loop() { uniform float i; float acc = 0;
//!   for (i = 0; i < 4; i += 1) acc += s;  Ci = color(acc); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "uniform_loop");
    let ci = b.g("Ci");
    let i = b.local("i", T::FLOAT, U);
    let acc = b.local("acc", T::FLOAT, V);
    let init = b.setf(acc, 0.0);
    let i0 = b.setf(i, 0.0);
    let (iv, four) = (b.v(i), b.f(4.0));
    let cond = b.lt(iv, four);
    let sv = b.gv("s");
    let body = b.inc(acc, sv);
    let one = b.f(1.0);
    let step = b.inc(i, one);
    let accv = b.v(acc);
    let c = b.col(accv);
    let out = b.assign(ci, c);
    b.finish(vec![init, i0, while_(cond, vec![body], vec![step]), out])
}
