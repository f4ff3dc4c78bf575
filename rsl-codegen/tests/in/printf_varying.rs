//! surface printf_varying() { if (s > 0.5) printf("s=%.2f\n", s); printf("once\n"); }
use crate::builder::*;
use rsl_frontend::ir::Unit;
use rsl_frontend::syntax::ast::ShaderKind;

pub fn unit() -> Unit {
    let mut b = B::new(ShaderKind::Surface, "printf_varying");
    let (sv, half) = (b.gv("s"), b.f(0.5));
    let cond = b.gt(sv, half);
    let (fmt, sv) = (b.s("s=%.2f\n"), b.gv("s"));
    let args = vec![b.val(fmt), b.val(sv)];
    let p = b.call("printf", args, T::VOID, V, false);
    let once = b.s("once\n");
    let args = vec![b.val(once)];
    let p2 = b.call("printf", args, T::VOID, U, false);
    b.finish(vec![if_(cond, vec![Stmt::Eval(p)], vec![]), Stmt::Eval(p2)])
}
