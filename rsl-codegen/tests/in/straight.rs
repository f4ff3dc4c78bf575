//! surface straight(float Kd = 0.5; color tint = color(1, .5, .25);)
//! { uniform float k = Kd * 2; float h = s * k + t; Ci = tint * h; Oi = Os; }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "straight");
    let kd = b.param("Kd", T::FLOAT, U, Const::Float(0.5));
    let tint = b.param("tint", T::COLOR, U, Const::Triple([1.0, 0.5, 0.25]));
    let s = b.global("s", T::FLOAT, V, false);
    let t = b.global("t", T::FLOAT, V, false);
    let ci = b.global("Ci", T::COLOR, V, true);
    let oi = b.global("Oi", T::COLOR, V, true);
    let os = b.global("Os", T::COLOR, V, false);
    let k = b.local("k", T::FLOAT, U);
    let h = b.local("h", T::FLOAT, V);
    let (kdv, two) = (b.v(kd), b.f(2.0));
    let kv = b.mul(kdv, two);
    let st1 = b.assign(k, kv);
    let (sv, kv) = (b.v(s), b.v(k));
    let sk = b.mul(sv, kv);
    let tv = b.v(t);
    let hv = b.add(sk, tv);
    let st2 = b.assign(h, hv);
    let (tintv, hv) = (b.v(tint), b.v(h));
    let hc = b.conv(hv, T::COLOR);
    let civ = b.mul(tintv, hc);
    let st3 = b.assign(ci, civ);
    let osv = b.v(os);
    let st4 = b.assign(oi, osv);
    b.finish(vec![st1, st2, st3, st4])
}
