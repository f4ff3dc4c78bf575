//! The map from the preprocessor's output back to original files.
//!
//! The expanded text is covered by [`Segment`]s in increasing output order. A segment either
//! copies bytes of a file one to one, or holds text produced by a macro expansion, which maps as
//! a whole to the place the macro was invoked. Text not covered by any segment (newlines or
//! spaces the preprocessor inserted) maps to the end of the segment before it.

use super::{FileId, FileSpan, Span};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SegmentOrigin {
    /// Output byte `out + k` is byte `src + k` of `file`.
    File { file: FileId, src: u32 },
    /// Text produced by a macro body; index into [`SourceMap::expansions`].
    Expansion(u32),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Segment {
    /// Start of the segment in the expanded text.
    pub out: u32,
    pub len: u32,
    pub origin: SegmentOrigin,
}

/// One macro invocation whose body produced output text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Expansion {
    pub name: String,
    /// Where the (outermost) invocation stands in the source.
    pub call: FileSpan,
    /// Where the macro was defined.
    pub def: FileSpan,
}

#[derive(Clone, Debug, Default)]
pub struct SourceMap {
    segments: Vec<Segment>,
    expansions: Vec<Expansion>,
    /// The file the compilation started from; positions before every segment map here.
    root: Option<FileId>,
}

impl SourceMap {
    pub fn new(root: FileId) -> SourceMap {
        SourceMap { segments: Vec::new(), expansions: Vec::new(), root: Some(root) }
    }

    /// A map for text that was not preprocessed: the whole text is `file`, byte for byte.
    pub fn identity(file: FileId, len: u32) -> SourceMap {
        let mut map = SourceMap::new(file);
        map.push_file(0, len, file, 0);
        map
    }

    /// Records that output `out..out+len` copies `file` from byte `src`. Adjacent pieces that
    /// continue each other are merged. Segments must be pushed in increasing output order.
    pub fn push_file(&mut self, out: u32, len: u32, file: FileId, src: u32) {
        if len == 0 {
            return;
        }
        if let Some(last) = self.segments.last_mut() {
            debug_assert!(last.out + last.len <= out, "segments pushed out of order");
            if let SegmentOrigin::File { file: f, src: s } = last.origin {
                if f == file && last.out + last.len == out && s + last.len == src {
                    last.len += len;
                    return;
                }
            }
        }
        self.segments.push(Segment { out, len, origin: SegmentOrigin::File { file, src } });
    }

    /// Registers a macro expansion; its index is used with [`SourceMap::push_expansion`].
    pub fn add_expansion(&mut self, expansion: Expansion) -> u32 {
        self.expansions.push(expansion);
        (self.expansions.len() - 1) as u32
    }

    /// Records that output `out..out+len` came from the body of expansion `index`.
    pub fn push_expansion(&mut self, out: u32, len: u32, index: u32) {
        if len == 0 {
            return;
        }
        if let Some(last) = self.segments.last_mut() {
            if last.origin == SegmentOrigin::Expansion(index) && last.out + last.len == out {
                last.len += len;
                return;
            }
        }
        self.segments.push(Segment { out, len, origin: SegmentOrigin::Expansion(index) });
    }

    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    pub fn expansions(&self) -> &[Expansion] {
        &self.expansions
    }

    /// Index of the last segment starting at or before `pos`.
    fn segment_at(&self, pos: u32) -> Option<usize> {
        match self.segments.binary_search_by(|s| s.out.cmp(&pos)) {
            Ok(i) => Some(i),
            Err(0) => None,
            Err(i) => Some(i - 1),
        }
    }

    /// The original position of one output byte (or of the point just after the output).
    fn point(&self, pos: u32, as_end: bool) -> Option<FileSpan> {
        let i = self.segment_at(pos)?;
        let seg = self.segments[i];
        let inside = pos < seg.out + seg.len || (as_end && pos == seg.out + seg.len);
        match seg.origin {
            SegmentOrigin::File { file, src } => {
                let off = if inside { src + (pos - seg.out) } else { src + seg.len };
                Some(FileSpan::new(file, off, off))
            }
            SegmentOrigin::Expansion(e) => Some(self.expansions[e as usize].call),
        }
    }

    /// The original source range of an expanded-text span.
    ///
    /// A span inside one file maps to the same bytes; a span that starts in a macro expansion
    /// maps to the invocation; a span whose ends fall into different files is cut at the end of
    /// the piece where it starts.
    pub fn resolve(&self, span: Span) -> FileSpan {
        let Some(start) = self.point(span.lo, false) else {
            let file = self.root.unwrap_or(FileId(0));
            return FileSpan::new(file, 0, 0);
        };
        if span.hi <= span.lo {
            return FileSpan::new(start.file, start.lo, start.lo.max(start.hi));
        }
        let end = self.point(span.hi, true).unwrap_or(start);
        if end.file == start.file && end.hi >= start.lo {
            FileSpan::new(start.file, start.lo, end.hi.max(start.hi))
        } else {
            // The span leaves the piece it started in: stop at that piece's end.
            let i = self.segment_at(span.lo).expect("start resolved");
            let seg = self.segments[i];
            match seg.origin {
                SegmentOrigin::File { file, src } => FileSpan::new(file, start.lo, src + seg.len),
                SegmentOrigin::Expansion(_) => start,
            }
        }
    }

    /// The macro expansion that produced the byte at `pos`, if any.
    pub fn expansion_at(&self, pos: u32) -> Option<&Expansion> {
        let seg = self.segments[self.segment_at(pos)?];
        match seg.origin {
            SegmentOrigin::Expansion(e) if pos < seg.out + seg.len => {
                Some(&self.expansions[e as usize])
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn identity_maps_bytes_one_to_one() {
        let map = SourceMap::identity(FileId(0), 10);
        assert_eq!(map.resolve(Span::new(3, 7)), FileSpan::new(FileId(0), 3, 7));
        // The end of the text maps to the end of the file.
        assert_eq!(map.resolve(Span::new(10, 10)), FileSpan::new(FileId(0), 10, 10));
    }

    #[test]
    fn adjacent_copies_merge_and_gaps_map_to_the_previous_end() {
        let mut map = SourceMap::new(FileId(0));
        map.push_file(0, 5, FileId(0), 0);
        map.push_file(5, 5, FileId(0), 5);
        assert_eq!(map.segments().len(), 1);
        // output 10..12 is inserted text (not covered), then 12.. copies file 1.
        map.push_file(12, 4, FileId(1), 100);
        assert_eq!(map.resolve(Span::new(11, 11)), FileSpan::new(FileId(0), 10, 10));
        assert_eq!(map.resolve(Span::new(13, 15)), FileSpan::new(FileId(1), 101, 103));
        // Crossing from file 0 into file 1 is cut at the end of file 0's piece.
        assert_eq!(map.resolve(Span::new(8, 14)), FileSpan::new(FileId(0), 8, 10));
    }

    #[test]
    fn macro_text_maps_to_the_invocation() {
        let mut map = SourceMap::new(FileId(0));
        map.push_file(0, 4, FileId(0), 0);
        let call = FileSpan::new(FileId(0), 4, 9);
        let e = map.add_expansion(Expansion {
            name: "TWO".into(),
            call,
            def: FileSpan::new(FileId(0), 20, 30),
        });
        map.push_expansion(4, 3, e);
        map.push_file(7, 2, FileId(0), 9);
        assert_eq!(map.resolve(Span::new(5, 6)), call);
        assert_eq!(map.expansion_at(5).map(|e| e.name.as_str()), Some("TWO"));
        assert_eq!(map.expansion_at(7), None);
        assert_eq!(map.resolve(Span::new(0, 9)), FileSpan::new(FileId(0), 0, 11));
    }
}
