//! Uniform demotion: a variable that is varying only by default (a local declared without a
//! class) but only ever receives uniform values under uniform control holds one value per
//! grid, so it becomes uniform. This changes how fast the code runs, never what it computes.
//!
//! The pass is an optimistic fixed point: every candidate starts uniform; a candidate that
//! receives a varying value (computed with the current assumptions), is written under varying
//! control ([`super::mask`]) or is written by a call with data from elsewhere (message
//! passing, co-shader methods, illuminance and gather outputs) becomes varying, until nothing
//! changes. Variables whose class follows their value (temporaries and copies of arguments
//! made by lowering, given with the expressions that decide them) are recomputed alongside.
//! Finally every expression's class is recomputed.

use std::collections::{HashMap, HashSet};

use super::builtin::{self as bi, Written};
use super::classify::classify;
use super::{Arg, Body, ExprId, ExprKind, Place, Stmt, Var, VarId, mask, visit};
use crate::sema::types::Class;
use crate::syntax::ast::ShaderKind;

/// Demotes the candidates of `body` that can be uniform; updates the classes of `vars` and of
/// the body's expressions. `derived` maps the variables whose class is the join of some
/// expressions' classes to those expressions. `declared_at` gives, for locals, the size of the
/// arena when they were declared: a write under a mask whose construct began before that is
/// a write to a local of the masked code, which may still be uniform
/// ([`mask::declared_inside`]). Returns the candidates made uniform.
pub fn demote(
    body: &mut Body,
    vars: &mut [Var],
    kind: Option<ShaderKind>,
    candidates: &HashSet<VarId>,
    derived: &HashMap<VarId, Vec<ExprId>>,
    declared_at: &HashMap<VarId, u32>,
) -> Vec<VarId> {
    let mut assumed: Vec<Class> = vars.iter().map(|v| v.class).collect();
    let valid = |v: &VarId| (v.0 as usize) < assumed.len();
    let cands: Vec<VarId> = candidates.iter().copied().filter(valid).collect();
    let derived: Vec<(VarId, &Vec<ExprId>)> =
        derived.iter().filter(|(v, _)| valid(v)).map(|(v, d)| (*v, d)).collect();
    for v in cands.iter().chain(derived.iter().map(|(v, _)| v)) {
        assumed[v.0 as usize] = Class::Uniform;
    }
    let is_cand: HashSet<VarId> = cands.iter().copied().collect();

    let classes = loop {
        let classes = classify(body, &|v| assumed[v.0 as usize], kind);
        let class_of = |e: ExprId| classes.get(e.0 as usize).copied().unwrap_or(Class::Varying);
        let mut varying: Vec<VarId> = Vec::new();
        for (v, deps) in &derived {
            if Class::join_all(deps.iter().map(|d| class_of(*d))) == Class::Varying {
                varying.push(*v);
            }
        }
        mask::walk(&body.block, &class_of, &mut |s, m| {
            writes(s, body, &class_of, &mut |v, c| {
                if !is_cand.contains(&v) {
                    return;
                }
                let masked = m.for_var(declared_at.get(&v).copied()).is_masked();
                if c == Class::Varying || masked {
                    varying.push(v);
                }
            });
        });
        let mut changed = false;
        for v in varying {
            let slot = &mut assumed[v.0 as usize];
            if *slot != Class::Varying {
                *slot = Class::Varying;
                changed = true;
            }
        }
        if !changed {
            break classes;
        }
    };

    let mut demoted = Vec::new();
    for v in cands.iter().chain(derived.iter().map(|(v, _)| v)) {
        let var = &mut vars[v.0 as usize];
        let new = assumed[v.0 as usize];
        if var.class != new {
            if new == Class::Uniform && is_cand.contains(v) {
                demoted.push(*v);
            }
            var.class = new;
        }
    }
    for (e, c) in body.exprs.iter_mut().zip(classes) {
        e.class = c;
    }
    demoted.sort();
    demoted
}

/// Calls `f(var, class)` for each variable statement `s` writes directly, with the class of
/// what it writes.
fn writes(
    s: &Stmt,
    body: &Body,
    class_of: &dyn Fn(ExprId) -> Class,
    f: &mut dyn FnMut(VarId, Class),
) {
    let place_class = |p: &Place, c: Class| match p {
        Place::Var(_) => c,
        Place::Element(_, i) => c.join(class_of(*i)),
    };
    match s {
        Stmt::Assign { place, value, .. } => {
            f(visit::place_var(place), place_class(place, class_of(*value)));
        }
        Stmt::Illuminance(il) => {
            for (_, v) in &il.receive {
                f(*v, Class::Varying);
            }
        }
        Stmt::Gather(g) => {
            for (_, v) in &g.outputs {
                f(*v, Class::Varying);
            }
        }
        _ => {}
    }
    for root in visit::stmt_exprs(s) {
        for id in visit::subtree(&body.exprs, root) {
            let Some(e) = body.exprs.get(id.0 as usize) else { continue };
            match &e.kind {
                ExprKind::Builtin { builtin, args, .. } => {
                    let written = match bi::entry(*builtin) {
                        Some(entry) => bi::written(entry, class_of(id)),
                        None => Written::External,
                    };
                    let c = match written {
                        Written::Class(c) => c,
                        Written::External => Class::Varying,
                    };
                    for a in args {
                        if let Arg::Out(p) = a {
                            f(visit::place_var(p), place_class(p, c));
                        }
                    }
                }
                ExprKind::MethodCall { args, .. } => {
                    for a in args {
                        if let Arg::Out(p) = a {
                            f(visit::place_var(p), Class::Varying);
                        }
                    }
                }
                _ => {}
            }
        }
    }
}
