//! surface deriv_in_if() { float d = -1; if (s > 0.3) d = Du(s * s); Ci = color(d); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "deriv_in_if");
    let ci = b.g("Ci");
    let d = b.local("d", T::FLOAT, V);
    let s0 = b.setf(d, -1.0);
    let (sv, c3) = (b.gv("s"), b.f(0.3));
    let cond = b.gt(sv, c3);
    let (s1, s2) = (b.gv("s"), b.gv("s"));
    let ss = b.mul(s1, s2);
    let arg = b.val(ss);
    let du = b.call("Du", vec![arg], T::FLOAT, V, true);
    let then = b.assign(d, du);
    let dv = b.v(d);
    let c = b.col(dv);
    let out = b.assign(ci, c);
    b.finish(vec![s0, if_(cond, vec![then], vec![]), out])
}
