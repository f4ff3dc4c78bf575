//! `cpp`-style output: the expanded text with `#line` markers where the origin jumps.

use super::Expanded;
use super::expand::quote;
use crate::source::SourceFiles;

/// The expanded text with a `#line N "file"` line before each output line whose presumed
/// position does not simply follow the line before it (the first line, the start and end of
/// an included file, the line after a `#line` directive).
pub fn with_line_markers(expanded: &Expanded, files: &SourceFiles) -> String {
    let text = &expanded.text;
    let mut out = String::with_capacity(text.len() + text.len() / 16);
    let mut marks = expanded.line_marks.iter().peekable();
    // Presumed (name, line) of the next output line, once known.
    let mut current: Option<(String, u32)> = None;
    let mut offset = 0u32;
    for line in text.split_inclusive('\n') {
        let mut mark = None;
        while let Some(m) = marks.peek() {
            if m.out > offset {
                break;
            }
            mark = marks.next();
        }
        if let Some(m) = mark {
            let name = match &m.name {
                Some(n) => n.clone(),
                None => files.get(m.file).name.clone(),
            };
            let expected = Some((name.clone(), m.line));
            if current != expected {
                out.push_str(&format!("#line {} {}\n", m.line, quote(&name)));
                current = expected;
            }
        }
        out.push_str(line);
        if let Some((_, l)) = &mut current {
            *l += 1;
        }
        offset += line.len() as u32;
    }
    out
}
