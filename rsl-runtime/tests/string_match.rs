//! `match()`: POSIX basic regular expressions, unanchored, with expected results worked out
//! from the BRE rules.

use rsl_runtime::ops::string::{PatternError, PatternErrorKind as K, Regex, matches};
use std::time::{Duration, Instant};

/// Whether `pattern` matches `subject`, asserting the pattern is valid.
#[track_caller]
fn m(pattern: &str, subject: &str) -> bool {
    let (v, e) = matches(pattern, subject);
    assert_eq!(e, None, "pattern {pattern:?} rejected");
    assert!(v == 0.0 || v == 1.0);
    v == 1.0
}

/// The error kind a bad pattern gives (and that `match` is 0).
#[track_caller]
fn bad(pattern: &str) -> PatternError {
    let (v, e) = matches(pattern, "anything at all");
    assert_eq!(v, 0.0);
    e.unwrap_or_else(|| panic!("pattern {pattern:?} accepted"))
}

#[test]
fn literals_search_anywhere() {
    assert!(m("abc", "xxabcxx"));
    assert!(m("abc", "abc"));
    assert!(!m("abd", "abc"));
    assert!(!m("abc", "ab"));
    assert!(m("", ""));
    assert!(m("", "x"));
    assert!(m("b", "abc"));
    assert!(m("é.ü", "aéxü"));
}

#[test]
fn dot() {
    assert!(m("a.c", "abc"));
    assert!(m("a.c", "a c"));
    assert!(m("a.c", "a\nc"));
    assert!(!m("a.c", "ac"));
    assert!(!m(".", ""));
}

#[test]
fn star() {
    assert!(m("^ab*c$", "ac"));
    assert!(m("^ab*c$", "abbbc"));
    assert!(!m("^ab*c$", "adc"));
    // At the start of an expression `*` is literal.
    assert!(m("*a", "x*a"));
    assert!(!m("*a", "a"));
    assert!(m("^*x", "*x"));
    assert!(!m("^*x", "x"));
    assert!(m("\\(*a\\)", "*a"));
    assert!(!m("\\(*a\\)", "a"));
    assert!(m("x\\|*a", "*a"));
    // `.*` spans anything.
    assert!(m("^a.*z$", "a to z"));
}

#[test]
fn anchors() {
    assert!(m("^abc", "abcd"));
    assert!(!m("^abc", "xabc"));
    assert!(m("abc$", "xxabc"));
    assert!(!m("abc$", "abcx"));
    assert!(m("^$", ""));
    assert!(!m("^$", "a"));
    assert!(m("^abc$", "abc"));
    // Elsewhere ^ and $ are literal.
    assert!(m("a^b", "a^b"));
    assert!(!m("a^b", "ab"));
    assert!(m("a$b", "a$b"));
    assert!(m("$a", "x$a"));
    // Anchors inside groups and alternatives.
    assert!(m("\\(^a\\)", "ab"));
    assert!(!m("\\(^a\\)", "ba"));
    assert!(!m("x$\\|^y", "ay"));
    assert!(m("x$\\|^y", "ax"));
    assert!(!m("x$\\|^y", "xa"));
    assert!(m("x$\\|^y", "yay"));
    // No multi-line semantics: a newline is an ordinary character.
    assert!(!m("^b", "a\nb"));
}

#[test]
fn bracket_expressions() {
    assert!(m("[abc]", "xbx"));
    assert!(!m("[abc]", "xyz"));
    assert!(m("[a-c]x", "bx"));
    assert!(!m("[a-c]x", "dx"));
    assert!(!m("[^a-c]", "abcabc"));
    assert!(m("[^a-c]", "abcd"));
    assert!(m("^[0-9a-fA-F]*$", "09afAF"));
    assert!(!m("^[0-9a-fA-F]*$", "09g"));
    // `]` first is literal, also after `^`.
    assert!(m("[]a]", "]"));
    assert!(!m("^[^]a]*$", "x]"));
    assert!(m("^[^]a]*$", "xyz"));
    // `-` first or last is literal.
    assert!(m("[a-]", "-"));
    assert!(m("[-a]", "-"));
    assert!(!m("[-a]", "b"));
    // Backslash is literal inside brackets.
    assert!(m("[\\]", "a\\b"));
    assert!(m("[\\n]", "n"));
    // Special characters are literal inside brackets.
    assert!(m("[.*$^]", "$"));
    assert!(!m("[.*$]", "a"));
    // Collating symbols and equivalence classes of one character.
    assert!(m("[[.-.]]", "-"));
    assert!(m("[[=a=]b]", "a"));
    assert!(m("[[.a.]-c]", "b"));
}

#[test]
fn character_classes() {
    assert!(m("[[:digit:]]\\{3\\}", "ab123"));
    assert!(!m("[[:digit:]]\\{3\\}", "ab12c"));
    assert!(m("[[:upper:]]", "aBc"));
    assert!(!m("[[:upper:]]", "abc"));
    assert!(m("[[:lower:]]", "ABc"));
    assert!(m("[[:space:]]", "a\tb"));
    assert!(!m("[[:blank:]]", "a\nb"));
    assert!(m("^[[:alpha:][:digit:]_]*$", "abc_123"));
    assert!(!m("^[[:alnum:]]*$", "abc_123"));
    assert!(m("[[:punct:]]", "a,b"));
    assert!(m("[[:xdigit:]]", "zzF"));
    assert!(!m("[[:xdigit:]]", "zzg"));
    assert!(m("[[:cntrl:]]", "a\u{7}"));
    assert!(!m("[[:graph:]]", " \t"));
    assert!(m("[[:print:]]", " "));
    assert!(m("[^[:digit:]]", "12a"));
    assert!(!m("[^[:digit:]]", "123"));
}

#[test]
fn groups() {
    assert!(m("^\\(ab\\)*c$", "ababc"));
    assert!(m("^\\(ab\\)*c$", "c"));
    assert!(!m("^\\(ab\\)*c$", "abac"));
    assert!(m("^\\(\\)$", ""));
    assert!(m("^\\(a\\(b\\)*\\)*$", "abbaab"));
    // Unescaped parentheses are literal.
    assert!(m("(a)", "x(a)"));
    assert!(!m("(a)", "a"));
}

#[test]
fn intervals() {
    assert!(!m("^a\\{2,3\\}$", "a"));
    assert!(m("^a\\{2,3\\}$", "aa"));
    assert!(m("^a\\{2,3\\}$", "aaa"));
    assert!(!m("^a\\{2,3\\}$", "aaaa"));
    assert!(m("^a\\{2\\}$", "aa"));
    assert!(!m("^a\\{2\\}$", "aaa"));
    assert!(m("^a\\{2,\\}$", "aaaaa"));
    assert!(!m("^a\\{2,\\}$", "a"));
    assert!(m("^\\(ab\\)\\{2\\}$", "abab"));
    assert!(!m("^\\(ab\\)\\{2\\}$", "ab"));
    assert!(m("^ba\\{0\\}b$", "bb"));
    assert!(m("^a\\{0,0\\}$", ""));
    assert!(m("^[xy]\\{1,2\\}z$", "yxz"));
    assert!(m("^a\\{255\\}$", &"a".repeat(255)));
    assert!(!m("^a\\{255\\}$", &"a".repeat(254)));
    // Unescaped braces are literal.
    assert!(m("a{2}", "a{2}"));
    assert!(!m("a{2}", "aa"));
}

#[test]
fn gnu_extensions() {
    assert!(!m("^ab\\+c$", "ac"));
    assert!(m("^ab\\+c$", "abbc"));
    assert!(m("^ab\\?c$", "ac"));
    assert!(m("^ab\\?c$", "abc"));
    assert!(!m("^ab\\?c$", "abbc"));
    assert!(m("^\\(cat\\|dog\\)s$", "dogs"));
    assert!(m("^\\(cat\\|dog\\)s$", "cats"));
    assert!(!m("^\\(cat\\|dog\\)s$", "cows"));
    assert!(m("a\\|b", "xbx"));
    assert!(!m("a\\|b", "xyz"));
    assert!(m("^\\(a\\|\\)b$", "b"));
    // Unescaped + ? | are literal.
    assert!(m("a+b", "a+b"));
    assert!(!m("a+b", "aab"));
    assert!(m("a?", "a?"));
    assert!(!m("a?", "b"));
    assert!(m("a|b", "a|b"));
    assert!(!m("a|b", "a"));
    // With nothing to repeat, \+ and \? are literal too.
    assert!(m("\\+1", "+1"));
    assert!(m("^\\?", "?"));
}

#[test]
fn escapes() {
    assert!(m("a\\.c", "a.c"));
    assert!(!m("a\\.c", "abc"));
    assert!(m("a\\*", "a*"));
    assert!(!m("^a\\*$", "aa"));
    assert!(m("\\\\", "a\\b"));
    assert!(m("\\[x\\]", "[x]"));
    assert!(m("\\^a", "^a"));
    assert!(m("a\\$", "a$"));
    assert!(m("\\}", "}"));
}

#[test]
fn bad_patterns_give_zero_and_an_error() {
    let kind = |p: &str| bad(p).kind;
    assert_eq!(kind("\\(ab"), K::UnmatchedOpenGroup);
    assert_eq!(kind("ab\\)"), K::UnmatchedCloseGroup);
    assert_eq!(kind("\\(a\\)\\)"), K::UnmatchedCloseGroup);
    assert_eq!(kind("[abc"), K::UnterminatedBracket);
    assert_eq!(kind("[]"), K::UnterminatedBracket);
    assert_eq!(kind("[[:alpha:]"), K::UnterminatedBracket);
    assert_eq!(kind("[[:alpha]"), K::UnterminatedBracket);
    assert_eq!(kind("[z-a]"), K::InvalidRange);
    assert_eq!(kind("[a-[:digit:]]"), K::InvalidRange);
    assert_eq!(kind("[[:foo:]]"), K::BadClass("foo".into()));
    assert_eq!(kind("[[.ab.]]"), K::BadClass("ab".into()));
    assert_eq!(kind("a\\{2,1\\}"), K::BadInterval);
    assert_eq!(kind("a\\{256\\}"), K::BadInterval);
    assert_eq!(kind("a\\{99999999999\\}"), K::BadInterval);
    assert_eq!(kind("a\\{x\\}"), K::BadInterval);
    assert_eq!(kind("a\\{2"), K::BadInterval);
    assert_eq!(kind("a\\{,2\\}"), K::BadInterval);
    assert_eq!(kind("\\{2\\}"), K::NothingToRepeat);
    assert_eq!(kind("^\\{2\\}"), K::NothingToRepeat);
    assert_eq!(kind("\\(a\\)\\1"), K::BackReference);
    assert_eq!(kind("\\w"), K::UnsupportedEscape('w'));
    assert_eq!(kind("\\0"), K::UnsupportedEscape('0'));
    assert_eq!(kind("abc\\"), K::TrailingBackslash);
    assert_eq!(kind("\\(a\\{255\\}\\)\\{255\\}"), K::TooLarge);
    assert_eq!(kind(&format!("a{}", "*".repeat(17))), K::TooLarge);
    assert_eq!(kind(&"\\(".repeat(65)), K::TooLarge);
    // Deep but within the limits is fine.
    let deep = format!("{}a{}", "\\(".repeat(64), "\\)".repeat(64));
    assert!(m(&deep, "a"));
    assert!(m(&format!("a{}", "*".repeat(16)), "aaa"));
    // Errors say where.
    let e = bad("ab[cd");
    assert_eq!(e.offset, 2);
    assert_eq!(e.to_string(), "bad regular expression at character 2: [ without a closing ]");
}

#[test]
fn no_exponential_blowup() {
    let start = Instant::now();
    let subject = "a".repeat(20_000);
    assert!(!m("\\(a*\\)*b", &subject));
    assert!(!m("\\(a\\|aa\\)*c", &subject));
    assert!(!m("\\(a*\\)*\\(a*\\)*\\(a*\\)*b", &subject));
    assert!(m("^\\(a*\\)*$", &subject));
    assert!(!m("^\\(a\\?\\)\\{30\\}a\\{30\\}$", &"a".repeat(29)));
    assert!(m("^\\(a\\?\\)\\{30\\}a\\{30\\}$", &"a".repeat(30)));
    // Generous even for a debug build on a busy machine; exponential would take forever.
    assert!(start.elapsed() < Duration::from_secs(20), "{:?}", start.elapsed());
}

#[test]
fn compiled_pattern_reuse() {
    let re = Regex::new("^[[:alpha:]_][[:alnum:]_]*$").unwrap_or_else(|e| panic!("{e}"));
    assert!(re.is_match("shader_2"));
    assert!(!re.is_match("2shader"));
    assert!(!re.is_match(""));
    assert!(Regex::new("\\(").is_err());
}
