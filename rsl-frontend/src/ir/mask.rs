//! Which statements run under varying control: for only some of the points of a grid.
//!
//! A statement is *masked* when it is inside an `if` or loop whose condition is varying, inside
//! an illuminance, illuminate, solar or gather body (always varying), or after some points
//! have left the enclosing code early under varying control:
//! - after a varying `continue`, the rest of that loop body;
//! - after a varying `break` (or a `continue` / `break` of an outer loop, or an `Exit` or
//!   `Return` from inside the loop), the whole loop: later iterations run for the remaining
//!   points only;
//! - after a varying `Exit`, the rest of the region; after a varying `Return`, the rest of the
//!   method.
//!
//! The class pass uses this to reject assignments to uniform variables under varying control,
//! and uniform demotion uses it to keep such variables varying.

use std::collections::HashMap;

use super::{Block, ExprId, Stmt};
use crate::sema::types::Class;

/// Why a statement is masked: the expression whose varying value decides it (an `if` or loop
/// condition, or the position of a lighting construct).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cause {
    /// `None` for a `solar` without a cone, which has no expression to point at.
    pub expr: Option<ExprId>,
    pub kind: CauseKind,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CauseKind {
    /// An `if` or loop condition.
    Condition,
    /// A lighting construct (illuminance, illuminate, solar, gather) runs per point and light.
    Lighting,
}

/// A way out of the current code taken by some points only.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Escape {
    Break(u32),
    Continue(u32),
    Exit,
    Return,
}

#[derive(Clone, Debug, Default)]
struct Escapes(Vec<(Escape, Cause)>);

impl Escapes {
    fn add(&mut self, e: Escape, c: Cause) {
        if !self.0.iter().any(|(x, _)| *x == e) {
            self.0.push((e, c));
        }
    }

    fn merge(&mut self, other: Escapes) {
        for (e, c) in other.0 {
            self.add(e, c);
        }
    }

    fn first_cause(&self) -> Option<Cause> {
        self.0.first().map(|(_, c)| *c)
    }
}

/// Walks `block`, calling `visit(stmt, cause)` for every statement (nested ones included,
/// parents first) with the reason it is masked, or `None` when it runs for all points of the
/// code around it. `class_of` gives the class of a condition.
pub fn walk(
    block: &Block,
    class_of: &dyn Fn(ExprId) -> Class,
    visit: &mut dyn FnMut(&Stmt, Option<Cause>),
) {
    let mut w = Walker { class_of, visit: Some(visit), memo: HashMap::new() };
    w.block(block, None);
}

/// The visitor of [`walk`].
type Visit<'a, 'v> = &'a mut (dyn FnMut(&Stmt, Option<Cause>) + 'v);

struct Walker<'a, 'v> {
    class_of: &'a dyn Fn(ExprId) -> Class,
    /// `None` while analysing (finding escapes without visiting).
    visit: Option<Visit<'a, 'v>>,
    /// Escapes of a loop body analysed under a given mask, by statement address.
    memo: HashMap<(usize, bool), Escapes>,
}

impl Walker<'_, '_> {
    fn varying(&self, e: ExprId) -> bool {
        (self.class_of)(e) == Class::Varying
    }

    fn block(&mut self, block: &Block, cause: Option<Cause>) -> Escapes {
        let mut cause = cause;
        let mut out = Escapes::default();
        for s in &block.stmts {
            let e = self.stmt(s, cause);
            if cause.is_none() {
                cause = e.first_cause();
            }
            out.merge(e);
        }
        out
    }

    fn stmt(&mut self, s: &Stmt, cause: Option<Cause>) -> Escapes {
        if let Some(v) = self.visit.as_mut() {
            v(s, cause);
        }
        let mut out = Escapes::default();
        let escape = |e: Escape, out: &mut Escapes| {
            if let Some(c) = cause {
                out.add(e, c);
            }
        };
        match s {
            Stmt::Assign { .. } | Stmt::Eval(_) => {}
            Stmt::Break(n) => escape(Escape::Break(*n), &mut out),
            Stmt::Continue(n) => escape(Escape::Continue(*n), &mut out),
            Stmt::Exit => escape(Escape::Exit, &mut out),
            Stmt::Return(_) => escape(Escape::Return, &mut out),
            Stmt::If { cond, then, else_ } => {
                let inner = cause.or(self.cond_cause(*cond));
                out.merge(self.block(then, inner));
                out.merge(self.block(else_, inner));
            }
            Stmt::Loop { cond, body, step } => {
                let inner = cause.or(self.cond_cause(*cond));
                let analysed = self.analyse_loop(s, body, step, inner);
                let leaving = analysed
                    .0
                    .iter()
                    .find(|(e, _)| !matches!(e, Escape::Continue(1)))
                    .map(|(_, c)| *c);
                let loop_cause = inner.or(leaving);
                let mut inside = self.block(body, loop_cause);
                inside.merge(self.block(step, loop_cause));
                for (e, c) in inside.0 {
                    match e {
                        Escape::Break(n) if n > 1 => out.add(Escape::Break(n - 1), c),
                        Escape::Continue(n) if n > 1 => out.add(Escape::Continue(n - 1), c),
                        Escape::Break(_) | Escape::Continue(_) => {}
                        Escape::Exit | Escape::Return => out.add(e, c),
                    }
                }
            }
            Stmt::Region(b) => {
                for (e, c) in self.block(b, cause).0 {
                    if e != Escape::Exit {
                        out.add(e, c);
                    }
                }
            }
            Stmt::Illuminance(il) => {
                let c =
                    cause.or(Some(Cause { expr: Some(il.position), kind: CauseKind::Lighting }));
                out.merge(self.block(&il.body, c));
            }
            Stmt::Illuminate { position, body, .. } => {
                let c = cause.or(Some(Cause { expr: Some(*position), kind: CauseKind::Lighting }));
                out.merge(self.block(body, c));
            }
            Stmt::Solar { cone, body } => {
                let expr = cone.map(|(axis, _)| axis);
                let c = cause.or(Some(Cause { expr, kind: CauseKind::Lighting }));
                out.merge(self.block(body, c));
            }
            Stmt::Gather(g) => {
                let c = cause.or(Some(Cause { expr: Some(g.position), kind: CauseKind::Lighting }));
                out.merge(self.block(&g.body, c));
                out.merge(self.block(&g.else_body, c));
            }
        }
        out
    }

    fn cond_cause(&self, cond: ExprId) -> Option<Cause> {
        self.varying(cond).then_some(Cause { expr: Some(cond), kind: CauseKind::Condition })
    }

    /// The escapes of a loop's body and step when entered with `cause`, without visiting.
    fn analyse_loop(
        &mut self,
        s: &Stmt,
        body: &Block,
        step: &Block,
        cause: Option<Cause>,
    ) -> Escapes {
        let key = (s as *const Stmt as usize, cause.is_some());
        if let Some(e) = self.memo.get(&key) {
            return e.clone();
        }
        let saved = self.visit.take();
        let mut e = self.block(body, cause);
        e.merge(self.block(step, cause));
        self.visit = saved;
        self.memo.insert(key, e.clone());
        e
    }
}
