//! Which overload a call resolves to: by exact match, by conversions, by the type the
//! context wants (assignment, cast, argument slot, arithmetic), and by table order.

use rsl_frontend::builtins::builtins;
use rsl_frontend::sema::Type;
use rsl_frontend::sema::typed_ast::{Expr, ExprKind, Program};

use crate::support::{init_of, lines, program, surface};

/// The signature (in RSL spelling) of the builtin a call expression resolved to.
fn builtin_sig(e: &Expr) -> String {
    match &e.kind {
        ExprKind::Builtin { builtin, .. } => {
            builtins().lookup(builtin.name)[builtin.signature as usize].sig.to_string()
        }
        ExprKind::Convert(inner) | ExprKind::InSpace { expr: inner, .. } => builtin_sig(inner),
        other => panic!("not a builtin call: {other:?}"),
    }
}

/// The argument `i` of a builtin or user call.
fn arg(e: &Expr, i: usize) -> &Expr {
    match &e.kind {
        ExprKind::Builtin { args, .. } | ExprKind::Call { args, .. } => &args[i],
        other => panic!("not a call: {other:?}"),
    }
}

/// The result type of the user function a call expression resolved to.
fn user_ret(p: &Program, e: &Expr) -> Type {
    match &e.kind {
        ExprKind::Call { func, .. } => p.function(*func).ret,
        other => panic!("not a user call: {other:?}"),
    }
}

fn no_diagnostics(src: &str) {
    assert_eq!(lines(src), Vec::<String>::new(), "\n{src}");
}

#[test]
fn noise_takes_its_type_from_the_context() {
    let src = surface(
        "    color c = noise(P);\n\
         \x20   float f = noise(P);\n\
         \x20   float g = float noise(P) * 2;\n\
         \x20   vector w = vector noise(P * 2);\n\
         \x20   float m = pow(noise(P), 2);\n\
         \x20   color k = mix(noise(P), Cs, 0.5);\n\
         \x20   color a = 2 * noise(P);\n\
         \x20   Ci = c + f + g + xcomp(w) + m + k + a;\n",
    );
    no_diagnostics(&src);
    let p = program(&src);
    assert_eq!(builtin_sig(init_of(&p, "c")), "color noise(point p)");
    assert_eq!(builtin_sig(init_of(&p, "f")), "float noise(point p)");
    // float noise(P) * 2: the cast picks the float noise.
    let g = init_of(&p, "g");
    let ExprKind::Binary { lhs, .. } = &g.kind else { panic!("{g:?}") };
    assert_eq!(builtin_sig(lhs), "float noise(point p)");
    assert_eq!(builtin_sig(init_of(&p, "w")), "vector noise(point p)");
    // The argument slot of pow is float.
    assert_eq!(builtin_sig(arg(init_of(&p, "m"), 0)), "float noise(point p)");
    // mix(noise(P), Cs, 0.5): mix is the color mix, so its first argument is a color noise.
    let k = init_of(&p, "k");
    assert_eq!(builtin_sig(k), "color mix(color x, color y, float alpha)");
    assert_eq!(builtin_sig(arg(k, 0)), "color noise(point p)");
    // 2 * noise(P) into a color: the operands of * get the wanted type.
    let a = init_of(&p, "a");
    let ExprKind::Binary { lhs, rhs, .. } = &a.kind else { panic!("{a:?}") };
    assert_eq!(builtin_sig(rhs), "color noise(point p)");
    assert!(matches!(&lhs.kind, ExprKind::Convert(x) if matches!(x.kind, ExprKind::Float(2.0))));
    assert_eq!(lhs.ty, Type::COLOR);
}

#[test]
fn noise_without_context_is_float_with_a_warning() {
    let src = surface("    printf(\"%f\\n\", noise(P));\n");
    assert_eq!(lines(&src).len(), 1);
    let p = program(&src);
    let call = match &p.units[0].body.as_ref().unwrap().stmts[0].kind {
        rsl_frontend::sema::typed_ast::StmtKind::Expr(e) => e.clone(),
        other => panic!("{other:?}"),
    };
    assert_eq!(builtin_sig(arg(&call, 1)), "float noise(point p)");
}

#[test]
fn mix_of_floats_and_colors() {
    let src = surface(
        "    float a = mix(0, 1, 0.5);\n\
         \x20   color b = mix(Cs, Os, 0.5);\n\
         \x20   color c = mix(Cs, 1, 0.5);\n\
         \x20   color d = mix(Cs, Os, Cs);\n\
         \x20   Ci = a + b + c + d;\n",
    );
    no_diagnostics(&src);
    let p = program(&src);
    assert_eq!(builtin_sig(init_of(&p, "a")), "float mix(float x, float y, float alpha)");
    assert_eq!(builtin_sig(init_of(&p, "b")), "color mix(color x, color y, float alpha)");
    let c = init_of(&p, "c");
    assert_eq!(builtin_sig(c), "color mix(color x, color y, float alpha)");
    // The 1 is promoted to a color explicitly.
    assert!(matches!(arg(c, 1).kind, ExprKind::Convert(_)));
    assert_eq!(arg(c, 1).ty, Type::COLOR);
    assert_eq!(builtin_sig(init_of(&p, "d")), "color mix(color x, color y, color alpha)");
}

#[test]
fn transform_forms() {
    let src = surface(
        "    matrix m = 1;\n\
         \x20   point a = transform(\"world\", P);\n\
         \x20   normal b = transform(\"world\", N);\n\
         \x20   vector c = transform(\"object\", \"world\", vector(1, 0, 0));\n\
         \x20   point d = transform(m, P);\n\
         \x20   point e = transform(\"world\", m, P);\n\
         \x20   vector f = vtransform(\"world\", I);\n\
         \x20   Ci = xcomp(a) + xcomp(b) + xcomp(c) + xcomp(d) + xcomp(e) + xcomp(f);\n",
    );
    no_diagnostics(&src);
    let p = program(&src);
    assert_eq!(builtin_sig(init_of(&p, "a")), "point transform(uniform string to, point p)");
    assert_eq!(builtin_sig(init_of(&p, "b")), "normal transform(uniform string to, normal p)");
    assert_eq!(
        builtin_sig(init_of(&p, "c")),
        "vector transform(uniform string from, uniform string to, vector p)"
    );
    assert_eq!(builtin_sig(init_of(&p, "d")), "point transform(matrix m, point p)");
    assert_eq!(
        builtin_sig(init_of(&p, "e")),
        "point transform(uniform string from, matrix m, point p)"
    );
    assert_eq!(builtin_sig(init_of(&p, "f")), "vector vtransform(uniform string to, vector v)");
}

#[test]
fn user_overloads_by_argument_type() {
    let src = "float a_plus_b(float a, b) { return a + b; }\n\
               color a_plus_b(color a, b) { return a + b; }\n\
               surface s()\n{\n\
               \x20   float f = a_plus_b(1, 2);\n\
               \x20   color c = a_plus_b(Cs, color(0.5, 0.25, 0));\n\
               \x20   color d = a_plus_b(Cs, 1);\n\
               \x20   Ci = c / 3 * f + d;\n}\n";
    no_diagnostics(src);
    let p = program(src);
    assert_eq!(user_ret(&p, init_of(&p, "f")), Type::FLOAT);
    assert_eq!(user_ret(&p, init_of(&p, "c")), Type::COLOR);
    // a_plus_b(Cs, 1): only the color version takes a color; the 1 is promoted.
    let d = init_of(&p, "d");
    assert_eq!(user_ret(&p, d), Type::COLOR);
    assert!(matches!(arg(d, 1).kind, ExprKind::Convert(_)));
}

#[test]
fn exact_matches_beat_promotions() {
    let src = "float helper(float x) { return x * 2; }\n\
               color helper(color c) { return c * 0.5; }\n\
               float helper(point p) { return zcomp(p); }\n\
               surface s()\n{\n\
               \x20   float a = helper(2);\n\
               \x20   float b = helper(P);\n\
               \x20   color c = helper(Cs);\n\
               \x20   Ci = a + b + c;\n}\n";
    no_diagnostics(src);
    let p = program(src);
    let param_ty = |e: &Expr| match &e.kind {
        ExprKind::Call { func, .. } => p.var(p.function(*func).params[0]).ty,
        other => panic!("{other:?}"),
    };
    assert_eq!(param_ty(init_of(&p, "a")), Type::FLOAT);
    assert_eq!(param_ty(init_of(&p, "b")), Type::POINT);
    assert_eq!(param_ty(init_of(&p, "c")), Type::COLOR);
}

#[test]
fn point_like_conversion_beats_promotion() {
    // (vector, float): f(point, float) needs a point-like conversion, f(vector, color) a
    // promotion; the worst conversion decides, and point-like is the cheaper one.
    let src = "float f(point a; float b) { return 1; }\n\
               float f(vector a; color b) { return 2; }\n\
               surface s()\n{\n\
               \x20   float a = f(I, 1);\n\
               \x20   Ci = a;\n}\n";
    no_diagnostics(src);
    let p = program(src);
    let a = init_of(&p, "a");
    assert!(matches!(arg(a, 0).kind, ExprKind::Convert(_)));
    assert_eq!(arg(a, 0).ty, Type::POINT);
    assert_eq!(arg(a, 1).ty, Type::FLOAT);
    // A float argument promotes to a vector and to a color alike: an equal tie.
    let tie = "float g(vector v) { return 1; }\n\
               float g(color c) { return 2; }\n\
               surface s()\n{\n\
               \x20   Ci = g(1);\n}\n";
    assert_eq!(
        lines(tie),
        [
            "t.sl:5:10: error: ambiguous call of g: both float g(vector v) and float g(color c) match (float) equally well; convert an argument to say which"
        ]
    );
}

#[test]
fn user_overloads_by_return_type() {
    let src = "float snoise(point p) { return 2 * float noise(p) - 1; }\n\
               vector snoise(point p) { return 2 * vector noise(p) - 1; }\n\
               surface s()\n{\n\
               \x20   vector w = snoise(P);\n\
               \x20   float f = snoise(P);\n\
               \x20   Ci = xcomp(w) + f;\n}\n";
    no_diagnostics(src);
    let p = program(src);
    assert_eq!(user_ret(&p, init_of(&p, "w")), Type::VECTOR);
    assert_eq!(user_ret(&p, init_of(&p, "f")), Type::FLOAT);
}

#[test]
fn a_user_function_hides_the_builtin_of_its_name() {
    let src = "float raylevel() { return 0; }\n\
               surface s()\n{\n\
               \x20   float r = raylevel();\n\
               \x20   Ci = r;\n}\n";
    no_diagnostics(src);
    let p = program(src);
    assert!(matches!(init_of(&p, "r").kind, ExprKind::Call { .. }));
}

#[test]
fn untyped_tuples_take_the_parameter_type() {
    let src = surface(
        "    float d = distance((0, 0, 0), (3, 4, 0));\n\
         \x20   Ci = d;\n",
    );
    no_diagnostics(&src);
    let p = program(&src);
    let d = init_of(&p, "d");
    for i in 0..2 {
        assert!(matches!(arg(d, i).kind, ExprKind::Tuple(_)));
        assert_eq!(arg(d, i).ty, Type::POINT);
    }
}
