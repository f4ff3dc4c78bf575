//! Helpers: check a text, render its diagnostics one line each, find things in the program.

use rsl_frontend::diag::{RenderStyle, render_all};
use rsl_frontend::driver::{self, Checked};
use rsl_frontend::preprocess::{FsLoader, Options};
use rsl_frontend::sema::check::check;
use rsl_frontend::sema::typed_ast::{Expr, Program, Stmt, StmtKind, VarId, VarKind};

/// Checks `src` as the file `t.sl`.
pub fn run(src: &str) -> Checked {
    driver::check_text("t.sl", src.to_string(), &Options::default(), &mut FsLoader)
}

/// Every diagnostic of `src`, one line each (`t.sl:LINE:COL: severity: message`).
pub fn lines(src: &str) -> Vec<String> {
    let c = run(src);
    render_all(&c.parsed.files, c.diags().iter(), RenderStyle::Short)
        .lines()
        .map(str::to_string)
        .collect()
}

/// Asserts the diagnostics of `src` are exactly `want`.
#[track_caller]
pub fn expect(src: &str, want: &[&str]) {
    let got = lines(src);
    assert_eq!(got, want, "\n--- source:\n{src}");
}

/// A surface shader `s` around `body` (whose first line is line 3 of the file).
pub fn surface(body: &str) -> String {
    format!("surface s()\n{{\n{body}}}\n")
}

/// The program of a text that must check without errors (warnings allowed).
#[track_caller]
pub fn program(src: &str) -> Program {
    let c = run(src);
    let text = render_all(&c.parsed.files, c.diags().iter(), RenderStyle::Short);
    assert!(!c.has_errors(), "unexpected errors:\n{text}\n--- source:\n{src}");
    // The driver keeps the program when there are no errors; it is also what check() gives.
    let unit = c.parsed.unit.as_ref().expect("parsed");
    let mut diags = rsl_frontend::diag::Diagnostics::new();
    let again = check(unit, &c.parsed.expanded.map, &mut diags);
    assert_eq!(again.vars.len(), c.program.as_ref().expect("a program").vars.len());
    c.program.expect("a program")
}

/// The variable declared (as a local) with this name; panics when there is not exactly one.
pub fn var_named(p: &Program, name: &str) -> VarId {
    let ids: Vec<VarId> = (0..p.vars.len() as u32)
        .map(VarId)
        .filter(|&v| p.var(v).name == name && p.var(v).kind == VarKind::Local)
        .collect();
    assert_eq!(ids.len(), 1, "variables named {name}: {ids:?}");
    ids[0]
}

/// Every statement of a block and of the blocks inside it, in order.
pub fn all_stmts<'a>(stmts: &'a [Stmt], out: &mut Vec<&'a Stmt>) {
    for s in stmts {
        out.push(s);
        match &s.kind {
            StmtKind::If { arms, else_body } => {
                for (_, b) in arms {
                    all_stmts(&b.stmts, out);
                }
                if let Some(e) = else_body {
                    all_stmts(&e.stmts, out);
                }
            }
            StmtKind::While { body, .. }
            | StmtKind::For { body, .. }
            | StmtKind::Illuminance { body, .. }
            | StmtKind::Illuminate { body, .. }
            | StmtKind::Solar { body, .. } => all_stmts(&body.stmts, out),
            StmtKind::Gather { body, else_body, .. } => {
                all_stmts(&body.stmts, out);
                if let Some(e) = else_body {
                    all_stmts(&e.stmts, out);
                }
            }
            _ => {}
        }
    }
}

/// The statements of the first unit's body.
pub fn body(p: &Program) -> Vec<&Stmt> {
    let mut out = Vec::new();
    all_stmts(&p.units[0].body.as_ref().expect("a shader body").stmts, &mut out);
    out
}

/// The initializer of the local `name` in the first unit's body.
pub fn init_of<'a>(p: &'a Program, name: &str) -> &'a Expr {
    let v = var_named(p, name);
    body(p)
        .into_iter()
        .find_map(|s| match &s.kind {
            StmtKind::Decl(init) if init.var == v => init.init.as_ref(),
            _ => None,
        })
        .unwrap_or_else(|| panic!("no initializer for {name}"))
}
