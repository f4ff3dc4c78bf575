//! A short RSL-like rendering of an IR expression, for `DefaultValue::Computed` in a shader's
//! INFO (the text a user reads in `rslc info`).

use rsl_frontend::ir::{Arg, BinaryOp, Body, Const, ExprId, ExprKind, Place, UnaryOp, Unit};

fn konst(c: &Const) -> String {
    match c {
        Const::Float(f) => format!("{f}"),
        Const::Triple([a, b, c]) => format!("({a}, {b}, {c})"),
        Const::Matrix(m) => {
            format!("({})", m.iter().map(|f| f.to_string()).collect::<Vec<_>>().join(", "))
        }
        Const::String(s) => format!("{s:?}"),
        Const::Array(xs) => format!("{{{}}}", xs.iter().map(konst).collect::<Vec<_>>().join(", ")),
        Const::Null => "null".into(),
    }
}

fn op(o: BinaryOp) -> &'static str {
    match o {
        BinaryOp::Add => "+",
        BinaryOp::Sub => "-",
        BinaryOp::Mul => "*",
        BinaryOp::Div => "/",
        BinaryOp::Dot => ".",
        BinaryOp::Cross => "^",
        BinaryOp::Lt => "<",
        BinaryOp::Le => "<=",
        BinaryOp::Gt => ">",
        BinaryOp::Ge => ">=",
        BinaryOp::Eq => "==",
        BinaryOp::Ne => "!=",
        BinaryOp::And => "&&",
        BinaryOp::Or => "||",
    }
}

pub(crate) fn render(unit: &Unit, body: &Body, id: ExprId, depth: u32) -> String {
    let Some(e) = body.exprs.get(id.0 as usize) else { return "?".into() };
    if depth > 32 {
        return "...".into();
    }
    let r = |x: ExprId| render(unit, body, x, depth + 1);
    let var = |v: rsl_frontend::ir::VarId| {
        unit.vars.get(v.0 as usize).map(|v| v.name.clone()).unwrap_or_else(|| "?".into())
    };
    match &e.kind {
        ExprKind::Const(c) => konst(c),
        ExprKind::Var(v) => var(*v),
        ExprKind::Element(v, i) => format!("{}[{}]", var(*v), r(*i)),
        ExprKind::Construct(xs) => {
            format!("{}({})", e.ty, xs.iter().map(|x| r(*x)).collect::<Vec<_>>().join(", "))
        }
        ExprKind::Convert(x) => r(*x),
        ExprKind::InSpace { space, expr } => format!("{} {:?} {}", e.ty, space, r(*expr)),
        ExprKind::Unary(UnaryOp::Neg, x) => format!("-{}", r(*x)),
        ExprKind::Unary(UnaryOp::Not, x) => format!("!{}", r(*x)),
        ExprKind::Binary(o, a, b) => format!("({} {} {})", r(*a), op(*o), r(*b)),
        ExprKind::Select { cond, then, else_ } => {
            format!("({} ? {} : {})", r(*cond), r(*then), r(*else_))
        }
        ExprKind::Builtin { builtin, args, .. } => {
            let args: Vec<String> = args
                .iter()
                .map(|a| match a {
                    Arg::Value(x) => r(*x),
                    Arg::Out(Place::Var(v)) => var(*v),
                    Arg::Out(Place::Element(v, i)) => format!("{}[{}]", var(*v), r(*i)),
                })
                .collect();
            format!("{}({})", builtin.name, args.join(", "))
        }
        ExprKind::Member { base, name } => format!("{}->{}", r(*base), name),
        ExprKind::MethodCall { base, method, .. } => format!("{}->{}(...)", r(*base), method),
        ExprKind::This => "this".into(),
    }
}
