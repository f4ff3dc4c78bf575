//! float f(float x) { if (x > 0.5) return 1; return x * 2; }
//! surface early_return() { Ci = color(f(s)); }
//! (inlined: x = s; { if (x > 0.5) { r = 1; exit } r = x * 2; exit } Ci = color(r))
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "early_return");
    let ci = b.g("Ci");
    let x = b.local("x", T::FLOAT, V);
    let r = b.local("$f.result", T::FLOAT, V);
    let sv = b.gv("s");
    let s0 = b.assign(x, sv);
    let (xv, half) = (b.v(x), b.f(0.5));
    let cond = b.gt(xv, half);
    let r1 = b.setf(r, 1.0);
    let (xv, two) = (b.v(x), b.f(2.0));
    let x2 = b.mul(xv, two);
    let r2 = b.assign(r, x2);
    let region = Stmt::Region(block(vec![if_(cond, vec![r1, Stmt::Exit], vec![]), r2, Stmt::Exit]));
    let rv = b.v(r);
    let c = b.col(rv);
    let out = b.assign(ci, c);
    b.finish(vec![s0, region, out])
}
