//! Every signature of the builtin table, called once with arguments of exactly its parameter
//! types in a shader type that allows it: a supported entry type-checks and resolves to that
//! very entry; one the back end cannot translate yet checks with a warning at the call, and a
//! renderer-specific or obsolete one fails at the call with the table's message.

use rsl_frontend::builtins::{Builtin, CallContext, SigType, builtins};
use rsl_frontend::sema::typed_ast::{Expr, ExprKind, StmtKind};
use rsl_frontend::sema::{BaseType, Type};
use rsl_frontend::syntax::ast::ShaderKind;

use crate::support::{all_stmts, lines, program};

/// A value of a base type, as RSL source.
fn value(b: BaseType) -> &'static str {
    match b {
        BaseType::String => "\"world\"",
        BaseType::Shader => "null",
        _ => "1",
    }
}

/// The shader source that calls `b`, the line and column of the call's name, and the
/// builtin's name.
fn call_source(b: &Builtin) -> (String, usize, usize) {
    let kind = [
        ShaderKind::Surface,
        ShaderKind::Light,
        ShaderKind::Volume,
        ShaderKind::Displacement,
        ShaderKind::Imager,
    ]
    .into_iter()
    .find(|k| b.props.kinds.contains(*k))
    .expect("a shader type");
    let mut decls = String::new();
    let mut args = Vec::new();
    for (i, p) in b.sig.params.iter().enumerate() {
        let v = format!("a{i}");
        let decl = match p.ty {
            SigType::Type(Type::Base(t)) => format!("{t} {v} = {};", value(t)),
            SigType::Type(Type::Array(t, _)) => {
                let x = value(t);
                format!("{t} {v}[4] = {{{x}, {x}, {x}, {x}}};")
            }
            SigType::VarArray if p.resizable => format!("float {v}[];"),
            SigType::VarArray => format!("float {v}[4] = {{1, 2, 3, 4}};"),
            SigType::Var | SigType::Any => format!("float {v} = 1;"),
            SigType::Type(t) => panic!("{}: parameter type {t}", b.sig),
        };
        decls.push_str(&format!("    {decl}\n"));
        args.push(v);
    }
    let call = format!("{}({})", b.name(), args.join(", "));
    let (assign, prefix) = match b.sig.ret {
        SigType::Type(Type::Void) => (format!("{call};"), String::new()),
        SigType::Type(Type::Base(t)) => (format!("{t} r = {call};"), format!("{t} r = ")),
        SigType::Type(Type::Array(t, _)) => (format!("{t} r[] = {call};"), format!("{t} r[] = ")),
        SigType::Var | SigType::Any => (format!("float r = {call};"), "float r = ".to_string()),
        other => panic!("{}: result {other:?}", b.sig),
    };
    let decl_lines = b.sig.params.len();
    let (body, line, indent) = if b.props.context == CallContext::Illuminance {
        (
            format!("{decls}    illuminance(P)\n    {{\n        {assign}\n    }}\n"),
            3 + decl_lines + 2,
            8,
        )
    } else {
        (format!("{decls}    {assign}\n"), 3 + decl_lines, 4)
    };
    let src = format!("{} s()\n{{\n{body}}}\n", kind.keyword());
    (src, line, indent + prefix.len() + 1)
}

/// The builtin calls of an expression tree, by (name, signature index).
fn calls(e: &Expr, out: &mut Vec<(String, u32)>) {
    match &e.kind {
        ExprKind::Builtin { builtin, args } => {
            out.push((builtin.name.to_string(), builtin.signature));
            for a in args {
                calls(a, out);
            }
        }
        ExprKind::Convert(x) | ExprKind::InSpace { expr: x, .. } => calls(x, out),
        _ => {}
    }
}

#[test]
fn every_builtin_signature_can_be_called() {
    let table = builtins();
    assert!(table.len() > 250, "the table has {} entries", table.len());
    let mut seen: std::collections::HashMap<String, u32> = Default::default();
    let mut failures = Vec::new();
    for b in table.iter() {
        let index = seen.entry(b.name().to_string()).or_insert(0);
        let this = *index;
        *index += 1;
        let (src, line, col) = call_source(b);
        let got: Vec<String> =
            lines(&src).into_iter().filter(|l| l.contains(": error: ")).collect();
        let not_yet = matches!(b.props.support, rsl_frontend::builtins::Support::NotYet(_));
        match b.unsupported_message() {
            // Not translated yet, but valid RSL: checks with a warning at the call.
            Some(m) if not_yet => {
                let warned: Vec<String> =
                    lines(&src).into_iter().filter(|l| l.contains(": warning: ")).collect();
                let want = format!(
                    "t.sl:{line}:{col}: warning: {m}; the shader checks, but cannot be compiled to Rust until it is"
                );
                if !got.is_empty() || !warned.contains(&want) {
                    failures.push(format!(
                        "{}:\n  want {want:?}\n  got  {got:?} {warned:?}\n{src}",
                        b.sig
                    ));
                }
            }
            Some(m) => {
                let want = vec![format!("t.sl:{line}:{col}: error: {m}")];
                if got != want {
                    failures.push(format!("{}:\n  want {want:?}\n  got  {got:?}\n{src}", b.sig));
                }
            }
            None => {
                if !got.is_empty() {
                    failures.push(format!("{}: {got:?}\n{src}", b.sig));
                    continue;
                }
                let p = program(&src);
                let mut stmts = Vec::new();
                all_stmts(&p.units[0].body.as_ref().unwrap().stmts, &mut stmts);
                let mut found = Vec::new();
                for s in stmts {
                    match &s.kind {
                        StmtKind::Expr(e) => calls(e, &mut found),
                        StmtKind::Decl(init) => {
                            if let Some(e) = &init.init {
                                calls(e, &mut found)
                            }
                        }
                        _ => {}
                    }
                }
                let want = (b.name().to_string(), this);
                if !found.contains(&want) {
                    failures.push(format!("{}: resolved to {found:?}, not {want:?}\n{src}", b.sig));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{} failures:\n{}", failures.len(), failures.join("\n"));
}
