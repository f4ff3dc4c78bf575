//! surface params(varying float amp = 2; output varying float result = 0;
//!                point center = point "shader" (1, 2, 3); string label = "a\"b";
//!                output float total = 0;)
//! { result = amp * s; total = xcomp(center) + ycomp(center); Ci = color(result); }
use crate::builder::*;
use rsl_frontend::ir::{Arg, Unit};
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "params");
    let amp = b.param("amp", T::FLOAT, V, Const::Float(2.0));
    let result = b.output_param("result", T::FLOAT, V, Const::Float(0.0));
    let center = b.param("center", T::POINT, U, Const::Triple([1.0, 2.0, 3.0]));
    b.unit.params[2].space = Some("shader".into());
    b.param("label", T::STRING, U, Const::String("a\"b".into()));
    let total = b.output_param("total", T::FLOAT, U, Const::Float(0.0));
    let ci = b.g("Ci");
    let (av, sv) = (b.v(amp), b.gv("s"));
    let r = b.mul(av, sv);
    let s0 = b.assign(result, r);
    let c1 = b.v(center);
    let x = b.call("xcomp", vec![Arg::Value(c1)], T::FLOAT, U, false);
    let c2 = b.v(center);
    let y = b.call("ycomp", vec![Arg::Value(c2)], T::FLOAT, U, false);
    let sum = b.add(x, y);
    let s1 = b.assign(total, sum);
    let rv = b.v(result);
    let c = b.col(rv);
    let s2 = b.assign(ci, c);
    b.finish(vec![s0, s1, s2])
}
