//! `rslc shade` for files that are not compiled into rslc: every shader file of the command is
//! compiled here (diagnostics are rslc's own, exit 1, before cargo runs), the generated Rust
//! goes into a shade program (`shade_project`) under the cache folder, cargo builds it offline,
//! and the program runs with the same arguments.
//!
//! The cache folder is `$RSLC_CACHE_DIR`, else `rslc-cache` beside the folder of the rslc
//! executable (`target/rslc-cache` for a `target/debug/rslc`). All shade programs share one
//! cargo target folder there, so the first build compiles `rsl` and its dependencies once (a
//! minute or two) and a program for an edited shader compiles only its own small crate. The
//! cache keeps the most recently used programs (`shade_prune`).

use std::ffi::OsString;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::Command;

use rsl_codegen::pipeline::{CompileOptions, CompiledFile, compile_file};

use super::EXIT_ERRORS;
use super::shade::Args;
use super::shade_project::{Project, project};
use super::shade_prune;

/// The folder shade programs and their build live in.
fn cache_dir() -> PathBuf {
    if let Some(dir) = std::env::var_os("RSLC_CACHE_DIR").filter(|d| !d.is_empty()) {
        return PathBuf::from(dir);
    }
    let exe_dir = std::env::current_exe().ok().and_then(|e| e.parent().map(Path::to_path_buf));
    match exe_dir.as_deref().and_then(Path::parent) {
        Some(target) => target.join("rslc-cache"),
        None => std::env::temp_dir().join("rslc-cache"),
    }
}

/// Compiles every shader file of the command once; prints diagnostics; `None` on errors.
fn compile_all(args: &Args) -> Option<Vec<CompiledFile>> {
    let mut opts = CompileOptions {
        include_dirs: args.include.clone(),
        defines: args.defines(),
        undefines: args.undefine.clone(),
        ..CompileOptions::default()
    };
    opts.emit.runtime_path = "::rsl::runtime".into();
    let mut files: Vec<PathBuf> = Vec::new();
    for f in args.shader_files() {
        let key = std::fs::canonicalize(&f).unwrap_or_else(|_| f.clone());
        if !files.iter().any(|g| std::fs::canonicalize(g).unwrap_or_else(|_| g.clone()) == key) {
            files.push(f);
        }
    }
    let mut compiled = Vec::new();
    let mut failed = false;
    for f in &files {
        match compile_file(f, &opts) {
            Ok(c) => {
                eprint!("{}", c.warnings_rendered);
                compiled.push(c);
            }
            Err(e) => {
                eprint!("{}", e.rendered);
                failed = true;
            }
        }
    }
    (!failed).then_some(compiled)
}

/// Writes `text` to `path` unless it already holds it, through a temporary file and a rename
/// so that a concurrent rslc never reads half a file.
fn write_file(path: &Path, text: &str) -> std::io::Result<()> {
    if std::fs::read(path).is_ok_and(|old| old == text.as_bytes()) {
        return Ok(());
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = path.with_extension(format!("tmp{}", std::process::id()));
    std::fs::write(&tmp, text)?;
    std::fs::rename(&tmp, path)
}

fn write_project(dir: &Path, p: &Project, rsl_dir: &Path) -> std::io::Result<()> {
    for f in &p.files {
        write_file(&dir.join(&f.path), &f.text)?;
    }
    // The versions the rsl workspace was tested with; cargo drops what this crate does not use.
    let lock = dir.join("Cargo.lock");
    if !lock.exists() {
        if let Ok(text) = std::fs::read_to_string(rsl_dir.join("Cargo.lock")) {
            write_file(&lock, &text)?;
        }
    }
    Ok(())
}

/// Builds the shade program; cargo's output is shown only when the build fails.
fn build(cache: &Path, dir: &Path, name: &str) -> Result<PathBuf, String> {
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| OsString::from("cargo"));
    let target = cache.join("target");
    if std::io::stderr().is_terminal() && !target.join("debug").join(name).exists() {
        eprintln!(
            "note: building a shade program for this shader (the first build takes a minute)"
        );
    }
    let out = Command::new(&cargo)
        .arg("build")
        .arg("--offline")
        .arg("--manifest-path")
        .arg(dir.join("Cargo.toml"))
        .arg("--target-dir")
        .arg(&target)
        .env_remove("CARGO_TARGET_DIR")
        .output()
        .map_err(|e| format!("cannot run cargo ({}): {e}", Path::new(&cargo).display()))?;
    if !out.status.success() {
        return Err(format!(
            "building the shade program in `{}` failed:\n{}",
            dir.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let exe = target.join("debug").join(format!("{name}{}", std::env::consts::EXE_SUFFIX));
    Ok(exe)
}

/// The arguments rslc was given after `shade`, to hand on unchanged.
fn shade_arguments() -> Vec<OsString> {
    let mut all = std::env::args_os().skip(1);
    let mut rest: Vec<OsString> = Vec::new();
    for a in all.by_ref() {
        if a == "shade" {
            rest.extend(all);
            break;
        }
    }
    rest
}

pub(crate) fn run(args: &Args, rsl_dir: &Path) -> u8 {
    if !rsl_dir.join("Cargo.toml").exists() {
        eprintln!(
            "error: `{}` is not compiled into rslc, and the rsl sources it was built from (`{}`) \
             are gone, so it cannot be compiled here",
            args.file.display(),
            rsl_dir.display()
        );
        return EXIT_ERRORS;
    }
    let Some(compiled) = compile_all(args) else {
        return EXIT_ERRORS;
    };
    let rsl_text = rsl_dir.display().to_string();
    let p = match project(&compiled, &rsl_text) {
        Ok(p) => p,
        Err(m) => {
            eprintln!("error: {m}");
            return EXIT_ERRORS;
        }
    };
    let cache = cache_dir();
    let dir = cache.join(&p.name);
    if let Err(e) = write_project(&dir, &p, rsl_dir) {
        eprintln!("error: cannot write the shade program to `{}`: {e}", dir.display());
        return EXIT_ERRORS;
    }
    shade_prune::touch(&dir);
    let exe = match build(&cache, &dir, &p.name) {
        Ok(exe) => exe,
        Err(m) => {
            eprintln!("error: {m}");
            return EXIT_ERRORS;
        }
    };
    shade_prune::prune(&cache, shade_prune::KEEP, shade_prune::GRACE, &p.name);
    match Command::new(&exe).args(shade_arguments()).status() {
        Ok(status) => status.code().map_or(EXIT_ERRORS, |c| u8::try_from(c).unwrap_or(EXIT_ERRORS)),
        Err(e) => {
            eprintln!("error: cannot run `{}`: {e}", exe.display());
            EXIT_ERRORS
        }
    }
}
