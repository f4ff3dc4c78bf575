//! Lighting fusion in the code generator: a statement that calls `diffuse(N)` and
//! `specular(N, V, roughness)` with the same variable N gets one pass over the lights
//! (`illum::diffuse_specular_gang*`); other statements keep the separate calls. (That the
//! fused pass computes the same values, bit for bit, is a unit test of `rsl_runtime::illum`;
//! plastic, which is fused, is checked against the formula in tests/shade_standard.rs.)

use std::path::Path;

use rsl::codegen::pipeline::{CompileOptions, compile_file};

fn rust_of(file: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/rsl/fusion").join(file);
    let compiled = compile_file(&path, &CompileOptions::default()).expect("compiles");
    compiled.shaders.into_iter().map(|s| s.rust).collect()
}

#[test]
fn one_statement_with_the_same_normal_is_fused() {
    let rust = rust_of("same_normal.sl");
    assert_eq!(rust.matches("diffuse_specular_gang_uniform").count(), 1, "{rust}");
    assert!(!rust.contains("illum::diffuse_gang") && !rust.contains("illum::specular_gang"));
}

#[test]
fn different_normals_or_statements_are_not_fused() {
    let rust = rust_of("two_normals.sl");
    assert!(!rust.contains("diffuse_specular_gang"), "{rust}");
    assert_eq!(rust.matches("illum::diffuse_gang").count(), 2, "{rust}");
    assert_eq!(rust.matches("illum::specular_gang_uniform").count(), 2, "{rust}");
}
