//! Source text through the whole front end (the driver's lowering step): preprocess, parse,
//! check, lower.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use rsl_frontend::diag::{Diagnostics, RenderStyle, render_all};
use rsl_frontend::driver;
use rsl_frontend::ir::Module;
use rsl_frontend::preprocess::{FsLoader, Options};
use rsl_frontend::source::SourceFiles;

pub struct Lowered {
    pub files: SourceFiles,
    pub diags: Diagnostics,
    /// `None` when a stage before lowering reported an error.
    pub module: Option<Module>,
}

impl Lowered {
    /// Every diagnostic, one line each (`file:line:column: error: message`).
    pub fn short(&self) -> String {
        render_all(&self.files, self.diags.iter(), RenderStyle::Short)
    }

    /// The error diagnostics only, one line each.
    pub fn errors(&self) -> String {
        render_all(&self.files, self.diags.iter().filter(|d| d.is_error()), RenderStyle::Short)
    }

    /// The module, failing the test with the diagnostics when there is none or errors.
    pub fn module(&self) -> &Module {
        match &self.module {
            Some(m) if !self.diags.has_errors() => m,
            _ => panic!("front end failed:\n{}", self.short()),
        }
    }
}

/// Runs the front end on `text`, named `name` in diagnostics.
pub fn lower_text(name: &str, text: &str) -> Lowered {
    lower_text_with_includes(name, text, &[])
}

/// Runs the front end on `text`, with headers searched in `include_dirs`.
pub fn lower_text_with_includes(name: &str, text: &str, include_dirs: &[PathBuf]) -> Lowered {
    let opts = Options { include_dirs: include_dirs.to_vec(), ..Options::default() };
    from_driver(driver::lower_text(name, text.to_string(), &opts, &mut FsLoader))
}

/// Runs the front end on the file at `path` (headers are found relative to it).
pub fn lower_path(path: &Path, include_dirs: &[PathBuf]) -> Lowered {
    let opts = Options { include_dirs: include_dirs.to_vec(), ..Options::default() };
    from_driver(driver::lower_file(path, &opts, &mut FsLoader).expect("readable file"))
}

fn from_driver(l: driver::Lowered) -> Lowered {
    Lowered { files: l.files, diags: l.diags, module: l.module }
}
