//! The build.rs path: every shader of shaders/ compiled into OUT_DIR, brought in by
//! `rsl_runtime::include_shaders!()` in src/main.rs.

fn main() -> Result<(), Box<dyn std::error::Error>> {
    rsl_codegen::compile_dir("shaders")?;
    Ok(())
}
