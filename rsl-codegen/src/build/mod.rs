//! build.rs integration: compile a folder of shaders into `OUT_DIR`, for
//! `rsl_runtime::include_shaders!()`.
//!
//! ```no_run
//! // build.rs
//! fn main() -> Result<(), Box<dyn std::error::Error>> {
//!     rsl_codegen::compile_dir("shaders")?;
//!     Ok(())
//! }
//! ```
//! and in the crate: `rsl_runtime::include_shaders!();`, which brings in one `pub mod NAME`
//! per shader and `pub static REGISTRY` listing them all.

mod builder;
mod output;

pub use builder::{BuildError, Builder, Output, compile_dir};
pub(crate) use output::{module_name, write_if_changed};
