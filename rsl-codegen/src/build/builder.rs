//! The builder behind `compile_dir`: include paths, defines, the output folder, the runtime
//! path, formatting.

use std::fmt;
use std::path::{Path, PathBuf};

use super::output::{module_name, write_if_changed};
use crate::pipeline::{CompileError, CompileOptions, CompiledFile, compile_file};

/// Compiles every `.sl` file of `dir` into `OUT_DIR` with the default settings: the one line a
/// build.rs needs.
pub fn compile_dir(dir: impl AsRef<Path>) -> Result<Output, BuildError> {
    Builder::new().compile_dir(dir)
}

/// Settings for compiling shaders in a build script.
#[derive(Clone, Debug)]
pub struct Builder {
    opts: CompileOptions,
    out_dir: Option<PathBuf>,
    cargo_directives: bool,
}

impl Default for Builder {
    fn default() -> Self {
        Builder::new()
    }
}

/// What a build produced.
#[derive(Clone, Debug, Default)]
pub struct Output {
    /// The folder the files were written to.
    pub out_dir: PathBuf,
    /// The RSL names of the compiled shaders, in file order.
    pub shaders: Vec<String>,
    /// Every file read (sources and headers).
    pub files_read: Vec<PathBuf>,
    /// The files this run (re)wrote; unchanged files are not rewritten.
    pub written: Vec<PathBuf>,
}

/// Why a build failed.
pub enum BuildError {
    /// A shader has errors: every diagnostic, rendered.
    Shader(Vec<CompileError>),
    /// Reading the folder or writing the output failed.
    Io(String),
    /// Two files define a shader of the same name.
    Duplicate { name: String, first: PathBuf, second: PathBuf },
}

impl fmt::Display for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            BuildError::Shader(errors) => {
                for e in errors {
                    f.write_str(&e.rendered)?;
                }
                let n = errors.len();
                write!(f, "{n} shader file{} failed to compile", if n == 1 { "" } else { "s" })
            }
            BuildError::Io(m) => f.write_str(m),
            BuildError::Duplicate { name, first, second } => write!(
                f,
                "shader `{name}` is defined in both `{}` and `{}`",
                first.display(),
                second.display()
            ),
        }
    }
}

// `fn main() -> Result<(), Box<dyn Error>>` prints errors with Debug: make that the readable
// diagnostic text rather than a struct dump.
impl fmt::Debug for BuildError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "\n{self}")
    }
}

impl std::error::Error for BuildError {}

impl Builder {
    pub fn new() -> Builder {
        Builder { opts: CompileOptions::default(), out_dir: None, cargo_directives: true }
    }

    /// Adds a folder searched by `#include` (after the including file's folder).
    pub fn include_dir(mut self, dir: impl Into<PathBuf>) -> Builder {
        self.opts.include_dirs.push(dir.into());
        self
    }

    /// Defines a preprocessor macro (`value` None means 1).
    pub fn define(mut self, name: &str, value: Option<&str>) -> Builder {
        self.opts.defines.push((name.to_string(), value.map(String::from)));
        self
    }

    /// Where generated files go (default: `$OUT_DIR/rsl`).
    pub fn out_dir(mut self, dir: impl Into<PathBuf>) -> Builder {
        self.out_dir = Some(dir.into());
        self
    }

    /// The path of the runtime crate as generated code sees it (default `::rsl_runtime`; a
    /// crate that re-exports it, like `rsl`, passes `::rsl::runtime`).
    pub fn runtime_path(mut self, path: &str) -> Builder {
        self.opts.emit.runtime_path = path.to_string();
        self
    }

    /// Formats generated code with prettyplease (default on).
    pub fn format(mut self, on: bool) -> Builder {
        self.opts.emit.format = on;
        self
    }

    /// Fails the build on warnings too.
    pub fn deny_warnings(mut self, on: bool) -> Builder {
        self.opts.deny_warnings = on;
        self
    }

    /// Prints `cargo:rerun-if-changed` and `cargo:warning` lines (default on; off for tools that
    /// are not build scripts).
    pub fn cargo_directives(mut self, on: bool) -> Builder {
        self.cargo_directives = on;
        self
    }

    fn resolve_out_dir(&self) -> Result<PathBuf, BuildError> {
        match &self.out_dir {
            Some(d) => Ok(d.clone()),
            None => {
                std::env::var_os("OUT_DIR").map(|d| PathBuf::from(d).join("rsl")).ok_or_else(|| {
                    BuildError::Io(
                        "OUT_DIR is not set: call this from a build script, or set out_dir()"
                            .into(),
                    )
                })
            }
        }
    }

    /// Compiles every `.sl` file directly in `dir` (sorted by name).
    pub fn compile_dir(&self, dir: impl AsRef<Path>) -> Result<Output, BuildError> {
        let dir = dir.as_ref();
        if self.cargo_directives {
            // The folder itself, so that a new shader file triggers a rebuild.
            println!("cargo:rerun-if-changed={}", dir.display());
        }
        let entries = std::fs::read_dir(dir)
            .map_err(|e| BuildError::Io(format!("cannot read `{}`: {e}", dir.display())))?;
        let mut files: Vec<PathBuf> = entries
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "sl"))
            .collect();
        files.sort();
        self.compile_files(&files)
    }

    /// Compiles the given files.
    pub fn compile_files(&self, files: &[PathBuf]) -> Result<Output, BuildError> {
        let out_dir = self.resolve_out_dir()?;
        let mut compiled: Vec<CompiledFile> = Vec::new();
        let mut errors = Vec::new();
        let mut files_read = Vec::new();
        for f in files {
            match compile_file(f, &self.opts) {
                Ok(c) => {
                    files_read.extend(c.files_read.iter().cloned());
                    compiled.push(c)
                }
                Err(e) => {
                    files_read.extend(e.files_read.iter().cloned());
                    errors.push(e)
                }
            }
        }
        files_read.sort();
        files_read.dedup();
        if self.cargo_directives {
            for f in &files_read {
                println!("cargo:rerun-if-changed={}", f.display());
            }
            for c in &compiled {
                for w in &c.warnings {
                    println!("cargo:warning={w}");
                }
            }
        }
        if !errors.is_empty() {
            // The error holds every diagnostic in full; `main` returning it prints them once
            // on stderr, which cargo shows for a failed build script.
            return Err(BuildError::Shader(errors));
        }
        self.write(out_dir, compiled, files_read)
    }

    fn write(
        &self,
        out_dir: PathBuf,
        compiled: Vec<CompiledFile>,
        files_read: Vec<PathBuf>,
    ) -> Result<Output, BuildError> {
        let io = |e: std::io::Error| BuildError::Io(format!("writing generated code: {e}"));
        let mut out = Output { out_dir: out_dir.clone(), files_read, ..Output::default() };
        let mut seen: Vec<(String, PathBuf)> = Vec::new();
        let mut index = String::new();
        index.push_str(
            "// @generated by rsl-codegen: the shaders compiled by build.rs. Do not edit.\n",
        );
        let mut registry = String::new();
        let rt = &self.opts.emit.runtime_path;
        for c in &compiled {
            for s in &c.shaders {
                if let Some((_, first)) = seen.iter().find(|(n, _)| *n == s.name) {
                    return Err(BuildError::Duplicate {
                        name: s.name.clone(),
                        first: first.clone(),
                        second: c.source.clone(),
                    });
                }
                seen.push((s.name.clone(), c.source.clone()));
                let module = module_name(&s.name);
                let file = out_dir.join(format!("{module}.rs"));
                let text = format!(
                    "// @generated by rsl-codegen from {}. Do not edit.\n{}",
                    c.source.display(),
                    s.rust
                );
                if write_if_changed(&file, &text).map_err(io)? {
                    out.written.push(file.clone());
                }
                index.push_str(&format!(
                    "pub mod {module} {{\n    include!({:?});\n}}\n",
                    file.display().to_string()
                ));
                registry.push_str(&format!(
                    "    {rt}::registry::RegistryEntry {{ info: &{module}::INFO, new: {module}::new_any, source: {:?} }},\n",
                    c.source_text
                ));
                out.shaders.push(s.name.clone());
            }
        }
        index.push_str(&format!(
            "/// Every shader of this build, by name.\npub static REGISTRY: {rt}::registry::Registry = {rt}::registry::Registry {{ entries: &[\n{registry}] }};\n"
        ));
        let index_file = out_dir.join("shaders.rs");
        if write_if_changed(&index_file, &index).map_err(io)? {
            out.written.push(index_file);
        }
        Ok(out)
    }
}
