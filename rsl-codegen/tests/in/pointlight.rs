//! light pointlight(float intensity = 1; color lightcolor = 1;
//!                  point from = point "shader" (0,0,0);)
//! { illuminate(from) Cl = intensity * lightcolor / (L . L); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Light, "pointlight");
    let intensity = b.param("intensity", T::FLOAT, U, Const::Float(1.0));
    let lightcolor = b.param("lightcolor", T::COLOR, U, Const::Triple([1.0; 3]));
    let from = b.param("from", T::POINT, U, Const::Triple([0.0; 3]));
    b.unit.params[2].space = Some("shader".into());
    let cl = b.g("Cl");
    let (iv, lc) = (b.v(intensity), b.v(lightcolor));
    let ic = b.col(iv);
    let num = b.mul(ic, lc);
    let (l1, l2) = (b.gv("L"), b.gv("L"));
    let ll = b.bin(BinaryOp::Dot, l1, l2);
    let llc = b.col(ll);
    let val = b.div(num, llc);
    let set = b.assign(cl, val);
    let pos = b.v(from);
    b.finish(vec![Stmt::Illuminate { position: pos, cone: None, body: block(vec![set]) }])
}
