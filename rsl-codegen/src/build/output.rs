//! Writing generated files: only when their content changed (so cargo does not rebuild what did
//! not change), each with an `@generated` header.

use std::io;
use std::path::Path;

/// Writes `content` to `path` unless the file already holds exactly that. Returns whether it
/// wrote.
pub(crate) fn write_if_changed(path: &Path, content: &str) -> io::Result<bool> {
    if let Ok(old) = std::fs::read(path) {
        if old == content.as_bytes() {
            return Ok(false);
        }
    }
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(path, content)?;
    Ok(true)
}

/// A Rust identifier for a module named after an RSL shader: RSL names are `[A-Za-z_][A-Za-z0-9_]*`
/// already; Rust keywords get a raw-identifier-free suffix (`type` -> `type_`), since `r#` names
/// read badly in paths users type.
pub fn module_name(rsl_name: &str) -> String {
    const KEYWORDS: &[&str] = &[
        "as", "async", "await", "break", "const", "continue", "crate", "dyn", "else", "enum",
        "extern", "false", "fn", "for", "gen", "if", "impl", "in", "let", "loop", "match", "mod",
        "move", "mut", "pub", "ref", "return", "self", "Self", "static", "struct", "super",
        "trait", "true", "try", "type", "unsafe", "use", "where", "while", "abstract", "become",
        "box", "do", "final", "macro", "override", "priv", "typeof", "unsized", "virtual", "yield",
        "union",
    ];
    if KEYWORDS.contains(&rsl_name) { format!("{rsl_name}_") } else { rsl_name.to_string() }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_only_when_the_content_changes() {
        let dir = std::env::temp_dir().join(format!("rsl-write-test-{}", std::process::id()));
        let path = dir.join("a/b.rs");
        assert!(write_if_changed(&path, "x").unwrap());
        let before = std::fs::metadata(&path).unwrap().modified().unwrap();
        assert!(!write_if_changed(&path, "x").unwrap());
        assert_eq!(std::fs::metadata(&path).unwrap().modified().unwrap(), before);
        assert!(write_if_changed(&path, "y").unwrap());
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "y");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn keywords_are_mangled_for_module_names() {
        assert_eq!(module_name("plastic"), "plastic");
        assert_eq!(module_name("match"), "match_");
        assert_eq!(module_name("gen"), "gen_");
    }
}
