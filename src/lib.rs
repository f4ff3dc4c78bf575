//! `rsl`: the facade over the RSL compiler crates, and the `rslc` tool.

pub use rsl_frontend as frontend;
pub use rsl_runtime as runtime;
