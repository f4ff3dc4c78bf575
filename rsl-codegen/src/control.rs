//! Which loops and inlined-function regions need lane masks.
//!
//! A loop runs as plain Rust control flow when its condition is uniform and no lane can leave
//! it on its own; it needs a loop mask when its condition is varying, or when a `break` or
//! `continue` aimed at it can happen under varying control. The test used here is a safe
//! over-approximation: a departure aimed at the loop *and* any varying control flow anywhere in
//! its body. Regions (inlined functions) likewise need an exit mask when they contain an `Exit`
//! and varying control flow; otherwise `Exit` is a labeled `break`.

use rsl_frontend::ir::{Block, Body, Stmt};

use crate::uses::expr_varying;

/// Whether `block` contains varying control flow (at any depth).
pub(crate) fn has_varying_control(body: &Body, block: &Block) -> bool {
    block.stmts.iter().any(|s| match s {
        Stmt::If { cond, then, else_ } => {
            expr_varying(body, *cond)
                || has_varying_control(body, then)
                || has_varying_control(body, else_)
        }
        Stmt::Loop { cond, body: b, step } => {
            expr_varying(body, *cond)
                || has_varying_control(body, b)
                || has_varying_control(body, step)
        }
        Stmt::Region(b) => has_varying_control(body, b),
        Stmt::Illuminance(_) | Stmt::Illuminate { .. } | Stmt::Solar { .. } | Stmt::Gather(_) => {
            true
        }
        _ => false,
    })
}

/// Whether `block` (the body of a loop `depth` loops inside the loop in question) has a
/// `break` or `continue` aimed at that loop.
fn departs_loop(block: &Block, depth: u32) -> bool {
    block.stmts.iter().any(|s| match s {
        Stmt::Break(n) | Stmt::Continue(n) => *n == depth + 1,
        Stmt::Loop { body, step, .. } => {
            departs_loop(body, depth + 1) || departs_loop(step, depth + 1)
        }
        Stmt::If { then, else_, .. } => departs_loop(then, depth) || departs_loop(else_, depth),
        Stmt::Region(b) => departs_loop(b, depth),
        Stmt::Illuminance(il) => departs_loop(&il.body, depth),
        Stmt::Illuminate { body, .. } | Stmt::Solar { body, .. } => departs_loop(body, depth),
        Stmt::Gather(g) => departs_loop(&g.body, depth) || departs_loop(&g.else_body, depth),
        _ => false,
    })
}

/// Whether `block` (a region's body) has an `Exit` aimed at that region.
pub(crate) fn exits_region(block: &Block) -> bool {
    block.stmts.iter().any(|s| match s {
        Stmt::Exit => true,
        Stmt::Loop { body, step, .. } => exits_region(body) || exits_region(step),
        Stmt::If { then, else_, .. } => exits_region(then) || exits_region(else_),
        Stmt::Illuminance(il) => exits_region(&il.body),
        Stmt::Illuminate { body, .. } | Stmt::Solar { body, .. } => exits_region(body),
        Stmt::Gather(g) => exits_region(&g.body) || exits_region(&g.else_body),
        // A nested region's exits are its own.
        _ => false,
    })
}

/// Whether the loop `while (cond) { body; step }` needs lane masks.
pub(crate) fn loop_needs_mask(body: &Body, cond_varying: bool, b: &Block) -> bool {
    cond_varying || (departs_loop(b, 0) && has_varying_control(body, b))
}

/// Whether a region needs an exit mask.
pub(crate) fn region_needs_mask(body: &Body, b: &Block) -> bool {
    exits_region(b) && has_varying_control(body, b)
}

/// The statements of a region at the top level of a shader, when it can be spliced into the
/// surrounding code: it has no `Exit` but possibly one as its very last statement (where it
/// does nothing).
pub(crate) fn flattenable(b: &Block) -> Option<&[Stmt]> {
    let stmts = match b.stmts.split_last() {
        Some((Stmt::Exit, rest)) => rest,
        _ => &b.stmts[..],
    };
    let inner = Block { stmts: stmts.to_vec() };
    (!exits_region(&inner)).then_some(stmts)
}
