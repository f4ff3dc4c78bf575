//! Reading a shader folder under short names: `plastic.sl` rather than
//! `/home/me/lib/shaders/plastic.sl`, so the generated crate holds no machine-specific path
//! (warning sites read `plastic.sl:12:5`) and is the same wherever it is generated from.

use std::path::{Path, PathBuf};

use rsl_frontend::preprocess::FileLoader;

/// Loads relative paths from under `root`, absolute ones as they are.
pub(crate) struct RootedLoader {
    pub root: PathBuf,
}

impl FileLoader for RootedLoader {
    fn load(&mut self, path: &Path) -> std::io::Result<String> {
        let full = if path.is_absolute() { path.to_path_buf() } else { self.root.join(path) };
        let bytes = std::fs::read(full)?;
        Ok(String::from_utf8_lossy(&bytes).into_owned())
    }
}
