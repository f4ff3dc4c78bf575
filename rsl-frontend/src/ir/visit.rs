//! Traversal helpers shared by the IR passes: the operands of an expression, the expressions
//! and blocks of a statement, and the places a statement writes.

use std::collections::HashSet;

use super::{Arg, Block, ExprId, ExprKind, Place, Stmt, VarId};

/// The operands of an expression, in evaluation order (an `Element`'s index, a builtin's
/// value arguments and the indices of its output places included).
pub fn operands(kind: &ExprKind) -> Vec<ExprId> {
    let mut out = Vec::new();
    match kind {
        ExprKind::Const(_) | ExprKind::Var(_) | ExprKind::This => {}
        ExprKind::Element(_, i) => out.push(*i),
        ExprKind::Construct(items) => out.extend(items.iter().copied()),
        ExprKind::Convert(e) | ExprKind::InSpace { expr: e, .. } | ExprKind::Unary(_, e) => {
            out.push(*e)
        }
        ExprKind::Binary(_, a, b) => out.extend([*a, *b]),
        ExprKind::Select { cond, then, else_ } => out.extend([*cond, *then, *else_]),
        ExprKind::Builtin { args, .. } => args_operands(args, &mut out),
        ExprKind::Member { base, .. } => out.push(*base),
        ExprKind::MethodCall { base, args, .. } => {
            out.push(*base);
            args_operands(args, &mut out);
        }
    }
    out
}

fn args_operands(args: &[Arg], out: &mut Vec<ExprId>) {
    for a in args {
        match a {
            Arg::Value(e) => out.push(*e),
            Arg::Out(p) => out.extend(place_index(p)),
        }
    }
}

/// The index expression of a place, if it has one.
pub fn place_index(place: &Place) -> Option<ExprId> {
    match place {
        Place::Var(_) => None,
        Place::Element(_, i) => Some(*i),
    }
}

/// The variable a place belongs to.
pub fn place_var(place: &Place) -> VarId {
    match place {
        Place::Var(v) | Place::Element(v, _) => *v,
    }
}

/// The expressions a statement uses directly (not those of nested blocks), in evaluation
/// order.
pub fn stmt_exprs(stmt: &Stmt) -> Vec<ExprId> {
    let mut out = Vec::new();
    let cone = |c: &Option<(ExprId, ExprId)>, out: &mut Vec<ExprId>| {
        if let Some((a, b)) = c {
            out.extend([*a, *b]);
        }
    };
    match stmt {
        Stmt::Assign { place, value, .. } => {
            out.extend(place_index(place));
            out.push(*value);
        }
        Stmt::Eval(e) => out.push(*e),
        Stmt::If { cond, .. } | Stmt::Loop { cond, .. } => out.push(*cond),
        Stmt::Return(e) => out.extend(*e),
        Stmt::Break(_) | Stmt::Continue(_) | Stmt::Region(_) | Stmt::Exit => {}
        Stmt::Illuminance(il) => {
            out.extend(il.category);
            out.push(il.position);
            cone(&il.cone, &mut out);
            out.extend(il.send.iter().map(|(_, e)| *e));
        }
        Stmt::Illuminate { position, cone: c, .. } => {
            out.push(*position);
            cone(c, &mut out);
        }
        Stmt::Solar { cone: c, .. } => cone(c, &mut out),
        Stmt::Gather(g) => {
            out.extend([g.category, g.position, g.direction, g.angle, g.samples]);
            out.extend(g.options.iter().map(|(_, e)| *e));
        }
    }
    out
}

/// The blocks nested directly in a statement, in source order.
pub fn stmt_blocks(stmt: &Stmt) -> Vec<&Block> {
    match stmt {
        Stmt::If { then, else_, .. } => vec![then, else_],
        Stmt::Loop { body, step, .. } => vec![body, step],
        Stmt::Region(b) => vec![b],
        Stmt::Illuminance(il) => vec![&il.body],
        Stmt::Illuminate { body, .. } | Stmt::Solar { body, .. } => vec![body],
        Stmt::Gather(g) => vec![&g.body, &g.else_body],
        Stmt::Assign { .. }
        | Stmt::Eval(_)
        | Stmt::Break(_)
        | Stmt::Continue(_)
        | Stmt::Exit
        | Stmt::Return(_) => Vec::new(),
    }
}

/// Calls `f` on every statement of `block`, nested ones included, parents first.
pub fn for_each_stmt<'a>(block: &'a Block, f: &mut dyn FnMut(&'a Stmt)) {
    for s in &block.stmts {
        f(s);
        for b in stmt_blocks(s) {
            for_each_stmt(b, f);
        }
    }
}

/// The expressions reachable from `root` (itself included), operands before their users.
pub fn subtree(exprs: &[super::Expr], root: ExprId) -> Vec<ExprId> {
    let mut out = Vec::new();
    let mut stack = vec![(root, false)];
    while let Some((id, expanded)) = stack.pop() {
        if expanded {
            out.push(id);
            continue;
        }
        stack.push((id, true));
        if let Some(e) = exprs.get(id.0 as usize) {
            for c in operands(&e.kind).into_iter().rev() {
                stack.push((c, false));
            }
        }
    }
    out
}

/// The variables written by `stmts` (nested blocks included): assigned places, output
/// arguments of calls, illuminance messages read back and gather outputs.
pub fn written_vars(stmts: &[Stmt], exprs: &[super::Expr], out: &mut HashSet<VarId>) {
    for s in stmts {
        match s {
            Stmt::Assign { place, .. } => {
                out.insert(place_var(place));
            }
            Stmt::Illuminance(il) => out.extend(il.receive.iter().map(|(_, v)| *v)),
            Stmt::Gather(g) => out.extend(g.outputs.iter().map(|(_, v)| *v)),
            _ => {}
        }
        for root in stmt_exprs(s) {
            for id in subtree(exprs, root) {
                if let Some(e) = exprs.get(id.0 as usize) {
                    out_places(&e.kind, &mut |p| {
                        out.insert(place_var(p));
                    });
                }
            }
        }
        for b in stmt_blocks(s) {
            written_vars(&b.stmts, exprs, out);
        }
    }
}

/// Calls `f` on each output place of a call expression.
pub fn out_places(kind: &ExprKind, f: &mut dyn FnMut(&Place)) {
    if let ExprKind::Builtin { args, .. } | ExprKind::MethodCall { args, .. } = kind {
        for a in args {
            if let Arg::Out(p) = a {
                f(p);
            }
        }
    }
}

/// Whether the expression `root` reads one of `vars`.
pub fn reads_any(exprs: &[super::Expr], root: ExprId, vars: &HashSet<VarId>) -> bool {
    subtree(exprs, root).into_iter().any(|id| match exprs.get(id.0 as usize).map(|e| &e.kind) {
        Some(ExprKind::Var(v) | ExprKind::Element(v, _)) => vars.contains(v),
        Some(k @ (ExprKind::Builtin { .. } | ExprKind::MethodCall { .. })) => {
            // An output argument is also read (setcomp changes one component).
            let mut hit = false;
            out_places(k, &mut |p| hit |= vars.contains(&place_var(p)));
            hit
        }
        _ => false,
    })
}
