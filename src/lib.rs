//! `rsl`: the facade over the RSL compiler crates, and the `rslc` tool.

pub use rsl_frontend as frontend;
pub use rsl_runtime as runtime;

/// The shaders of shaders/ compiled into this crate.
pub mod shaders {
    use rsl_runtime::registry::Registry;

    /// Every compiled-in shader by name. Empty until the code generator lands: the root
    /// build.rs will then compile shaders/ and fill it.
    pub fn registry() -> Registry {
        Registry { entries: &[] }
    }
}
