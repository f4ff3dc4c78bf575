//! A bounded property test of the class rules: every valid file of the corpus, with a
//! `uniform` or `varying` written before one type keyword at a time (a parameter, a local, a
//! function formal, ...). Each variant either fails with ordinary diagnostics or lowers to IR
//! that validates; lowering never panics and never reports an internal error.

#[path = "support/pipeline.rs"]
mod pipeline;

use std::path::{Path, PathBuf};

use rsl_frontend::ir;

const TYPES: &[&str] = &["float ", "color ", "point ", "vector ", "normal ", "string "];
/// Variants per file and class word, to bound the run time in a debug build.
const PER_FILE: usize = 12;

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn sl_files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "sl"))
        .collect();
    out.sort();
    out
}

/// Byte offsets of type keywords that start a word and follow a space, `(`, `;` or `,`.
fn type_positions(text: &str) -> Vec<usize> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    for t in TYPES {
        let mut from = 0;
        while let Some(i) = text[from..].find(t) {
            let at = from + i;
            let before = if at == 0 { b' ' } else { bytes[at - 1] };
            if matches!(before, b' ' | b'(' | b';' | b',' | b'\n' | b'\t') {
                out.push(at);
            }
            from = at + t.len();
        }
    }
    out.sort();
    out
}

#[test]
fn class_words_anywhere_never_break_lowering() {
    let mut files = sl_files(&repo().join("tests/rsl/seed"));
    files.extend(sl_files(&repo().join("tests/rsl/constructs")));
    files.extend(sl_files(&repo().join("shaders")));
    let includes = [repo().join("tests/rsl/include")];
    let mut lowered = 0;
    let mut with_errors = 0;
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        let positions = type_positions(&text);
        let step = (positions.len() / PER_FILE).max(1);
        for word in ["uniform ", "varying "] {
            for &at in positions.iter().step_by(step).take(PER_FILE) {
                let mut variant = text.clone();
                variant.insert_str(at, word);
                let name = path.file_name().unwrap().to_string_lossy().to_string();
                let out = pipeline::lower_text_with_includes(&name, &variant, &includes);
                let Some(module) = &out.module else { continue };
                let short = out.short();
                assert!(
                    !short.contains("internal error"),
                    "{} with `{word}` at byte {at}:\n{short}",
                    path.display()
                );
                if out.diags.has_errors() {
                    with_errors += 1;
                } else {
                    lowered += 1;
                    if let Err(e) = ir::validate::validate_module(module) {
                        panic!("{} with `{word}` at byte {at}: {e:?}", path.display());
                    }
                }
            }
        }
    }
    // Both outcomes occur: the mutations do reach lowering and do make class errors.
    assert!(lowered > 100 && with_errors > 20, "lowered {lowered}, class errors {with_errors}");
}
