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

pub(crate) use crate::names::module_name;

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
