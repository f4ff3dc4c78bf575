//! IR -> Rust. Not written yet: the code-generation issue fills this crate (the Rust backend,
//! the build.rs `Builder` and `compile_dir`, and the crate emitter). Until then it exports
//! nothing, so nothing can call into a half-built backend.
