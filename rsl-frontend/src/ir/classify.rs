//! The class of each expression, computed from the classes of the variables it reads: what
//! lowering decides as it builds expressions, recomputed by demotion after it changes
//! variables' classes, and checked by validation.

use super::builtin as bi;
use super::{Arg, Body, ExprKind, VarId, visit};
use crate::sema::types::Class;
use crate::syntax::ast::ShaderKind;

/// The class of every expression of `body` (in arena order), with `var_class` giving the class
/// of each variable. A builtin whose class follows its destination (`random()`) keeps the
/// class it has. Operands must come before their users in the arena; an operand that does
/// not counts as varying.
pub fn classify(
    body: &Body,
    var_class: &dyn Fn(VarId) -> Class,
    kind: Option<ShaderKind>,
) -> Vec<Class> {
    let mut out: Vec<Class> = Vec::with_capacity(body.exprs.len());
    for (i, e) in body.exprs.iter().enumerate() {
        let of = |id: super::ExprId| -> Class {
            if (id.0 as usize) < i { out[id.0 as usize] } else { Class::Varying }
        };
        let join_ops = || Class::join_all(visit::operands(&e.kind).into_iter().map(of));
        let c = match &e.kind {
            ExprKind::Const(_) | ExprKind::This => Class::Uniform,
            ExprKind::Var(v) => var_class(*v),
            ExprKind::Element(v, idx) => var_class(*v).join(of(*idx)),
            ExprKind::Construct(_)
            | ExprKind::Convert(_)
            | ExprKind::InSpace { .. }
            | ExprKind::Unary(..)
            | ExprKind::Binary(..)
            | ExprKind::Select { .. } => join_ops(),
            ExprKind::Builtin { builtin, args, .. } => match bi::entry(*builtin) {
                Some(entry) => {
                    let values = args.iter().filter_map(|a| match a {
                        Arg::Value(v) => Some(of(*v)),
                        Arg::Out(_) => None,
                    });
                    bi::result_class(entry, values, kind).unwrap_or(e.class)
                }
                None => Class::Varying,
            },
            ExprKind::Member { .. } | ExprKind::MethodCall { .. } => Class::Varying,
        };
        out.push(c.max(Class::Uniform));
    }
    out
}
