//! IR snapshots: every `tests/ir/in/NAME.sl` is lowered and printed, and the text must equal
//! the committed `tests/ir/out/NAME.ir`. After an intended change, regenerate the snapshots
//! with `RSL_BLESS=1 cargo test -p rsl-frontend --test ir_snapshots` and review the diff.

#[path = "support/pipeline.rs"]
mod pipeline;

use std::path::{Path, PathBuf};

use rsl_frontend::ir;

fn dir(sub: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/ir").join(sub)
}

/// The first line that differs, for a readable failure.
fn first_difference(expected: &str, got: &str) -> String {
    for (i, (a, b)) in expected.lines().zip(got.lines()).enumerate() {
        if a != b {
            return format!("line {}:\n  expected: {a}\n  got:      {b}", i + 1);
        }
    }
    format!("lengths differ: {} vs {} lines", expected.lines().count(), got.lines().count())
}

#[test]
fn every_input_lowers_to_its_snapshot() {
    let bless = std::env::var_os("RSL_BLESS").is_some();
    let mut inputs: Vec<PathBuf> = std::fs::read_dir(dir("in"))
        .expect("tests/ir/in")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "sl"))
        .collect();
    inputs.sort();
    assert!(inputs.len() >= 10, "too few inputs: {}", inputs.len());
    let mut failures = Vec::new();
    for path in &inputs {
        let name = path.file_stem().unwrap().to_string_lossy().to_string();
        let text = std::fs::read_to_string(path).expect("readable input");
        let out = pipeline::lower_text(&format!("{name}.sl"), &text);
        let module = out.module();
        ir::validate::validate_module(module).unwrap_or_else(|e| panic!("{name}: {e:?}"));
        let printed = ir::print(module);
        let snap = dir("out").join(format!("{name}.ir"));
        if bless {
            std::fs::write(&snap, &printed).expect("write snapshot");
            continue;
        }
        match std::fs::read_to_string(&snap) {
            Ok(expected) if expected == printed => {}
            Ok(expected) => {
                failures.push(format!("{name}: {}", first_difference(&expected, &printed)))
            }
            Err(_) => failures
                .push(format!("{name}: no snapshot {} (run with RSL_BLESS=1)", snap.display())),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
