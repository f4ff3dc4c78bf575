//! Runs the stages in order for one shader file, stopping before a stage when an earlier one
//! reported an error. The command-line tool, the build.rs builder and the proc macro all call
//! these functions, so a shader behaves the same way wherever it is compiled.

use std::io;
use std::path::{Path, PathBuf};

use crate::diag::Diagnostics;
use crate::ir;
use crate::preprocess::{self, Expanded, FileLoader};
use crate::sema::typed_ast::Program;
use crate::source::{FileId, SourceFiles, SourceMap};
use crate::syntax::{self, ast};

/// Everything known about one file after preprocessing and parsing.
#[derive(Debug)]
pub struct Parsed {
    pub files: SourceFiles,
    pub main: FileId,
    pub expanded: Expanded,
    /// `None` when preprocessing failed (the parser did not run).
    pub unit: Option<ast::SourceUnit>,
    pub diags: Diagnostics,
}

impl Parsed {
    pub fn has_errors(&self) -> bool {
        self.diags.has_errors()
    }
}

/// Reads the main file through `loader`; the error names the file.
pub fn load_main(
    path: &Path,
    loader: &mut dyn FileLoader,
    files: &mut SourceFiles,
) -> io::Result<FileId> {
    let text = loader
        .load(path)
        .map_err(|e| io::Error::new(e.kind(), format!("cannot read `{}`: {e}", path.display())))?;
    Ok(files.add(path.to_path_buf(), path.display().to_string(), text))
}

/// Preprocesses the file already loaded as `main`.
pub fn preprocess_loaded(
    files: &mut SourceFiles,
    main: FileId,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
    diags: &mut Diagnostics,
) -> Expanded {
    preprocess::preprocess(files, main, opts, loader, diags)
}

/// Preprocesses and parses a file from disk (or from `loader`).
pub fn parse_file(
    path: &Path,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> io::Result<Parsed> {
    let mut files = SourceFiles::new();
    let main = load_main(path, loader, &mut files)?;
    Ok(parse_loaded(files, main, opts, loader))
}

/// Preprocesses and parses text that is not on disk (tests, editors, generated sources).
pub fn parse_text(
    name: &str,
    text: String,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> Parsed {
    let mut files = SourceFiles::new();
    let main = files.add(PathBuf::from(name), name.to_string(), text);
    parse_loaded(files, main, opts, loader)
}

fn parse_loaded(
    mut files: SourceFiles,
    main: FileId,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> Parsed {
    let mut diags = Diagnostics::new();
    let expanded = preprocess_loaded(&mut files, main, opts, loader, &mut diags);
    let unit = if diags.has_errors() {
        None
    } else {
        Some(syntax::parse(&expanded.text, &expanded.map, &mut diags))
    };
    Parsed { files, main, expanded, unit, diags }
}

/// Everything known about one file after the checker: the parse, and the typed program.
#[derive(Debug)]
pub struct Checked {
    /// Preprocessing and parsing; `parsed.diags` also holds the checker's diagnostics.
    pub parsed: Parsed,
    /// `None` when a stage (preprocessing, parsing or checking) reported an error: the
    /// stages after the checker do not run then.
    pub program: Option<Program>,
}

impl Checked {
    pub fn has_errors(&self) -> bool {
        self.parsed.diags.has_errors()
    }

    pub fn diags(&self) -> &Diagnostics {
        &self.parsed.diags
    }
}

/// Runs the checker on a parsed file, unless preprocessing or parsing reported an error.
pub fn check_parsed(mut parsed: Parsed) -> Checked {
    let program = match &parsed.unit {
        Some(unit) if !parsed.diags.has_errors() => {
            let program = crate::sema::check::check(unit, &parsed.expanded.map, &mut parsed.diags);
            (!parsed.diags.has_errors()).then_some(program)
        }
        _ => None,
    };
    Checked { parsed, program }
}

/// Preprocesses, parses and checks a file from disk (or from `loader`).
pub fn check_file(
    path: &Path,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> io::Result<Checked> {
    parse_file(path, opts, loader).map(check_parsed)
}

/// Preprocesses, parses and checks text that is not on disk.
pub fn check_text(
    name: &str,
    text: String,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> Checked {
    check_parsed(parse_text(name, text, opts, loader))
}

/// Everything known about one file after lowering: what the back end needs.
#[derive(Debug)]
pub struct Lowered {
    pub files: SourceFiles,
    pub main: FileId,
    /// The map from the expanded text back to the files, for diagnostics of later stages.
    pub map: SourceMap,
    /// Every file read, the main file first (for `cargo:rerun-if-changed`).
    pub files_read: Vec<PathBuf>,
    /// The diagnostics of every stage.
    pub diags: Diagnostics,
    /// `None` when a stage before lowering reported an error. When lowering itself reported
    /// one (a storage-class error), the module is there but must not be compiled further.
    pub module: Option<ir::Module>,
}

impl Lowered {
    pub fn has_errors(&self) -> bool {
        self.diags.has_errors()
    }
}

/// Lowers a checked file to IR, unless an earlier stage reported an error.
pub fn lower_checked(checked: Checked) -> Lowered {
    let Checked { mut parsed, program } = checked;
    let module = program.map(|p| crate::lower::lower(&p, &parsed.expanded.map, &mut parsed.diags));
    Lowered {
        files: parsed.files,
        main: parsed.main,
        map: parsed.expanded.map,
        files_read: parsed.expanded.files_read,
        diags: parsed.diags,
        module,
    }
}

/// Preprocesses, parses, checks and lowers a file from disk (or from `loader`).
pub fn lower_file(
    path: &Path,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> io::Result<Lowered> {
    check_file(path, opts, loader).map(lower_checked)
}

/// Preprocesses, parses, checks and lowers text that is not on disk.
pub fn lower_text(
    name: &str,
    text: String,
    opts: &preprocess::Options,
    loader: &mut dyn FileLoader,
) -> Lowered {
    lower_checked(check_text(name, text, opts, loader))
}

/// Stack size for [`on_compiler_stack`]. The parser and the passes after it limit nesting, so
/// this is a margin, not a requirement: they also work on a default 2 MiB thread.
pub const COMPILER_STACK: usize = 64 << 20;

/// Runs `f` on a thread with a large stack and returns its result (a panic in `f` is resumed
/// on the caller's thread).
pub fn on_compiler_stack<T: Send>(f: impl FnOnce() -> T + Send) -> T {
    std::thread::scope(|scope| {
        let handle = std::thread::Builder::new()
            .name("rsl-compiler".into())
            .stack_size(COMPILER_STACK)
            .spawn_scoped(scope, f)
            .expect("spawning the compiler thread");
        match handle.join() {
            Ok(v) => v,
            Err(panic) => std::panic::resume_unwind(panic),
        }
    })
}
