//! `rsl`: the facade over the RSL compiler crates, and the `rslc` tool.

pub use rsl_frontend as frontend;
pub use rsl_runtime as runtime;

/// The shaders of shaders/ compiled into this crate by its build script (all but the ones that
/// read texture maps, which are not supported yet).
pub mod shaders {
    rsl_runtime::include_shaders!();

    /// Every compiled-in shader by name.
    pub fn registry() -> rsl_runtime::registry::Registry {
        REGISTRY
    }
}
