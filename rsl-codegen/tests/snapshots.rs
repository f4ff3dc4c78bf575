//! Snapshot tests: each tests/in/NAME.rs builds a unit's IR; its generated Rust is compared
//! with tests/out/NAME.rs (run with UPDATE_SNAPSHOTS=1 to rewrite them after a deliberate
//! change). The outputs are compiled and run by tests/run_generated.rs.

#[path = "common/builder.rs"]
mod builder;

#[path = "."]
mod cases {
    #[path = "in/straight.rs"]
    pub mod straight;
}

use rsl_codegen::{EmitOptions, emit_unit};

fn check(name: &str, unit: rsl_frontend::ir::Unit) {
    let opts = EmitOptions::default();
    let text =
        emit_unit(&unit, &format!("{name}.sl"), &opts).unwrap_or_else(|e| panic!("{name}: {e}"));
    // The same IR always gives the same bytes.
    assert_eq!(
        text,
        emit_unit(&unit, &format!("{name}.sl"), &opts).unwrap(),
        "{name}: not deterministic"
    );
    let path = format!("{}/tests/out/{name}.rs", env!("CARGO_MANIFEST_DIR"));
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &text).unwrap();
        return;
    }
    let want = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        want == text,
        "{name}: output differs from {path} (UPDATE_SNAPSHOTS=1 rewrites it)\n{text}"
    );
}

#[test]
fn straight() {
    check("straight", cases::straight::unit());
}
