//! surface nested_loops() {
//!   float count = 0, i = 0;
//!   while (i < 4) {
//!     float j = 0;
//!     while (j < 4) {
//!       j += 1;
//!       if (j == 2) continue;
//!       count += 1;
//!       if (count > s * 10) break 2;
//!     }
//!     i += 1;
//!   }
//!   Ci = color(count, i, j);
//! }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "nested_loops");
    let ci = b.g("Ci");
    let count = b.local("count", T::FLOAT, V);
    let i = b.local("i", T::FLOAT, V);
    let j = b.local("j", T::FLOAT, V);
    let s0 = b.setf(count, 0.0);
    let s1 = b.setf(i, 0.0);
    let (iv, four) = (b.v(i), b.f(4.0));
    let outer_cond = b.lt(iv, four);
    let j0 = b.setf(j, 0.0);
    let (jv, four) = (b.v(j), b.f(4.0));
    let inner_cond = b.lt(jv, four);
    let one = b.f(1.0);
    let jinc = b.inc(j, one);
    let (jv, two) = (b.v(j), b.f(2.0));
    let j2 = b.eq(jv, two);
    let one = b.f(1.0);
    let cinc = b.inc(count, one);
    let (cv, sv, ten) = (b.v(count), b.gv("s"), b.f(10.0));
    let s10 = b.mul(sv, ten);
    let big = b.gt(cv, s10);
    let inner = while_(
        inner_cond,
        vec![
            jinc,
            if_(j2, vec![Stmt::Continue(1)], vec![]),
            cinc,
            if_(big, vec![Stmt::Break(2)], vec![]),
        ],
        vec![],
    );
    let one = b.f(1.0);
    let iinc = b.inc(i, one);
    let outer = while_(outer_cond, vec![j0, inner, iinc], vec![]);
    let (cv, iv, jv) = (b.v(count), b.v(i), b.v(j));
    let c = b.construct(T::COLOR, &[cv, iv, jv]);
    let out = b.assign(ci, c);
    b.finish(vec![s0, s1, outer, out])
}
