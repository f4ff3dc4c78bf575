//! Rendering diagnostics as text: `file:line:column`, the source line and a caret, through
//! codespan-reporting.

use codespan_reporting::diagnostic as cs;
use codespan_reporting::files::{Error as FilesError, Files};
use codespan_reporting::term;

use super::{Diagnostic, Severity};
use crate::source::{FileId, SourceFiles};

/// How rendered diagnostics look.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum RenderStyle {
    /// Several lines: header, `--> file:line:column`, the source line with a caret, notes.
    #[default]
    Rich,
    /// One line: `file:line:column: error: message` (for `cargo:warning` and logs).
    Short,
}

impl<'a> Files<'a> for SourceFiles {
    type FileId = FileId;
    type Name = &'a str;
    type Source = &'a str;

    fn name(&'a self, id: FileId) -> Result<&'a str, FilesError> {
        self.check(id)?;
        Ok(&self.get(id).name)
    }

    fn source(&'a self, id: FileId) -> Result<&'a str, FilesError> {
        self.check(id)?;
        Ok(&self.get(id).text)
    }

    fn line_index(&'a self, id: FileId, byte_index: usize) -> Result<usize, FilesError> {
        self.check(id)?;
        Ok(self.get(id).line_index(byte_index as u32))
    }

    fn line_range(
        &'a self,
        id: FileId,
        line_index: usize,
    ) -> Result<std::ops::Range<usize>, FilesError> {
        self.check(id)?;
        let f = self.get(id);
        if line_index >= f.line_count() {
            return Err(FilesError::LineTooLarge { given: line_index, max: f.line_count() - 1 });
        }
        let start = f.line_start(line_index) as usize;
        let end = if line_index + 1 < f.line_count() {
            f.line_start(line_index + 1) as usize
        } else {
            f.text.len()
        };
        Ok(start..end)
    }
}

impl SourceFiles {
    fn check(&self, id: FileId) -> Result<(), FilesError> {
        if (id.0 as usize) < self.len() { Ok(()) } else { Err(FilesError::FileMissing) }
    }
}

fn to_codespan(files: &SourceFiles, d: &Diagnostic) -> cs::Diagnostic<FileId> {
    let severity = match d.severity {
        Severity::Error => cs::Severity::Error,
        Severity::Warning => cs::Severity::Warning,
        Severity::Note => cs::Severity::Note,
    };
    let clamp = |span: crate::source::FileSpan| {
        let len = files.get(span.file).text.len();
        let lo = (span.lo as usize).min(len);
        let hi = (span.hi as usize).clamp(lo, len);
        lo..hi
    };
    let mut labels = vec![
        cs::Label::primary(d.primary.span.file, clamp(d.primary.span))
            .with_message(d.primary.message.clone()),
    ];
    for l in &d.labels {
        labels
            .push(cs::Label::secondary(l.span.file, clamp(l.span)).with_message(l.message.clone()));
    }
    cs::Diagnostic::new(severity)
        .with_message(d.message.clone())
        .with_labels(labels)
        .with_notes(d.notes.clone())
}

/// Renders one diagnostic as plain text (no colour), ending with a newline.
pub fn render(files: &SourceFiles, d: &Diagnostic, style: RenderStyle) -> String {
    let config = term::Config {
        display_style: match style {
            RenderStyle::Rich => term::DisplayStyle::Rich,
            RenderStyle::Short => term::DisplayStyle::Short,
        },
        chars: term::Chars::ascii(),
        ..term::Config::default()
    };
    match term::emit_into_string(&config, files, &to_codespan(files, d)) {
        Ok(s) => s,
        // Only reachable with a span into a file that is not in `files`: still say something.
        Err(_) => format!("{}: {}\n", severity_word(d.severity), d.message),
    }
}

/// Renders every diagnostic in order, separated as a compiler would print them.
pub fn render_all<'a>(
    files: &SourceFiles,
    diags: impl IntoIterator<Item = &'a Diagnostic>,
    style: RenderStyle,
) -> String {
    let mut out = String::new();
    for d in diags {
        out.push_str(&render(files, d, style));
        if style == RenderStyle::Rich {
            out.push('\n');
        }
    }
    out
}

fn severity_word(s: Severity) -> &'static str {
    match s {
        Severity::Error => "error",
        Severity::Warning => "warning",
        Severity::Note => "note",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::source::FileSpan;

    #[test]
    fn rich_rendering_names_file_line_column_and_shows_a_caret() {
        let mut files = SourceFiles::new();
        let f = files.add("a.sl", "a.sl", "surface s()\n{\n    Ci = 1\n}\n".to_string());
        // The caret sits just after `1` on line 3 (column 11).
        let d = Diagnostic::error("expected ';' after this statement", FileSpan::new(f, 24, 24))
            .with_label_message("add ';' here");
        let text = render(&files, &d, RenderStyle::Rich);
        assert!(text.starts_with("error: expected ';' after this statement\n"), "{text}");
        assert!(text.contains("--> a.sl:3:11"), "{text}");
        assert!(text.contains("3 |     Ci = 1"), "{text}");
        assert!(text.contains("^ add ';' here"), "{text}");
    }

    #[test]
    fn short_rendering_is_one_line() {
        let mut files = SourceFiles::new();
        let f = files.add("b.sl", "b.sl", "x\ny\n".to_string());
        let d = Diagnostic::warning("unused variable `y`", FileSpan::new(f, 2, 3));
        assert_eq!(
            render(&files, &d, RenderStyle::Short),
            "b.sl:2:1: warning: unused variable `y`\n"
        );
    }
}
