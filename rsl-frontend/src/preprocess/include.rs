//! `#include`: reading the file name, finding the file, entering it.
//!
//! Both forms (`"f"` and `<f>`) search the folder of the including file first, then the `-I`
//! folders in order. Paths are normalised lexically (`a/./b/../c` is `a/c`) so that a file is
//! read once however it is named. A file that said `#pragma once` is not entered again.

use std::collections::HashSet;
use std::io::ErrorKind;
use std::path::{Component, Path, PathBuf};

use super::errors::Msg;
use super::lexer::{Cursor, Kind};
use super::pp::{MAX_INCLUDE_DEPTH, MAX_INCLUDES, Pp};
use super::token::{Tok, flag};
use crate::source::{FileId, FileSpan};

/// A path with `.` removed and `dir/..` folded, without touching the file system.
pub(crate) fn normalize(p: &Path) -> PathBuf {
    let mut out: Vec<Component> = Vec::new();
    for c in p.components() {
        match c {
            Component::CurDir => {}
            Component::ParentDir => match out.last() {
                Some(Component::Normal(_)) => {
                    out.pop();
                }
                Some(Component::RootDir) | Some(Component::Prefix(_)) => {}
                _ => out.push(c),
            },
            _ => out.push(c),
        }
    }
    out.iter().collect()
}

/// The folder part of a path ("" for a bare file name).
fn folder(p: &Path) -> PathBuf {
    p.parent().map(Path::to_path_buf).unwrap_or_default()
}

impl Pp<'_> {
    /// Processes an `#include` line (`directive` is the `include` token).
    pub fn do_include(&mut self, start: usize, directive: &Tok) {
        let name = self.include_name(directive);
        if name.is_some() {
            self.warn_extra_tokens("include");
        }
        self.finish_include_line(start);
        let Some((name, span)) = name else { return };
        if name.is_empty() {
            self.report(Msg::IncludeEmptyName, span);
            return;
        }
        self.includes += 1;
        if self.includes > MAX_INCLUDES {
            self.fatal_error(Msg::TooManyIncludes(MAX_INCLUDES), span);
            return;
        }
        let from = self.top_id();
        let Some(id) = self.find_include(&name, from, span) else {
            return;
        };
        if self.once.contains(&id) {
            return;
        }
        let depth = self.stack.iter().filter(|f| f.emit).count();
        if depth > MAX_INCLUDE_DEPTH {
            let chain = self.include_chain(id);
            self.fatal_error(Msg::IncludeTooDeep { limit: MAX_INCLUDE_DEPTH, chain }, span);
            return;
        }
        self.note_read(id);
        let emit = self.stack.last().is_some_and(|f| f.emit);
        self.enter(id, emit);
    }

    fn finish_include_line(&mut self, start: usize) {
        if let Some(fc) = self.stack.last() {
            let ft = fc.text.clone();
            let mut c = Cursor::new(&ft.clean, fc.pos);
            let unterminated = c.skip_line();
            self.set_pos(c.pos);
            if let Some(p) = unterminated {
                self.report_unterminated_comment(p);
            }
        }
        self.end_group(start);
    }

    /// The file name of an `#include` line and its span; reports a malformed one.
    fn include_name(&mut self, directive: &Tok) -> Option<(String, FileSpan)> {
        let fc = self.stack.last()?;
        let ft = fc.text.clone();
        let mut c = Cursor::new(&ft.clean, fc.pos);
        c.skip_ws();
        let s = ft.clean.as_bytes();
        let open = c.pos;
        let close = match c.peek() {
            Some(b'"') => Some(b'"'),
            Some(b'<') => Some(b'>'),
            _ => None,
        };
        if let Some(close) = close {
            let end =
                s[open + 1..].iter().position(|&b| b == close || b == b'\n').map(|p| open + 1 + p);
            return match end {
                Some(e) if s[e] == close => {
                    self.set_pos(e + 1);
                    let name = ft.clean[open + 1..e].to_string();
                    let lo = ft.raw(open as u32);
                    let span = FileSpan::new(self.top_id(), lo, ft.raw_end(e as u32 + 1));
                    Some((name, span))
                }
                _ => {
                    self.report(Msg::IncludeExpectsName, self.point(open));
                    None
                }
            };
        }
        // `#include MACRO`: expand, then read a string literal or `<` tokens `>`.
        let toks = self.lex_rest();
        let Some(first) = toks.first().copied() else {
            self.report(Msg::IncludeExpectsName, self.after(directive));
            return None;
        };
        let expanded = self.expand_list(toks);
        let span = self.tok_span(&first);
        match expanded.first() {
            Some(t) if t.kind == Kind::Str => {
                let text = self.interner.get(t.sym);
                let name = text[1..text.len() - 1].to_string();
                Some((name, span))
            }
            Some(t) if self.interner.get(t.sym) == "<" => {
                let mut name = String::new();
                for (i, t) in expanded[1..].iter().enumerate() {
                    let text = self.interner.get(t.sym);
                    if text == ">" {
                        return Some((name, span));
                    }
                    if i > 0 && t.has(flag::WS) {
                        name.push(' ');
                    }
                    name.push_str(text);
                }
                self.report(Msg::IncludeExpectsName, span);
                None
            }
            _ => {
                self.report(Msg::IncludeExpectsName, span);
                None
            }
        }
    }

    /// Finds and loads an included file; reports it when it cannot be found or read.
    fn find_include(&mut self, name: &str, from: FileId, span: FileSpan) -> Option<FileId> {
        let spelled = Path::new(name);
        let includer = self.files.get(from);
        let mut candidates: Vec<(PathBuf, PathBuf)> = Vec::new(); // (path, display name)
        let mut searched: Vec<PathBuf> = Vec::new();
        if spelled.is_absolute() {
            candidates.push((normalize(spelled), normalize(spelled)));
        } else {
            let dir = folder(&includer.path);
            let shown = folder(Path::new(&includer.name));
            candidates.push((normalize(&dir.join(spelled)), normalize(&shown.join(spelled))));
            searched.push(dir);
            for dir in &self.opts.include_dirs {
                let p = normalize(&dir.join(spelled));
                candidates.push((p.clone(), p));
                searched.push(dir.clone());
            }
        }
        for (path, shown) in candidates {
            if let Some(id) = self.files.find(&path) {
                return Some(id);
            }
            if self.missing.contains(&path) {
                continue;
            }
            match self.loader.load(&path) {
                Ok(text) => {
                    let shown = shown.to_string_lossy().into_owned();
                    return Some(self.files.add(path, shown, text));
                }
                Err(e)
                    if matches!(
                        e.kind(),
                        ErrorKind::NotFound | ErrorKind::NotADirectory | ErrorKind::IsADirectory
                    ) =>
                {
                    self.missing.insert(path);
                }
                Err(e) => {
                    self.report(Msg::IncludeReadError { path, error: e.to_string() }, span);
                    return None;
                }
            }
        }
        if spelled.is_absolute() {
            searched.clear();
        }
        self.report(Msg::IncludeNotFound { name: name.to_string(), searched }, span);
        None
    }

    /// The names of the files on the include stack and the one being included, cut after the
    /// first file that repeats.
    fn include_chain(&self, next: FileId) -> Vec<String> {
        let mut names: Vec<String> = self
            .stack
            .iter()
            .filter(|f| f.emit)
            .map(|f| self.files.get(f.id).name.clone())
            .collect();
        names.push(self.files.get(next).name.clone());
        let mut seen = HashSet::new();
        let mut chain = Vec::new();
        for n in &names {
            chain.push(n.clone());
            if !seen.insert(n.clone()) {
                chain.push("...".to_string());
                return chain;
            }
        }
        if chain.len() > 8 {
            let tail = chain.split_off(chain.len() - 3);
            chain.truncate(4);
            chain.push("...".to_string());
            chain.extend(tail);
        }
        chain
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normalize_folds_dots_lexically() {
        assert_eq!(normalize(Path::new("a/./b/../c.h")), PathBuf::from("a/c.h"));
        assert_eq!(normalize(Path::new("./x.h")), PathBuf::from("x.h"));
        assert_eq!(normalize(Path::new("../up/x.h")), PathBuf::from("../up/x.h"));
        assert_eq!(normalize(Path::new("a/../../x.h")), PathBuf::from("../x.h"));
        assert_eq!(normalize(Path::new("/r/../x.h")), PathBuf::from("/x.h"));
        assert_eq!(folder(Path::new("main.sl")), PathBuf::new());
        assert_eq!(folder(Path::new("s/main.sl")), PathBuf::from("s"));
    }
}
