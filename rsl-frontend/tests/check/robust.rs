//! Bad input never panics or hangs the checker: the deepest trees the parser accepts, on the
//! default test thread (2 MiB of stack), and mangled versions of every corpus file.

use std::time::{Duration, Instant};

use rsl_frontend::driver;
use rsl_frontend::preprocess::{FsLoader, Options};

use crate::support::{lines, run, surface};

/// Builds `depth` nestings of `wrap` around `leaf`.
fn nest(depth: usize, leaf: &str, wrap: impl Fn(&str) -> String) -> String {
    let mut e = leaf.to_string();
    for _ in 0..depth {
        e = wrap(&e);
    }
    e
}

fn parses(src: &str) -> bool {
    !driver::parse_text("t.sl", src.to_string(), &Options::default(), &mut FsLoader).has_errors()
}

/// The deepest nesting (at most 250, at least 100) of `build` that the parser accepts.
fn deepest(build: impl Fn(usize) -> String) -> String {
    let mut d = 250;
    while !parses(&build(d)) {
        assert!(d > 100, "the parser refuses even {d} levels");
        d -= 5;
    }
    build(d)
}

/// Checks `src` in reasonable time.
#[track_caller]
fn checks_quickly(src: &str) {
    let start = Instant::now();
    let c = run(src);
    let took = start.elapsed();
    assert!(took < Duration::from_secs(20), "took {took:?}");
    assert!(c.program.is_some() || c.has_errors());
}

type Wrap = fn(&str) -> String;

#[test]
fn deep_expressions() {
    let wraps: [(&str, Wrap); 9] = [
        ("u", |e| format!("({e} + 1)")),
        ("u", |e| format!("-{e}")),
        ("u", |e| format!("sin({e})")),
        ("P", |e| format!("noise({e})")),
        ("P", |e| format!("point noise({e})")),
        ("1", |e| format!("(u > 0.5 ? {e} : 0)")),
        ("Cs", |e| format!("mix({e}, Cs, noise(P))")),
        ("(1, 2, 3)", |e| format!("({e} + (1, 0, 0))")),
        ("1", |e| format!("float {e}")),
    ];
    for (leaf, wrap) in wraps {
        checks_quickly(&deepest(|d| surface(&format!("    Ci = {};\n", nest(d, leaf, wrap)))));
    }
    checks_quickly(&deepest(|d| {
        surface(&format!("{}    Ci = 1;\n{}", "    {\n".repeat(d), "    }\n".repeat(d)))
    }));
    checks_quickly(&deepest(|d| surface(&format!("{}Ci = 1;\n", "    if (u > 0.5)\n".repeat(d)))));
    let deep_loops = deepest(|d| {
        surface(&format!(
            "    uniform float i = 0;\n{}        break {d};\n",
            "    while (i < 1)\n".repeat(d)
        ))
    });
    assert_eq!(lines(&deep_loops), Vec::<String>::new());
}

/// A small deterministic generator (xorshift).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const WORDS: &[&str] = &[
    "P",
    "N",
    "Ci",
    "Cl",
    "L",
    "alpha",
    "x",
    "1",
    "\"s\"",
    "(1,2,3)",
    "noise(P)",
    "{1,2}",
    "illuminance(P)",
    "return",
    "break",
    "extern",
    "float",
    "color",
    "output",
    "public",
    "this",
    "null",
    "->",
    "[0]",
    "=",
    "+=",
    "^",
    ".",
    "?",
    ":",
    ";",
    "(",
    ")",
    "{",
    "}",
];

/// Mangles a text: replaces, drops or repeats words and lines.
fn mangle(text: &str, rng: &mut Rng) -> String {
    let mut words: Vec<String> = text.split(' ').map(str::to_string).collect();
    for _ in 0..1 + rng.below(4) {
        let i = rng.below(words.len());
        match rng.below(4) {
            0 => words[i] = WORDS[rng.below(WORDS.len())].to_string(),
            1 => {
                words.remove(i);
            }
            2 => {
                let w = words[i].clone();
                words.insert(i, w);
            }
            _ => words[i].push_str(WORDS[rng.below(WORDS.len())]),
        }
        if words.is_empty() {
            break;
        }
    }
    words.join(" ")
}

#[test]
fn mangled_corpus_files_do_not_panic() {
    let root = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let mut checked = 0;
    for dir in ["shaders", "tests/rsl/seed", "tests/rsl/constructs", "tests/rsl/bad-sema"] {
        let mut files: Vec<_> =
            std::fs::read_dir(root.join(dir)).unwrap().map(|e| e.unwrap().path()).collect();
        files.sort();
        for f in files.iter().filter(|p| p.extension().is_some_and(|x| x == "sl")) {
            let text = std::fs::read_to_string(f).unwrap_or_default();
            for _ in 0..12 {
                let src = mangle(&text, &mut rng);
                let c = run(&src);
                if c.parsed.unit.is_some() && !c.parsed.has_errors() {
                    checked += 1;
                }
            }
        }
    }
    // Enough of the mangled files parse for the checker to see them.
    assert!(checked > 200, "only {checked} mangled files parsed");
}
