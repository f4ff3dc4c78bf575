//! Source text through the whole front end: preprocess, parse, check, lower.
#![allow(dead_code)]

use std::path::PathBuf;

use rsl_frontend::diag::{Diagnostics, RenderStyle, render_all};
use rsl_frontend::ir::Module;
use rsl_frontend::preprocess::{self, FsLoader, Options};
use rsl_frontend::source::SourceFiles;
use rsl_frontend::{lower, sema, syntax};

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
    lower_source(PathBuf::from(name), name, text, include_dirs)
}

/// Runs the front end on the file at `path` (headers are found relative to it).
pub fn lower_path(path: &std::path::Path, include_dirs: &[PathBuf]) -> Lowered {
    let text = std::fs::read_to_string(path).expect("readable file");
    let name = path.file_name().unwrap().to_string_lossy().to_string();
    lower_source(path.to_path_buf(), &name, &text, include_dirs)
}

fn lower_source(path: PathBuf, name: &str, text: &str, include_dirs: &[PathBuf]) -> Lowered {
    let opts = Options { include_dirs: include_dirs.to_vec(), ..Options::default() };
    let mut files = SourceFiles::new();
    let main = files.add(path, name.to_string(), text.to_string());
    let mut diags = Diagnostics::new();
    let exp = preprocess::preprocess(&mut files, main, &opts, &mut FsLoader, &mut diags);
    if diags.has_errors() {
        return Lowered { files, diags, module: None };
    }
    let ast = syntax::parse(&exp.text, &exp.map, &mut diags);
    if diags.has_errors() {
        return Lowered { files, diags, module: None };
    }
    let program = sema::check::check(&ast, &exp.map, &mut diags);
    if diags.has_errors() {
        return Lowered { files, diags, module: None };
    }
    let module = lower::lower(&program, &exp.map, &mut diags);
    Lowered { files, diags, module: Some(module) }
}
