//! Tests of the C preprocessor: fixtures with hand-computed expected text and diagnostics
//! (tests/preprocess/<name>/{main.sl, options, expected.out, expected.diags}), source-map
//! checks, and adversarial inputs that must end quickly without a panic.
//!
//! Expected texts follow the layout documented in `preprocess/mod.rs`: one output line per
//! physical line, directives and skipped lines blank, an included file's lines after the blank
//! line of its `#include`.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use rsl_frontend::diag::{Diagnostics, RenderStyle, render_all};
use rsl_frontend::preprocess::{
    Expanded, FileLoader, FsLoader, Options, predefined_macros, preprocess, with_line_markers,
};
use rsl_frontend::source::{FileId, SourceFiles, Span};

/// Files in memory, by path.
struct MemLoader(HashMap<PathBuf, String>);

impl FileLoader for MemLoader {
    fn load(&mut self, path: &Path) -> std::io::Result<String> {
        self.0.get(path).cloned().ok_or_else(|| std::io::Error::from(std::io::ErrorKind::NotFound))
    }
}

struct Run {
    files: SourceFiles,
    main: FileId,
    diags: Diagnostics,
    out: Expanded,
}

impl Run {
    fn text(&self) -> &str {
        &self.out.text
    }

    fn diags(&self) -> String {
        render_all(&self.files, self.diags.iter(), RenderStyle::Short)
    }

    /// `file:line:column` of expanded-text position `pos`.
    fn origin(&self, pos: usize) -> String {
        let span = self.out.map.resolve(Span::new(pos as u32, pos as u32 + 1));
        let f = self.files.get(span.file);
        let (line, col) = f.line_col(span.lo);
        format!("{}:{line}:{col}", f.name)
    }

    /// Position in the expanded text of the `n`-th (0-based) occurrence of `needle`.
    fn find(&self, needle: &str, n: usize) -> usize {
        self.text()
            .match_indices(needle)
            .nth(n)
            .unwrap_or_else(|| panic!("{needle:?} #{n} not in {:?}", self.text()))
            .0
    }
}

/// Preprocesses `main` (named `main.sl`) with other files given as `(path, text)`.
fn run_with(main: &str, others: &[(&str, &str)], opts: &Options) -> Run {
    let mut files = SourceFiles::new();
    let main_id = files.add("main.sl", "main.sl", main.to_string());
    let mut loader =
        MemLoader(others.iter().map(|(p, t)| (PathBuf::from(p), t.to_string())).collect());
    let mut diags = Diagnostics::new();
    let out = preprocess(&mut files, main_id, opts, &mut loader, &mut diags);
    Run { files, main: main_id, diags, out }
}

fn run(main: &str) -> Run {
    run_with(main, &[], &Options::default())
}

// ---------------------------------------------------------------------------- fixtures

fn fixture_dir(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/preprocess").join(name)
}

/// Every file under `dir`, by path relative to it.
fn read_tree(dir: &Path, rel: &Path, into: &mut HashMap<PathBuf, String>) {
    for entry in std::fs::read_dir(dir).expect("fixture folder") {
        let entry = entry.expect("fixture entry");
        let path = entry.path();
        let rel = rel.join(entry.file_name());
        if path.is_dir() {
            read_tree(&path, &rel, into);
        } else {
            into.insert(rel, std::fs::read_to_string(&path).expect("fixture file"));
        }
    }
}

/// `-I dir`, `-D NAME[=VALUE]`, `-U NAME`, one per line.
fn parse_options(text: &str) -> Options {
    let mut opts = Options::default();
    for line in text.lines() {
        if let Some(d) = line.strip_prefix("-I ") {
            opts.include_dirs.push(PathBuf::from(d));
        } else if let Some(d) = line.strip_prefix("-D ") {
            match d.split_once('=') {
                Some((n, v)) => opts.defines.push((n.to_string(), Some(v.to_string()))),
                None => opts.defines.push((d.to_string(), None)),
            }
        } else if let Some(u) = line.strip_prefix("-U ") {
            opts.undefines.push(u.to_string());
        } else if !line.is_empty() {
            panic!("bad options line {line:?}");
        }
    }
    opts
}

fn fixture(name: &str) {
    let dir = fixture_dir(name);
    let mut tree = HashMap::new();
    read_tree(&dir, Path::new(""), &mut tree);
    let main = tree.remove(Path::new("main.sl")).expect("main.sl");
    let opts = parse_options(tree.get(Path::new("options")).map_or("", String::as_str));
    let expected = tree.get(Path::new("expected.out")).cloned().expect("expected.out");
    let expected_diags = tree.get(Path::new("expected.diags")).cloned().unwrap_or_default();
    let mut files = SourceFiles::new();
    let main_id = files.add("main.sl", "main.sl", main);
    let mut diags = Diagnostics::new();
    let out = preprocess(&mut files, main_id, &opts, &mut MemLoader(tree), &mut diags);
    let rendered = render_all(&files, diags.iter(), RenderStyle::Short);
    assert_eq!(out.text, expected, "expanded text of fixture {name}");
    assert_eq!(rendered, expected_diags, "diagnostics of fixture {name}");
}

#[test]
fn fixture_include_basic() {
    fixture("include_basic");
}

#[test]
fn fixture_include_missing() {
    fixture("include_missing");
}

#[test]
fn fixture_include_guarded_mutual() {
    fixture("include_guarded_mutual");
}

#[test]
fn fixture_include_macro_and_pragma_once() {
    fixture("include_macro");
}

#[test]
fn fixture_object_macros() {
    fixture("object_macros");
}

#[test]
fn fixture_function_macros() {
    fixture("function_macros");
}

#[test]
fn fixture_stringize_paste() {
    fixture("stringize_paste");
}

#[test]
fn fixture_variadic() {
    fixture("variadic");
}

#[test]
fn fixture_macro_errors() {
    fixture("macro_errors");
}

#[test]
fn fixture_c_standard_rescan() {
    fixture("c_standard_rescan");
}

#[test]
fn fixture_c_standard_strings() {
    fixture("c_standard_strings");
}

#[test]
fn fixture_c_standard_placemarkers() {
    fixture("c_standard_placemarkers");
}

#[test]
fn fixture_c_standard_variadic() {
    fixture("c_standard_variadic");
}

#[test]
fn fixture_conditionals() {
    fixture("conditionals");
}

#[test]
fn fixture_conditional_errors() {
    fixture("conditional_errors");
}

#[test]
fn fixture_directives_misc() {
    fixture("directives_misc");
}

#[test]
fn fixture_comments_splices() {
    fixture("comments_splices");
}

#[test]
fn fixture_builtins_and_options() {
    fixture("builtins_and_options");
}

// ---------------------------------------------------------------------------- line endings

#[test]
fn crlf_line_endings_are_newlines() {
    let r = run("a\r\n#define X 1\r\nX + X\r\n");
    assert_eq!(r.text(), "a\r\n\n1 + 1\r\n");
    assert_eq!(r.diags(), "");
}

#[test]
fn splice_before_crlf_joins_lines() {
    let r = run("#define Y 2 \\\r\n + 3\r\nY\r\n");
    assert_eq!(r.text(), "\n\n2 + 3\r\n");
    assert_eq!(r.diags(), "");
}

#[test]
fn missing_final_newline_is_supplied() {
    assert_eq!(run("x\nlast").text(), "x\nlast\n");
    assert_eq!(run("#define Z 1\nZ").text(), "\n1\n");
    assert_eq!(run("#if 1\nq\n#endif").text(), "\nq\n\n");
}

#[test]
fn empty_and_blank_files() {
    let r = run("");
    assert_eq!(r.text(), "");
    assert_eq!(r.diags(), "");
    assert!(r.out.map.segments().is_empty());
    assert_eq!(with_line_markers(&r.out, &r.files), "");
    assert_eq!(run("\n\n").text(), "\n\n");
}

#[test]
fn trailing_comments_become_spaces() {
    // One space per comment, blanks kept as they are.
    assert_eq!(run("x; // two\n").text(), "x;  \n");
    assert_eq!(run("/* only */\n").text(), " \n");
    assert_eq!(run("#define A 1\nA // c\n").text(), "\n1  \n");
}

#[test]
fn unterminated_comment_is_an_error_at_its_start() {
    let r = run("a /* never\nends");
    assert_eq!(r.text(), "a  \n\n");
    assert_eq!(r.diags(), "main.sl:1:3: error: unterminated comment\n");
    // Also inside a skipped block, where it swallows the `#endif`.
    let r = run("#if 0\n/* x\n#endif\n");
    assert_eq!(
        r.diags(),
        "main.sl:2:1: error: unterminated comment\nmain.sl:1:2: error: unterminated `#if`\n"
    );
}

#[test]
fn binary_garbage_passes_through() {
    let r = run("\0\u{1}abc\u{7f} @ $ ` \\ \u{fffd}\n#define X \0\nX\0X\n");
    assert_eq!(r.text(), "\0\u{1}abc\u{7f} @ $ ` \\ \u{fffd}\n\n\0\0\0\n");
    assert_eq!(r.diags(), "");
    // Every byte value (as the loader's lossy UTF-8) in text and in a skipped block.
    let all: String = (0u8..=255).map(char::from).collect();
    let r = run(&format!("{all}\n#if 0\n{all}\n#endif\n"));
    assert!(r.text().starts_with('\0'));
    assert_eq!(r.diags(), "");
}

// ---------------------------------------------------------------------------- pragmas, markers

#[test]
fn pragmas_are_kept_and_recorded() {
    let src = "#pragma nolint\n  #  pragma   annotation  \"é\" /* c */ 1\nx\n#if 0\n#pragma skipped\n#endif\n";
    let r = run(src);
    assert_eq!(r.text(), "#pragma nolint\n  #  pragma   annotation  \"é\"   1\nx\n\n\n\n");
    let texts: Vec<&str> = r.out.pragmas.iter().map(|p| p.text.as_str()).collect();
    assert_eq!(texts, ["nolint", "annotation  \"é\" 1"]);
    // The span covers the text after `pragma`.
    let p = &r.out.pragmas[1];
    let f = r.files.get(p.span.file);
    assert_eq!(f.line_col(p.span.lo), (2, 15));
    assert_eq!(&f.text[p.span.lo as usize..p.span.hi as usize], "annotation  \"é\" /* c */ 1");
}

#[test]
fn line_markers_follow_includes_and_line_directives() {
    let r = run_with(
        "a\n#include \"h.h\"\nb\n#line 50 \"x.sl\"\nc\nd\n",
        &[("h.h", "h1\nh2\n")],
        &Options::default(),
    );
    assert_eq!(r.text(), "a\n\nh1\nh2\nb\n\nc\nd\n");
    assert_eq!(
        with_line_markers(&r.out, &r.files),
        "#line 1 \"main.sl\"\na\n\n#line 1 \"h.h\"\nh1\nh2\n#line 3 \"main.sl\"\nb\n\n#line 50 \"x.sl\"\nc\nd\n"
    );
}

// ---------------------------------------------------------------------------- source map

#[test]
fn header_tokens_map_to_the_header() {
    let r = run_with(
        "#include \"inc/h.h\"\nuse(hx);\n",
        &[("inc/h.h", "// header\n  float hx = 1;\n")],
        &Options::default(),
    );
    assert_eq!(r.text(), "\n \n  float hx = 1;\nuse(hx);\n");
    assert_eq!(r.origin(r.find("hx", 0)), "inc/h.h:2:9");
    assert_eq!(r.origin(r.find("hx", 1)), "main.sl:2:5");
    assert_eq!(r.origin(r.find("use", 0)), "main.sl:2:1");
}

#[test]
fn macro_body_tokens_map_to_the_invocation() {
    let r = run("#define M (1 + 2)\nx = M;\n");
    assert_eq!(r.text(), "\nx = (1 + 2);\n");
    let plus = r.find("+", 0);
    let span = r.out.map.resolve(Span::new(plus as u32, plus as u32 + 1));
    let f = r.files.get(span.file);
    assert_eq!(&f.text[span.lo as usize..span.hi as usize], "M");
    assert_eq!(f.line_col(span.lo), (2, 5));
    let e = r.out.map.expansion_at(plus as u32).expect("an expansion");
    assert_eq!(e.name, "M");
    assert_eq!(r.files.get(e.def.file).line_col(e.def.lo), (1, 9));
    // Text around the expansion is copied from the file.
    assert_eq!(r.origin(r.find(";", 0)), "main.sl:2:6");
}

#[test]
fn argument_tokens_map_to_where_they_were_written() {
    let r = run("#define F(a) [a]\ny = F(arg);\n");
    assert_eq!(r.text(), "\ny = [arg];\n");
    assert_eq!(r.origin(r.find("arg", 0)), "main.sl:2:7");
    let open = r.find("[", 0) as u32;
    let e = r.out.map.expansion_at(open).expect("an expansion");
    assert_eq!(e.name, "F");
    let f = r.files.get(e.call.file);
    assert_eq!(&f.text[e.call.lo as usize..e.call.hi as usize], "F(arg)");
}

#[test]
fn nested_expansions_map_to_the_outermost_invocation() {
    let r = run("#define IN 7\n#define OUT (IN)\nz OUT\n");
    assert_eq!(r.text(), "\n\nz (7)\n");
    let seven = r.find("7", 0) as u32;
    let e = r.out.map.expansion_at(seven).expect("an expansion");
    assert_eq!(e.name, "IN");
    assert_eq!(r.files.get(e.call.file).line_col(e.call.lo), (3, 3));
    assert_eq!(r.files.get(e.def.file).line_col(e.def.lo), (1, 9));
}

#[test]
fn spliced_tokens_map_piece_by_piece() {
    let r = run("ab\\\ncd x\n");
    assert_eq!(r.text(), "abcd x\n\n");
    assert_eq!(r.origin(0), "main.sl:1:1");
    assert_eq!(r.origin(2), "main.sl:2:1");
    assert_eq!(r.origin(5), "main.sl:2:4");
}

#[test]
fn comment_spaces_map_to_the_comment() {
    let r = run("a /* c */ b\n");
    assert_eq!(r.text(), "a   b\n");
    assert_eq!(r.origin(2), "main.sl:1:3");
    assert_eq!(r.origin(4), "main.sl:1:11");
}

#[test]
fn plain_text_is_one_segment() {
    let src: String = (0..100).map(|i| format!("float v{i} = {i};\n")).collect();
    let r = run(&src);
    assert_eq!(r.text(), src);
    assert_eq!(r.out.map.segments().len(), 1);
}

#[test]
fn files_read_lists_each_file_once_main_first() {
    let dir = fixture_dir("include_basic");
    let main_path = dir.join("main.sl");
    let mut files = SourceFiles::new();
    let main = files.add(&main_path, "main.sl", std::fs::read_to_string(&main_path).unwrap());
    let opts =
        Options { include_dirs: vec![dir.join("inc"), dir.join("inc2")], ..Options::default() };
    let mut diags = Diagnostics::new();
    let out = preprocess(&mut files, main, &opts, &mut FsLoader, &mut diags);
    assert!(diags.is_empty());
    let expected: Vec<PathBuf> =
        ["main.sl", "local.h", "inc/sys.h", "inc2/only2.h", "sub/deep.h", "sub/sibling.h"]
            .iter()
            .map(|p| dir.join(p))
            .collect();
    assert_eq!(out.files_read, expected);
    // The display names are relative to the main file's name.
    assert_eq!(files.get(FileId(main.0 + 5)).name, "sub/deep.h");
}

// ---------------------------------------------------------------------------- predefined

#[test]
fn predefined_macros_are_only_rslc() {
    assert_eq!(predefined_macros(), &[("__RSLC__", "1")]);
}

#[test]
fn bad_command_line_names_are_reported_there() {
    let opts = Options { defines: vec![("3X".into(), None)], ..Options::default() };
    let r = run_with("x\n", &[], &opts);
    assert_eq!(
        r.diags(),
        "<command line>:1:9: error: macro names must be identifiers, found `3X`\n"
    );
}

#[test]
fn builtin_macros_warn_when_redefined_or_undefined() {
    let r =
        run("#define __LINE__ 3\n#undef __FILE__\n__FILE__ __LINE__\n#undef __RSLC__\n__RSLC__\n");
    assert_eq!(r.text(), "\n\n__FILE__ 3\n\n__RSLC__\n");
    assert_eq!(
        r.diags(),
        "main.sl:1:9: warning: redefining the built-in macro `__LINE__`\n\
         main.sl:2:8: warning: undefining the built-in macro `__FILE__`\n"
    );
}

#[test]
fn redefinition_points_at_the_previous_definition() {
    let r = run("#define A 1\n#define A 2\n");
    let d: Vec<_> = r.diags.iter().collect();
    assert_eq!(d.len(), 1);
    let prev = &d[0].labels[0];
    assert_eq!(prev.message, "previous definition");
    assert_eq!(r.files.get(prev.span.file).line_col(prev.span.lo), (1, 9));
    // Same body, other spacing inside a run of blanks: no warning.
    assert_eq!(run("#define B (1  +  2)\n#define B (1 + 2)\n").diags(), "");
    // Whitespace added where there was none is a different body.
    assert_eq!(
        run("#define C (1+2)\n#define C (1 + 2)\n").diags(),
        "main.sl:2:9: warning: `C` redefined with a different body\n"
    );
}

// ---------------------------------------------------------------------------- invocations

#[test]
fn unterminated_invocation_at_end_of_file() {
    let r = run("#define F(x) x\nF(1,\n2");
    assert_eq!(r.text(), "\nF\n\n");
    assert_eq!(r.diags(), "main.sl:2:1: error: unterminated argument list invoking macro `F`\n");
}

#[test]
fn tokens_do_not_paste_across_expansions() {
    assert_eq!(run("#define M -\n-M\nM-\n").text(), "\n- -\n- -\n");
    assert_eq!(run("#define S /\nS/x\n").text(), "\n/ /x\n");
    assert_eq!(run("#define I(x) x\nI(a)I(b)\n").text(), "\na b\n");
}

#[test]
fn spacing_before_an_invocation_is_kept() {
    assert_eq!(run("#define V 1\n    Ci  =\tV  *  2;\n").text(), "\n    Ci  =\t1  *  2;\n");
}

#[test]
fn line_of_arguments_and_of_bodies() {
    // A body's `__LINE__` is the line of the invocation; an argument's, its own line.
    let r = run("#define L() __LINE__\n#define ID(x) x\nL(\n) ID(\n__LINE__)\n");
    assert_eq!(r.text(), "\n\n3 5\n\n\n");
}

#[test]
fn rescan_ambiguity_resolves_as_gcc_does() {
    // C leaves open whether this gives `2*9*g` or `2*f(9)`; GCC (and we) give the first.
    let r = run("#define f(a) a*g\n#define g(a) f(a)\nf(2)(9)\n");
    assert_eq!(r.text(), "\n\n2*9*g\n");
}

#[test]
fn invocations_do_not_continue_past_the_end_of_a_file() {
    let others = [("open.h", "#define F(x) [x]\nF(1,\n"), ("name.h", "F\n")];
    let r = run_with(
        "#include \"open.h\"\n2)\n#include \"name.h\"\n(3)\n",
        &others,
        &Options::default(),
    );
    assert_eq!(r.text(), "\n\nF\n2)\n\nF\n(3)\n");
    assert_eq!(r.diags(), "open.h:2:1: error: unterminated argument list invoking macro `F`\n");
}

#[test]
fn include_line_errors() {
    let r = run_with(
        "#include\n#include \"\"\n#include <open\n#include 42\n#include \"h.h\" extra\n",
        &[("h.h", "h\n")],
        &Options::default(),
    );
    assert_eq!(r.text(), "\n\n\n\n\nh\n");
    assert_eq!(
        r.diags(),
        "main.sl:1:9: error: `#include` expects \"FILENAME\" or <FILENAME>\n\
         main.sl:2:10: error: empty file name in `#include`\n\
         main.sl:3:10: error: `#include` expects \"FILENAME\" or <FILENAME>\n\
         main.sl:4:10: error: `#include` expects \"FILENAME\" or <FILENAME>\n\
         main.sl:5:16: warning: extra tokens at end of `#include` directive\n"
    );
}

#[test]
fn pragma_once_is_recorded_and_honoured() {
    let r = run_with(
        "#include \"o.h\"\n#include \"o.h\"\n",
        &[("o.h", "#pragma once\no\n")],
        &Options::default(),
    );
    assert_eq!(r.text(), "\n#pragma once\no\n\n");
    let texts: Vec<&str> = r.out.pragmas.iter().map(|p| p.text.as_str()).collect();
    assert_eq!(texts, ["once"]);
}

// ---------------------------------------------------------------------------- adversarial

/// Runs `f` and checks it took less than `limit` (generous: debug builds, shared machine).
fn quick<T>(limit: Duration, f: impl FnOnce() -> T) -> T {
    let start = Instant::now();
    let r = f();
    let took = start.elapsed();
    assert!(took < limit, "took {took:?}");
    r
}

#[test]
fn self_referential_and_mutually_recursive_macros_stop() {
    let r =
        run("#define foo foo + 1\n#define a b\n#define b a\n#define f(x) f(x) g\nfoo a b f(2)\n");
    assert_eq!(r.text(), "\n\n\n\nfoo + 1 a b f(2) g\n");
}

#[test]
fn exponential_macros_end_with_an_error() {
    let mut src: String = "#define A0 x\n".into();
    for i in 1..64 {
        src.push_str(&format!("#define A{i} A{} A{}\n", i - 1, i - 1));
    }
    src.push_str("A63\n");
    let r = quick(Duration::from_secs(20), || run(&src));
    assert_eq!(
        r.diags(),
        "main.sl:65:1: error: macro expansion produced more than 4194304 tokens (is a macro expanding exponentially?)\n"
    );
}

#[test]
fn huge_output_ends_with_an_error() {
    let long = "y".repeat(4000);
    let mut src = format!("#define B0 {long}\n");
    for i in 1..64 {
        src.push_str(&format!("#define B{i} B{} B{}\n", i - 1, i - 1));
    }
    src.push_str("B63\n");
    let r = quick(Duration::from_secs(20), || run(&src));
    assert_eq!(
        r.diags(),
        "main.sl:65:1: error: preprocessed text is larger than 64 MiB (is a macro expanding exponentially?)\n"
    );
    assert!(r.text().len() <= 64 << 20);
}

#[test]
fn include_cycle_names_the_chain() {
    let r = quick(Duration::from_secs(10), || {
        run_with(
            "#include \"a.h\"\nafter\n",
            &[("a.h", "#include \"b.h\"\n"), ("b.h", "#include \"a.h\"\n")],
            &Options::default(),
        )
    });
    assert_eq!(
        r.diags(),
        "b.h:1:10: error: #include nested more than 64 levels deep: main.sl -> a.h -> b.h -> a.h -> ...\n"
    );
    // Every file's `#include` line gave a blank line until the limit (main + 64 levels).
    assert_eq!(r.text(), "\n".repeat(65));
}

#[test]
fn exponential_includes_end_with_an_error() {
    let mut others: Vec<(String, String)> = Vec::new();
    for i in 0..30 {
        others.push((
            format!("h{i}.h"),
            format!("#include \"h{0}.h\"\n#include \"h{0}.h\"\n", i + 1),
        ));
    }
    others.push(("h30.h".into(), String::new()));
    let refs: Vec<(&str, &str)> = others.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect();
    let r = quick(Duration::from_secs(20), || {
        run_with("#include \"h0.h\"\n", &refs, &Options::default())
    });
    assert_eq!(r.diags.error_count(), 1);
    assert!(
        r.diags().contains("error: more than 10000 `#include`s in one compilation"),
        "{}",
        r.diags()
    );
}

#[test]
fn ten_thousand_nested_ifs() {
    let src = format!("{}x\n{}", "#if 1\n".repeat(10_000), "#endif\n".repeat(10_000));
    let r = quick(Duration::from_secs(10), || run(&src));
    assert_eq!(r.text(), format!("{}x\n{}", "\n".repeat(10_000), "\n".repeat(10_000)));
    assert_eq!(r.diags(), "");
    // Unterminated: one error per open `#if`, the outermost first.
    let src = format!("{}x\n", "#if 1\n".repeat(10_000));
    let r = quick(Duration::from_secs(10), || run(&src));
    assert_eq!(r.diags.error_count(), 10_000);
    assert!(r.diags().starts_with("main.sl:1:2: error: unterminated `#if`\nmain.sl:2:2: error"));
}

#[test]
fn deeply_nested_invocations_end_with_an_error() {
    let src = format!("#define F(x) x\n{}1{}\n", "F(".repeat(10_000), ")".repeat(10_000));
    let r = quick(Duration::from_secs(10), || run(&src));
    assert_eq!(
        r.diags(),
        "main.sl:2:403: error: macro arguments nested more than 200 levels deep\n"
    );
    // 200 levels are fine.
    let src = format!("#define F(x) x\n{}1{}\n", "F(".repeat(200), ")".repeat(200));
    let r = run(&src);
    assert_eq!(r.text(), "\n1\n");
    assert_eq!(r.diags(), "");
}

#[test]
fn deeply_nested_if_expression_is_an_error() {
    let src = format!("#if {}1{}\nx\n#endif\n", "(".repeat(10_000), ")".repeat(10_000));
    let r = quick(Duration::from_secs(10), || run(&src));
    assert_eq!(r.diags(), "main.sl:1:262: error: preprocessor expression nested too deeply\n");
    assert_eq!(r.text(), "\n\n\n");
}

/// Random mixes of directive, macro and lexical fragments (fixed seed): each run must end, keep
/// its map inside the text, and resolve every position.
#[test]
fn random_fragments_never_panic() {
    const PIECES: &[&str] = &[
        "#define ",
        "#undef ",
        "#if ",
        "#ifdef ",
        "#elif ",
        "#else",
        "#endif",
        "#include \"a.h\"",
        "#line 3",
        "# 5 \"q\"",
        "#pragma x",
        "#error e",
        "F",
        "G",
        "x",
        "(",
        ")",
        ",",
        "##",
        "#",
        "\"",
        "'",
        "/*",
        "*/",
        "//",
        "\\\n",
        "\n",
        "\n",
        " ",
        "\r\n",
        "__VA_ARGS__",
        "...",
        "defined",
        "1",
        "0",
        "/",
        "\0",
        "é",
        "__LINE__",
        "__FILE__",
        "F(x)",
        "G(a,b)",
        "a ## b",
        "#x",
        "+",
        "?",
        ":",
        "0x",
        "1e+",
        ".",
        "\\",
    ];
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    let mut pick = |n: usize| -> String {
        (0..n).map(|_| PIECES[(next() % PIECES.len() as u64) as usize]).collect()
    };
    quick(Duration::from_secs(30), || {
        for _ in 0..400 {
            let main = pick(60);
            let header = pick(30);
            let r = run_with(&main, &[("a.h", header.as_str())], &Options::default());
            let len = r.text().len() as u32;
            for seg in r.out.map.segments() {
                assert!(seg.out + seg.len <= len, "segment past the text for {main:?}");
            }
            for p in 0..len {
                let span = r.out.map.resolve(Span::new(p, p + 1));
                assert!(span.lo as usize <= r.files.get(span.file).text.len());
            }
            let _ = with_line_markers(&r.out, &r.files);
        }
    });
}

// ---------------------------------------------------------------------------- speed

/// A 2,000-line shader: mostly plain code, a few macro uses, an include with a guard.
fn big_shader() -> String {
    let mut s = String::from(
        "#include \"lib.h\"\n#define SCALE 2.5\n#define MIX(a, b, t) ((a) * (1 - (t)) + (b) * (t))\n",
    );
    s.push_str("surface big(float Ka = 1; float Kd = 0.5;)\n{\n");
    let mut n = 5;
    while n < 1999 {
        if n % 20 == 0 {
            s.push_str(&format!("    float m{n} = MIX(Ka, Kd, SCALE * {n});\n"));
        } else if n % 7 == 0 {
            s.push_str(&format!("    /* step {n} */ Ci += color(s * {n}, t, 0.5); // note\n"));
        } else {
            s.push_str(&format!("    float v{n} = noise(P * {n}.0) + Ka * Kd;\n"));
        }
        n += 1;
    }
    s.push_str("}\n");
    s
}

#[test]
fn a_two_thousand_line_shader_is_fast() {
    let src = big_shader();
    assert_eq!(src.lines().count(), 2000);
    let lib = "#ifndef LIB_H\n#define LIB_H\nfloat lib_f(float x) { return x; }\n#endif\n";
    let r = run_with(&src, &[("lib.h", lib)], &Options::default());
    assert_eq!(r.diags(), "");
    // Debug build on a shared machine; release is many times faster.
    let mut best = Duration::MAX;
    for _ in 0..5 {
        let start = Instant::now();
        let again = run_with(&src, &[("lib.h", lib)], &Options::default());
        best = best.min(start.elapsed());
        assert_eq!(again.text(), r.text());
    }
    assert!(best < Duration::from_millis(100), "best of 5: {best:?}");
    // Lines without macro uses are copied in large segments: a line without comments or macro
    // uses continues the segment of the line before it. Counted by hand: 6 segments for the
    // directives and lib.h; 2 for each line with two comments (a comment's space maps to its
    // `/`, so it continues the text before it; the text after it starts a segment); 12 for
    // each line with a MIX call (see the expected line below: 5 pieces of MIX's body, 2 of
    // SCALE's, `Ka`, `Kd`, ` * {n}` twice, and `;` which runs on into the next line).
    let macro_lines = (5..1999).filter(|n| n % 20 == 0).count();
    let comment_lines = (5..1999).filter(|n| n % 20 != 0 && n % 7 == 0).count();
    assert_eq!(r.out.map.segments().len(), 6 + 2 * comment_lines + 12 * macro_lines);
    // Main line 21 (n = 20) follows the 4 lines of lib.h.
    let line = r.text().lines().nth(24).unwrap_or("");
    assert_eq!(line, "    float m20 = ((Ka) * (1 - (2.5 * 20)) + (Kd) * (2.5 * 20));");
}

#[test]
fn main_file_is_first_in_files() {
    let r = run("x\n");
    assert_eq!(r.main, FileId(0));
    assert_eq!(r.out.files_read, [PathBuf::from("main.sl")]);
}
