//! surface messages(string which = "key";) { color acc = 0; float x = 0;
//!   illuminance(which, P, "light:shade", x) { acc += Cl * x + color(0, 0, L . N); }
//!   Ci = acc; }
use crate::builder::*;
use rsl_frontend::ir::{Illuminance, Unit};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "messages");
    let which = b.param("which", T::STRING, U, Const::String("key".into()));
    let ci = b.g("Ci");
    let acc = b.local("acc", T::COLOR, V);
    let x = b.local("x", T::FLOAT, V);
    let zero = b.c3(T::COLOR, [0.0; 3]);
    let s0 = b.assign(acc, zero);
    let s1 = b.setf(x, 0.0);
    let (l, cl, ol) =
        (b.local("$L", T::VECTOR, V), b.local("$Cl", T::COLOR, V), b.local("$Ol", T::COLOR, V));
    let (clv, xv) = (b.v(cl), b.v(x));
    let xc = b.col(xv);
    let t = b.mul(clv, xc);
    let (lv, nv) = (b.v(l), b.gv("N"));
    let ln = b.bin(BinaryOp::Dot, lv, nv);
    let z = b.f(0.0);
    let z2 = b.f(0.0);
    let ldotn = b.construct(T::COLOR, &[z, z2, ln]);
    let t = b.add(t, ldotn);
    let add = b.inc(acc, t);
    let (cat, p) = (b.v(which), b.gv("P"));
    let il = Illuminance {
        category: Some(cat),
        position: p,
        cone: None,
        send: vec![],
        receive: vec![("shade".into(), x)],
        refresh: false,
        l,
        cl,
        ol,
        body: block(vec![add]),
    };
    let accv = b.v(acc);
    let out = b.assign(ci, accv);
    b.finish(vec![s0, s1, Stmt::Illuminance(il), out])
}
