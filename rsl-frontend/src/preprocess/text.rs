//! A file's text as the preprocessor reads it: backslash-newline splices removed, with the way
//! back to the original bytes.
//!
//! Everything after this step (lexing, line scanning, token offsets) works on the *clean* text.
//! Offsets are turned back into offsets of the original file only when they go into the source
//! map or a diagnostic.

/// The clean text of one file and the places where splices were removed.
#[derive(Debug)]
pub(crate) struct FileText {
    pub clean: String,
    /// `(clean offset, bytes removed up to and including this splice)`, increasing. A splice at
    /// clean offset `c` was removed just before the byte now at `c`.
    splices: Vec<(u32, u32)>,
}

impl FileText {
    /// Removes every backslash that is directly followed by `\n` or `\r\n`, with that newline.
    pub fn new(raw: &str) -> FileText {
        let bytes = raw.as_bytes();
        let mut clean = String::new();
        let mut splices = Vec::new();
        let mut copied = 0;
        let mut removed = 0u32;
        let mut i = 0;
        while let Some(p) = bytes[i..].iter().position(|&b| b == b'\\') {
            let at = i + p;
            let len = match (bytes.get(at + 1), bytes.get(at + 2)) {
                (Some(b'\n'), _) => 2,
                (Some(b'\r'), Some(b'\n')) => 3,
                _ => 0,
            };
            if len == 0 {
                i = at + 1;
                continue;
            }
            if splices.is_empty() {
                clean.reserve(raw.len());
            }
            clean.push_str(&raw[copied..at]);
            removed += len as u32;
            splices.push((clean.len() as u32, removed));
            i = at + len;
            copied = i;
        }
        if splices.is_empty() {
            clean = raw.to_owned();
        } else {
            clean.push_str(&raw[copied..]);
        }
        FileText { clean, splices }
    }

    pub fn len(&self) -> usize {
        self.clean.len()
    }

    /// The original offset of the clean byte at `clean`.
    pub fn raw(&self, clean: u32) -> u32 {
        if self.splices.is_empty() {
            return clean;
        }
        let i = self.splices.partition_point(|&(c, _)| c <= clean);
        if i == 0 { clean } else { clean + self.splices[i - 1].1 }
    }

    /// The original offset where a range that ends at clean offset `clean` ends (before a splice
    /// that sits exactly there).
    pub fn raw_end(&self, clean: u32) -> u32 {
        if clean == 0 { 0 } else { self.raw(clean - 1) + 1 }
    }

    /// Calls `f(clean_lo, raw_lo, len)` for each piece of `lo..hi` that is contiguous in the
    /// original text (one piece unless the range crosses a splice).
    pub fn raw_runs(&self, lo: usize, hi: usize, mut f: impl FnMut(usize, u32, usize)) {
        if hi <= lo {
            return;
        }
        let mut a = lo;
        if !self.splices.is_empty() {
            let first = self.splices.partition_point(|&(c, _)| c as usize <= lo);
            for &(c, _) in &self.splices[first..] {
                let c = c as usize;
                if c >= hi {
                    break;
                }
                if c > a {
                    f(a, self.raw(a as u32), c - a);
                    a = c;
                }
            }
        }
        f(a, self.raw(a as u32), hi - a);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_without_splices_is_unchanged() {
        let t = FileText::new("a \\ b\nc\\x\n");
        assert_eq!(t.clean, "a \\ b\nc\\x\n");
        assert_eq!(t.raw(5), 5);
    }

    #[test]
    fn splices_are_removed_and_offsets_map_back() {
        // "ab\\\ncd\\\r\nef": clean "abcdef"; c is raw 4, e is raw 9.
        let t = FileText::new("ab\\\ncd\\\r\nef");
        assert_eq!(t.clean, "abcdef");
        assert_eq!(t.raw(0), 0);
        assert_eq!(t.raw(1), 1);
        assert_eq!(t.raw(2), 4);
        assert_eq!(t.raw(4), 9);
        assert_eq!(t.raw_end(2), 2);
        let mut runs = Vec::new();
        t.raw_runs(1, 5, |c, r, n| runs.push((c, r, n)));
        assert_eq!(runs, vec![(1, 1, 1), (2, 4, 2), (4, 9, 1)]);
    }

    #[test]
    fn consecutive_splices_accumulate() {
        let t = FileText::new("a\\\n\\\nb");
        assert_eq!(t.clean, "ab");
        assert_eq!(t.raw(1), 5);
        let mut runs = Vec::new();
        t.raw_runs(0, 2, |c, r, n| runs.push((c, r, n)));
        assert_eq!(runs, vec![(0, 0, 1), (1, 5, 1)]);
    }
}
